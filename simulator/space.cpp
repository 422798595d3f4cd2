#include "simulator/space.h"

#include <algorithm>
#include <cmath>

#include "common/utility/errors.h"

namespace swarmanoid::sim {

// ---------------------------------------------------------------------------------------------
// SpatialGrid

void SpatialGrid::Configure(const math::Vector2& min_corner, const math::Vector2& max_corner,
                            double cell_m) {
  min_ = min_corner;
  const math::Vector2 extent = max_corner - min_corner;
  // At most kMaxCells cells: a 30 km arena must not ask for gigabytes of grid (larger cells cost
  // query time, never correctness: every query filters its candidates exactly).
  constexpr double kMaxCells = 1 << 22;
  while (std::ceil(extent.x() / cell_m) * std::ceil(extent.y() / cell_m) > kMaxCells) cell_m *= 2.0;
  cell_ = cell_m;
  inverse_cell_ = 1.0 / cell_m;
  columns_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cell_)));
  rows_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cell_)));
  starts_.assign(static_cast<std::size_t>(columns_) * rows_ + 1, 0);
  items_.clear();
}

void SpatialGrid::BuildCentres(const std::vector<BodyRecord>& bodies, std::uint32_t begin,
                               std::uint32_t end) {
  // Counting sort by cell: count, prefix sum, scatter.
  std::fill(starts_.begin(), starts_.end(), 0);
  cell_of_.resize(end - begin);
  for (std::uint32_t i = begin; i < end; ++i) {
    const std::size_t c = Cell(CellX(bodies[i].center.x()), CellY(bodies[i].center.y()));
    cell_of_[i - begin] = static_cast<std::uint32_t>(c);
    ++starts_[c + 1];
  }
  for (std::size_t c = 1; c < starts_.size(); ++c) starts_[c] += starts_[c - 1];
  items_.resize(end - begin + 1);  // +1 keeps &items_[start] valid for the last empty cell
  // Scatter with a running cursor per cell, reusing starts_ shifted by one.
  for (std::uint32_t i = begin; i < end; ++i) items_[starts_[cell_of_[i - begin]]++] = i;
  // starts_[c] now holds the end of cell c; shift back so starts_[c] is its beginning.
  for (std::size_t c = starts_.size() - 1; c > 0; --c) starts_[c] = starts_[c - 1];
  starts_[0] = 0;
}

void SpatialGrid::BuildCovering(const std::vector<BodyRecord>& bodies, std::uint32_t begin,
                                std::uint32_t end) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;  // (cell, body); set-up only
  for (std::uint32_t i = begin; i < end; ++i) {
    const BodyRecord& b = bodies[i];
    double ex = b.radius, ey = b.radius;
    if (b.is_box) {
      ex = std::abs(b.cos_yaw) * b.half_x + std::abs(b.sin_yaw) * b.half_y;
      ey = std::abs(b.sin_yaw) * b.half_x + std::abs(b.cos_yaw) * b.half_y;
    }
    for (int cy = CellY(b.center.y() - ey); cy <= CellY(b.center.y() + ey); ++cy)
      for (int cx = CellX(b.center.x() - ex); cx <= CellX(b.center.x() + ex); ++cx)
        pairs.emplace_back(static_cast<std::uint32_t>(Cell(cx, cy)), i);
  }
  std::sort(pairs.begin(), pairs.end());
  std::fill(starts_.begin(), starts_.end(), 0);
  items_.resize(pairs.size() + 1);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    ++starts_[pairs[k].first + 1];
    items_[k] = pairs[k].second;
  }
  for (std::size_t c = 1; c < starts_.size(); ++c) starts_[c] += starts_[c - 1];
}

// ---------------------------------------------------------------------------------------------
// Space

void Space::SetArena(const math::Vector3& size, const math::Vector3& center) {
  arena_size_ = size;
  arena_center_ = center;
}

math::Vector2 Space::ArenaMin() const {
  return arena_center_.head<2>() - 0.5 * arena_size_.head<2>();
}
math::Vector2 Space::ArenaMax() const {
  return arena_center_.head<2>() + 0.5 * arena_size_.head<2>();
}

BodyRecord Space::MakeRecord(const Shape& shape, const math::Vector2& center, math::Radians yaw) {
  BodyRecord r;
  r.center = center;
  r.cos_yaw = yaw.Cos();
  r.sin_yaw = yaw.Sin();
  r.is_box = shape.kind == Shape::Kind::kBox;
  r.radius = shape.BoundingRadius();
  r.half_x = 0.5 * shape.size.x();
  r.half_y = 0.5 * shape.size.y();
  r.z_top = shape.Height();
  return r;
}

Entity& Space::Add(std::unique_ptr<Entity> entity) {
  if (placing_) throw LogicError("Space::Add while placing");
  Entity& e = *entity;
  if (auto* floor = e.FindPart<FloorPart>()) {
    if (floor_) throw InputError("'" + e.Id() + "' is a second floor: an arena has one floor");
    floor_ = floor;
  }
  e.SetIndex(entities_.size());
  by_id_[e.Id()] = &e;
  if (e.IsRobot()) robots_.push_back(&e);
  if (e.FindPart<LightPart>()) lights_.push_back(&e);
  // Keep a record for placement checks right away.
  const auto body = static_cast<std::uint32_t>(bodies_.size());
  BodyRecord r = MakeRecord(e.body.shape, e.body.position.head<2>(), e.body.yaw);
  r.z_top += e.body.position.z();
  r.z_bottom = e.body.position.z();
  r.entity = static_cast<std::uint32_t>(e.Index());
  bodies_.push_back(r);
  body_of_entity_.push_back(body);
  entities_.push_back(std::move(entity));
  if (indexed_) BuildIndex();  // every body again, in its pass (the grids' sizes may change)
  else if (e.body.solid) AddToPlacement(body);
  return e;
}

void Space::Truncate(std::size_t first) {
  if (placing_) throw LogicError("Space::Truncate while placing");
  if (!indexed_) throw LogicError("Space::Truncate before BuildIndex");
  if (first >= entities_.size()) return;
  for (std::size_t i = first; i < entities_.size(); ++i) {
    const Entity& e = *entities_[i];
    by_id_.erase(e.Id());
    if (floor_ && e.FindPart<FloorPart>() == floor_) floor_ = nullptr;
  }
  const auto later = [first](const Entity* e) { return e->Index() >= first; };
  robots_.erase(std::remove_if(robots_.begin(), robots_.end(), later), robots_.end());
  lights_.erase(std::remove_if(lights_.begin(), lights_.end(), later), lights_.end());
  entities_.resize(first);
  body_of_entity_.resize(first);
  BuildIndex();
}

void Space::AddToPlacement(std::uint32_t body) {
  const BodyRecord& r = bodies_[body];
  const double reach = r.radius;
  const auto key = [](int cx, int cy) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(cx)) << 32) |
           static_cast<std::uint32_t>(cy);
  };
  if (!PlacementCellsFit(r.center, reach)) {
    placement_large_.push_back(body);
    return;
  }
  for (int cy = static_cast<int>(std::floor((r.center.y() - reach) / kPlacementCell));
       cy <= static_cast<int>(std::floor((r.center.y() + reach) / kPlacementCell)); ++cy)
    for (int cx = static_cast<int>(std::floor((r.center.x() - reach) / kPlacementCell));
         cx <= static_cast<int>(std::floor((r.center.x() + reach) / kPlacementCell)); ++cx)
      placement_cells_[key(cx, cy)].push_back(body);
}

void Space::BeginPlacement() {
  if (!indexed_) throw LogicError("Space::BeginPlacement before BuildIndex");
  placing_ = true;
  placement_cells_.clear();
  placement_large_.clear();
  placed_.assign(bodies_.size(), 0);
}

void Space::Place(const Entity& entity) {
  if (!placing_) throw LogicError("Space::Place outside BeginPlacement/EndPlacement");
  const std::uint32_t body = BodyOf(entity);
  if (entity.body.movable) Refresh(body);  // static bodies never move
  if (!entity.body.solid || placed_[body]) return;
  placed_[body] = 1;
  AddToPlacement(body);
}

void Space::EndPlacement() {
  placing_ = false;
  placement_cells_.clear();
  placement_large_.clear();
  placed_.clear();
  UpdateIndex();
}

Entity* Space::Find(const std::string& id) const {
  auto it = by_id_.find(id);
  return it == by_id_.end() ? nullptr : it->second;
}

bool Space::PlacementCellsFit(const math::Vector2& center, double radius) {
  // Also false for NaN: the cell indices must fit an int, and the span must stay small.
  const double span = 2.0 * radius / kPlacementCell;
  const double far = (std::max(std::abs(center.x()), std::abs(center.y())) + radius) / kPlacementCell;
  return span <= kMaxPlacementSpan && far < 1e9;
}

void Space::BuildIndex() {
  // Re-order bodies: static solid first, then movable solid, then the rest (in no grid);
  // body_of_entity_ follows.
  std::vector<BodyRecord> ordered;
  ordered.reserve(bodies_.size());
  const auto pass_of = [](const Entity& e) { return !e.body.solid ? 2 : (e.body.movable ? 1 : 0); };
  for (int pass = 0; pass < 3; ++pass)
    for (const auto& e : entities_)
      if (pass_of(*e) == pass) {
        body_of_entity_[e->Index()] = static_cast<std::uint32_t>(ordered.size());
        BodyRecord r = MakeRecord(e->body.shape, e->body.position.head<2>(), e->body.yaw);
        r.z_top += e->body.position.z();
        r.z_bottom = e->body.position.z();
        r.entity = static_cast<std::uint32_t>(e->Index());
        ordered.push_back(r);
      }
  num_static_ = 0;
  num_indexed_ = 0;
  for (const auto& e : entities_) {
    if (pass_of(*e) == 0) ++num_static_;
    if (pass_of(*e) < 2) ++num_indexed_;
  }
  bodies_ = std::move(ordered);
  placement_cells_.clear();
  placement_large_.clear();

  // The ground layer: as high as the tallest wheeled robot. What flies above it is out of the
  // 2D footprint tests (a foot-bot neither bumps into nor senses an eye-bot overhead).
  double tallest = -1.0;
  for (const auto& e : entities_)
    if (e->wheels) tallest = std::max(tallest, e->body.shape.Height());
  ground_top_ = tallest < 0 ? std::numeric_limits<double>::infinity() : FloorZ() + tallest;
  for (BodyRecord& r : bodies_) r.airborne = r.z_bottom >= ground_top_;

  // Cells: large enough that a disc query of a typical sensor reach covers few of them.
  max_movable_radius_ = 0.0;
  for (std::uint32_t b = num_static_; b < num_indexed_; ++b)
    max_movable_radius_ = std::max(max_movable_radius_, bodies_[b].radius);
  const double cell = std::max(0.5, 4.0 * max_movable_radius_);
  // Bodies may stand a little outside the arena: pad the grid by a cell.
  const math::Vector2 pad(cell, cell);
  static_grid_.Configure(ArenaMin() - pad, ArenaMax() + pad, 2.0 * cell);
  movable_grid_.Configure(ArenaMin() - pad, ArenaMax() + pad, cell);
  static_grid_.BuildCovering(bodies_, 0, num_static_);
  movable_grid_.BuildCentres(bodies_, num_static_, num_indexed_);
  indexed_ = true;
}

void Space::Refresh(std::uint32_t body) {
  BodyRecord& r = bodies_[body];
  const Entity& e = *entities_[r.entity];
  r.center = e.body.position.head<2>();
  r.cos_yaw = e.body.cos_yaw;
  r.sin_yaw = e.body.sin_yaw;
  r.z_top = e.body.position.z() + e.body.shape.Height();
  r.z_bottom = e.body.position.z();
  r.airborne = r.z_bottom >= ground_top_;
}

void Space::UpdateIndex() {
  const std::uint32_t n = num_indexed_;
  for (std::uint32_t b = num_static_; b < n; ++b) Refresh(b);
  movable_grid_.BuildCentres(bodies_, num_static_, n);
}

void Space::GatherNear(const math::Vector2& center, double radius,
                       std::vector<std::uint32_t>& out) const {
  // The cells x0..x1 of a row are contiguous in a grid's item array: one span per row.
  // Static bodies may cover several cells: deduplicate them against what this call added.
  const std::size_t first = out.size();
  {
    const int x0 = static_grid_.CellX(center.x() - radius), x1 = static_grid_.CellX(center.x() + radius);
    const int y0 = static_grid_.CellY(center.y() - radius), y1 = static_grid_.CellY(center.y() + radius);
    for (int cy = y0; cy <= y1; ++cy) {
      const std::uint32_t* const end = static_grid_.CellEnd(x1, cy);
      for (const std::uint32_t* p = static_grid_.CellBegin(x0, cy); p != end; ++p) {
        const BodyRecord& b = bodies_[*p];
        const double reach = radius + b.radius;
        if ((b.center - center).squaredNorm() > reach * reach) continue;
        if (std::find(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(), *p) != out.end()) continue;
        out.push_back(*p);
      }
    }
  }
  // Movable bodies sit in the cell of their centre: widen by the largest movable radius.
  const double r = radius + max_movable_radius_;
  const int x0 = movable_grid_.CellX(center.x() - r), x1 = movable_grid_.CellX(center.x() + r);
  const int y0 = movable_grid_.CellY(center.y() - r), y1 = movable_grid_.CellY(center.y() + r);
  for (int cy = y0; cy <= y1; ++cy) {
    const std::uint32_t* const end = movable_grid_.CellEnd(x1, cy);
    for (const std::uint32_t* p = movable_grid_.CellBegin(x0, cy); p != end; ++p) {
      const BodyRecord& b = bodies_[*p];
      const double reach = radius + b.radius;
      if ((b.center - center).squaredNorm() > reach * reach) continue;
      out.push_back(*p);
    }
  }
}

bool Space::DiscHits(const BodyRecord& b, const math::Vector2& center, double radius) {
  if (b.airborne) return false;
  if (!b.is_box) {
    const double reach = radius + b.radius;
    return (b.center - center).squaredNorm() < reach * reach;
  }
  return geometry::PointBoxDistanceSquared(center, b.center, b.cos_yaw, b.sin_yaw, b.half_x,
                                           b.half_y) < radius * radius;
}

double Space::RayHits(const BodyRecord& b, const math::Vector2& o, const math::Vector2& d) {
  if (b.airborne) return geometry::kNoHit;
  if (!b.is_box) return geometry::RayCircle(o, d, b.center, b.radius);
  return geometry::RayBox(o, d, b.center, b.cos_yaw, b.sin_yaw, b.half_x, b.half_y);
}

double Space::CastRay(const math::Vector2& origin, const math::Vector2& direction,
                      double max_length, std::uint32_t ignore_entity,
                      std::uint32_t* hit_entity) const {
  thread_local std::vector<std::uint32_t> candidates;
  candidates.clear();
  const math::Vector2 mid = origin + 0.5 * max_length * direction;
  GatherNear(mid, 0.5 * max_length, candidates);
  double best = geometry::kNoHit;
  for (std::uint32_t c : candidates) {
    const BodyRecord& b = bodies_[c];
    if (b.entity == ignore_entity) continue;
    const double t = RayHits(b, origin, direction);
    if (t <= max_length && t < best) {
      best = t;
      if (hit_entity) *hit_entity = b.entity;
    }
  }
  return best;
}

template <typename F>
void Space::ForEachPlacementCandidate(const math::Vector2& center, double radius, F&& f) const {
  if (indexed_ && !placing_) {
    thread_local std::vector<std::uint32_t> candidates;
    candidates.clear();
    GatherNear(center, radius, candidates);
    for (std::uint32_t c : candidates) f(bodies_[c]);
    return;
  }
  const auto key = [](int cx, int cy) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(cx)) << 32) |
           static_cast<std::uint32_t>(cy);
  };
  if (!PlacementCellsFit(center, radius)) {
    // A query as large as that: every body is a candidate (each once).
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      const BodyRecord& b = bodies_[i];
      if (placing_ && !placed_[i]) continue;
      if (entities_.size() > b.entity && entities_[b.entity]->body.solid) f(b);
    }
    return;
  }
  for (std::uint32_t b : placement_large_) f(bodies_[b]);
  thread_local std::vector<std::uint32_t> seen;
  seen.clear();
  for (int cy = static_cast<int>(std::floor((center.y() - radius) / kPlacementCell));
       cy <= static_cast<int>(std::floor((center.y() + radius) / kPlacementCell)); ++cy)
    for (int cx = static_cast<int>(std::floor((center.x() - radius) / kPlacementCell));
         cx <= static_cast<int>(std::floor((center.x() + radius) / kPlacementCell)); ++cx) {
      auto it = placement_cells_.find(key(cx, cy));
      if (it == placement_cells_.end()) continue;
      for (std::uint32_t b : it->second) {
        if (std::find(seen.begin(), seen.end(), b) != seen.end()) continue;
        seen.push_back(b);
        f(bodies_[b]);
      }
    }
}

bool Space::DiscOverlaps(const math::Vector2& center, double radius,
                         std::uint32_t ignore_entity) const {
  bool hit = false;
  ForEachPlacementCandidate(center, radius, [&](const BodyRecord& b) {
    if (!hit && b.entity != ignore_entity && DiscHits(b, center, radius)) hit = true;
  });
  return hit;
}

bool Space::ShapeOverlaps(const Shape& shape, const math::Vector2& center, math::Radians yaw,
                          std::uint32_t ignore_entity, std::string* with, double z_bottom) const {
  const BodyRecord me = MakeRecord(shape, center, yaw);
  const bool check_z = std::isfinite(z_bottom);
  const double z_top = z_bottom + shape.Height();
  bool hit = false;
  ForEachPlacementCandidate(center, me.radius, [&](const BodyRecord& b) {
    if (hit || b.entity == ignore_entity) return;
    if (check_z) {
      // Placement in 3D: prisms, whatever the layer.
      BodyRecord me3 = me;
      me3.z_bottom = z_bottom;
      me3.z_top = z_top;
      if (PrismsOverlap(me3, b)) {
        hit = true;
        if (with) *with = entities_[b.entity]->Id();
      }
      return;
    }
    if (b.airborne) return;
    bool overlap;
    if (!me.is_box) {
      overlap = DiscHits(b, center, me.radius);
    } else if (!b.is_box) {
      overlap = DiscHits(me, b.center, b.radius);
    } else {
      overlap = geometry::BoxesOverlap(me.center, me.cos_yaw, me.sin_yaw, me.half_x, me.half_y,
                                       b.center, b.cos_yaw, b.sin_yaw, b.half_x, b.half_y);
    }
    if (overlap) {
      hit = true;
      if (with) *with = entities_[b.entity]->Id();
    }
  });
  return hit;
}

// ---------------------------------------------------------------------------------------------
// 3D queries. A body is a vertical prism: its footprint (disc or oriented box) extruded over
// [z_bottom, z_top]. A ray enters it at the latest of its entries into the footprint's column
// and into the height slab, if that comes before the earliest exit.

namespace {

// The interval [t_in, t_out] of a 2D ray (unit direction) inside a footprint; false if none.
bool FootprintInterval(const BodyRecord& b, const math::Vector2& o, const math::Vector2& d,
                       double& t_in, double& t_out) {
  if (!b.is_box) {
    const math::Vector2 m = o - b.center;
    const double half_b = m.dot(d);
    const double c = m.squaredNorm() - b.radius * b.radius;
    const double disc = half_b * half_b - c;
    if (disc < 0.0) return false;
    const double root = std::sqrt(disc);
    t_in = -half_b - root;
    t_out = -half_b + root;
    return true;
  }
  const math::Vector2 rel = o - b.center;
  const double oo[2] = {b.cos_yaw * rel.x() + b.sin_yaw * rel.y(), -b.sin_yaw * rel.x() + b.cos_yaw * rel.y()};
  const double dd[2] = {b.cos_yaw * d.x() + b.sin_yaw * d.y(), -b.sin_yaw * d.x() + b.cos_yaw * d.y()};
  const double hh[2] = {b.half_x, b.half_y};
  t_in = -geometry::kNoHit;
  t_out = geometry::kNoHit;
  for (int i = 0; i < 2; ++i) {
    if (std::abs(dd[i]) < 1e-15) {
      if (oo[i] < -hh[i] || oo[i] > hh[i]) return false;
      continue;
    }
    double t1 = (-hh[i] - oo[i]) / dd[i], t2 = (hh[i] - oo[i]) / dd[i];
    if (t1 > t2) std::swap(t1, t2);
    t_in = std::max(t_in, t1);
    t_out = std::min(t_out, t2);
    if (t_in > t_out) return false;
  }
  return true;
}

}  // namespace

double Space::RayHits3D(const BodyRecord& b, const math::Vector3& o, const math::Vector3& d) {
  double t_in = 0.0, t_out = geometry::kNoHit;
  // The height slab.
  if (std::abs(d.z()) < 1e-15) {
    if (o.z() < b.z_bottom || o.z() > b.z_top) return geometry::kNoHit;
    t_in = -geometry::kNoHit;
  } else {
    double t1 = (b.z_bottom - o.z()) / d.z(), t2 = (b.z_top - o.z()) / d.z();
    if (t1 > t2) std::swap(t1, t2);
    t_in = t1;
    t_out = t2;
  }
  // The footprint's column, parametrised along the 3D ray through its horizontal part.
  const math::Vector2 h(d.x(), d.y());
  const double s = h.norm();
  if (s < 1e-12) {
    if (!DiscHitsIgnoringLayer(b, o.head<2>())) return geometry::kNoHit;
  } else {
    double f_in, f_out;
    if (!FootprintInterval(b, o.head<2>(), h / s, f_in, f_out)) return geometry::kNoHit;
    t_in = std::max(t_in, f_in / s);
    t_out = std::min(t_out, f_out / s);
  }
  if (t_in > t_out || t_out < 0.0) return geometry::kNoHit;
  return std::max(t_in, 0.0);
}

bool Space::DiscHitsIgnoringLayer(const BodyRecord& b, const math::Vector2& p) {
  if (!b.is_box) return (b.center - p).squaredNorm() <= b.radius * b.radius;
  return geometry::PointBoxDistanceSquared(p, b.center, b.cos_yaw, b.sin_yaw, b.half_x, b.half_y) == 0.0;
}

bool Space::PrismsOverlap(const BodyRecord& a, const BodyRecord& b, double tolerance_m) {
  if (a.z_top - tolerance_m <= b.z_bottom || b.z_top - tolerance_m <= a.z_bottom) return false;
  if (!a.is_box && !b.is_box) {
    const double reach = a.radius + b.radius - tolerance_m;
    return reach > 0 && (a.center - b.center).squaredNorm() < reach * reach;
  }
  if (a.is_box != b.is_box) {
    const BodyRecord& box = a.is_box ? a : b;
    const BodyRecord& disc = a.is_box ? b : a;
    const double r = disc.radius - tolerance_m;
    if (r <= 0) return false;
    return geometry::PointBoxDistanceSquared(disc.center, box.center, box.cos_yaw, box.sin_yaw,
                                             box.half_x, box.half_y) < r * r;
  }
  const double t = tolerance_m;
  return geometry::BoxesOverlap(a.center, a.cos_yaw, a.sin_yaw, std::max(0.0, a.half_x - 0.5 * t),
                                std::max(0.0, a.half_y - 0.5 * t), b.center, b.cos_yaw, b.sin_yaw,
                                std::max(0.0, b.half_x - 0.5 * t), std::max(0.0, b.half_y - 0.5 * t));
}

namespace {

// Calls f(body) for every body of the grid's cells that the segment a-b's shadow, widened by
// `margin` (m), passes through, row by row: in each row only the columns the segment spans.
// Stops at the first f that returns true. A body may be seen more than once.
template <typename F>
bool AnyAlongSegment(const SpatialGrid& grid, const math::Vector2& a, const math::Vector2& b,
                     double margin, F&& f) {
  const double cell = grid.CellSize();
  const math::Vector2 d = b - a;
  const int r0 = grid.CellY(std::min(a.y(), b.y()) - margin);
  const int r1 = grid.CellY(std::max(a.y(), b.y()) + margin);
  for (int cy = r0; cy <= r1; ++cy) {
    // This row's band (the edge rows hold everything beyond the grid), widened by the margin.
    const double lo = cy == 0 ? -geometry::kNoHit : grid.MinCorner().y() + cy * cell - margin;
    const double hi = cy == grid.Rows() - 1 ? geometry::kNoHit : grid.MinCorner().y() + (cy + 1) * cell + margin;
    double t0 = 0.0, t1 = 1.0;
    if (std::abs(d.y()) > 1e-15) {
      double ta = (lo - a.y()) / d.y(), tb = (hi - a.y()) / d.y();
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      if (t0 > t1) continue;
    } else if (a.y() < lo || a.y() > hi) {
      continue;
    }
    const double xa = a.x() + t0 * d.x(), xb = a.x() + t1 * d.x();
    const int c0 = grid.CellX(std::min(xa, xb) - margin), c1 = grid.CellX(std::max(xa, xb) + margin);
    for (int cx = c0; cx <= c1; ++cx)
      for (const std::uint32_t* p = grid.CellBegin(cx, cy); p != grid.CellEnd(cx, cy); ++p)
        if (f(*p)) return true;
  }
  return false;
}

}  // namespace

bool Space::SegmentBlocked(const math::Vector3& from, const math::Vector3& to,
                           std::uint32_t ignore_a, std::uint32_t ignore_b) const {
  const math::Vector3 delta = to - from;
  const double length = delta.norm();
  if (length < 1e-12) return false;
  const math::Vector3 direction = delta / length;
  // A body blocks when the segment enters it before reaching `to` (touching the far end does
  // not count: an LED on the rim of its own body is seen).
  const double limit = length - 1e-9;
  const auto blocks = [&](std::uint32_t index) {
    const BodyRecord& b = bodies_[index];
    if (b.entity == ignore_a || b.entity == ignore_b) return false;
    return RayHits3D(b, from, direction) < limit;
  };
  const math::Vector2 a = from.head<2>(), b = to.head<2>();
  // Static bodies sit in every cell they cover; movable ones in the cell of their centre.
  return AnyAlongSegment(static_grid_, a, b, 1e-9, blocks) ||
         AnyAlongSegment(movable_grid_, a, b, max_movable_radius_ + 1e-9, blocks);
}

double Space::CastRay3D(const math::Vector3& origin, const math::Vector3& direction,
                        double max_length, std::uint32_t ignore_entity,
                        std::uint32_t* hit_entity) const {
  thread_local std::vector<std::uint32_t> candidates;
  candidates.clear();
  // The ray's shadow on the floor bounds the bodies it may meet.
  const double horizontal = max_length * direction.head<2>().norm();
  const math::Vector2 mid = origin.head<2>() + 0.5 * max_length * direction.head<2>();
  GatherNear(mid, 0.5 * horizontal + 1e-9, candidates);
  double best = geometry::kNoHit;
  for (std::uint32_t c : candidates) {
    const BodyRecord& b = bodies_[c];
    if (b.entity == ignore_entity) continue;
    const double t = RayHits3D(b, origin, direction);
    if (t <= max_length && t < best) {
      best = t;
      if (hit_entity) *hit_entity = b.entity;
    }
  }
  return best;
}

}  // namespace swarmanoid::sim
