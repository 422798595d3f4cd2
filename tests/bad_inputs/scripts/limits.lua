-- Scripts that try to outlast the Lua limits (tests/bad_inputs/8N_lua_*.xml and
-- tests/integration/reliability/lua_limits_test.cpp): each way of catching or hiding the
-- instruction limit or the memory limit. Every one must stop the run, naming the robot and this
-- script. params.case picks one; params.when is "load" (the main chunk) or "step".
local function loop() while true do end end
local function hog()
  local t = {}
  while true do t[#t + 1] = {} end
end

local cases = {
  -- The instruction limit, caught.
  pcall_loop = function() while true do pcall(loop) end end,
  xpcall_loop = function() xpcall(loop, loop) end,
  gc_loop = function()
    setmetatable({}, {__gc = loop})
    collectgarbage()
  end,
  resume_loop = function() while true do coroutine.resume(coroutine.create(loop)) end end,
  load_reader_loop = function() while true do load(loop) end end,
  close_loop = function()
    while true do
      pcall(function()
        local guard <close> = setmetatable({}, {__close = loop})
        error("unwind")
      end)
    end
  end,
  -- The memory limit, caught.
  pcall_alloc = function() while true do pcall(hog) end end,
  xpcall_alloc = function() xpcall(hog, hog) end,
  gc_alloc = function()
    setmetatable({}, {__gc = hog})
    collectgarbage()
  end,
  wrap_alloc = function() while true do pcall(coroutine.wrap(hog)) end end,
  -- Lua's C library, out of the hook's reach: only the watchdog stops it.
  pattern = function() return string.rep("a", 4000):find(".-.-.-.-.-.-b") end,
}

local chosen = cases[params.case]
if not chosen then error("unknown case " .. tostring(params.case)) end
if params.when == "load" then chosen() end

function step()
  chosen()
end
