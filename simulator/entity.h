#pragma once
// Entities are composed of parts, not class trees: every entity has an id, a type and a body
// (shape + pose); robots add wheels, an LED ring and a controllable part (controller, sensors,
// actuators); plugins may attach parts of their own (EntityPart). Boxes, cylinders, walls and
// robots are all Entity objects; what differs is which parts they carry.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "common/math/vectors.h"
#include "common/utility/color.h"

namespace swarmanoid {
class CCI_Controller;
}

namespace swarmanoid::sim {

class SimulatedSensor;
class SimulatedActuator;
class PhysicsEngine;

// The footprint and height of a body. Cylinders stand on their base; boxes are centred on
// their base's centre. Sizes in metres.
struct Shape {
  enum class Kind { kCylinder, kBox };
  Kind kind = Kind::kCylinder;
  double radius = 0.0;                   // cylinders
  math::Vector3 size = {0.0, 0.0, 0.0};  // boxes: x, y, z extents
  double height = 0.0;                   // cylinders

  // The radius of the smallest vertical cylinder around the body (for spatial queries).
  double BoundingRadius() const;
  double Height() const { return kind == Kind::kBox ? size.z() : height; }
};

struct BodyPart {
  Shape shape;
  math::Vector3 position = {0, 0, 0};  // m; the centre of the body's base
  math::Quaternion orientation = math::Quaternion::Identity();
  math::Radians yaw;  // kept with orientation: the heading used by the 2D engines
  double cos_yaw = 1.0, sin_yaw = 0.0;  // of `yaw`, cached for the hot paths
  bool movable = false;
  double mass_kg = 1.0;

  // Sets yaw (normalised), its cosine and sine, and a level orientation about z.
  void SetYaw(math::Radians y);
};

// A differential drive: two wheels on an axis through the body's centre.
struct WheelsPart {
  double interwheel_distance_m = 0.14;
  double wheel_radius_m = 0.029;
  double max_speed_cm_s = 30.0;
  // Commanded by the differential_steering actuator during act; read by the engine.
  double left_cm_s = 0.0;
  double right_cm_s = 0.0;
};

// LEDs fixed on the body, at offsets in the body frame (m). Colours are written by the leds
// actuator during act.
struct LEDRingPart {
  struct LED {
    math::Vector3 offset;
    Color color;
  };
  std::vector<LED> leds;
};

// What makes an entity a robot: its controller and devices.
struct ControllablePart {
  std::string config_id;  // the <controllers> entry it runs
  std::unique_ptr<CCI_Controller> controller;
  std::vector<std::unique_ptr<SimulatedSensor>> sensors;
  std::vector<std::unique_ptr<SimulatedActuator>> actuators;

  ControllablePart();
  ~ControllablePart();
};

// A part contributed by a plugin (a gripper, a turret, a rope...).
class EntityPart {
 public:
  virtual ~EntityPart();
};

class Entity {
 public:
  Entity(std::string id, std::string type);
  ~Entity();
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  const std::string& Id() const { return id_; }
  const std::string& Type() const { return type_; }
  // Position in the space's entity list; stable for the whole run.
  std::size_t Index() const { return index_; }
  void SetIndex(std::size_t index) { index_ = index; }

  BodyPart body;
  std::unique_ptr<WheelsPart> wheels;
  std::unique_ptr<LEDRingPart> leds;
  std::unique_ptr<ControllablePart> controllable;
  // The engine that moves this entity (nullptr for static ones).
  PhysicsEngine* engine = nullptr;

  bool IsRobot() const { return controllable != nullptr; }

  // Plugin parts, found by type (set-up time only; hot paths cache the pointer).
  void AddPart(std::unique_ptr<EntityPart> part) { parts_.push_back(std::move(part)); }
  template <typename T>
  T* FindPart() const {
    for (const auto& p : parts_)
      if (auto* t = dynamic_cast<T*>(p.get())) return t;
    return nullptr;
  }

 private:
  std::string id_;
  std::string type_;
  std::size_t index_ = 0;
  std::vector<std::unique_ptr<EntityPart>> parts_;
};

}  // namespace swarmanoid::sim
