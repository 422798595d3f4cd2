-- The registry's utilities from a script, checked with asserts; logs "utilities ok".
function init()
  -- Functions: arguments in the declared order, optional ones with their default.
  local l, r = utility.wheels_from_vector(5, 0, 10)
  assert(l == 5 and r == 5, "straight ahead")
  l, r = utility.wheels_from_vector(0, 5, 10, "no_reverse")
  assert(l == -5 and r == 5, "a target on the left: turn in place")
  l, r = utility.wheels_from_direction(4, 0)
  assert(l == 4 and r == 4)
  assert(math.abs(utility.proximity_angle(1, 4) - math.pi / 4) < 1e-12, "positions from 1 in Lua")
  assert(math.abs(utility.normalize_angle(3 * math.pi) - math.pi) < 1e-12)
  -- An object with methods, as the C++ FilterVector.
  local f = utility.filter_vector(0.5, 2)
  assert(tostring(f) == "utility filter_vector")
  local x, y = f:filter(4, 2)
  assert(x == 2 and y == 1, "0.5 (4, 2) + 0.25 (0 + 0)")
  f:set_window(10)
  f:reset()
  x, y = f:filter(4, 2)
  assert(x == 2 and y == 1)
  -- Their errors name the utility and the argument.
  local ok, e = pcall(utility.wheels_from_vector, 0, 5, 10, "backwards")
  assert(not ok and e:find("utility.wheels_from_vector: mode: expected", 1, true), e)
  ok, e = pcall(utility.proximity_angle, 5, 4)
  assert(not ok and e:find("index: the ring has 4 sensors", 1, true), e)
  ok, e = pcall(utility.proximity_angle, 0, 4)
  assert(not ok and e:find("positions start at 1", 1, true), e)
  ok, e = pcall(f.set_window, f, 0)
  assert(not ok and e:find("window: expected 1 to 100000 ticks", 1, true), e)
  ok, e = pcall(utility.filter_vector, 2, 5)
  assert(not ok and e:find("alpha: expected a number in the open interval (0, 1)", 1, true), e)
  ok, e = pcall(utility.wheels_from_vector, "x", 0, 1)
  assert(not ok and e:find("number expected", 1, true), e)
  assert(f.no_such_method == nil)
  log("utilities ok")
end

function step() end
