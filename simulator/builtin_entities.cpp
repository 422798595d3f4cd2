// The entity types of the core: boxes (walls are boxes) and cylinders (pillars). Movable ones
// are bodies a physics engine may push; static ones never move. Registered by the core library
// itself (Simulation's constructor), as a plugin library registers its own.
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
