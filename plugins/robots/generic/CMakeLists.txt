# Devices shared by several robots.
swarmanoid_add_plugin(generic_devices
  differential_steering_actuator.cpp
  leds_actuator.cpp)
