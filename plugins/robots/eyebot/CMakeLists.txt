# The eye-bot: its entity type, its own devices and its drawing (range and bearing is the generic device).
swarmanoid_add_plugin(eyebot
  eyebot_distance_scanner.cpp
  eyebot_drawing.cpp
  eyebot_entity.cpp
  eyebot_flight.cpp
  eyebot_light_sensor.cpp
  eyebot_pan_tilt_camera.cpp)
