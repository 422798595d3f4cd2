# The foot-bot: its entity type and its own devices.
swarmanoid_add_plugin(footbot
  footbot_entity.cpp
  footbot_proximity_sensor.cpp)
