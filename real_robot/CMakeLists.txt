# real_robot: cross-compilation for the i.MX31 boards comes with its own issue.
