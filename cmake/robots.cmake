# The robots. Each has two homes, one on each side of the split the robots' boards need:
#
#   common/robots/<robot>/    its control interface (CCI devices), its device table, its robot
#                             state for the behavioral toolkit, its HIL codecs: cross-compiles
#                             for the robot
#   plugins/robots/<robot>/   its entity type, simulated devices, Lua binding and drawing
#
# Adding a robot is adding its two folders and its name to this list (docs/adding-a-robot.md).
# The device table of robot R is the macro SWARMANOID_<R upper-cased>_DEVICES in
# common/robots/R/R_devices.h; its Lua binding, when it has one, is plugins/robots/R/lua_R.cpp.
set(SWARMANOID_ROBOTS footbot handbot eyebot epuck)
