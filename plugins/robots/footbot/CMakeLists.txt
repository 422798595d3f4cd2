# The foot-bot: its entity type, its own devices and its drawing.
swarmanoid_add_plugin(footbot
  beacon_actuator.cpp
  distance_scanner.cpp
  footbot_drawing.cpp
  footbot_entity.cpp
  footbot_proximity_sensor.cpp
  gripper.cpp
  ground_sensors.cpp
  light_sensor.cpp
  turret.cpp)
