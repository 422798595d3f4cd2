#!/usr/bin/env bash
# Test: the target scripts/demo builds (swarmanoid_sim) is the swarmanoid command and the
# libraries it loads, and none of the test suites, fuzz targets or the ARM cross build.
#   demo_target_test.sh BINARY_DIR
set -euo pipefail
bin="$1"
[ -f "$bin/Makefile" ] || { echo "skipped: not a Makefile build"; exit 77; }
plan="$(cmake --build "$bin" --target swarmanoid_sim -- -n 2>/dev/null)"
for wanted in swarmanoid swarmanoid_footbot swarmanoid_kinematics2d swarmanoid_text footbot_diffusion; do
  grep -q "/$wanted.dir/" <<< "$plan" || { echo "FAIL: swarmanoid_sim does not build $wanted"; exit 1; }
done
extra="$(grep -oE "/(integration_tests|unit_tests|simulator_unit_tests|fuzz_[a-z_]+|swarmanoid_robot_arm|[a-z_]*test[a-z_]*)\.dir/" <<< "$plan" | sort -u || true)"
[ -z "$extra" ] || { echo "FAIL: swarmanoid_sim also builds: $extra"; exit 1; }
echo "demo target: ok"
