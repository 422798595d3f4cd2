-- Enables the camera and sets the LEDs in init(): both must hold from the first tick.
function init()
  robot.camera.enable()
  robot.leds.set_all("blue")
end

function step(state)
  log("tick " .. robot.tick .. " blobs " .. #robot.camera.blobs)
end
