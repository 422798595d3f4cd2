// The entity types of the core: boxes (walls are boxes) and cylinders (pillars). Movable ones
// are bodies a physics engine may push; static ones never move. Registered by the core library
// itself (Simulation's constructor), as a plugin library registers its own. Their drawings:
// static ones in stone colours, movable ones (objects to push) brighter.
#include "simulator/drawing.h"
#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"

namespace swarmanoid::sim {
namespace {

class BoxType : public EntityType {
 public:
  void Build(const ConfigNode& xml, Entity& e) override {
    e.body.shape.kind = Shape::Kind::kBox;
    e.body.shape.size = xml.GetPositiveVector3("size", std::nullopt);
    e.body.movable = xml.Get<bool>("movable", false);
    e.body.mass_kg = xml.GetPositive("mass", 1.0);
  }
};

class CylinderType : public EntityType {
 public:
  void Build(const ConfigNode& xml, Entity& e) override {
    e.body.shape.kind = Shape::Kind::kCylinder;
    e.body.shape.radius = xml.GetPositive("radius", std::nullopt);
    e.body.shape.height = xml.GetPositive("height", std::nullopt);
    e.body.movable = xml.Get<bool>("movable", false);
    e.body.mass_kg = xml.GetPositive("mass", 1.0);
  }
};

constexpr Rgba kWall = {168, 124, 84};        // static boxes: walls, obstacles
constexpr Rgba kMovableBox = {214, 170, 70};  // objects to push
constexpr Rgba kPillar = {112, 124, 146};     // static cylinders
constexpr Rgba kMovableCylinder = {176, 132, 196};

class BoxDrawing : public EntityDrawing {
 public:
  void Draw(Canvas& c, const Entity& e) const override {
    const Canvas::Frame f = Canvas::BodyFrame(e);
    const math::Vector3 size = e.body.shape.size;
    c.Box(f, {0, 0, 0.5 * size.z()}, size, e.body.movable ? kMovableBox : kWall);
    c.Leds(e, f, 0.015);
  }
  LookInputs LookInputsOf(const Entity&) const override {
    return [](std::string&) {};  // the body and the LEDs only
  }
};

class CylinderDrawing : public EntityDrawing {
 public:
  void Draw(Canvas& c, const Entity& e) const override {
    const Canvas::Frame f = Canvas::BodyFrame(e);
    c.Cylinder(f, {0, 0, 0}, e.body.shape.radius, e.body.shape.height, e.body.movable ? kMovableCylinder : kPillar);
    c.Leds(e, f, 0.015);
  }
  LookInputs LookInputsOf(const Entity&) const override {
    return [](std::string&) {};  // the body and the LEDs only
  }
};

}  // namespace

}  // namespace swarmanoid::sim

SWARMANOID_REGISTER_ENTITY(swarmanoid::sim::BoxType,
                           {.name = "box",
                            .short_description = "A box: walls, obstacles, objects to push",
                            .author = "swarmanoid",
                            .parameters = {{"size", "vector3", "", "m", "extent along x, y, z"},
                                           {"movable", "bool", "false", "", "whether an engine may move it"},
                                           {"mass", "double", "1", "kg", "mass, for dynamics engines"}}})
SWARMANOID_REGISTER_ENTITY(swarmanoid::sim::CylinderType,
                           {.name = "cylinder",
                            .short_description = "A vertical cylinder: pillars, objects to push",
                            .author = "swarmanoid",
                            .parameters = {{"radius", "double", "", "m", "radius"},
                                           {"height", "double", "", "m", "height"},
                                           {"movable", "bool", "false", "", "whether an engine may move it"},
                                           {"mass", "double", "1", "kg", "mass, for dynamics engines"}}})
SWARMANOID_REGISTER_DRAWING(swarmanoid::sim::BoxDrawing,
                            {.name = "box", .short_description = "A box in wall or object colours", .author = "swarmanoid"})
SWARMANOID_REGISTER_DRAWING(swarmanoid::sim::CylinderDrawing,
                            {.name = "cylinder", .short_description = "A cylinder in pillar or object colours",
                             .author = "swarmanoid"})
