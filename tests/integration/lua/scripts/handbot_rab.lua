-- Two hand-bots talk by range and bearing: each sends a byte (10 from hb0, 20 from hb1) and
-- logs what it heard and where it is.
function step()
  robot.rab.send({robot.id == "hb0" and 10 or 20})
  if robot.tick == 3 then
    local heard = robot.rab.received
    log(string.format("heard %d byte %d at x %.1f", #heard, heard[1].data[1], robot.positioning.position.x))
  end
end
