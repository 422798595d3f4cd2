#pragma once
// The space: every entity of the experiment, and a flat copy of their footprints in a uniform
// grid so that positional queries (ray casts, neighbours, overlap checks) cost what the bodies
// nearby cost, not what the swarm costs. Static bodies are indexed once; movable bodies are
// re-indexed in the update phase of every tick (a counting sort: O(N + cells), no allocation).
#include <cstdint>
#include <limits>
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
  double z_bottom = 0.0;      // m, height of the base (> 0 for flying or climbing bodies)
  // Entirely above the ground layer (the tallest wheeled robot): the 2D footprint tests
  // (DiscHits, RayHits, CastRay) skip it, so foot-bots drive and sense under eye-bots.
  bool airborne = false;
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

  // Clamped to the grid before the conversion to int (a body far out, a NaN: the edge cells).
  int CellX(double x) const {
    const double c = (x - min_.x()) * inverse_cell_;
    return !(c >= 0.0) ? 0 : (c >= columns_ ? columns_ - 1 : static_cast<int>(c));
  }
  int CellY(double y) const {
    const double c = (y - min_.y()) * inverse_cell_;
    return !(c >= 0.0) ? 0 : (c >= rows_ ? rows_ - 1 : static_cast<int>(c));
  }
  int Columns() const { return columns_; }
  const math::Vector2& MinCorner() const { return min_; }  // m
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
  double FloorZ() const { return arena_center_.z() - 0.5 * arena_size_.z(); }    // m
  double CeilingZ() const { return arena_center_.z() + 0.5 * arena_size_.z(); }  // m
  // The top of the ground layer (m): the floor plus the height of the tallest wheeled robot
  // (+infinity when there is none). Bodies whose base is at or above it are airborne.
  double GroundLayerTop() const { return ground_top_; }

  // Takes ownership; the id must be new (the loader checks and reports duplicates). Entities
  // whose body is not solid (lights, the floor) get a record but stay out of every query.
  // InputError for a second entity with a FloorPart. After BuildIndex, the index is built
  // again with it (entities added by the loop functions before the run starts).
  Entity& Add(std::unique_ptr<Entity> entity);
  // Removes the entities of index `first` and above (the last ones added), re-indexing (after
  // BuildIndex: Reset's removal of what the loop functions added).
  void Truncate(std::size_t first);
  Entity* Find(const std::string& id) const;
  const std::vector<std::unique_ptr<Entity>>& Entities() const { return entities_; }
  const std::vector<Entity*>& Robots() const { return robots_; }
  // The entities with a LightPart, in the order they were added.
  const std::vector<Entity*>& Lights() const { return lights_; }
  // The floor's colour (the <floor> entity), nullptr when the arena has none.
  const FloorPart* Floor() const { return floor_; }
  FloorPart* Floor() { return floor_; }

  // Freezes the static index and builds the movable one; call once after loading.
  void BuildIndex();
  // Refreshes movable footprints from the entities' poses and re-indexes them.
  void UpdateIndex();

  // Placing again, after BuildIndex (Simulation::Reset draws distributed entities anew): between
  // BeginPlacement and EndPlacement the placement queries (ShapeOverlaps, DiscOverlaps) see only
  // the bodies Place()d since, at their entities' poses when placed, as loading saw the bodies
  // added so far. EndPlacement re-indexes every movable body at its entity's pose.
  void BeginPlacement();
  void Place(const Entity& entity);
  void EndPlacement();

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
  // With a finite `z_bottom` (m) only bodies whose height range meets the shape's count.
  bool ShapeOverlaps(const Shape& shape, const math::Vector2& center, math::Radians yaw,
                     std::uint32_t ignore_entity, std::string* with = nullptr,
                     double z_bottom = -std::numeric_limits<double>::infinity()) const;

  // --- 3D queries: bodies are vertical prisms (footprint x [z_bottom, z_top]); the airborne
  // flag does not apply. ---

  // Distance along a 3D ray (unit direction) to the first body hit but `ignore_entity`.
  double CastRay3D(const math::Vector3& origin, const math::Vector3& direction, double max_length,
                   std::uint32_t ignore_entity, std::uint32_t* hit_entity = nullptr) const;
  // Does the segment from -> to (m) pass through any body but the two ignored entities? For
  // occlusion over metres (light, cameras, range and bearing): walks the grid cells along the
  // segment's shadow, so its cost grows with the length and the bodies nearby, not the swarm.
  bool SegmentBlocked(const math::Vector3& from, const math::Vector3& to, std::uint32_t ignore_a,
                      std::uint32_t ignore_b) const;
  // Distance along a 3D ray (unit direction) into one body's prism, or geometry::kNoHit.
  static double RayHits3D(const BodyRecord& b, const math::Vector3& o, const math::Vector3& d);
  // Do two prisms overlap by more than `tolerance_m` (m) horizontally and vertically?
  static bool PrismsOverlap(const BodyRecord& a, const BodyRecord& b, double tolerance_m = 0.0);

  static BodyRecord MakeRecord(const Shape& shape, const math::Vector2& center, math::Radians yaw);

  // Exact distance test of a disc against one record. Ground level: airborne records miss.
  static bool DiscHits(const BodyRecord& b, const math::Vector2& center, double radius);
  // Distance along a 2D ray into one record. Ground level: airborne records miss.
  static double RayHits(const BodyRecord& b, const math::Vector2& o, const math::Vector2& d);

 private:
  static bool DiscHitsIgnoringLayer(const BodyRecord& b, const math::Vector2& point);
  // Does a disc's footprint fit the placement cells (few of them, int indices)?
  static bool PlacementCellsFit(const math::Vector2& center, double radius);
  void Refresh(std::uint32_t body);
  // Files a solid body into the placement cells (or the large list).
  void AddToPlacement(std::uint32_t body);
  template <typename F>
  void ForEachPlacementCandidate(const math::Vector2& center, double radius, F&& f) const;

  math::Vector3 arena_size_ = {10, 10, 2};
  math::Vector3 arena_center_ = {0, 0, 1};
  std::vector<std::unique_ptr<Entity>> entities_;
  std::vector<Entity*> robots_;
  std::vector<Entity*> lights_;
  FloorPart* floor_ = nullptr;
  std::unordered_map<std::string, Entity*> by_id_;

  // Bodies: static solid ones first, then movable solid ones, then those that are not solid
  // (in no grid): [0, num_static_), [num_static_, num_indexed_), [num_indexed_, end).
  std::vector<BodyRecord> bodies_;
  std::vector<std::uint32_t> body_of_entity_;
  // Placement before BuildIndex: a hashed grid of every body added so far.
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> placement_cells_;
  static constexpr double kPlacementCell = 0.5;
  // Bodies whose footprint spans more than kMaxPlacementSpan cells a side (a 10 km platform,
  // a body far out): listed once and checked by every placement query, so that neither the
  // index nor a query walks millions of cells.
  static constexpr double kMaxPlacementSpan = 64;
  std::vector<std::uint32_t> placement_large_;
  std::uint32_t num_static_ = 0;
  std::uint32_t num_indexed_ = 0;
  double ground_top_ = std::numeric_limits<double>::infinity();
  double max_movable_radius_ = 0.0;
  SpatialGrid static_grid_, movable_grid_;
  bool indexed_ = false;
  bool placing_ = false;        // between BeginPlacement and EndPlacement
  std::vector<char> placed_;    // per body, while placing_
};

}  // namespace swarmanoid::sim
