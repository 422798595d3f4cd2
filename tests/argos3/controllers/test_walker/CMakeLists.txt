add_library(test_walker SHARED test_walker.h test_walker.cpp)
target_link_libraries(test_walker
  argos3core_simulator
  argos3plugin_simulator_footbot
  argos3plugin_simulator_genericrobot)
