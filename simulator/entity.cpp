#include "simulator/entity.h"

#include <cmath>

#include "common/control_interface/ci_controller.h"
#include "simulator/plugin_kinds.h"

namespace swarmanoid::sim {

double Shape::BoundingRadius() const {
  if (kind == Kind::kCylinder) return radius;
  return 0.5 * std::hypot(size.x(), size.y());
}

void BodyPart::SetYaw(math::Radians y) {
  yaw = y.SignedNormalized();
  orientation = math::Quaternion(Eigen::AngleAxisd(yaw.Value(), math::Vector3::UnitZ()));
}

ControllablePart::ControllablePart() = default;
ControllablePart::~ControllablePart() = default;
EntityPart::~EntityPart() = default;

Entity::Entity(std::string id, std::string type) : id_(std::move(id)), type_(std::move(type)) {}
Entity::~Entity() = default;

}  // namespace swarmanoid::sim
