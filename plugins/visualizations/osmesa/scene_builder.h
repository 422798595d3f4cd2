#pragma once
// From the space to a Scene: every entity drawn by its type's drawing (simulator/drawing.h: the
// registration of kind "drawing" named after the type, in the type's home), the floor, and the
// overlays (ids, trails, proximity rays, range-and-bearing links, FSM state tags).
//
// The SceneBuilder is the osmesa visualization's Canvas: the drawings read the entities' parts
// and call its solids, which it turns into the Scene's meshes. Overlays read parts too (the
// rays and messages a robot's sensors perceived: sim::PerceptionPart), never a controller.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/math/vectors.h"
#include "common/utility/color.h"
#include "plugins/visualizations/osmesa/camera.h"
#include "plugins/visualizations/osmesa/scene.h"
#include "simulator/drawing.h"
#include "simulator/entity.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins::osmesa {

struct Overlays {
  bool ids = false;       // robot ids above the robots
  unsigned trails = 0;    // ticks of trail behind each robot (0 = none)
  bool rays = false;      // proximity rays, red where they hit
  bool rab = false;       // a line to every range-and-bearing packet received
  bool fsm = false;       // a tag in the colour of each robot's FSM state, and a legend
};

struct Style {
  Color floor = {215, 215, 210};
  Color background = {62, 66, 76};
};

// Whether entities of a type may rise up to the ceiling (they fly or climb): its drawing says.
bool ReachesCeiling(sim::Simulation& simulation, const std::string& type);

// What the overlays need that the space does not keep: each robot's last positions and its
// FSM state. Recorded every tick by the visualization.
struct History {
  // Positions of robot i (index in Space::Robots()), oldest first, at most `trails` long;
  // kept as a ring: positions[i][(start[i] + k) % size].
  std::vector<std::vector<math::Vector3>> positions;
  std::vector<std::size_t> start;
  // The current state of each robot's first state machine ("" = not known yet), and each
  // state's tag colour.
  std::vector<std::string> machine, state;
  std::map<std::string, Rgba> colors;

  Rgba StateColor(const std::string& name) const;

  void Record(const sim::Simulation& simulation, unsigned trails, bool fsm);
};

class SceneBuilder final : public sim::Canvas {
 public:
  SceneBuilder(sim::Simulation& simulation, const Style& style, const Overlays& overlays);
  ~SceneBuilder() override;

  // The world part of a frame (floor, solids, world lines), with as much detail as the
  // camera can show.
  void BuildWorld(const CameraView& view, const History& history, Scene& scene);
  // The camera's part: matrices and screen overlays (ids, tags, legend).
  void BuildView(const CameraView& view, const History& history, Scene& scene);

  // The centre and radius of a sphere holding the whole arena (for depth ranges).
  math::Vector3 SceneCenter() const;
  double SceneRadius() const;

  // --- The Canvas the drawings draw on. ---
  void Box(const Frame& frame, const math::Vector3& center, const math::Vector3& size, sim::Rgba color,
           sim::Shading shading = sim::Shading::kLit) override;
  void Cylinder(const Frame& frame, const math::Vector3& base, double radius, double height, sim::Rgba color,
                sim::Shading shading = sim::Shading::kLit) override;
  void Disc(const Frame& frame, const math::Vector3& center, double radius, sim::Rgba color,
            sim::Shading shading = sim::Shading::kLit) override;
  void Sphere(const Frame& frame, const math::Vector3& center, double radius, sim::Rgba color,
              sim::Shading shading = sim::Shading::kLit) override;
  void WorldLine(const math::Vector3& a, const math::Vector3& b, sim::Rgba color, float width_px) override;
  // How much of the entity being drawn the camera can show.
  Detail CurrentDetail() const override { return detail_; }
  double FloorZ() const override { return floor_z_; }
  double CeilingZ() const override { return ceiling_z_; }

 private:
  void Prepare();
  void BuildFloor(Scene& scene);
  void Trails(const History& history);
  void Rays();
  void RangeAndBearingLinks();

  sim::Simulation& simulation_;
  Style style_;
  Overlays overlays_;
  Scene* scene_ = nullptr;  // the scene being built
  Detail detail_ = Detail::kFull;  // of the entity being drawn
  bool prepared_ = false;
  // One drawing per entity type (null: none registered), and per entity, in Space::Entities()
  // order, its drawing and what its sensors perceived.
  std::map<std::string, std::unique_ptr<sim::EntityDrawing>> drawings_;
  std::vector<const sim::EntityDrawing*> draw_;
  std::vector<const sim::PerceptionPart*> perception_;
  double floor_z_ = 0, ceiling_z_ = 1;
  std::uint64_t floor_version_ = 0;
  std::uint64_t floor_tick_ = ~std::uint64_t{0};  // when the floor was last sampled
  sim::FloorImage floor_cells_;                   // scratch for sampling
};


}  // namespace swarmanoid::plugins::osmesa
