#!/usr/bin/env bash
# Test: scripts/create_behavior_controller.sh generates controllers for the three robots that
# build unmodified (with -Werror) against this build tree, and the foot-bot one runs its
# experiment: robots move and the FSM changes state at the period.
#   generated_controller_test.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src="$1"; bin="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for robot in footbot handbot eyebot; do
  "$src/scripts/create_behavior_controller.sh" "gen_$robot" --robot "$robot" --root "$work/root" >/dev/null
done
# A second run without --force must refuse to overwrite.
if "$src/scripts/create_behavior_controller.sh" gen_footbot --robot footbot --root "$work/root" 2>/dev/null; then
  echo "FAIL: overwrote an existing controller without --force"; exit 1
fi
cmake -S "$src/tests/tools/user_project" -B "$work/build" -DSWARMANOID_SOURCE_DIR="$src" \
  -DSWARMANOID_BINARY_DIR="$bin" -DGENERATED_ROOT="$work/root" \
  "-DCONTROLLERS=gen_footbot;gen_handbot;gen_eyebot" >/dev/null
cmake --build "$work/build" -j2 >/dev/null || { cmake --build "$work/build" 2>&1 | tail -30; echo "FAIL: generated code does not build"; exit 1; }
cd "$work"
export SWARMANOID_PLUGIN_PATH="$work/build/plugins:${SWARMANOID_PLUGIN_PATH:-}"
"$bin/bin/swarmanoid" run "$work/root/experiments/gen_footbot.xml" --out "$work" --quiet
grep -q "^51,fb0,gen_footbot,active,rest,tired$" gen_footbot_states.csv || { cat gen_footbot_states.csv; echo "FAIL: no transition at tick 51"; exit 1; }
grep -q "^101,fb0,gen_footbot,rest,active,rested$" gen_footbot_states.csv || { echo "FAIL: no transition back at tick 101"; exit 1; }
# fb0 starts at (-0.5,-0.5) and must have moved by tick 50.
line=$(grep "^50,fb0," gen_footbot.csv)
x=$(echo "$line" | cut -d, -f4)
awk -v x="$x" 'BEGIN { exit !(x != -0.5) }' || { echo "FAIL: fb0 did not move ($line)"; exit 1; }
# The hand-bot and eye-bot experiments run where their robots exist.
for robot in handbot eyebot; do
  entity="${robot/bot/-bot}"
  if "$bin/bin/swarmanoid" query entity | grep -q " $entity "; then
    "$bin/bin/swarmanoid" run "$work/root/experiments/gen_$robot.xml" --out "$work" --quiet
  else
    echo "note: no $entity entity type installed yet: gen_$robot only built"
  fi
done
echo "generated controllers: ok"
