#pragma once
// How entities look, for every viewer: the osmesa visualization today, a browser viewer later.
//
// An entity type's home registers its drawing under the type's name (SWARMANOID_REGISTER_DRAWING,
// kind "drawing"): a robot by plugins/robots/<robot>/<robot>_drawing.cpp, a box by the
// core. A viewer looks the drawing up by Entity::Type() and hands it a Canvas, the viewer's
// own implementation of a few solids in world coordinates. A drawing reads the entity's parts
// only (body, LEDs, and the parts its devices write: joints, gripper, tether...), never a
// controller or its devices: what is drawn is the state of the simulation, the same whatever
// implements the devices. A type without a drawing is drawn from its body shape.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "common/math/vectors.h"
#include "common/plugin/plugin.h"
#include "common/utility/color.h"

namespace swarmanoid::sim {

class Entity;
class Space;
struct GripperLinkPart;

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  constexpr bool operator==(const Rgba&) const = default;
};
inline Rgba ToRgba(const Color& c, std::uint8_t alpha = 255) { return {c.r, c.g, c.b, alpha}; }
// What a gripper holding something is drawn in: its jaws, and the line to what it holds.
inline constexpr Rgba kGripLinkColor = {255, 140, 0};

enum class Shading : std::uint8_t {
  kLit,   // lit by the scene's light: bodies
  kGlow,  // the colour as given: LEDs, lights, tags
  kHalo,  // added to what is behind it: the glow around lights
};

class Canvas {
 public:
  virtual ~Canvas();

  // A rigid frame: world position (m) and rotation.
  struct Frame {
    math::Vector3 origin;
    Eigen::Matrix3d rotation;
    // The frame `offset` away (in this frame), turned by `yaw_rad` about its z axis.
    Frame Then(const math::Vector3& offset, double yaw_rad = 0.0) const;
  };
  // The body's frame: its base centre, turned as it is.
  static Frame BodyFrame(const Entity& entity);

  // How much of the entity being drawn the view can show: bodies a few pixels wide are drawn
  // with coarse meshes, and ones smaller still as a few solids in their main colours.
  enum class Detail { kFull, kCoarse, kTiny };
  virtual Detail CurrentDetail() const = 0;
  // The arena's floor and ceiling heights (m).
  virtual double FloorZ() const = 0;
  virtual double CeilingZ() const = 0;

  // Solids in a frame: `center` is the local centre (boxes, spheres) or base centre
  // (cylinders, discs); sizes in metres. Discs are flat, facing the frame's +z.
  virtual void Box(const Frame& frame, const math::Vector3& center, const math::Vector3& size, Rgba color,
                   Shading shading = Shading::kLit) = 0;
  virtual void Cylinder(const Frame& frame, const math::Vector3& base, double radius, double height, Rgba color,
                        Shading shading = Shading::kLit) = 0;
  virtual void Disc(const Frame& frame, const math::Vector3& center, double radius, Rgba color,
                    Shading shading = Shading::kLit) = 0;
  virtual void Sphere(const Frame& frame, const math::Vector3& center, double radius, Rgba color,
                      Shading shading = Shading::kLit) = 0;
  // A line in the world (m), `width_px` pixels wide.
  virtual void WorldLine(const math::Vector3& a, const math::Vector3& b, Rgba color, float width_px) = 0;

  // ---- Made of the above ----
  // An LED (or any small light): a glowing sphere, dark when off (a cube when small).
  void Led(const Frame& frame, const math::Vector3& center, double radius, const Color& color);
  // The LEDs of the entity's LED ring, if it has one.
  void Leds(const Entity& entity, const Frame& frame, double radius);
  // The line from a gripper's tip to the body its link holds (nothing when it holds nothing).
  void GripLink(const math::Vector3& tip, const GripperLinkPart& link);
  // The most frequent colour of the entity's lit LEDs (black when none is lit).
  static Color MainColor(const Entity& entity);
};

// How an entity whose type has no drawing looks: its body shape in grey, with its LEDs.
void DrawBodyShape(Canvas& canvas, const Entity& entity);

// The arena floor's colours (the <floor> entity's colour function), as every viewer draws them:
// sampled at the centres of cells of about a centimetre, at most kMaxFloorCells a side, row by
// row from the arena's minimum corner (row 0 at its lowest y, x along a row).
inline constexpr int kMaxFloorCells = 512;
struct FloorImage {
  int columns = 0, rows = 0;      // cells
  std::vector<std::uint8_t> rgb;  // rows * columns * 3
  bool operator==(const FloorImage&) const = default;
};
// Samples the space's floor into `image` (its memory reused). False, and `image` left alone,
// when the arena has no <floor> entity: a viewer then draws its own plain floor.
bool SampleFloor(const Space& space, FloorImage& image);

// How the entities of one type look. Registered under the entity type's name.
class EntityDrawing : public Plugin {
 public:
  ~EntityDrawing() override;
  virtual void Draw(Canvas& canvas, const Entity& entity) const = 0;
  // What an entity's look depends on besides its body (pose, shape, movable) and its LED
  // ring's colours, for viewers that keep looks and redraw an entity only when these change
  // (the browser viewer, which would otherwise draw every robot every tick). For one entity, a
  // function that appends every other value Draw reads to `digest` (the parts are looked up
  // once, when it is made). An empty function, the default, means "not known": the entity is
  // redrawn every tick. Keep it next to Draw: a value Draw reads and this omits is a look that
  // a viewer shows late.
  using LookInputs = std::function<void(std::string& digest)>;
  virtual LookInputs LookInputsOf(const Entity& entity) const;
  // Whether entities of the type may rise to the ceiling (they fly or climb): overview cameras
  // then frame the arena up to it.
  virtual bool ReachesCeiling() const { return false; }
};

}  // namespace swarmanoid::sim

// SWARMANOID_REGISTER_DRAWING(Class, {.name = "<entity type>", .short_description = ...})
#define SWARMANOID_REGISTER_DRAWING(CLASS, ...) \
  SWARMANOID_REGISTER_PLUGIN("drawing", ::swarmanoid::sim::EntityDrawing, CLASS, __VA_ARGS__)
