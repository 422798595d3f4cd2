// Space and its grids, with hand-made entities: what is indexed where, and every query's answer
// on a layout small enough to check by hand.
//
//        y
//        ^   wall (box 2 x 0.2, static) centred at (0, 1.5)
//    1.5 |  ==============
//        |
//    0.5 |        o pillar (cylinder r 0.1, static) at (0.5, 0.5)
//        |
//      0 +--o---------o-----> x       robots (cylinders r 0.1, movable) at (0, 0) and (1, 0)
//
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <set>

#include "common/utility/errors.h"
#include "simulator/media/point_grid.h"
#include "simulator/space.h"

using namespace swarmanoid;
using namespace swarmanoid::sim;
using Catch::Matchers::WithinAbs;

namespace {

std::unique_ptr<Entity> Cylinder(const std::string& id, double x, double y, bool movable, double radius = 0.1,
                                 double height = 0.2) {
  auto e = std::make_unique<Entity>(id, "cylinder");
  e->body.shape.kind = Shape::Kind::kCylinder;
  e->body.shape.radius = radius;
  e->body.shape.height = height;
  e->body.movable = movable;
  e->body.position = math::Vector3(x, y, 0);
  return e;
}

std::unique_ptr<Entity> Box(const std::string& id, double x, double y, double sx, double sy, double yaw_rad = 0) {
  auto e = std::make_unique<Entity>(id, "box");
  e->body.shape.kind = Shape::Kind::kBox;
  e->body.shape.size = math::Vector3(sx, sy, 0.5);
  e->body.position = math::Vector3(x, y, 0);
  e->body.SetYaw(math::Radians(yaw_rad));
  return e;
}

struct Layout {
  Space space;
  Entity *wall, *pillar, *a, *b;
  Layout() {
    space.SetArena(math::Vector3(4, 4, 1), math::Vector3(0, 0, 0.5));
    wall = &space.Add(Box("wall", 0, 1.5, 2, 0.2));
    pillar = &space.Add(Cylinder("pillar", 0.5, 0.5, false));
    a = &space.Add(Cylinder("a", 0, 0, true));
    b = &space.Add(Cylinder("b", 1, 0, true));
    space.BuildIndex();
  }
  std::set<std::string> Near(double x, double y, double r) const {
    std::vector<std::uint32_t> out;
    space.GatherNear(math::Vector2(x, y), r, out);
    std::set<std::string> ids;
    for (std::uint32_t body : out) {
      const auto id = space.Entities()[space.Body(body).entity]->Id();
      CHECK(ids.insert(id).second);  // each body once
    }
    return ids;
  }
};

}  // namespace

TEST_CASE("space: entities by id and index; the floor is unique", "[space]") {
  Space space;
  space.SetArena(math::Vector3(4, 2, 1), math::Vector3(1, 0, 0.5));
  CHECK(space.ArenaMin() == math::Vector2(-1, -1));
  CHECK(space.ArenaMax() == math::Vector2(3, 1));
  CHECK(space.FloorZ() == 0);
  CHECK(space.CeilingZ() == 1);
  Entity& first = space.Add(Cylinder("first", 0, 0, false));
  Entity& second = space.Add(Cylinder("second", 1, 0, true));
  CHECK(first.Index() == 0);
  CHECK(second.Index() == 1);
  CHECK(space.Find("second") == &second);
  CHECK(space.Find("third") == nullptr);
  CHECK(space.Robots().empty());  // no controllable part: not a robot

  auto floor = std::make_unique<Entity>("floor", "floor");
  floor->body.solid = false;
  floor->AddPart(std::make_unique<FloorPart>());
  space.Add(std::move(floor));
  auto another = std::make_unique<Entity>("floor2", "floor");
  another->AddPart(std::make_unique<FloorPart>());
  CHECK_THROWS_WITH(space.Add(std::move(another)),
                    Catch::Matchers::ContainsSubstring("'floor2' is a second floor: an arena has one floor"));
  space.BuildIndex();
}

TEST_CASE("space: an entity added after the index is indexed at once; Truncate removes the last ones", "[space]") {
  Space space;
  space.SetArena(math::Vector3(4, 4, 1), math::Vector3(0, 0, 0.5));
  space.Add(Cylinder("wall", -1, 0, false));
  space.Add(Cylinder("mover", 1, 0, true));
  space.BuildIndex();
  // The loop functions add a static and a movable body before the run starts.
  Entity& post = space.Add(Cylinder("post", 0, 1, false));
  Entity& late = space.Add(Cylinder("late", 0, -1, true));
  CHECK(late.Index() == 3);
  std::string with;
  CHECK(space.ShapeOverlaps(late.body.shape, math::Vector2(0, 1.05), math::Radians(0), UINT32_MAX, &with));
  CHECK(with == "post");
  CHECK(space.ShapeOverlaps(post.body.shape, math::Vector2(0.05, -1), math::Radians(0), UINT32_MAX, &with));
  CHECK(with == "late");
  std::vector<std::uint32_t> near;
  space.GatherNear(math::Vector2(0, -1), 0.05, near);
  REQUIRE(near.size() == 1);
  CHECK(space.Body(near[0]).entity == late.Index());
  // The movable one moves with the index as the others do.
  late.body.position.x() = 1.5;
  space.UpdateIndex();
  near.clear();
  space.GatherNear(math::Vector2(1.5, -1), 0.05, near);
  REQUIRE(near.size() == 1);
  CHECK(space.Body(near[0]).entity == late.Index());

  space.Truncate(2);
  CHECK(space.Entities().size() == 2);
  CHECK(space.Find("post") == nullptr);
  CHECK(space.Find("late") == nullptr);
  CHECK_FALSE(space.ShapeOverlaps(Cylinder("probe", 0, 0, true)->body.shape, math::Vector2(0, 1), math::Radians(0),
                                  UINT32_MAX, &with));
  CHECK(space.ShapeOverlaps(Cylinder("probe", 0, 0, true)->body.shape, math::Vector2(1, 0.05), math::Radians(0),
                            UINT32_MAX, &with));
  CHECK(with == "mover");
}

TEST_CASE("space: placement checks before and after indexing agree", "[space]") {
  Space space;
  space.SetArena(math::Vector3(4, 4, 1), math::Vector3(0, 0, 0.5));
  space.Add(Box("wall", 0, 1.5, 2, 0.2));
  space.Add(Cylinder("pillar", 0.5, 0.5, false));
  Shape disc;
  disc.radius = 0.1;
  disc.height = 0.2;
  std::string with;
  for (int pass = 0; pass < 2; ++pass) {
    // Overlapping the wall's edge, touching the pillar, clear.
    CHECK(space.ShapeOverlaps(disc, math::Vector2(0.9, 1.35), math::Radians(0), UINT32_MAX, &with));
    CHECK(with == "wall");
    CHECK_FALSE(space.ShapeOverlaps(disc, math::Vector2(0.71, 0.5), math::Radians(0), UINT32_MAX));
    CHECK(space.ShapeOverlaps(disc, math::Vector2(0.69, 0.5), math::Radians(0), UINT32_MAX, &with));
    CHECK(with == "pillar");
    CHECK_FALSE(space.ShapeOverlaps(disc, math::Vector2(-1, -1), math::Radians(0), UINT32_MAX));
    // A body above the wall's top does not meet it.
    CHECK_FALSE(space.ShapeOverlaps(disc, math::Vector2(0, 1.5), math::Radians(0), UINT32_MAX, nullptr, 0.6));
    if (pass == 0) space.BuildIndex();
  }
}

TEST_CASE("space: GatherNear finds every body near a point once, movable ones where they are now", "[space]") {
  Layout l;
  CHECK(l.Near(0, 0, 0.05) == std::set<std::string>{"a"});
  CHECK(l.Near(0.5, 0.25, 0.2) == std::set<std::string>{"pillar"});
  // The wall is 2 m long: found from its far end, though its centre is 1.4 m away.
  CHECK(l.Near(0.95, 1.3, 0.1).count("wall") == 1);
  CHECK(l.Near(0.5, 0, 0.5) == std::set<std::string>{"a", "b", "pillar"});
  // Moving a body moves it in the index at the next update only.
  l.b->body.position = math::Vector3(-1.5, -1.5, 0);
  CHECK(l.Near(1, 0, 0.05) == std::set<std::string>{"b"});
  l.space.UpdateIndex();
  CHECK(l.Near(1, 0, 0.05).empty());
  CHECK(l.Near(-1.5, -1.5, 0.05) == std::set<std::string>{"b"});
}

TEST_CASE("space: ray casts, disc overlaps and segments", "[space]") {
  Layout l;
  std::uint32_t hit = UINT32_MAX;
  // From a, along x: b's surface at 1 - 0.1 - a's centre.
  CHECK_THAT(l.space.CastRay(math::Vector2(0, 0), math::Vector2(1, 0), 2.0, l.a->Index(), &hit), WithinAbs(0.9, 1e-12));
  CHECK(hit == l.b->Index());
  // Up from a: the wall's lower face at y = 1.4.
  CHECK_THAT(l.space.CastRay(math::Vector2(0, 0), math::Vector2(0, 1), 2.0, l.a->Index(), &hit), WithinAbs(1.4, 1e-12));
  CHECK(hit == l.wall->Index());
  // Beyond the ray's length: no hit.
  CHECK(l.space.CastRay(math::Vector2(0, 0), math::Vector2(0, 1), 1.0, l.a->Index()) == geometry::kNoHit);
  CHECK(l.space.DiscOverlaps(math::Vector2(0.55, 0.5), 0.1, UINT32_MAX));
  CHECK_FALSE(l.space.DiscOverlaps(math::Vector2(0, 0), 0.1, l.a->Index()));  // only itself
  // Segments: a to b is clear of the pillar; a to the pillar's far side is not.
  CHECK_FALSE(l.space.SegmentBlocked(math::Vector3(0, 0, 0.1), math::Vector3(1, 0, 0.1), l.a->Index(), l.b->Index()));
  CHECK(l.space.SegmentBlocked(math::Vector3(0, 0, 0.1), math::Vector3(1, 1, 0.1), l.a->Index(), UINT32_MAX));
  // Over the pillar's top (0.2 m): clear.
  CHECK_FALSE(l.space.SegmentBlocked(math::Vector3(0, 0, 0.3), math::Vector3(1, 1, 0.3), l.a->Index(), UINT32_MAX));
  // 3D: down onto the pillar's top.
  CHECK_THAT(l.space.CastRay3D(math::Vector3(0.5, 0.5, 1), math::Vector3(0, 0, -1), 2, UINT32_MAX, &hit), WithinAbs(0.8, 1e-12));
  CHECK(hit == l.pillar->Index());
}

TEST_CASE("space: a turned box's footprint", "[space]") {
  Space space;
  space.SetArena(math::Vector3(4, 4, 1), math::Vector3(0, 0, 0.5));
  space.Add(Box("turned", 0, 0, 2, 0.2, M_PI / 2));  // now along y
  space.BuildIndex();
  CHECK(space.DiscOverlaps(math::Vector2(0, 0.9), 0.05, UINT32_MAX));
  CHECK_FALSE(space.DiscOverlaps(math::Vector2(0.9, 0), 0.05, UINT32_MAX));
  const BodyRecord& r = space.Body(space.BodyOf(*space.Find("turned")));
  CHECK_THAT(r.radius, WithinAbs(std::hypot(1.0, 0.1), 1e-12));
  CHECK(r.is_box);
}

TEST_CASE("spatial grid: each body in the cell of its centre, or in every cell it covers", "[space][grid]") {
  std::vector<BodyRecord> bodies(3);
  bodies[0].center = math::Vector2(0.25, 0.25);
  bodies[0].radius = 0.1;
  bodies[1].center = math::Vector2(1.75, 0.25);
  bodies[1].radius = 0.1;
  bodies[2].center = math::Vector2(1.0, 1.0);  // a disc of radius 0.6 over four cells
  bodies[2].radius = 0.6;
  SpatialGrid grid;
  grid.Configure(math::Vector2(0, 0), math::Vector2(2, 2), 1.0);
  CHECK(grid.Columns() == 2);
  CHECK(grid.Rows() == 2);
  auto cell = [&](int cx, int cy) { return std::vector<std::uint32_t>(grid.CellBegin(cx, cy), grid.CellEnd(cx, cy)); };
  grid.BuildCentres(bodies, 0, 3);
  CHECK(cell(0, 0) == std::vector<std::uint32_t>{0});
  CHECK(cell(1, 0) == std::vector<std::uint32_t>{1});
  CHECK(cell(1, 1) == std::vector<std::uint32_t>{2});
  CHECK(cell(0, 1).empty());
  grid.BuildCovering(bodies, 0, 3);
  CHECK(cell(0, 0) == std::vector<std::uint32_t>{0, 2});
  CHECK(cell(0, 1) == std::vector<std::uint32_t>{2});
  // Far out, or NaN: the edge cells, never outside the grid.
  CHECK(grid.CellX(-1e300) == 0);
  CHECK(grid.CellX(1e300) == 1);
  CHECK(grid.CellY(std::nan("")) == 0);
  // A huge arena asks for at most a bounded number of cells.
  grid.Configure(math::Vector2(0, 0), math::Vector2(1e6, 1e6), 0.01);
  CHECK(static_cast<double>(grid.Columns()) * grid.Rows() <= double(1 << 22));
}

TEST_CASE("point grid: candidates of a disc, in a fixed order", "[space][grid]") {
  PointGrid grid;
  grid.Configure(math::Vector2(-2, -2), math::Vector2(2, 2), 1.0);
  const std::vector<math::Vector2> points = {{0.5, 0.5}, {-1.5, -1.5}, {0.6, 0.4}, {1.9, 1.9}};
  grid.Build(points);
  std::vector<std::uint32_t> seen;
  grid.ForEachCandidate(math::Vector2(0.5, 0.5), 0.2, [&](std::uint32_t i) { seen.push_back(i); });
  CHECK(seen == std::vector<std::uint32_t>{0, 2});  // the cell's points, in index order
  seen.clear();
  grid.ForEachCandidate(math::Vector2(0, 0), 2.0, [&](std::uint32_t i) { seen.push_back(i); });
  std::sort(seen.begin(), seen.end());
  CHECK(seen == std::vector<std::uint32_t>{0, 1, 2, 3});
  // Rebuilt every tick: the same grid, other points.
  grid.Build({{-1.5, 1.5}});
  seen.clear();
  grid.ForEachCandidate(math::Vector2(0.5, 0.5), 0.2, [&](std::uint32_t i) { seen.push_back(i); });
  CHECK(seen.empty());
}
