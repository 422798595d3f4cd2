# Devices shared by several robots (the robots' device tables say which carry each), and the
# pieces several robots' own devices share (proximity_rays.h, floor_sampling.h).
swarmanoid_add_plugin(generic_devices
  battery_sensor.cpp
  colored_blob_cameras.cpp
  differential_steering_actuator.cpp
  differential_steering_sensor.cpp
  leds_actuator.cpp
  positioning_sensor.cpp
  range_and_bearing.cpp)
