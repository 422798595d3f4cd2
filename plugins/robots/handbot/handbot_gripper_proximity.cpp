// handbot_gripper_proximity:default — 12 infrared sensors around each gripper.
//
// Sensor j of a gripper looks out from the gripper's rim, perpendicular to its arm, at
// j * 30 degrees about the arm's axis plus the gripper's rotation:
//
//   seen along the arm (from the head)        j = 0 points to the arm's left, j = 3 up,
//                 3                            j = 6 right, j = 9 down (gripper rotation 0)
//             4   |   2
//          6 ---( o )--- 0
//             8   |   10
//                 9
//
// Each is a 3D ray of `range` metres against every body near the gripper (prisms: a ray that
// passes over or under a body misses it); the robot itself is ignored. Reading = 1 - d / range,
// 0 when nothing is hit; with noise_level > 0 a uniform value in [-noise_level, noise_level]
// is added, clamped to [0, 1].
#include <algorithm>

#include "common/robots/handbot/ci_handbot_gripper_proximity_sensor.h"
#include "plugins/robots/handbot/handbot_entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins::handbot {
namespace {

class GripperProximitySensor final : public CCI_HandBotGripperProximitySensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    robot_ = &robot;
    space_ = &simulation.GetSpace();
    joints_ = &RequirePart<JointsPart>(robot, "handbot_gripper_proximity");
    range_ = xml.GetPositive("range", 0.1);
    noise_level_ = xml.GetInRange<double>("noise_level", 0.0, 0.0, 1.0);
    random_ = simulation.MakeStream(robot.Id() + "/handbot_gripper_proximity");
  }

  void Update() override {
    for (int side = 0; side < 2; ++side) Sense(side, side == 0 ? left_ : right_);
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  void Sense(int side, GripperReadings& readings) {
    const sim::BodyPart& body = robot_->body;
    const math::Vector3 centre = GripperPosition(body, *joints_, side);
    const math::Radians heading = ArmHeading(body, *joints_, side);
    // The plane perpendicular to the arm: its left and up.
    const math::Vector3 left(-heading.Sin(), heading.Cos(), 0.0), up(0, 0, 1);
    const auto self = static_cast<std::uint32_t>(robot_->Index());
    for (std::size_t j = 0; j < kNumPerGripper; ++j) {
      const math::Radians a = readings[j].angle + joints_->gripper_rotation[side];
      const math::Vector3 dir = a.Cos() * left + a.Sin() * up;
      const double d = space_->CastRay3D(centre + kGripperRadius * dir, dir, range_, self);
      double value = d < range_ ? 1.0 - d / range_ : 0.0;
      if (noise_level_ > 0) value = std::clamp(value + random_.Uniform(-noise_level_, noise_level_), 0.0, 1.0);
      readings[j].value = value;
    }
  }

  const sim::Entity* robot_ = nullptr;
  const sim::Space* space_ = nullptr;
  const JointsPart* joints_ = nullptr;
  double range_ = 0.1;
  double noise_level_ = 0.0;
  RandomStream random_;
};

}  // namespace
}  // namespace swarmanoid::plugins::handbot

SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::handbot::GripperProximitySensor,
                           {.name = "handbot_gripper_proximity:default",
                            .short_description = "12 infrared proximity sensors around each gripper",
                            .long_description = "Sensor j at j * 30 degrees about the arm's axis from the arm's left "
                                                "(plus the gripper's rotation); reading 1 - d/range in [0, 1].",
                            .author = "swarmanoid",
                            .parameters = {{"range", "double", "0.1", "m", "reach of each ray from the gripper's rim"},
                                           {"noise_level", "double", "0", "", "uniform noise amplitude added to each reading"}},
                            .robots = {"hand-bot"}})
