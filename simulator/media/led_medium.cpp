#include "simulator/media/led_medium.h"

#include <limits>

#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::sim {

namespace {
constexpr double kDefaultCell = 1.0;  // m: about the reach of a camera, a query covers a few cells
}  // namespace

void LEDMedium::Init(const ConfigNode& xml, Simulation& simulation) {
  const Space& space = simulation.GetSpace();
  const double cell = xml.GetPositive("cell", kDefaultCell);
  const math::Vector2 pad(cell, cell);
  grid_.Configure(space.ArenaMin() - pad, space.ArenaMax() + pad, cell);
  for (const auto& e : space.Entities()) EntityAdded(*e);
}

void LEDMedium::EntityAdded(const Entity& e) {
  const auto* single = e.FindPart<SingleLEDPart>();
  if (e.leds || single) sources_.push_back({&e, e.leds.get(), single});
}

void LEDMedium::Update() {
  leds_.clear();
  points_.clear();
  max_height_m_ = -std::numeric_limits<double>::infinity();
  const auto add = [&](const Entity& e, const math::Vector3& offset, Color color) {
    if (color == Color::Black()) return;
    const BodyPart& b = e.body;
    const math::Vector3 p(b.position.x() + b.cos_yaw * offset.x() - b.sin_yaw * offset.y(),
                          b.position.y() + b.sin_yaw * offset.x() + b.cos_yaw * offset.y(),
                          b.position.z() + offset.z());
    leds_.push_back({p, color, static_cast<std::uint32_t>(e.Index())});
    points_.push_back(p.head<2>());
    max_height_m_ = std::max(max_height_m_, p.z());
  };
  for (const Source& s : sources_) {
    if (s.ring)
      for (const auto& led : s.ring->leds) add(*s.entity, led.offset, led.color);
    if (s.single) add(*s.entity, s.single->offset_m, s.single->color);
  }
  grid_.Build(points_);
}

LEDMedium& LEDMedium::For(Simulation& simulation, const ConfigNode& device_xml) {
  return static_cast<LEDMedium&>(FindMediumFor(simulation, device_xml, "led"));
}

}  // namespace swarmanoid::sim

SWARMANOID_REGISTER_MEDIUM(swarmanoid::sim::LEDMedium,
                           {.name = "led",
                            .short_description = "The lit LEDs of the arena, for cameras",
                            .long_description =
                                "Every lit LED (robots' rings, beacons, lights) with its position and colour "
                                "as of the end of the last tick, in a grid on the ground plane.",
                            .author = "swarmanoid",
                            .parameters = {{"cell", "double", "1", "m",
                                            "side of the grid's cells (about a camera's reach)"}}})
