-- diffusion.lua: random walk with obstacle avoidance, composed from the behavior repository.
--
-- The same two C++ behaviors as footbot_diffusion_bt_controller, in the same order on the
-- robot's state (a sequence: obstacle avoidance overrides the walk's wheels only near
-- obstacles), drawing from the same random stream: for the same seed the robots drive exactly as
-- they do with the C++ controller (tests/integration/lua/ checks it tick by tick).
--
-- <params> takes the C++ controller's attributes: random_walk_* and obstacle_avoidance_* (see
-- docs/behaviors.md), e.g. <params random_walk_max_speed="8" obstacle_avoidance_method="dummy"/>.

local walk, avoid

-- The <params> attributes "<prefix>_<name>", as {name = value}.
local function prefixed(prefix)
  local selected = {}
  for key, value in pairs(params) do
    local name = key:match("^" .. prefix .. "_(.+)$")
    if name then selected[name] = value end
  end
  return selected
end

function init()
  walk = behavior("random_walk", prefixed("random_walk"))
  avoid = behavior("obstacle_avoidance", prefixed("obstacle_avoidance"))
end

function step(state)
  walk:step(state)
  avoid:step(state)
end

function reset()
  walk:reset()
  avoid:reset()
end
