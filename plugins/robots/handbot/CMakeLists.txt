# The hand-bot: its entity type, its own devices and its drawing (its LEDs use the generic leds actuator).
swarmanoid_add_plugin(handbot
  handbot_arms.cpp
  handbot_drawing.cpp
  handbot_entity.cpp
  handbot_gripper_proximity.cpp
  handbot_head_camera.cpp
  handbot_rope_launcher.cpp)
