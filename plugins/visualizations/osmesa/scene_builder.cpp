#include "plugins/visualizations/osmesa/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "plugins/visualizations/osmesa/bitmap_font.h"
#include "simulator/entity.h"

namespace swarmanoid::plugins::osmesa {
namespace {

using Frame = SceneBuilder::Frame;
using math::Vector3;

Rgba ToRgba(const Color& c, std::uint8_t alpha = 255) { return {c.r, c.g, c.b, alpha}; }
// The drawings' colours and shadings, as the back end takes them.
Rgba ToScene(sim::Rgba c) { return {c.r, c.g, c.b, c.a}; }
Shading ToScene(sim::Shading s) { return static_cast<Shading>(s); }
static_assert(static_cast<int>(Shading::kLit) == static_cast<int>(sim::Shading::kLit) &&
              static_cast<int>(Shading::kGlow) == static_cast<int>(sim::Shading::kGlow) &&
              static_cast<int>(Shading::kHalo) == static_cast<int>(sim::Shading::kHalo));

Matrix4f Place(const Eigen::Matrix3d& rotation, const Vector3& scale, const Vector3& translation) {
  const Eigen::Matrix3d m = rotation * scale.asDiagonal();
  Matrix4f out{};
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) out[c * 4 + r] = static_cast<float>(m(r, c));
  for (int r = 0; r < 3; ++r) out[12 + r] = static_cast<float>(translation(r));
  out[15] = 1.0f;
  return out;
}

std::uint32_t Fnv1a(const std::string& s) {
  std::uint32_t h = 2166136261u;
  for (unsigned char c : s) {
    h ^= c;
    h *= 16777619u;
  }
  return h;
}

// Distinct, saturated colours for tags and trails.
constexpr Rgba kPalette[] = {{230, 25, 75},  {60, 180, 75},  {255, 225, 25}, {0, 130, 200},
                             {245, 130, 48}, {145, 30, 180}, {70, 240, 240}, {240, 50, 230},
                             {210, 245, 60}, {250, 190, 212}, {0, 128, 128}, {170, 110, 40}};
constexpr std::size_t kPaletteSize = sizeof kPalette / sizeof kPalette[0];

}  // namespace

Rgba History::StateColor(const std::string& name) const {
  const auto it = colors.find(name);
  return it == colors.end() ? Rgba{128, 128, 128, 255} : it->second;
}

// --- History -----------------------------------------------------------------------------------

void History::Record(const sim::Simulation& simulation, unsigned trails, bool fsm) {
  const auto& robots = simulation.GetSpace().Robots();
  if (trails > 0) {
    positions.resize(robots.size());
    start.resize(robots.size(), 0);
    for (std::size_t i = 0; i < robots.size(); ++i) {
      auto& ring = positions[i];
      if (ring.size() < trails) {
        ring.push_back(robots[i]->body.position);
      } else {
        ring[start[i]] = robots[i]->body.position;
        start[i] = (start[i] + 1) % ring.size();
      }
    }
  }
  if (fsm) {
    machine.resize(robots.size());
    state.resize(robots.size());
    for (const auto& c : simulation.StateChanges()) {
      if (c.robot >= robots.size()) continue;
      // Each robot's first machine to report is the one its tag shows (the top-level one).
      if (machine[c.robot].empty()) machine[c.robot] = c.change.machine;
      if (c.change.machine != machine[c.robot]) continue;
      state[c.robot] = c.change.to;
      // Colours in the order states first appear: distinct for the first dozen, and the
      // same for the same run.
      if (!colors.count(c.change.to)) colors.emplace(c.change.to, kPalette[colors.size() % kPaletteSize]);
    }
  }
}

// --- SceneBuilder ------------------------------------------------------------------------------

SceneBuilder::SceneBuilder(sim::Simulation& simulation, const Style& style, const Overlays& overlays)
    : simulation_(simulation), style_(style), overlays_(overlays) {
  const auto& space = simulation_.GetSpace();
  floor_z_ = space.ArenaCenter().z() - 0.5 * space.ArenaSize().z();
  ceiling_z_ = space.ArenaCenter().z() + 0.5 * space.ArenaSize().z();
}

SceneBuilder::~SceneBuilder() = default;

bool ReachesCeiling(sim::Simulation& simulation, const std::string& type) {
  if (!simulation.Registry().Find("drawing", type)) return false;
  return simulation.Registry().Create<sim::EntityDrawing>("drawing", type)->ReachesCeiling();
}

void SceneBuilder::Prepare() {
  prepared_ = true;
  const auto& entities = simulation_.GetSpace().Entities();
  draw_.resize(entities.size());
  perception_.resize(entities.size());
  for (std::size_t i = 0; i < entities.size(); ++i) {
    // Each type's registered drawing, made once; none for a type without one (its body shape
    // is drawn instead, when it is solid).
    const std::string& type = entities[i]->Type();
    auto it = drawings_.find(type);
    if (it == drawings_.end()) {
      std::unique_ptr<sim::EntityDrawing> drawing;
      if (simulation_.Registry().Find("drawing", type))
        drawing = simulation_.Registry().Create<sim::EntityDrawing>("drawing", type);
      it = drawings_.emplace(type, std::move(drawing)).first;
    }
    draw_[i] = it->second.get();
    perception_[i] = entities[i]->FindPart<sim::PerceptionPart>();
  }
}

math::Vector3 SceneBuilder::SceneCenter() const { return simulation_.GetSpace().ArenaCenter(); }

double SceneBuilder::SceneRadius() const { return 0.5 * simulation_.GetSpace().ArenaSize().norm() + 0.5; }

void SceneBuilder::BuildFloor(Scene& scene) {
  const auto& space = simulation_.GetSpace();
  Floor& floor = scene.floor;
  const math::Vector2 lo = space.ArenaMin(), hi = space.ArenaMax();
  floor.min = {static_cast<float>(lo.x()), static_cast<float>(lo.y())};
  floor.max = {static_cast<float>(hi.x()), static_cast<float>(hi.y())};
  floor.z = static_cast<float>(floor_z_);
  if (!space.Floor()) {
    // A plain floor: one cell of the floor colour, set once.
    if (floor.rgb.empty()) {
      floor.columns = floor.rows = 1;
      floor.rgb = {style_.floor.r, style_.floor.g, style_.floor.b};
      floor.version = ++floor_version_;
    }
    return;
  }
  // The <floor> entity's colours (sim::SampleFloor), once per tick: loop functions may change
  // its function between ticks.
  if (floor_tick_ == simulation_.Tick() && !floor.rgb.empty()) return;
  floor_tick_ = simulation_.Tick();
  sim::SampleFloor(space, floor_cells_);
  if (floor_cells_.columns != floor.columns || floor_cells_.rows != floor.rows || floor_cells_.rgb != floor.rgb) {
    floor.columns = floor_cells_.columns;
    floor.rows = floor_cells_.rows;
    floor.rgb.swap(floor_cells_.rgb);
    floor.version = ++floor_version_;
  }
}

void SceneBuilder::BuildWorld(const CameraView& view, const History& history, Scene& scene) {
  if (!prepared_) Prepare();
  scene_ = &scene;
  scene.ClearFrame();
  scene.background = ToRgba(style_.background);
  BuildFloor(scene);
  // Towards the light: above, a little to the right and behind the default camera.
  scene.light_direction = {0.3f, -0.5f, 1.0f};
  const auto& entities = simulation_.GetSpace().Entities();
  for (std::size_t i = 0; i < entities.size(); ++i) {
    const sim::Entity& e = *entities[i];
    // The body's radius on screen, in pixels.
    const double radius_px = e.body.shape.BoundingRadius() * view.PixelsPerMetreAt(e.body.position);
    detail_ = radius_px >= 12.0 ? Detail::kFull : radius_px >= 3.5 ? Detail::kCoarse : Detail::kTiny;
    if (draw_[i])
      draw_[i]->Draw(*this, e);
    else if (e.body.solid)
      sim::DrawBodyShape(*this, e);
  }
  detail_ = Detail::kFull;
  if (overlays_.trails > 0) Trails(history);
  if (overlays_.rays) Rays();
  if (overlays_.rab) RangeAndBearingLinks();
  scene_ = nullptr;
}

void SceneBuilder::Trails(const History& history) {
  const auto& robots = simulation_.GetSpace().Robots();
  for (std::size_t i = 0; i < history.positions.size() && i < robots.size(); ++i) {
    const auto& ring = history.positions[i];
    const std::size_t n = ring.size();
    if (n < 2) continue;
    Rgba color = kPalette[Fnv1a(robots[i]->Id()) % kPaletteSize];
    for (std::size_t k = 1; k < n; ++k) {
      const Vector3& a = ring[(history.start[i] + k - 1) % n];
      const Vector3& b = ring[(history.start[i] + k) % n];
      // Older segments fade out.
      color.a = static_cast<std::uint8_t>(40 + (200 * k) / n);
      WorldLine(a + Vector3(0, 0, 0.005), b + Vector3(0, 0, 0.005), {color.r, color.g, color.b, color.a}, 2.0f);
    }
  }
}

void SceneBuilder::Rays() {
  // Each ray as its sensor cast it (PerceptionPart): from its start on the body, red up to
  // what it hit, blue over its whole range when it hit nothing.
  const auto& entities = simulation_.GetSpace().Entities();
  for (std::size_t i = 0; i < entities.size(); ++i) {
    const auto* seen = perception_[i];
    if (!seen) continue;
    const Frame f = BodyFrame(*entities[i]);
    for (const auto& ray : seen->rays) {
      const Vector3 dir(ray.angle.Cos(), ray.angle.Sin(), 0);
      const Vector3 lift(0, 0, ray.height_m);
      const Vector3 from = f.origin + f.rotation * (ray.start_m * dir + lift);
      if (ray.value > 0) {
        const double d = ray.range_m * (1.0 - ray.value);
        WorldLine(from, f.origin + f.rotation * ((ray.start_m + d) * dir + lift), {255, 40, 40, 255}, 1.0f);
      } else {
        WorldLine(from, f.origin + f.rotation * ((ray.start_m + ray.range_m) * dir + lift), {60, 170, 255, 110}, 1.0f);
      }
    }
  }
}

void SceneBuilder::RangeAndBearingLinks() {
  // A line to where each message came from (PerceptionPart), from the top of the receiver.
  const auto& entities = simulation_.GetSpace().Entities();
  for (std::size_t i = 0; i < entities.size(); ++i) {
    const auto* seen = perception_[i];
    if (!seen || !seen->has_messages) continue;
    const sim::Entity& e = *entities[i];
    const Frame f = BodyFrame(e);
    const Vector3 from = f.origin + f.rotation * Vector3(0, 0, 0.8 * e.body.shape.Height());
    for (const auto& m : seen->messages) {
      const double horizontal = m.range_m * m.vertical_bearing.Cos();
      const Vector3 local(horizontal * m.horizontal_bearing.Cos(), horizontal * m.horizontal_bearing.Sin(),
                          m.range_m * m.vertical_bearing.Sin());
      WorldLine(from, from + f.rotation * local, {0, 225, 225, 150}, 1.0f);
    }
  }
}

void SceneBuilder::BuildView(const CameraView& view, const History& history, Scene& scene) {
  scene.view = view.View();
  scene.projection = view.Projection();
  scene.overlay.clear();
  if (!overlays_.ids && !overlays_.fsm) return;
  const int scale = std::max(1, static_cast<int>(std::lround(scene.height / 400.0)));
  const float text_h = TextHeight(scale);
  const auto& robots = simulation_.GetSpace().Robots();
  const bool tags = overlays_.fsm && !history.state.empty();
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const sim::Entity& e = *robots[i];
    const Vector3 top = e.body.position + Vector3(0, 0, e.body.shape.Height() + 0.02);
    const auto pixel = view.Project(top);
    if (!pixel || pixel->x() < -50 || pixel->y() < -50 || pixel->x() > scene.width + 50 ||
        pixel->y() > scene.height + 50)
      continue;
    const bool tag = tags && i < history.state.size() && !history.state[i].empty();
    const float id_w = overlays_.ids ? TextWidth(e.Id(), scale) : 0.0f;
    const float tag_w = tag ? text_h : 0.0f;
    const float gap = (tag && overlays_.ids) ? 2.0f * scale : 0.0f;
    float x = static_cast<float>(std::floor(pixel->x() - 0.5 * (id_w + gap + tag_w)));
    // Above the robot as seen: clear of its top by a third of its radius on screen.
    const double lift = 0.35 * e.body.shape.BoundingRadius() * view.PixelsPerMetreAt(top);
    const float y = static_cast<float>(std::floor(pixel->y() - lift)) - text_h - 2.0f * scale;
    if (tag) {
      scene.overlay.push_back({x - 1, y - 1, x + tag_w + 1, y + text_h + 1, {0, 0, 0, 255}});
      scene.overlay.push_back({x, y, x + tag_w, y + text_h, history.StateColor(history.state[i])});
      x += tag_w + gap;
    }
    if (overlays_.ids) DrawText(e.Id(), x, y, scale, {255, 255, 255, 255}, true, scene.overlay);
  }
  // The legend of the states shown, bottom left.
  if (tags) {
    std::vector<std::string> states;
    for (const auto& s : history.state)
      if (!s.empty()) states.push_back(s);
    std::sort(states.begin(), states.end());
    states.erase(std::unique(states.begin(), states.end()), states.end());
    const float line = text_h + 4.0f * scale;
    float y = scene.height - 4.0f * scale - line * states.size();
    for (const auto& s : states) {
      const float x = 4.0f * scale;
      scene.overlay.push_back({x - 1, y - 1, x + text_h + 1, y + text_h + 1, {0, 0, 0, 255}});
      scene.overlay.push_back({x, y, x + text_h, y + text_h, history.StateColor(s)});
      DrawText(s, x + text_h + 3.0f * scale, y, scale, {255, 255, 255, 255}, true, scene.overlay);
      y += line;
    }
  }
}

// --- Primitives ----------------------------------------------------------------------------------

void SceneBuilder::Box(const Frame& frame, const Vector3& center, const Vector3& size, sim::Rgba color,
                       sim::Shading shading) {
  scene_->solids.push_back(
      {Place(frame.rotation, size, frame.origin + frame.rotation * center), ToScene(color), Mesh::kBox, ToScene(shading)});
}

void SceneBuilder::Cylinder(const Frame& frame, const Vector3& base, double radius, double height, sim::Rgba color,
                            sim::Shading shading) {
  scene_->solids.push_back({Place(frame.rotation, {radius, radius, height}, frame.origin + frame.rotation * base),
                            ToScene(color), detail_ == Detail::kFull ? Mesh::kCylinder : Mesh::kCylinderCoarse,
                            ToScene(shading)});
}

void SceneBuilder::Disc(const Frame& frame, const Vector3& center, double radius, sim::Rgba color,
                        sim::Shading shading) {
  scene_->solids.push_back({Place(frame.rotation, {radius, radius, 1.0}, frame.origin + frame.rotation * center),
                            ToScene(color), Mesh::kDisc, ToScene(shading)});
}

void SceneBuilder::Sphere(const Frame& frame, const Vector3& center, double radius, sim::Rgba color,
                          sim::Shading shading) {
  scene_->solids.push_back({Place(frame.rotation, {radius, radius, radius}, frame.origin + frame.rotation * center),
                            ToScene(color), detail_ == Detail::kFull ? Mesh::kSphere : Mesh::kSphereCoarse,
                            ToScene(shading)});
}

void SceneBuilder::WorldLine(const Vector3& a, const Vector3& b, sim::Rgba color, float width_px) {
  scene_->lines.push_back({{static_cast<float>(a.x()), static_cast<float>(a.y()), static_cast<float>(a.z())},
                           {static_cast<float>(b.x()), static_cast<float>(b.y()), static_cast<float>(b.z())},
                           ToScene(color),
                           width_px});
}

}  // namespace swarmanoid::plugins::osmesa
