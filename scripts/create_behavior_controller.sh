#!/usr/bin/env bash
# Generates a behavior controller and its root behavior (a finite state machine) in
# user/controllers/NAME/, and an experiment that runs it in experiments/NAME.xml.
#
#   scripts/create_behavior_controller.sh NAME --robot footbot|handbot|eyebot [--root DIR] [--force]
#
# NAME: lower case letters, digits and '_', starting with a letter. The controller's XML type is
# NAME_controller; its library is libNAME. Every folder of user/controllers/ with a
# CMakeLists.txt is built automatically: rerun scripts/build, then
#   build/bin/swarmanoid run experiments/NAME.xml
set -euo pipefail
usage() { sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; }

name=""; robot=""; root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"; force=0
while [ $# -gt 0 ]; do
  case "$1" in
    --robot) robot="${2:-}"; shift 2 || { usage >&2; exit 2; };;
    --root) root="${2:-}"; shift 2 || { usage >&2; exit 2; };;
    --force) force=1; shift;;
    -h|--help) usage; exit 0;;
    -*) echo "create_behavior_controller: unknown option $1" >&2; usage >&2; exit 2;;
    *) [ -z "$name" ] || { echo "create_behavior_controller: one NAME only" >&2; exit 2; }; name="$1"; shift;;
  esac
done
[ -n "$name" ] || { usage >&2; exit 2; }
[[ "$name" =~ ^[a-z][a-z0-9_]*$ ]] || { echo "create_behavior_controller: NAME must be lower case letters, digits and '_', starting with a letter (got '$name')" >&2; exit 2; }
case "$robot" in
  footbot) state=CCI_FootBotState; entity=foot-bot; prefix=fb;;
  handbot) state=CCI_HandBotState; entity=hand-bot; prefix=hb;;
  eyebot) state=CCI_EyeBotState; entity=eye-bot; prefix=eb;;
  *) echo "create_behavior_controller: --robot must be footbot, handbot or eyebot (got '${robot}')" >&2; exit 2;;
esac
dir="$root/user/controllers/$name"
xml="$root/experiments/$name.xml"
if [ $force -eq 0 ] && { [ -e "$dir" ] || [ -e "$xml" ]; }; then
  echo "create_behavior_controller: $dir or $xml exists already (use --force to overwrite)" >&2; exit 1
fi
mkdir -p "$dir" "$root/experiments"
# CamelCase class names from the snake_case name.
class="$(echo "$name" | sed -E 's/(^|_)([a-z0-9])/\U\2/g')"
header="$robot"  # common/robots/<robot>/ci_<robot>_state.h

# --- the robot-specific parts -------------------------------------------------------------
case "$robot" in
  footbot)
    includes='#include "user/behaviors/random_walk_avoidance.h"'
    members='  behaviors::RandomWalkAvoidance explore_;'
    init='    explore_.Init(params);'
    step_active='      explore_.Step(state);
      state.SetAllLEDsColor(Color::Green());'
    step_rest='      state.SetWheelsVelocity(0.0, 0.0);
      state.SetAllLEDsColor(Color::Red());'
    params_extra='    AppendParameters(specs, explore_.Parameters());'
    link='target_link_libraries('"$name"' PRIVATE swarmanoid_behaviors)'
    devices='      <actuators><differential_steering implementation="default"/><leds implementation="default"/></actuators>
      <sensors><footbot_proximity implementation="default"/></sensors>'
    ;;
  handbot)
    includes=''
    members=''
    init=''
    step_active='      state.SetAllLEDsColor(Color::Green());'
    step_rest='      state.SetAllLEDsColor(Color::Red());'
    params_extra=''
    link=''
    devices='      <actuators><leds implementation="default"/></actuators>'
    ;;
  eyebot)
    includes=''
    members=''
    init=''
    step_active='      state.SetLightColor(Color::Green());'
    step_rest='      state.SetLightColor(Color::Red());'
    params_extra=''
    link=''
    devices='      <actuators><eyebot_rgb_light implementation="default"/></actuators>'
    ;;
esac

cat > "$dir/${name}_root_behavior.h" <<EOF
#pragma once
// The root behavior of ${name}: a finite state machine with two states.
//
//   active --(after period ticks)--> rest --(after period ticks)--> active
//
// A behavior is an FSM (thesis Fig. 4.10): add states with AddState, transitions with
// AddTransition(label, target), and feed it labels with Input(label) ("", or a label the
// current state has no transition for, does nothing). Every change is recorded for the text
// output, and a combiner asks GetStateID().
#include <memory>
#include <vector>

#include "common/behavioral_toolkit/ci_behavior.h"
#include "common/robots/${header}/ci_${header}_state.h"
#include "common/behavioral_toolkit/fsm.h"
${includes}

namespace swarmanoid::user {

class ${class}RootBehavior : public CCI_Behavior<${state}> {
 public:
  enum StateId { kActive = 0, kRest = 1 };

  ${class}RootBehavior() : CCI_Behavior("${name}") {
    AddState(kActive, "active").AddTransition("tired", kRest);
    AddState(kRest, "rest").AddTransition("rested", kActive);
    SetStartState(kActive);
  }

  // <params ${name}_period="50"/>: ticks in each state.
  void Init(const ConfigNode& params) override {
    period_ = params.GetInRange<std::uint64_t>("${name}_period", 50, 1, 1000000000);
${init}
  }

  void Step(${state}& state) override {
    Bind(state);  // transitions are stamped with the tick and reach the text output
    ++ticks_in_state_;
    if (ticks_in_state_ > period_) {
      Input(GetStateID() == kActive ? "tired" : "rested");
      ticks_in_state_ = 1;
    }
    if (GetStateID() == kActive) {
${step_active}
    } else {
${step_rest}
    }
  }

  void Reset() override {
    FSM::Reset();
    ticks_in_state_ = 0;
  }

  std::vector<ParameterSpec> Parameters() const override {
    std::vector<ParameterSpec> specs = {{"${name}_period", "uint64", "50", "ticks", "ticks spent in each state"}};
${params_extra}
    return specs;
  }

 private:
  std::uint64_t period_ = 50;     // ticks
  std::uint64_t ticks_in_state_ = 0;
${members}
};

}  // namespace swarmanoid::user
EOF

cat > "$dir/${name}.cpp" <<EOF
// ${name}: a behavior controller. Each tick: ReadState -> root behavior -> ApplyState.
#include <memory>

#include "common/behavioral_toolkit/ci_behavior_controller.h"
#include "user/controllers/${name}/${name}_root_behavior.h"

namespace swarmanoid::user {

class ${class}Controller : public CCI_BehaviorController<${state}> {
 protected:
  std::unique_ptr<Behavior> CreateRootBehavior(const ConfigNode&) override {
    return std::make_unique<${class}RootBehavior>();
  }
};

}  // namespace swarmanoid::user

SWARMANOID_REGISTER_CONTROLLER(swarmanoid::user::${class}Controller,
                               {.name = "${name}_controller",
                                .short_description = "${name}: a behavior controller (generated)",
                                .parameters = swarmanoid::user::${class}RootBehavior().Parameters()})
EOF

cat > "$dir/CMakeLists.txt" <<EOF
swarmanoid_add_controller(${name} ${name}.cpp)
${link}
EOF

cat > "$xml" <<EOF
<?xml version="1.0"?>
<!-- Runs ${name} (generated by scripts/create_behavior_controller.sh) on four ${entity}s. -->
<swarmanoid-configuration>
  <framework>
    <system threads="1"/>
    <experiment length="20" ticks_per_second="10" random_seed="1"/>
  </framework>
  <controllers>
    <${name}_controller id="ctl" library="lib${name}">
${devices}
      <params ${name}_period="50"/>
    </${name}_controller>
  </controllers>
  <arena size="4,4,2" center="0,0,1">
    <distribute>
      <position method="grid" center="0,0,0" distances="1,1,1" layout="2,2,1"/>
      <orientation method="constant" values="0,0,0"/>
      <entity quantity="4"><${entity} id="${prefix}"><controller config="ctl"/></${entity}></entity>
    </distribute>
  </arena>
  <physics_engines><kinematics2d id="k2d"/></physics_engines>
  <visualization><text file="${name}.csv" period="10" states_file="${name}_states.csv"/></visualization>
</swarmanoid-configuration>
EOF

echo "created $dir/ (${name}.cpp, ${name}_root_behavior.h, CMakeLists.txt) and $xml"
echo "build with scripts/build, then run: build/bin/swarmanoid run experiments/${name}.xml"
