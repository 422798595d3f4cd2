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
//
// Gripping makes compound bodies. When a body's gripper holds another body of this engine
// (GripperLinkPart::gripped), the two — and whatever else is linked to them — form one
// compound (the phat-bot model, thesis §5.1.2): it moves with the average of the motion
// vectors of the members that drive it, those with wheels, and its members keep their
// relative poses:
//
//   T = mean over the wheeled members of their own translation this tick
//   W = mean over the wheeled rigid members of their own rotation this tick
//   member i:  p_i' = c + T + R(W) (p_i - c),  yaw_i' = yaw_i + W     c = mean of the p_i
//
//        A ====> (own move of A)        A holds B: if B has no wheels (a hand-bot), the
//        o-[  B  ]                      compound moves at A's speed; if B has wheels and
//                                       keeps them still, at half A's speed
//
// (A compound without a wheeled member stays put.)
//
// Gripper mounts (GripperMountPart: a foot-bot's turret): a member whose gripper holds a member
// through a passive mount (and which nothing holds) is not rigid in yaw: its body turns in place
// by its own rotation, its mount turns back by as much, and its rotation does not count in W. A
// member whose mount is driven while it grips turns its body in place by minus the mount's step
// (the mount cannot turn against what it holds). The collision rule applies to the compound as
// a whole: if any member's new footprint would overlap a body outside the compound (where it is
// or where it goes), the border or a static body, no member translates or turns with the
// compound this tick (the in-place turns above still happen). Releasing the gripper ends the
// compound at the next step. Each member with a mount feels the difference between the
// compound's motion and its own as traction and torque (GripperMountPart, body frame):
//   traction = m (actual translation - own translation) / dt^2,
//   torque = (m r^2 / 2) (actual rotation - own rotation) / dt^2.
// Links to entities of other engines are the simulation's carry rule (simulation.cpp).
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
    links_.resize(owned_.size());
    mounts_.resize(owned_.size());
    for (std::size_t i = 0; i < owned_.size(); ++i) {
      slot_of_[owned_[i]->Index()] = static_cast<int>(i);
      links_[i] = owned_[i]->FindPart<sim::GripperLinkPart>();
      mounts_[i] = owned_[i]->FindPart<sim::GripperMountPart>();
    }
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
        b.compound = -1;
        b.own_move = math::Vector2(0, 0);
        b.own_turn = 0.0;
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
          b.own_move = b.new_pos - b.old_pos;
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
        b.own_move = b.new_pos - b.old_pos;
        b.own_turn = dtheta;
      }
    });
    const bool compounds = FormCompounds();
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
          const int other_slot = slot_of_[other.entity];
          if (b.compound >= 0 && other_slot >= 0 && bodies_[other_slot].compound == b.compound) continue;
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

    // A compound stops as a whole.
    if (compounds)
      for (const auto& members : groups_) {
        bool blocked = false;
        for (int m : members) blocked = blocked || bodies_[m].blocked;
        for (int m : members) bodies_[m].blocked = blocked;
      }

    // 3. Commit.
    pool.ParallelFor(owned_.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        sim::Entity& e = *owned_[i];
        const Body& b = bodies_[i];
        if (b.compound >= 0) {
          CommitMember(e, b, mounts_[i], dt);
          continue;
        }
        if (b.moving && !b.blocked) {
          e.body.position.x() = b.new_pos.x();
          e.body.position.y() = b.new_pos.y();
        }
        if (b.turning) e.body.SetYaw(b.new_yaw);
        if (mounts_[i]) {
          mounts_[i]->traction_n = math::Vector2(0, 0);
          mounts_[i]->torque_n_m = 0.0;
        }
      }
    });
  }

 private:
  struct Body {
    math::Vector2 old_pos, new_pos;
    math::Radians new_yaw;
    double radius = 0;
    bool moving = false, blocked = false, turning = false;
    // The body's own motion this tick, from its wheels (m, rad).
    math::Vector2 own_move = {0, 0};
    double own_turn = 0.0;
    // Compound members: the compound (its lowest slot), its rotation W (rad), the yaw if the
    // compound stays put, whether the body turns freely under a passive mount.
    int compound = -1;
    double compound_turn = 0.0;
    math::Radians blocked_yaw;
    bool free_yaw = false;
    std::vector<std::uint32_t> candidates;
  };

  int Root(int i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }

  // The slot of the body of this engine that slot i's gripper holds, or -1.
  int Gripped(std::size_t i) const {
    const sim::GripperLinkPart* link = links_[i];
    if (!link || !link->gripped) return -1;
    const int j = slot_of_[link->gripped->Index()];
    return j == static_cast<int>(i) ? -1 : j;
  }

  // Groups the linked bodies into compounds and replaces their tentative poses with the
  // compound's motion. Returns whether there is any compound.
  bool FormCompounds() {
    groups_.clear();
    bool any = false;
    for (std::size_t i = 0; i < owned_.size() && !any; ++i) any = Gripped(i) >= 0;
    if (!any) return false;
    const int n = static_cast<int>(owned_.size());
    parent_.resize(n);
    held_.assign(n, 0);
    for (int i = 0; i < n; ++i) parent_[i] = i;
    for (int i = 0; i < n; ++i) {
      const int j = Gripped(i);
      if (j < 0) continue;
      ++held_[j];
      const int a = Root(i), b = Root(j);
      if (a != b) parent_[std::max(a, b)] = std::min(a, b);  // the lowest slot is the root
    }
    // Members of each compound, in slot order, compounds in the order of their roots.
    group_of_.assign(n, -1);
    for (int i = 0; i < n; ++i) {
      const int r = Root(i);
      if (r == i && Gripped(i) < 0 && held_[i] == 0) continue;  // alone
      if (group_of_[r] < 0) {
        group_of_[r] = static_cast<int>(groups_.size());
        groups_.emplace_back();
      }
      groups_[group_of_[r]].push_back(i);
    }
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      const std::vector<int>& members = groups_[g];
      math::Vector2 centre(0, 0), move(0, 0);
      double turn = 0.0;
      int driving = 0, rigid = 0;
      for (int m : members) {
        Body& b = bodies_[m];
        centre += b.old_pos;
        b.free_yaw = mounts_[m] && mounts_[m]->mode == sim::GripperMountPart::Mode::kPassive && Gripped(m) >= 0 &&
                     held_[m] == 0;
        // Only the members with wheels drive the compound (the hand-bot's zero does not count).
        if (!owned_[m]->wheels) continue;
        move += b.own_move;
        ++driving;
        if (!b.free_yaw) {
          turn += b.own_turn;
          ++rigid;
        }
      }
      centre *= 1.0 / static_cast<double>(members.size());
      if (driving > 0) move *= 1.0 / static_cast<double>(driving);
      const double w = rigid > 0 ? turn / rigid : 0.0;
      const double cw = std::cos(w), sw = std::sin(w);
      for (int m : members) {
        Body& b = bodies_[m];
        const sim::Entity& e = *owned_[m];
        const math::Vector2 r = b.old_pos - centre;
        b.new_pos = centre + move + math::Vector2(cw * r.x() - sw * r.y(), sw * r.x() + cw * r.y());
        b.moving = b.new_pos != b.old_pos;
        b.turning = true;
        b.compound = static_cast<int>(g);
        b.compound_turn = w;
        if (b.free_yaw) {
          b.new_yaw = math::Radians(e.body.yaw.Value() + b.own_turn);
          b.blocked_yaw = b.new_yaw;
        } else {
          // A driven mount that holds something turns the body under it instead.
          const sim::GripperMountPart* t = mounts_[m];
          const double step = t && Gripped(m) >= 0 && t->mode != sim::GripperMountPart::Mode::kPassive
                                  ? t->rotation_step.Value()
                                  : 0.0;
          b.new_yaw = math::Radians(e.body.yaw.Value() + w - step);
          b.blocked_yaw = math::Radians(e.body.yaw.Value() - step);
        }
      }
    }
    return true;
  }

  // Writes a compound member's pose, its mount's angle (free members) and traction.
  static void CommitMember(sim::Entity& e, const Body& b, sim::GripperMountPart* mount, double dt) {
    const bool go = !b.blocked;
    if (go) {
      e.body.position.x() = b.new_pos.x();
      e.body.position.y() = b.new_pos.y();
    }
    e.body.SetYaw(go ? b.new_yaw : b.blocked_yaw);
    if (!mount) return;
    const double compound_turn = go ? b.compound_turn : 0.0;
    // The mount stays with what it holds while the body turns under it.
    if (b.free_yaw) mount->rotation = (mount->rotation + math::Radians(compound_turn - b.own_turn)).SignedNormalized();
    const math::Vector2 actual = go ? math::Vector2(b.new_pos - b.old_pos) : math::Vector2(0, 0);
    const math::Vector2 f = e.body.mass_kg * (actual - b.own_move) / (dt * dt);
    mount->traction_n = math::Vector2(e.body.cos_yaw * f.x() + e.body.sin_yaw * f.y(),
                                       -e.body.sin_yaw * f.x() + e.body.cos_yaw * f.y());
    const double inertia = 0.5 * e.body.mass_kg * b.radius * b.radius;
    mount->torque_n_m = b.free_yaw ? 0.0 : inertia * (compound_turn - b.own_turn) / (dt * dt);
  }

  sim::Simulation* simulation_ = nullptr;
  std::vector<sim::Entity*> owned_;
  std::vector<Body> bodies_;
  std::vector<int> slot_of_;  // entity index -> slot in owned_, -1 if not ours
  std::vector<const sim::GripperLinkPart*> links_;  // per slot, null when it has no gripper
  std::vector<sim::GripperMountPart*> mounts_;     // per slot, null when it has no gripper mount
  // Compounds of this tick: union-find parents, grips received, members per compound.
  std::vector<int> parent_, held_, group_of_;
  std::vector<std::vector<int>> groups_;
  double max_step_ = 0.0;
};

}  // namespace
}  // namespace swarmanoid::plugins

SWARMANOID_REGISTER_PHYSICS_ENGINE(swarmanoid::plugins::Kinematics2DEngine,
                                   {.name = "kinematics2d",
                                    .short_description = "2D kinematics: differential drive, no overlaps, "
                                                         "compounds from gripping",
                                    .long_description = "A body that would overlap another does not translate "
                                                        "that tick; order-free, so any thread count gives "
                                                        "the same result. Bodies linked by grippers move as "
                                                        "one compound with the mean of the motions of its "
                                                        "members with wheels.",
                                    .author = "swarmanoid"})
