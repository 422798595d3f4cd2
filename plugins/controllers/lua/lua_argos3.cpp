#include "plugins/controllers/lua/lua_argos3.h"

#include <string_view>

namespace swarmanoid::lua {
namespace {

// Lua, run once per robot: plain functions over swarmanoid's own, so that the sandbox and the
// instruction and memory limits apply as to the script itself.
constexpr std::string_view kArgos3Api = R"lua(
local robot, error, type, setmetatable, pcall, floor, log_fn = robot, error, type, setmetatable, pcall, math.floor, log

-- ARGoS3's colours: a name, or red, green, blue as three numbers.
local function colour(r, g, b)
  if g == nil then return r end
  return {r, g, b}
end

-- A table for an ARGoS3 device that swarmanoid has under another name or not at all: any use
-- stops the script at the line using it.
local function missing(name, instead)
  local function fail() error("ARGoS3's robot." .. name .. " is not available here: " .. instead, 2) end
  return setmetatable({}, {__index = fail, __newindex = fail, __call = fail, __len = fail})
end

-- LEDs: the foot-bot's ARGoS3 LED 13 is its beacon (when the controller has footbot_beacon).
local leds, beacon = robot.leds, robot.beacon
local has_beacon = beacon ~= nil and robot.type == "foot-bot"
local function set_beacon(c)
  if has_beacon and not pcall(beacon.set, c) then has_beacon = false end
end
if leds then
  leds.set_all_colors = function(r, g, b)
    local c = colour(r, g, b)
    leds.set_all(c)
    set_beacon(c)
  end
  leds.set_single_color = function(i, r, g, b)
    local c = colour(r, g, b)
    if i == 13 and robot.type == "foot-bot" then set_beacon(c) else leds.set(i, c) end
  end
end

-- Random numbers, from the robot's stream: ARGoS3's argument orders and ranges.
local random = robot.random
local uniform, uniform_int, gaussian = random.uniform, random.uniform_int, random.gaussian
random.uniform_int = function(a, b)  -- [0, a) or [a, b), as ARGoS3
  if b == nil then a, b = 0, a end
  a, b = floor(a), floor(b)
  if b <= a then return a end
  return uniform_int(a, b - 1)
end
random.gaussian = function(sd, mean) return gaussian(mean or 0, sd) end
random.exponential = function(mean) return -mean * math.log(1 - uniform()) end
random.poisson = function(mean)  -- Knuth's method, in chunks of mean 30
  local total = 0
  while mean > 0 do
    local chunk = mean < 30 and mean or 30
    mean = mean - chunk
    local limit, product = math.exp(-chunk), uniform()
    while product > limit do
      total = total + 1
      product = product * uniform()
    end
  end
  return total
end

-- Range and bearing: ARGoS3's readings (range in cm) and set_data/clear_data.
local rab = robot.rab
if rab then
  local payload = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0}
  local function send() rab.send(payload) end
  robot.range_and_bearing = setmetatable({
    set_data = function(i, v)
      if type(i) == "table" then
        for k = 1, #payload do payload[k] = i[k] or 0 end
      else
        payload[i] = v
      end
      send()
    end,
    clear_data = function()
      for k = 1, #payload do payload[k] = 0 end
      send()
    end,
  }, {
    __index = function(_, i)
      if type(i) ~= "number" then return nil end
      local p = rab.received[i]
      if p == nil then return nil end
      return {range = p.range * 100, horizontal_bearing = p.bearing, vertical_bearing = p.elevation, data = p.data}
    end,
    __len = function() return #rab.received end,
  })
end

-- The gripper: ARGoS3 locks to one side or the other; here it locks.
local gripper = robot.gripper
if gripper and gripper.lock then
  gripper.lock_positive = function() gripper.lock() end
  gripper.lock_negative = function() gripper.lock() end
  gripper.unlock = function() gripper.open() end
end

if robot.camera and not robot.colored_blob_omnidirectional_camera then
  robot.colored_blob_omnidirectional_camera = missing("colored_blob_omnidirectional_camera",
    "use robot.camera (robot.camera.enable(), robot.camera.blobs[i].distance in metres, .angle, .color a name or \"r,g,b\")")
end
for name, instead in pairs({
  differential_steering = "use robot.wheels (velocity_left, velocity_right, distance_left, distance_right in cm)",
  directional_leds = "swarmanoid has no directional LEDs: use robot.leds",
  colored_blob_perspective_camera = "swarmanoid's foot-bot has no front camera: use robot.camera",
  quadrotor = "use robot.flight.set_target(x, y, z [, yaw]) on the eye-bot",
}) do
  if rawget(robot, name) == nil then robot[name] = missing(name, instead) end
end

-- ARGoS3's log and logerr write their arguments one after the other, as one line.
local select, tostring, concat = select, tostring, table.concat
local function line(...)
  local parts = {}
  for i = 1, select("#", ...) do parts[i] = tostring((select(i, ...))) end
  return concat(parts)
end
log = function(...) log_fn(line(...)) end
logerr = function(...) log_fn("[error] " .. line(...)) end
)lua";

}  // namespace

void InstallArgos3Api(Context& context) { context.RunString(kArgos3Api, "ARGoS3 Lua API"); }

}  // namespace swarmanoid::lua
