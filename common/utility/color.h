#pragma once
// An RGB colour with 8-bit channels, as LEDs and blobs report it.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace swarmanoid {

struct Color {
  std::uint8_t r = 0, g = 0, b = 0;

  constexpr bool operator==(const Color&) const = default;

  static constexpr Color Black() { return {0, 0, 0}; }
  static constexpr Color White() { return {255, 255, 255}; }
  static constexpr Color Red() { return {255, 0, 0}; }
  static constexpr Color Green() { return {0, 255, 0}; }
  static constexpr Color Blue() { return {0, 0, 255}; }
  static constexpr Color Yellow() { return {255, 255, 0}; }
  static constexpr Color Cyan() { return {0, 255, 255}; }
  static constexpr Color Magenta() { return {255, 0, 255}; }
  static constexpr Color Violet() { return {127, 0, 255}; }
  static constexpr Color Orange() { return {255, 127, 0}; }
  static constexpr Color Gray() { return {127, 127, 127}; }

  // "red", "black", … or "r,g,b"; nullopt when it is neither.
  static std::optional<Color> Parse(std::string_view text);
  // The colour's name when it has one, "r,g,b" otherwise.
  std::string ToString() const;
};

}  // namespace swarmanoid
