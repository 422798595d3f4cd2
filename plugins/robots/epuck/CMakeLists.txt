# The e-puck: its entity type, its own devices (proximity ring, ground sensors) and its drawing;
# its wheels, LEDs, range and bearing, camera, positioning and battery are the generic devices.
# Its Lua binding (lua_epuck.cpp) is compiled into the Lua host (plugins/controllers/lua/).
swarmanoid_add_plugin(epuck
  epuck_drawing.cpp
  epuck_entity.cpp
  epuck_ground_sensor.cpp
  epuck_proximity_sensor.cpp)
