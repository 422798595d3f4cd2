#pragma once
// The space: every entity of the experiment, and a flat copy of their footprints in a uniform
// grid so that positional queries (ray casts, neighbours, overlap checks) cost what the bodies
// nearby cost, not what the swarm costs. Static bodies are indexed once; movable bodies are
// re-indexed in the update phase of every tick (a counting sort: O(N + cells), no allocation).
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/math/vectors.h"
#include "simulator/entity.h"
#include "simulator/geometry.h"

namespace swarmanoid::sim {

// The footprint of one body, as the grid and the queries see it.
struct BodyRecord {
  math::Vector2 center;  // m
  double cos_yaw = 1.0, sin_yaw = 0.0;
  double radius = 0.0;        // cylinders; bounding radius for boxes
  double half_x = 0.0, half_y = 0.0;  // boxes
  double z_top = 0.0;         // m, height of the top above the floor
  bool is_box = false;
  std::uint32_t entity = 0;   // index in Space::Entities()
};

// A uniform grid of cells holding body indices, stored as compressed rows.
class SpatialGrid {
 public:
  void Configure(const math::Vector2& min_corner, const math::Vector2& max_corner, double cell_m);
  // Each body of bodies[begin, end) in the cell of its centre.
  void BuildCentres(const std::vector<BodyRecord>& bodies, std::uint32_t begin, std::uint32_t end);
  // Each body of bodies[begin, end) in every cell its bounding box overlaps.
  void BuildCovering(const std::vector<BodyRecord>& bodies, std::uint32_t begin, std::uint32_t end);

  int CellX(double x) const {
    const int c = static_cast<int>((x - min_.x()) * inverse_cell_);
    return x < min_.x() ? 0 : (c >= columns_ ? columns_ - 1 : c);
  }
  int CellY(double y) const {
    const int c = static_cast<int>((y - min_.y()) * inverse_cell_);
    return y < min_.y() ? 0 : (c >= rows_ ? rows_ - 1 : c);
  }
  int Columns() const { return columns_; }
  int Rows() const { return rows_; }
  double CellSize() const { return cell_; }
  // The bodies of cell (cx, cy): [begin, end) of indices into the body array.
  const std::uint32_t* CellBegin(int cx, int cy) const { return &items_[starts_[Cell(cx, cy)]]; }
  const std::uint32_t* CellEnd(int cx, int cy) const { return &items_[0] + starts_[Cell(cx, cy) + 1]; }

 private:
  std::size_t Cell(int cx, int cy) const { return static_cast<std::size_t>(cy) * columns_ + cx; }
  math::Vector2 min_ = {0, 0};
  double cell_ = 1.0;
  double inverse_cell_ = 1.0;
  int columns_ = 1, rows_ = 1;
  std::vector<std::uint32_t> starts_;  // columns*rows + 1
  std::vector<std::uint32_t> items_;
  std::vector<std::uint32_t> cell_of_;  // scratch: cell of each body
};

class Space {
 public:
  // Arena size and centre in metres; the floor is at z = center.z - size.z / 2.
  void SetArena(const math::Vector3& size, const math::Vector3& center);
  const math::Vector3& ArenaSize() const { return arena_size_; }
  const math::Vector3& ArenaCenter() const { return arena_center_; }
  math::Vector2 ArenaMin() const;
  math::Vector2 ArenaMax() const;

  // Takes ownership; the id must be new (the loader checks and reports duplicates).
  Entity& Add(std::unique_ptr<Entity> entity);
  Entity* Find(const std::string& id) const;
  const std::vector<std::unique_ptr<Entity>>& Entities() const { return entities_; }
  const std::vector<Entity*>& Robots() const { return robots_; }

  // Freezes the static index and builds the movable one; call once after loading.
  void BuildIndex();
  // Refreshes movable footprints from the entities' poses and re-indexes them.
  void UpdateIndex();

  // --- Queries; safe to call from many threads at once between updates. ---

  // Appends to `out` the bodies whose footprint may intersect the disc (bounding test only),
  // each once. `out` is the caller's reusable buffer.
  void GatherNear(const math::Vector2& center, double radius, std::vector<std::uint32_t>& out) const;
  const BodyRecord& Body(std::uint32_t body) const { return bodies_[body]; }
  // The body record of an entity (every entity has exactly one).
  std::uint32_t BodyOf(const Entity& e) const { return body_of_entity_[e.Index()]; }

  // Distance along a ray to the first body hit, ignoring entity `ignore` (kNoHit if none
  // within max_length). Also returns the entity hit.
  double CastRay(const math::Vector2& origin, const math::Vector2& direction, double max_length,
                 std::uint32_t ignore_entity, std::uint32_t* hit_entity = nullptr) const;
  // Does a disc overlap any body but `ignore_entity`? Touching does not count.
  bool DiscOverlaps(const math::Vector2& center, double radius, std::uint32_t ignore_entity) const;
  // Does a body (shape at pose) overlap any indexed body but `ignore_entity`? For placement.
  bool ShapeOverlaps(const Shape& shape, const math::Vector2& center, math::Radians yaw,
                     std::uint32_t ignore_entity, std::string* with = nullptr) const;

  static BodyRecord MakeRecord(const Shape& shape, const math::Vector2& center, math::Radians yaw);

  // Exact distance test of a disc against one record.
  static bool DiscHits(const BodyRecord& b, const math::Vector2& center, double radius);
  static double RayHits(const BodyRecord& b, const math::Vector2& o, const math::Vector2& d);

 private:
  void Refresh(std::uint32_t body);
  template <typename F>
  void ForEachPlacementCandidate(const math::Vector2& center, double radius, F&& f) const;

  math::Vector3 arena_size_ = {10, 10, 2};
  math::Vector3 arena_center_ = {0, 0, 1};
  std::vector<std::unique_ptr<Entity>> entities_;
  std::vector<Entity*> robots_;
  std::unordered_map<std::string, Entity*> by_id_;

  // Bodies: static ones first, then movable ones.
  std::vector<BodyRecord> bodies_;
  std::vector<std::uint32_t> body_of_entity_;
  // Placement before BuildIndex: a hashed grid of every body added so far.
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> placement_cells_;
  static constexpr double kPlacementCell = 0.5;
  std::uint32_t num_static_ = 0;
  double max_movable_radius_ = 0.0;
  SpatialGrid static_grid_, movable_grid_;
  bool indexed_ = false;
};

}  // namespace swarmanoid::sim
