#include "simulator/media/range_and_bearing_medium.h"

#include <algorithm>

#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::sim {

namespace {
constexpr double kDefaultCell = 2.0;  // m
}  // namespace

void RangeAndBearingMedium::Init(const ConfigNode& xml, Simulation& simulation) {
  const Space& space = simulation.GetSpace();
  // Cells about a typical reach: a receiver's query covers a few of them.
  const double cell = xml.GetPositive("cell", kDefaultCell);
  const math::Vector2 pad(cell, cell);
  grid_.Configure(space.ArenaMin() - pad, space.ArenaMax() + pad, cell);
}

std::size_t RangeAndBearingMedium::AddEmitter(const Entity& robot, double range_m, double z_offset_m) {
  emitters_.push_back({&robot, range_m, z_offset_m});
  outbox_.emplace_back();
  max_range_m_ = std::max(max_range_m_, range_m);
  return emitters_.size() - 1;
}

void RangeAndBearingMedium::Update() {
  // The outbox of this tick becomes what receivers hear next tick; senders start afresh.
  messages_.clear();
  points_.clear();
  for (std::size_t i = 0; i < emitters_.size(); ++i) {
    Outgoing& out = outbox_[i];
    if (!out.sent) continue;
    out.sent = false;
    const Emitter& e = emitters_[i];
    const math::Vector3 p = e.robot->body.position + math::Vector3(0, 0, e.z_offset_m);
    messages_.push_back({p, e.range_m, static_cast<std::uint32_t>(e.robot->Index()), out.data});
    points_.push_back(p.head<2>());
  }
  grid_.Build(points_);
}

RangeAndBearingMedium& RangeAndBearingMedium::For(Simulation& simulation, const ConfigNode& device_xml) {
  return static_cast<RangeAndBearingMedium&>(FindMediumFor(simulation, device_xml, "range_and_bearing"));
}

}  // namespace swarmanoid::sim

SWARMANOID_REGISTER_MEDIUM(swarmanoid::sim::RangeAndBearingMedium,
                           {.name = "range_and_bearing",
                            .short_description = "The situated messages of the range-and-bearing devices",
                            .long_description =
                                "What each range_and_bearing actuator sent in a tick, at its robot's final "
                                "position, in a grid on the ground plane; received in the next tick.",
                            .author = "swarmanoid",
                            .parameters = {{"cell", "double", "2", "m",
                                            "side of the grid's cells (about a typical reach)"}}})
