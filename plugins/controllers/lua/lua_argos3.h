#pragma once
// ARGoS3's Lua API on swarmanoid's robot table, for the <lua_controller> of an ARGoS3 file (the
// translation marks it api="argos3"): ARGoS3's names where swarmanoid has the device under
// another name or unit (robot.leds.set_all_colors, robot.range_and_bearing in cm,
// robot.random.uniform_int's half-open range, gaussian(sd, mean), logerr...), and for what it
// lacks, an error at the script's line naming what to use instead.
#include "plugins/controllers/lua/lua_context.h"

namespace swarmanoid::lua {

// Runs in the robot's Lua state after the robot table and the toolkit are installed.
void InstallArgos3Api(Context& context);

}  // namespace swarmanoid::lua
