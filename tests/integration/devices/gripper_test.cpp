// Gripping: a locked gripper touching a gripping ring makes one compound body that moves with
// the mean of the motions of its members with wheels, keeps their relative poses, is seen by both robots'
// sensors, and comes apart when the gripper opens. Turrets: passive, the body turns under the
// turret; driven, the compound turns as one.
#include <cmath>

#include "common/robots/footbot/ci_footbot_gripper_actuator.h"
#include "common/robots/footbot/ci_footbot_turret_actuator.h"
#include "common/robots/footbot/ci_footbot_turret_torque_sensor.h"
#include "integration/devices/devices_harness.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;

namespace {

const char* kGripperDevices = "<footbot_gripper/><footbot_turret/>";
const char* kGripperSensors = "<footbot_gripper/><footbot_turret_encoder/><footbot_turret_torque/>";

// fb0 at the origin facing +x, backing away at `speed` cm/s; fb1 0.18 m ahead, its ring 0.01 m
// from fb0's jaws (at 0.085 m).
std::unique_ptr<sim::Simulation> Pair(double left, double right) {
  Experiment e;
  e.controllers = "<controllers>" + WheelsConfig("puller", left, right, kGripperDevices, kGripperSensors) +
                  WheelsConfig("still", 0, 0, kGripperDevices, kGripperSensors) + "</controllers>";
  e.arena = FootBot("fb0", "0,0,0", 0, "puller") + FootBot("fb1", "0.18,0,0", 0, "still");
  return Load(e.Text());
}

double X(sim::Simulation& s, const std::string& id) { return RobotNamed(s, id).body.position.x(); }
double Gap(sim::Simulation& s) {
  return (RobotNamed(s, "fb1").body.position - RobotNamed(s, "fb0").body.position).norm();
}

}  // namespace

TEST_CASE("gripping: the compound moves with the mean motion and comes apart when opened") {
  NoWarnings no_warnings;
  auto s = Pair(-5, -5);  // 0.5 cm per tick backwards
  auto& gripper = ActuatorOf<CCI_FootBotGripperActuator>(*s, "fb0");
  s->Step();  // not gripping yet: fb0 backs away alone
  CHECK(X(*s, "fb0") == Approx(-0.005).margin(1e-12));
  CHECK(X(*s, "fb1") == 0.18);
  CHECK_FALSE(SensorOf<CCI_FootBotGripperSensor>(*s, "fb0").GetReading().gripping);

  // Back to 0.01 m from the ring: the jaws are 0.015 m away. Lock: gripped in this tick's act.
  gripper.Lock();
  for (int i = 0; i < 10; ++i) s->Step();
  // Both move at the mean of (-0.005, 0) = -0.0025 m per tick.
  CHECK(X(*s, "fb0") == Approx(-0.005 - 0.025).margin(1e-12));
  CHECK(X(*s, "fb1") == Approx(0.18 - 0.025).margin(1e-12));
  CHECK(Gap(*s) == Approx(0.185).margin(1e-12));
  const auto& held = SensorOf<CCI_FootBotGripperSensor>(*s, "fb0").GetReading();
  CHECK(held.gripping);
  CHECK_FALSE(held.gripped);
  CHECK(held.aperture.Value() == 0.0);
  const auto& holding = SensorOf<CCI_FootBotGripperSensor>(*s, "fb1").GetReading();
  CHECK_FALSE(holding.gripping);
  CHECK(holding.gripped);
  // Traction: m (actual - own) / dt^2 = 1.6 (-0.0025 - -0.005) / 0.01 = 0.4 N forward on fb0
  // (the load holds it back), -0.4 N on fb1 (pulled backwards).
  CHECK(SensorOf<CCI_FootBotTurretTorqueSensor>(*s, "fb0").GetReading().traction_n.x() == Approx(0.4).margin(1e-9));
  CHECK(SensorOf<CCI_FootBotTurretTorqueSensor>(*s, "fb1").GetReading().traction_n.x() == Approx(-0.4).margin(1e-9));
  CHECK(SensorOf<CCI_FootBotTurretTorqueSensor>(*s, "fb0").GetReading().traction_n.y() == Approx(0.0).margin(1e-9));

  // Open: the next tick fb0 backs away alone again.
  gripper.Open();
  for (int i = 0; i < 10; ++i) s->Step();
  CHECK(X(*s, "fb0") == Approx(-0.03 - 0.05).margin(1e-12));
  CHECK(X(*s, "fb1") == Approx(0.155).margin(1e-12));
  CHECK_FALSE(SensorOf<CCI_FootBotGripperSensor>(*s, "fb0").GetReading().gripping);
  CHECK_FALSE(SensorOf<CCI_FootBotGripperSensor>(*s, "fb1").GetReading().gripped);
  CHECK(SensorOf<CCI_FootBotTurretTorqueSensor>(*s, "fb0").GetReading().traction_n.norm() == 0.0);
  no_warnings.Check();
}

TEST_CASE("gripping: nothing within reach, nothing gripped; a locked gripper grips what comes within reach") {
  Experiment e;
  e.controllers = "<controllers>" + WheelsConfig("pusher", 5, 5, kGripperDevices, kGripperSensors) +
                  WheelsConfig("still", 0, 0, kGripperDevices, kGripperSensors) + "</controllers>";
  // fb1 0.25 m ahead: its ring is 0.08 m from fb0's jaws.
  e.arena = FootBot("fb0", "0,0,0", 0, "pusher") + FootBot("fb1", "0.25,0,0", 0, "still");
  auto s = Load(e.Text());
  ActuatorOf<CCI_FootBotGripperActuator>(*s, "fb0").Lock();
  s->Step();
  CHECK_FALSE(RobotNamed(*s, "fb0").FindPart<sim::GripperLinkPart>()->gripped);
  // 0.5 cm per tick: the gap of 0.08 m shrinks to 0.02 m (reach) after 12 ticks, gripped then.
  for (int i = 0; i < 20; ++i) s->Step();
  CHECK(RobotNamed(*s, "fb0").FindPart<sim::GripperLinkPart>()->gripped == &RobotNamed(*s, "fb1"));
  // Pushing together now: fb1 moves at half fb0's speed, and they never overlap.
  CHECK(Gap(*s) >= 0.17 - 1e-9);
  CHECK(X(*s, "fb1") > 0.25);
}

TEST_CASE("gripping a hand-bot's ring: the compound drags the hand-bot") {
  Experiment e;
  e.controllers = "<controllers>" + WheelsConfig("puller", -4, -4, "<footbot_gripper/>", "<footbot_gripper/>") +
                  R"(<test_throwing_controller id="idle" library="libtest_controllers"><params throw_at="1000000"/></test_throwing_controller>)"
                  "</controllers>";
  // The hand-bot's ring (r 0.13 m, 0.07-0.13 m high) is 0.01 m beyond fb0's jaws.
  e.arena = FootBot("fb0", "0,0,0", 0, "puller") +
            R"(<hand-bot id="hb0"><body position="0.225,0,0"/><controller config="idle"/></hand-bot>)";
  auto s = Load(e.Text());
  ActuatorOf<CCI_FootBotGripperActuator>(*s, "fb0").Lock();
  for (int i = 0; i < 10; ++i) s->Step();
  // The compound moves with the mean motion of its members with wheels (thesis §5.1.2): the
  // hand-bot has none, so its zero does not count: -0.004 m per tick for both.
  CHECK(X(*s, "fb0") == Approx(-0.04).margin(1e-12));
  CHECK(X(*s, "hb0") == Approx(0.185).margin(1e-12));
  CHECK(SensorOf<CCI_FootBotGripperSensor>(*s, "fb0").GetReading().gripping);
}

TEST_CASE("gripping with a passive turret: the body turns under the turret, the compound stays") {
  auto s = Pair(-5, 5);  // fb0 turns in place, CCW
  ActuatorOf<CCI_FootBotGripperActuator>(*s, "fb0").Lock();
  for (int i = 0; i < 10; ++i) s->Step();
  // Rotation of fb0 alone: (r - l) / L dt = 0.1 / 0.14 * 0.1 rad per tick.
  const double w = 0.1 / 0.14 * 0.1;
  CHECK(RobotNamed(*s, "fb0").body.yaw.Value() == Approx(10 * w).margin(1e-9));
  CHECK(RobotNamed(*s, "fb1").body.position.x() == Approx(0.18).margin(1e-12));
  CHECK(RobotNamed(*s, "fb1").body.yaw.Value() == Approx(0.0).margin(1e-12));
  // The turret stayed on fb1's ring: it turned back by as much as the body turned. The encoder
  // read it at the start of tick 10, after 9 ticks of turning.
  CHECK(SensorOf<CCI_FootBotTurretEncoderSensor>(*s, "fb0").GetRotation().Value() == Approx(-9 * w).margin(1e-9));
}

TEST_CASE("gripping with a driven turret: the compound turns as one about its centre") {
  auto s = Pair(-5, 5);
  ActuatorOf<CCI_FootBotTurretActuator>(*s, "fb0").SetRotation(math::Radians(0));
  ActuatorOf<CCI_FootBotGripperActuator>(*s, "fb0").Lock();
  for (int i = 0; i < 10; ++i) s->Step();
  // The mean of fb0's rotation w and fb1's 0, about the centre (0.09, 0), each tick.
  const double w = 0.5 * 0.1 / 0.14 * 0.1;
  const double a = 10 * w;
  CHECK(RobotNamed(*s, "fb0").body.yaw.Value() == Approx(a).margin(1e-9));
  CHECK(RobotNamed(*s, "fb1").body.yaw.Value() == Approx(a).margin(1e-9));
  CHECK(RobotNamed(*s, "fb1").body.position.x() == Approx(0.09 + 0.09 * std::cos(a)).margin(1e-9));
  CHECK(RobotNamed(*s, "fb1").body.position.y() == Approx(0.09 * std::sin(a)).margin(1e-9));
  CHECK(Gap(*s) == Approx(0.18).margin(1e-12));
  CHECK(SensorOf<CCI_FootBotTurretEncoderSensor>(*s, "fb0").GetRotation().Value() == Approx(0.0).margin(1e-12));
}
