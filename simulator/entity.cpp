#include "simulator/entity.h"

#include <algorithm>
#include <cmath>

#include "common/control_interface/ci_controller.h"
#include "common/control_interface/controller_host.h"
#include "common/utility/errors.h"
#include "simulator/plugin_kinds.h"

namespace swarmanoid::sim {

double Shape::BoundingRadius() const {
  if (kind == Kind::kCylinder) return radius;
  return 0.5 * std::hypot(size.x(), size.y());
}

void BodyPart::SetYaw(math::Radians y) {
  yaw = y.SignedNormalized();
  cos_yaw = std::cos(yaw.Value());
  sin_yaw = std::sin(yaw.Value());
  // The half angle from the whole one, without more trigonometry: yaw/2 is in (-pi/2, pi/2],
  // so its cosine is the non-negative root.
  const double half_cos = std::sqrt(std::max(0.0, 0.5 * (1.0 + cos_yaw)));
  const double half_sin = half_cos > 1e-9 ? 0.5 * sin_yaw / half_cos : 1.0;
  orientation = math::Quaternion(half_cos, 0.0, 0.0, half_sin);
}

CCI_Controller& ControllablePart::Controller() const {
  if (!host) throw LogicError("robot with controller config '" + config_id + "' has no controller yet");
  return host->Controller();
}

ControllablePart::ControllablePart() = default;
ControllablePart::~ControllablePart() = default;
EntityPart::~EntityPart() = default;
GrippingRingPart::~GrippingRingPart() = default;
GripperLinkPart::~GripperLinkPart() = default;
TetherPart::~TetherPart() = default;
FlightPart::~FlightPart() = default;
GripperMountPart::~GripperMountPart() = default;
SingleLEDPart::~SingleLEDPart() = default;
CameraMountPart::~CameraMountPart() = default;
PerceptionPart::~PerceptionPart() = default;
LightPart::~LightPart() = default;
FloorPart::~FloorPart() = default;

Entity::Entity(std::string id, std::string type) : id_(std::move(id)), type_(std::move(type)) {}
Entity::~Entity() = default;

}  // namespace swarmanoid::sim
