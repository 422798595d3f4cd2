-- Uses ARGoS3's name for the omnidirectional camera, which swarmanoid calls robot.camera.
function step()
   robot.colored_blob_omnidirectional_camera.enable()
end
