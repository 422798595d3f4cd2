-- A diffusion controller written against ARGoS3's Lua API (robot.wheels, robot.proximity,
-- robot.leds, robot.range_and_bearing, robot.random, log): straight on, turning away from
-- what the proximity ring sees; LEDs green when the way is clear, red while turning.
local turns = 0
local heard = "nothing"

function init()
   robot.leds.set_all_colors("green")
   log("init ", robot.id)
end

function step()
   -- ARGoS3's ranges: uniform_int(n) in [0, n), uniform_int(a, b) in [a, b)
   local k = robot.random.uniform_int(3)
   assert(k >= 0 and k < 3 and k == math.floor(k), "uniform_int(3) gave " .. k)
   assert(robot.random.uniform_int(2, 3) == 2, "uniform_int(2, 3) is always 2")
   local g = robot.random.gaussian(0.01, 5)   -- standard deviation, then mean
   assert(g > 4 and g < 6, "gaussian(0.01, 5) gave " .. g)
   -- the obstacle's direction: the proximity readings as vectors
   local x, y = 0, 0
   for i = 1, #robot.proximity do
      x = x + robot.proximity[i].value * math.cos(robot.proximity[i].angle)
      y = y + robot.proximity[i].value * math.sin(robot.proximity[i].angle)
   end
   if x > 0.1 then
      turns = turns + 1
      robot.leds.set_all_colors(255, 0, 0)
      if y > 0 then robot.wheels.set_velocity(5, -5) else robot.wheels.set_velocity(-5, 5) end
   else
      robot.leds.set_all_colors("green")
      robot.wheels.set_velocity(10, 10)
   end
   robot.range_and_bearing.set_data(1, turns % 256)
   for i = 1, #robot.range_and_bearing do
      local p = robot.range_and_bearing[i]
      assert(p.range > 1, "range in cm: " .. p.range)
      heard = p.data[1]
   end
end

function reset()
   turns = 0
end

function destroy()
   log("turns: ", turns, " heard: ", heard)
end
