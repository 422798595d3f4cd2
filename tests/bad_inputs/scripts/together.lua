-- Holds params.mb megabytes (tests/integration/reliability/lua_limits_test.cpp: many robots
-- running it reach the limit of all scripts together before any reaches its own).
held = {}
for i = 1, tonumber(params.mb) do held[i] = string.rep(string.char(64 + i % 26), 1024 * 1024) end
function step() end
