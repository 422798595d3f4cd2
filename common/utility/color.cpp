#include "common/utility/color.h"

#include <array>
#include <charconv>
#include <utility>

namespace swarmanoid {
namespace {

constexpr std::array<std::pair<std::string_view, Color>, 12> kNamed = {{
    {"black", Color::Black()},   {"white", Color::White()}, {"red", Color::Red()},
    {"green", Color::Green()},   {"blue", Color::Blue()},   {"yellow", Color::Yellow()},
    {"cyan", Color::Cyan()},     {"magenta", Color::Magenta()}, {"violet", Color::Violet()},
    {"orange", Color::Orange()}, {"gray", Color::Gray()},   {"off", Color::Black()},
}};

}  // namespace

std::optional<Color> Color::Parse(std::string_view text) {
  for (const auto& [name, color] : kNamed)
    if (text == name) return color;
  // r,g,b with each channel an integer in [0, 255]
  Color c;
  std::uint8_t* channels[3] = {&c.r, &c.g, &c.b};
  const char* p = text.data();
  const char* end = text.data() + text.size();
  for (int i = 0; i < 3; ++i) {
    unsigned value = 0;
    auto [next, ec] = std::from_chars(p, end, value);
    if (ec != std::errc() || value > 255) return std::nullopt;
    *channels[i] = static_cast<std::uint8_t>(value);
    p = next;
    if (i < 2) {
      if (p == end || *p != ',') return std::nullopt;
      ++p;
    }
  }
  if (p != end) return std::nullopt;
  return c;
}

std::string Color::ToString() const {
  for (const auto& [name, color] : kNamed)
    if (color == *this && name != "off") return std::string(name);
  return std::to_string(r) + "," + std::to_string(g) + "," + std::to_string(b);
}

}  // namespace swarmanoid
