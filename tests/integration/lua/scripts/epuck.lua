-- An e-puck driven from Lua: forward at 5 cm/s, ring green, body LED blue; at tick 3 it logs
-- what its binding offers.
function step()
  robot.wheels.set_velocity(5, 5)
  robot.leds.set_all("green")
  robot.leds.set(9, "blue")
  if robot.tick == 3 then
    log(string.format("%s with %d IR sensors, %d ground sensors, %d LEDs, ground %.1f", robot.type,
                      #robot.proximity, #robot.ground, robot.leds.count, robot.ground[2].value))
  end
end
