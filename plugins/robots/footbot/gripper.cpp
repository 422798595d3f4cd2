// footbot_gripper:default (actuator and sensor) — the gripper on the turret.
//
// The jaws sit on the turret's rim: at angle yaw + turret rotation, kGripperRadius (0.085 m)
// from the axis, kGripperHeight (0.1 m) above the base. Locking closes them; a locked gripper
// that holds nothing grips, in the act phase of every tick, the gripping ring (GrippingRingPart
// of another entity: a foot-bot's LED ring, a hand-bot's ring) closest to the jaws if the ring
// passes within `reach` of them at their height:
//
//              jaws                 gripped when | distance(jaws, ring's axis) - ring radius |
//   (robot) ----o  )  (ring)                      <= reach, and the ring spans the jaws' height
//
// With objects="true" (ARGoS3's gripper, set by the translation of an ARGoS3 file), a movable
// cylinder or box that is no robot is gripped too when its side passes within `reach` of the
// jaws at their height.
//
// It then holds it (GripperLinkPart::gripped) until unlocked or opened: the engine makes the
// two one compound body. The sensor reports the aperture, whether this gripper holds
// something, and whether another robot's gripper holds this robot. Its noise_std_dev (rad)
// adds Gaussian noise to the aperture reading (clamped to [0, pi/2]).
#include <algorithm>
#include <cmath>
#include <vector>

#include "common/robots/footbot/ci_footbot_gripper_actuator.h"
#include "plugins/robots/footbot/footbot_entity.h"
#include "plugins/robots/footbot/footbot_parts.h"
#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins::footbot {
namespace {

class GripperActuator final : public CCI_FootBotGripperActuator, public sim::SimulatedActuator {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    robot_ = &robot;
    space_ = &simulation.GetSpace();
    link_ = &RequirePart<sim::GripperLinkPart>(robot, "gripper");
    state_ = &RequirePart<GripperStatePart>(robot, "gripper");
    turret_ = robot.FindPart<sim::GripperMountPart>();
    reach_ = xml.GetInRange<double>("reach", kGripperReach, 0.0, 0.5);
    objects_ = xml.Get<bool>("objects", false);
  }

  void Update() override {
    state_->aperture = locked_ ? kClosed : math::Radians(std::clamp(aperture_.Value(), 0.0, kOpen.Value()));
    if (!locked_) {
      link_->gripped = nullptr;
      return;
    }
    if (!link_->gripped) link_->gripped = RingInReach();
  }
  CCI_Actuator& Interface() override { return *this; }

 private:
  // The entity whose gripping ring is closest to the jaws within reach, or nullptr.
  sim::Entity* RingInReach() {
    const sim::BodyPart& b = robot_->body;
    const math::Radians heading = turret_ ? b.yaw + turret_->rotation : b.yaw;
    const math::Vector2 jaws = b.position.head<2>() + math::FromPolar(kGripperRadius, heading);
    const double jaws_z = b.position.z() + kGripperHeight;
    candidates_.clear();
    // Rings lie within their bodies' bounding discs (or just outside, by reach).
    space_->GatherNear(jaws, reach_ + 0.05, candidates_);
    sim::Entity* best = nullptr;
    double best_gap = reach_;
    const auto& entities = space_->Entities();
    for (std::uint32_t c : candidates_) {
      const sim::BodyRecord& r = space_->Body(c);
      if (r.entity == robot_->Index()) continue;
      sim::Entity& other = *entities[r.entity];
      const auto* ring = other.FindPart<sim::GrippingRingPart>();
      const double base = other.body.position.z();
      double gap;
      if (ring) {
        if (jaws_z < base + ring->z_bottom_m || jaws_z > base + ring->z_top_m) continue;
        gap = std::abs((jaws - other.body.position.head<2>()).norm() - ring->radius_m);
      } else if (objects_ && other.body.movable && other.body.solid && !other.IsRobot()) {
        if (jaws_z < base || jaws_z > base + other.body.shape.Height()) continue;
        gap = GapToSide(other.body, jaws);
      } else {
        continue;
      }
      if (gap <= best_gap) {
        // Ties go to the lower entity index (candidates come in grid order).
        if (gap == best_gap && best && best->Index() < other.Index()) continue;
        best_gap = gap;
        best = &other;
      }
    }
    return best;
  }

  // Distance from a point outside a body to its side (0 inside it), in the plane.
  static double GapToSide(const sim::BodyPart& body, const math::Vector2& p) {
    const math::Vector2 d = p - body.position.head<2>();
    if (body.shape.kind == sim::Shape::Kind::kCylinder) return std::max(0.0, d.norm() - body.shape.radius);
    // In the box's frame: how far outside its half-extents.
    const double x = std::abs(body.cos_yaw * d.x() + body.sin_yaw * d.y()) - body.shape.size.x() / 2;
    const double y = std::abs(-body.sin_yaw * d.x() + body.cos_yaw * d.y()) - body.shape.size.y() / 2;
    return std::hypot(std::max(x, 0.0), std::max(y, 0.0));
  }

  const sim::Entity* robot_ = nullptr;
  const sim::Space* space_ = nullptr;
  sim::GripperLinkPart* link_ = nullptr;
  GripperStatePart* state_ = nullptr;
  const sim::GripperMountPart* turret_ = nullptr;
  double reach_ = kGripperReach;
  bool objects_ = false;
  std::vector<std::uint32_t> candidates_;
};

class GripperSensor final : public CCI_FootBotGripperSensor, public sim::SimulatedSensor {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    robot_ = &robot;
    space_ = &simulation.GetSpace();
    link_ = &RequirePart<sim::GripperLinkPart>(robot, "gripper");
    state_ = &RequirePart<GripperStatePart>(robot, "gripper");
    noise_std_dev_ = xml.GetInRange<double>("noise_std_dev", 0.0, 0.0, 10.0);
    random_ = simulation.MakeStream(robot.Id() + "/footbot_gripper");
  }
  void Update() override {
    double aperture = state_->aperture.Value();
    if (noise_std_dev_ > 0) aperture = std::clamp(aperture + random_.Gaussian(0, noise_std_dev_), 0.0, math::kPi / 2);
    reading_.aperture = math::Radians(aperture);
    reading_.gripping = link_->gripped != nullptr;
    reading_.gripped = HeldByAnother();
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  // Does a neighbour's gripper hold this robot? Holders stay where they gripped: within their
  // jaws' radius plus reach of this robot's ring.
  bool HeldByAnother() {
    candidates_.clear();
    space_->GatherNear(robot_->body.position.head<2>(), robot_->body.shape.BoundingRadius() + 0.1, candidates_);
    const auto& entities = space_->Entities();
    for (std::uint32_t c : candidates_) {
      const sim::BodyRecord& r = space_->Body(c);
      if (r.entity == robot_->Index()) continue;
      const sim::Entity& other = *entities[r.entity];
      if (!other.IsRobot()) continue;
      const auto* link = other.FindPart<sim::GripperLinkPart>();
      if (link && link->gripped == robot_) return true;
    }
    return false;
  }

  const sim::Entity* robot_ = nullptr;
  const sim::Space* space_ = nullptr;
  const sim::GripperLinkPart* link_ = nullptr;
  const GripperStatePart* state_ = nullptr;
  double noise_std_dev_ = 0.0;
  RandomStream random_;
  std::vector<std::uint32_t> candidates_;
};

}  // namespace
}  // namespace swarmanoid::plugins::footbot

SWARMANOID_REGISTER_ACTUATOR(swarmanoid::plugins::footbot::GripperActuator,
                             {.name = "footbot_gripper:default",
                              .short_description = "Opens, closes and locks the gripper; a locked gripper grips the "
                                                   "ring in front of it",
                              .long_description = "Gripping a ring (another foot-bot's LED ring, a hand-bot's ring) "
                                                  "makes one compound body of the two until the gripper opens.",
                              .author = "swarmanoid",
                              .parameters = {{"reach", "double", "0.02", "m",
                                              "largest gap between the jaws and a ring that still grips it"},
                                             {"objects", "bool", "false", "",
                                              "movable cylinders and boxes (not robots) are gripped by their side "
                                              "too, as ARGoS3's gripper grips them"}},
                              .robots = {"foot-bot"}})
SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::footbot::GripperSensor,
                           {.name = "footbot_gripper:default",
                            .short_description = "The gripper's aperture, whether it holds something, whether this "
                                                 "robot is held",
                            .author = "swarmanoid",
                            .parameters = {{"noise_std_dev", "double", "0", "rad", "Gaussian noise on the aperture"}},
                            .robots = {"foot-bot"}})
