#pragma once
// Entities are composed of parts, not class trees: every entity has an id, a type and a body
// (shape + pose); robots add wheels, an LED ring and a controllable part (controller, sensors,
// actuators); plugins may attach parts of their own (EntityPart). Boxes, cylinders, walls and
// robots are all Entity objects; what differs is which parts they carry.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/math/vectors.h"
#include "common/utility/color.h"

namespace swarmanoid {
class CCI_Controller;
class ControllerHost;
}

namespace swarmanoid::sim {

class Entity;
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
  // False for positional entities (lights, the floor): they have a pose but no footprint, so
  // nothing collides with them, senses them by contact or is occluded by them.
  bool solid = true;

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

// What makes an entity a robot: its controller (hosted by a ControllerHost, as on the robot)
// and its simulated devices, in the order they were added.
struct ControllablePart {
  std::string config_id;  // the <controllers> entry it runs
  std::unique_ptr<ControllerHost> host;  // null until Simulation::HostController
  std::vector<std::unique_ptr<SimulatedSensor>> sensors;
  std::vector<std::unique_ptr<SimulatedActuator>> actuators;
  std::vector<std::string> sensor_names, actuator_names;  // their elements' names, same order

  // The hosted controller (LogicError before HostController).
  CCI_Controller& Controller() const;

  ControllablePart();
  ~ControllablePart();
};

// A part contributed by a plugin (a gripper, a turret, a rope...). Simulation::Reset returns
// every entity to its parts as they were when it was added: a part is a plain value, and derives
// from ValuePart<itself> to say how it is copied and put back. A part that does not (Clone()
// returns null) makes Reset refuse, naming it.
class EntityPart {
 public:
  virtual ~EntityPart();
  virtual std::unique_ptr<EntityPart> Clone() const { return nullptr; }
  // Back to `saved`, a Clone() of this part (in place: pointers to the part stay valid).
  virtual void Restore(const EntityPart& saved) { (void)saved; }
};

template <typename T>
struct ValuePart : EntityPart {
  std::unique_ptr<EntityPart> Clone() const override { return std::make_unique<T>(static_cast<const T&>(*this)); }
  void Restore(const EntityPart& saved) override { static_cast<T&>(*this) = static_cast<const T&>(saved); }
};

// --- Parts that several plugins share (robots, engines, media, viewers), named for the
// capability several robots have, never for one robot: gripping (ring, link, mount), tethers,
// flight, LEDs, camera mounts. A part only one robot's devices share lives in that robot's home
// (plugins/robots/<robot>/). Their key functions live in entity.cpp, so dynamic_cast finds them
// from every library.

// A rim that grippers lock onto (the hand-bot's ring at foot-bot gripper height). Seen from
// above it is the circle of radius `radius_m` around the body's axis; it spans
// [z_bottom_m, z_top_m] above the body's base.
struct GrippingRingPart : ValuePart<GrippingRingPart> {
  ~GrippingRingPart() override;
  double radius_m = 0.0;    // m, from the body's vertical axis
  double z_bottom_m = 0.0;  // m, above the body's base
  double z_top_m = 0.0;     // m, above the body's base
};

// What this entity's gripper holds. Written only by the holder's own devices (act phase, one
// robot each: no two robots write the same link), read by the engines in the physics phase.
// A link between two entities of one engine is that engine's business (kinematics2d's
// compound, ode's fixed joint); a link across engines follows the simulation's carry rule
// (simulation.cpp): the gripped entity follows its holders, never the other way round.
struct GripperLinkPart : ValuePart<GripperLinkPart> {
  ~GripperLinkPart() override;
  Entity* gripped = nullptr;  // the entity held, nullptr when the gripper holds nothing
};

// A vertical tether to the ceiling (the hand-bot's rope). The rope launcher writes it in the
// act phase; the owning engine hangs the body from (anchor, ceiling) and winds it up or down.
struct TetherPart : ValuePart<TetherPart> {
  ~TetherPart() override;
  bool attached = false;                 // the magnet holds on the ceiling
  math::Vector2 anchor_m = {0, 0};       // m, x-y of the magnet on the ceiling
  double winding_speed_m_s = 0.0;        // m/s, > 0 climbs (shortens the rope), < 0 descends
  double max_force_n = 60.0;             // N, what the winch can pull
  double min_length_m = 0.05;            // m, the rope never gets shorter (body top to ceiling)
};

// A flying body's commands and state (the eye-bot). The flight actuator writes the target in
// the act phase; the engine (pointmass3d) flies the body there and writes the state back.
struct FlightPart : ValuePart<FlightPart> {
  ~FlightPart() override;
  enum class Mode { kPosition, kVelocity };
  // Commands.
  Mode mode = Mode::kPosition;
  math::Vector3 target_position_m = {0, 0, 0};    // m, arena frame (base centre)
  math::Vector3 target_velocity_m_s = {0, 0, 0};  // m/s, arena frame
  math::Radians target_yaw;                       // rad, CCW from the arena's x axis
  bool attach_to_ceiling = false;                 // magnet on: stick when touching the ceiling
  // Limits of the stability model.
  double max_speed_m_s = 1.0;                     // m/s, horizontal and vertical
  double max_acceleration_m_s2 = 2.0;             // m/s^2
  double max_yaw_rate_rad_s = 1.5;                // rad/s
  // State, written by the engine.
  math::Vector3 velocity_m_s = {0, 0, 0};         // m/s
  math::Radians roll, pitch;                      // rad, the tilt that produces the acceleration
  bool attached_to_ceiling = false;
};

// The mount a gripper turns on: a ring around the body that turns about the body's vertical
// axis (the foot-bot's turret). The actuator that turns it integrates its rotation (act phase);
// the engine that resolves grips reads it and writes the traction back (physics phase).
//
//   seen from above:   gripper
//                         |  rotation: from the body's front (x), CCW
//                     .---o---.
//                    /  mount  \      the body turns under the mount when the mount turns
//                    \  (body) /      while the gripper holds something
//                     '-------'
struct GripperMountPart : ValuePart<GripperMountPart> {
  ~GripperMountPart() override;
  enum class Mode { kPassive, kPositionControl, kSpeedControl };
  Mode mode = Mode::kPassive;             // passive: turns freely (the body may turn under it)
  math::Radians rotation;                 // rad, from the body's front, CCW (state)
  math::Radians rotation_step;            // rad, how much the actuator turned it this tick
  double max_speed_rad_s = 3.0;           // rad/s
  // Written by the engine: the pull of what the gripper holds, in the body frame.
  math::Vector2 traction_n = {0, 0};      // N
  double torque_n_m = 0.0;                // N m, about the vertical axis, CCW positive
};

// One RGB LED of its own, apart from the LED ring, with an actuator of its own (the foot-bot's
// beacon on its mast), seen by the LED media like the ring's LEDs.
struct SingleLEDPart : ValuePart<SingleLEDPart> {
  ~SingleLEDPart() override;
  math::Vector3 offset_m = {0, 0, 0};  // m, in the body frame from the base's centre
  Color color = Color::Black();        // black = off
};

// Where a robot's body-fixed cameras look from (the foot-bot's omnidirectional and ceiling
// cameras on their mast, the e-puck's omnidirectional camera on its turret): the shared blob
// cameras read it. A robot without one has its cameras on the top of its body.
struct CameraMountPart : ValuePart<CameraMountPart> {
  ~CameraMountPart() override;
  math::Vector3 offset_m = {0, 0, 0};  // m, in the body frame from the base's centre
};

// What a robot's sensors perceived in the last sense phase, kept for viewers (the osmesa
// overlays): the sensors with something to show write it, visualizations read it, nothing in
// the simulation does. Body frame.
struct PerceptionPart : ValuePart<PerceptionPart> {
  ~PerceptionPart() override;
  // A proximity ray: from `start_m` off the body's axis, `height_m` above its base, along
  // `angle` (CCW from the front), `range_m` long; `value` as the sensor read it, in [0, 1]
  // (0: nothing in range; else the hit is range_m * (1 - value) from the start).
  struct Ray {
    math::Radians angle;
    double start_m = 0.0, height_m = 0.0, range_m = 0.0;
    double value = 0.0;
  };
  std::vector<Ray> rays;
  // The range-and-bearing messages received, as the sensor read them (range m, bearings in the
  // body frame); has_messages when a range-and-bearing sensor writes them.
  struct Message {
    double range_m = 0.0;
    math::Radians horizontal_bearing, vertical_bearing;
  };
  bool has_messages = false;
  std::vector<Message> messages;
};

// A light source (the <light> entity). Its colour is that of the entity's single LED
// (leds->leds[0]), so cameras see it through the LED media like any LED; light sensors read
// its intensity.
struct LightPart : ValuePart<LightPart> {
  ~LightPart() override;
  double intensity = 1.0;  // relative; 1 = a sensor facing it at its half distance reads 0.5
};

// The arena floor's colour (the <floor> entity). Ground sensors ask for the colour under a
// point; loop functions may replace the function between ticks. It is called from many threads
// at once in the sense phase: it must not write shared state.
struct FloorPart : ValuePart<FloorPart> {
  ~FloorPart() override;
  using ColorFunction = std::function<Color(const math::Vector2& position_m)>;  // arena frame, m
  ColorFunction color_at;
  Color ColorAt(const math::Vector2& position_m) const {
    return color_at ? color_at(position_m) : Color::White();
  }
  void SetColorFunction(ColorFunction f) { color_at = std::move(f); }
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
  const std::vector<std::unique_ptr<EntityPart>>& Parts() const { return parts_; }
  // The part of type T, added first if the entity has none (devices sharing a part).
  template <typename T>
  T& FindOrAddPart() {
    if (T* part = FindPart<T>()) return *part;
    auto part = std::make_unique<T>();
    T& added = *part;
    AddPart(std::move(part));
    return added;
  }

 private:
  std::string id_;
  std::string type_;
  std::size_t index_ = 0;
  std::vector<std::unique_ptr<EntityPart>> parts_;
};

}  // namespace swarmanoid::sim
