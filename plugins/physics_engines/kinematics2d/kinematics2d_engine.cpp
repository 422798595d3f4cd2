// kinematics2d — the simplified 2D kinematics engine.
//
// Each tick every wheeled body integrates its differential drive exactly along its arc:
//   v = (l + r) / 2,  w = (r - l) / L,  heading += w dt,  position += chord of the arc.
// Then collisions are resolved by one rule that needs no ordering: a body whose new footprint
// would overlap a static body, the arena's border, any other body where it was, or any other
// body where that one is going, does not translate this tick (it still turns in place, which a
// disc can always do). Bodies that keep still stay where they were, which overlapped nothing;
// bodies that move checked against both where others were and where they go. So the
// no-overlap invariant holds after every tick, and the outcome does not depend on the order
// of the bodies or on the number of threads.
#include <algorithm>
#include <cmath>
#include <vector>

#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"
#include "simulator/thread_pool.h"

namespace swarmanoid::plugins {
namespace {

class Kinematics2DEngine final : public sim::PhysicsEngine {
 public:
  void Init(const ConfigNode&, sim::Simulation& simulation) override {
    simulation_ = &simulation;
  }

  bool CanOwn(const sim::Entity& e) const override {
    // Discs on wheels; other movable bodies stay put as obstacles (no dynamics here).
    return e.body.movable && e.body.shape.kind == sim::Shape::Kind::kCylinder;
  }

  void AddEntity(sim::Entity& e) override { owned_.push_back(&e); }

  void Setup() override {
    const auto& entities = simulation_->GetSpace().Entities();
    slot_of_.assign(entities.size(), -1);
    bodies_.resize(owned_.size());
    for (std::size_t i = 0; i < owned_.size(); ++i) slot_of_[owned_[i]->Index()] = static_cast<int>(i);
    for (auto& b : bodies_) b.candidates.reserve(8);
  }

  void Step(double dt, sim::ThreadPool& pool) override {
    const sim::Space& space = simulation_->GetSpace();
    const math::Vector2 lo = space.ArenaMin(), hi = space.ArenaMax();
    // 1. Tentative poses.
    max_step_ = 0.0;
    pool.ParallelFor(owned_.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        const sim::Entity& e = *owned_[i];
        Body& b = bodies_[i];
        b.radius = e.body.shape.radius;
        b.old_pos = e.body.position.head<2>();
        b.new_pos = b.old_pos;
        b.new_yaw = e.body.yaw;
        b.moving = false;
        b.turning = false;
        if (!e.wheels) continue;
        const double l = 0.01 * e.wheels->left_cm_s, r = 0.01 * e.wheels->right_cm_s;  // m/s
        const double v = 0.5 * (l + r);
        const double w = (r - l) / e.wheels->interwheel_distance_m;
        const double yaw = e.body.yaw.Value();
        const double dtheta = w * dt;
        b.turning = dtheta != 0.0;
        if (!b.turning) {
          // Straight: no trigonometry, the cached heading will do.
          const double d = v * dt;
          b.new_pos = b.old_pos + math::Vector2(d * e.body.cos_yaw, d * e.body.sin_yaw);
          b.moving = d != 0.0;
          continue;
        }
        // The chord of the arc: length 2 (v/w) sin(dtheta/2), along the mean heading.
        const double chord = std::abs(dtheta) < 1e-12 ? v * dt : 2.0 * (v / w) * std::sin(0.5 * dtheta);
        if (chord != 0.0) {
          const double heading = yaw + 0.5 * dtheta;
          b.new_pos = b.old_pos + math::Vector2(chord * std::cos(heading), chord * std::sin(heading));
        }
        b.new_yaw = math::Radians(yaw + dtheta);
        b.moving = chord != 0.0;
      }
    });
    for (const Body& b : bodies_) max_step_ = std::max(max_step_, (b.new_pos - b.old_pos).norm());

    // 2. Collision check against statics, the border, and others' old and new footprints.
    pool.ParallelFor(owned_.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        Body& b = bodies_[i];
        b.blocked = false;
        if (!b.moving) continue;
        const math::Vector2 p = b.new_pos;
        if (p.x() - b.radius < lo.x() || p.x() + b.radius > hi.x() || p.y() - b.radius < lo.y() ||
            p.y() + b.radius > hi.y()) {
          b.blocked = true;
          continue;
        }
        b.candidates.clear();
        // Anything whose current footprint could reach the new disc, or that could move into it.
        space.GatherNear(p, b.radius + max_step_, b.candidates);
        const auto self = static_cast<std::uint32_t>(owned_[i]->Index());
        for (std::uint32_t c : b.candidates) {
          const sim::BodyRecord& other = space.Body(c);
          if (other.entity == self) continue;
          if (sim::Space::DiscHits(other, p, b.radius)) {
            b.blocked = true;
            break;
          }
          const int slot = slot_of_[other.entity];
          if (slot >= 0 && bodies_[slot].moving) {
            const Body& o = bodies_[slot];
            const double reach = b.radius + o.radius;
            if ((o.new_pos - p).squaredNorm() < reach * reach) {
              b.blocked = true;
              break;
            }
          }
        }
      }
    });

    // 3. Commit.
    pool.ParallelFor(owned_.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        sim::Entity& e = *owned_[i];
        const Body& b = bodies_[i];
        if (b.moving && !b.blocked) {
          e.body.position.x() = b.new_pos.x();
          e.body.position.y() = b.new_pos.y();
        }
        if (b.turning) e.body.SetYaw(b.new_yaw);
      }
    });
  }

 private:
  struct Body {
    math::Vector2 old_pos, new_pos;
    math::Radians new_yaw;
    double radius = 0;
    bool moving = false, blocked = false, turning = false;
    std::vector<std::uint32_t> candidates;
  };

  sim::Simulation* simulation_ = nullptr;
  std::vector<sim::Entity*> owned_;
  std::vector<Body> bodies_;
  std::vector<int> slot_of_;  // entity index -> slot in owned_, -1 if not ours
  double max_step_ = 0.0;
};

}  // namespace
}  // namespace swarmanoid::plugins

SWARMANOID_REGISTER_PHYSICS_ENGINE(swarmanoid::plugins::Kinematics2DEngine,
                                   {.name = "kinematics2d",
                                    .short_description = "2D kinematics: differential drive, no overlaps",
                                    .long_description = "A body that would overlap another does not translate "
                                                        "that tick; order-free, so any thread count gives "
                                                        "the same result.",
                                    .author = "swarmanoid"})
