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
  cell_ = cell_m;
  inverse_cell_ = 1.0 / cell_m;
  const math::Vector2 extent = max_corner - min_corner;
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
  if (indexed_) throw LogicError("Space::Add after BuildIndex");
  Entity& e = *entity;
  e.SetIndex(entities_.size());
  by_id_[e.Id()] = &e;
  if (e.IsRobot()) robots_.push_back(&e);
  // Keep a record for placement checks right away.
  const auto body = static_cast<std::uint32_t>(bodies_.size());
  BodyRecord r = MakeRecord(e.body.shape, e.body.position.head<2>(), e.body.yaw);
  r.z_top += e.body.position.z();
  r.entity = static_cast<std::uint32_t>(e.Index());
  bodies_.push_back(r);
  body_of_entity_.push_back(body);
  const double reach = r.radius;
  const auto key = [](int cx, int cy) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(cx)) << 32) |
           static_cast<std::uint32_t>(cy);
  };
  for (int cy = static_cast<int>(std::floor((r.center.y() - reach) / kPlacementCell));
       cy <= static_cast<int>(std::floor((r.center.y() + reach) / kPlacementCell)); ++cy)
    for (int cx = static_cast<int>(std::floor((r.center.x() - reach) / kPlacementCell));
         cx <= static_cast<int>(std::floor((r.center.x() + reach) / kPlacementCell)); ++cx)
      placement_cells_[key(cx, cy)].push_back(body);
  entities_.push_back(std::move(entity));
  return e;
}

Entity* Space::Find(const std::string& id) const {
  auto it = by_id_.find(id);
  return it == by_id_.end() ? nullptr : it->second;
}

void Space::BuildIndex() {
  // Re-order bodies: static first, then movable; body_of_entity_ follows.
  std::vector<BodyRecord> ordered;
  ordered.reserve(bodies_.size());
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& e : entities_)
      if (e->body.movable == (pass == 1)) {
        body_of_entity_[e->Index()] = static_cast<std::uint32_t>(ordered.size());
        BodyRecord r = MakeRecord(e->body.shape, e->body.position.head<2>(), e->body.yaw);
        r.z_top += e->body.position.z();
        r.entity = static_cast<std::uint32_t>(e->Index());
        ordered.push_back(r);
      }
  num_static_ = 0;
  for (const auto& e : entities_)
    if (!e->body.movable) ++num_static_;
  bodies_ = std::move(ordered);
  placement_cells_.clear();

  // Cells: large enough that a disc query of a typical sensor reach covers few of them.
  max_movable_radius_ = 0.0;
  for (std::uint32_t b = num_static_; b < bodies_.size(); ++b)
    max_movable_radius_ = std::max(max_movable_radius_, bodies_[b].radius);
  const double cell = std::max(0.5, 4.0 * max_movable_radius_);
  // Bodies may stand a little outside the arena: pad the grid by a cell.
  const math::Vector2 pad(cell, cell);
  static_grid_.Configure(ArenaMin() - pad, ArenaMax() + pad, 2.0 * cell);
  movable_grid_.Configure(ArenaMin() - pad, ArenaMax() + pad, cell);
  static_grid_.BuildCovering(bodies_, 0, num_static_);
  movable_grid_.BuildCentres(bodies_, num_static_, static_cast<std::uint32_t>(bodies_.size()));
  indexed_ = true;
}

void Space::Refresh(std::uint32_t body) {
  BodyRecord& r = bodies_[body];
  const Entity& e = *entities_[r.entity];
  r.center = e.body.position.head<2>();
  r.cos_yaw = e.body.cos_yaw;
  r.sin_yaw = e.body.sin_yaw;
  r.z_top = e.body.position.z() + e.body.shape.Height();
}

void Space::UpdateIndex() {
  const auto n = static_cast<std::uint32_t>(bodies_.size());
  for (std::uint32_t b = num_static_; b < n; ++b) Refresh(b);
  movable_grid_.BuildCentres(bodies_, num_static_, n);
}

void Space::GatherNear(const math::Vector2& center, double radius,
                       std::vector<std::uint32_t>& out) const {
  // Static bodies may cover several cells: deduplicate them against what this call added.
  const std::size_t first = out.size();
  {
    const int x0 = static_grid_.CellX(center.x() - radius), x1 = static_grid_.CellX(center.x() + radius);
    const int y0 = static_grid_.CellY(center.y() - radius), y1 = static_grid_.CellY(center.y() + radius);
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx)
        for (const std::uint32_t* p = static_grid_.CellBegin(cx, cy); p != static_grid_.CellEnd(cx, cy); ++p) {
          const BodyRecord& b = bodies_[*p];
          const double reach = radius + b.radius;
          if ((b.center - center).squaredNorm() > reach * reach) continue;
          if (std::find(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(), *p) != out.end()) continue;
          out.push_back(*p);
        }
  }
  // Movable bodies sit in the cell of their centre: widen by the largest movable radius.
  const double r = radius + max_movable_radius_;
  const int x0 = movable_grid_.CellX(center.x() - r), x1 = movable_grid_.CellX(center.x() + r);
  const int y0 = movable_grid_.CellY(center.y() - r), y1 = movable_grid_.CellY(center.y() + r);
  for (int cy = y0; cy <= y1; ++cy)
    for (int cx = x0; cx <= x1; ++cx)
      for (const std::uint32_t* p = movable_grid_.CellBegin(cx, cy); p != movable_grid_.CellEnd(cx, cy); ++p) {
        const BodyRecord& b = bodies_[*p];
        const double reach = radius + b.radius;
        if ((b.center - center).squaredNorm() > reach * reach) continue;
        out.push_back(*p);
      }
}

bool Space::DiscHits(const BodyRecord& b, const math::Vector2& center, double radius) {
  if (!b.is_box) {
    const double reach = radius + b.radius;
    return (b.center - center).squaredNorm() < reach * reach;
  }
  return geometry::PointBoxDistanceSquared(center, b.center, b.cos_yaw, b.sin_yaw, b.half_x,
                                           b.half_y) < radius * radius;
}

double Space::RayHits(const BodyRecord& b, const math::Vector2& o, const math::Vector2& d) {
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
  if (indexed_) {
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
                          std::uint32_t ignore_entity, std::string* with) const {
  const BodyRecord me = MakeRecord(shape, center, yaw);
  bool hit = false;
  ForEachPlacementCandidate(center, me.radius, [&](const BodyRecord& b) {
    if (hit || b.entity == ignore_entity) return;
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

}  // namespace swarmanoid::sim
