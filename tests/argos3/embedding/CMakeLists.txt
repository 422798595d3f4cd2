# A program that embeds the simulation in its own main, as ARGoS3 programs that run many
# simulations do (ARGoS3's examples: embedding/mpga).
add_executable(reset_twice reset_twice.cpp)
target_link_libraries(reset_twice
  argos3core_simulator
  argos3plugin_simulator_footbot)
