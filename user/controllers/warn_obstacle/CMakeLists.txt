swarmanoid_add_controller(warn_obstacle warn_obstacle_controller.cpp)
target_link_libraries(warn_obstacle PRIVATE swarmanoid_behaviors)  # the repository's behaviors
