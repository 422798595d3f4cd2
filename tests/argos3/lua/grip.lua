-- Grips what is in front (ARGoS3's robot.gripper.lock_positive) and backs away with it.
function step()
   robot.gripper.lock_positive()
   robot.wheels.set_velocity(-5, -5)
end
