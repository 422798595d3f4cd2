#include "simulator/drawing.h"

#include <algorithm>
#include <cmath>

#include "simulator/entity.h"
#include "simulator/space.h"

namespace swarmanoid::sim {
namespace {
constexpr Rgba kLedOff = {46, 46, 50};
constexpr Rgba kUnknown = {150, 150, 162};
}  // namespace

Canvas::~Canvas() = default;
EntityDrawing::~EntityDrawing() = default;
EntityDrawing::LookInputs EntityDrawing::LookInputsOf(const Entity&) const { return {}; }

Canvas::Frame Canvas::Frame::Then(const math::Vector3& offset, double yaw_rad) const {
  Frame f;
  f.origin = origin + rotation * offset;
  f.rotation = yaw_rad == 0.0
                   ? rotation
                   : Eigen::Matrix3d(rotation * Eigen::AngleAxisd(yaw_rad, math::Vector3::UnitZ()).toRotationMatrix());
  return f;
}

Canvas::Frame Canvas::BodyFrame(const Entity& entity) {
  return {entity.body.position, entity.body.orientation.toRotationMatrix()};
}

void Canvas::Led(const Frame& frame, const math::Vector3& center, double radius, const Color& color) {
  const Rgba rgba = color == Color::Black() ? kLedOff : ToRgba(color);
  const Shading shading = color == Color::Black() ? Shading::kLit : Shading::kGlow;
  // A few pixels wide, a cube reads as well as a sphere, with a twentieth of the triangles.
  if (CurrentDetail() == Detail::kFull)
    Sphere(frame, center, radius, rgba, shading);
  else
    Box(frame, center, math::Vector3::Constant(1.6 * radius), rgba, shading);
}

void Canvas::Leds(const Entity& entity, const Frame& frame, double radius) {
  if (!entity.leds) return;
  for (const auto& led : entity.leds->leds) Led(frame, led.offset, radius, led.color);
}

void Canvas::GripLink(const math::Vector3& tip, const GripperLinkPart& link) {
  if (!link.gripped) return;
  const math::Vector3& p = link.gripped->body.position;
  WorldLine(tip, {p.x(), p.y(), tip.z()}, kGripLinkColor, 3.0f);
}

Color Canvas::MainColor(const Entity& e) {
  Color best = Color::Black();
  int best_count = 0;
  if (!e.leds) return best;
  const auto& leds = e.leds->leds;
  for (std::size_t i = 0; i < leds.size(); ++i) {
    if (leds[i].color == Color::Black()) continue;
    int count = 0;
    for (const auto& other : leds) count += other.color == leds[i].color;
    if (count > best_count) {
      best = leds[i].color;
      best_count = count;
    }
  }
  return best;
}

void DrawBodyShape(Canvas& canvas, const Entity& entity) {
  const Canvas::Frame f = Canvas::BodyFrame(entity);
  const Shape& s = entity.body.shape;
  if (s.kind == Shape::Kind::kBox)
    canvas.Box(f, {0, 0, 0.5 * s.size.z()}, s.size, kUnknown);
  else
    canvas.Cylinder(f, {0, 0, 0}, s.radius, s.height, kUnknown);
  canvas.Leds(entity, f, 0.013);
}

bool SampleFloor(const Space& space, FloorImage& image) {
  const FloorPart* part = space.Floor();
  if (!part) return false;
  const math::Vector2 lo = space.ArenaMin(), hi = space.ArenaMax(), size = hi - lo;
  image.columns = std::clamp(static_cast<int>(std::ceil(size.x() * 100)), 1, kMaxFloorCells);
  image.rows = std::clamp(static_cast<int>(std::ceil(size.y() * 100)), 1, kMaxFloorCells);
  image.rgb.resize(static_cast<std::size_t>(image.columns) * image.rows * 3);
  std::size_t i = 0;
  for (int r = 0; r < image.rows; ++r)
    for (int c = 0; c < image.columns; ++c) {
      const math::Vector2 at(lo.x() + (c + 0.5) * size.x() / image.columns, lo.y() + (r + 0.5) * size.y() / image.rows);
      const Color color = part->ColorAt(at);
      image.rgb[i++] = color.r;
      image.rgb[i++] = color.g;
      image.rgb[i++] = color.b;
    }
  return true;
}

}  // namespace swarmanoid::sim
