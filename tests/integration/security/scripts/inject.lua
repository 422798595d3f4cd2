-- Names and messages that try to add a line of their own to an output file (an SSH key, say):
-- tests/integration/security/security_test.cpp checks that each stays inside its CSV field.
local evil = "x\nssh-ed25519 AAAAC3Nza attacker@host\n"
local target = 'a,b"c' .. evil .. "\0tail"
local label = 'go\r\n,"' .. evil

machine = fsm{
  name = 'm,"' .. evil,
  states = {"calm", target},
  transitions = {{from = "calm", to = target, label = label}},
}

function step(state)
  if params.fail == "yes" then error('a "quoted", line\nssh-ed25519 AAAAC3Nza attacker@host\n\0end') end
  if robot.tick == 2 then machine:input(label, state) end
end
