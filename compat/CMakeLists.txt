# compat/: layers that run other simulators' projects on swarmanoid.
add_subdirectory(argos3)
