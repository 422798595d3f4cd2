// A PNG floor: written here (stored deflate blocks, no compression library needed), read by
// the floor entity, sensed by the ground sensors.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "common/robots/footbot/ci_footbot_motor_ground_sensor.h"
#include "integration/devices/devices_harness.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;

namespace {

std::uint32_t Crc32(const std::string& bytes) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

std::string BigEndian(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

std::string Chunk(const std::string& type, const std::string& data) {
  return BigEndian(static_cast<std::uint32_t>(data.size())) + type + data + BigEndian(Crc32(type + data));
}

// An 8-bit RGB PNG of `width` x `height` pixels; pixel(col, row) gives each colour.
template <typename F>
void WritePng(const std::string& path, int width, int height, F pixel) {
  std::string raw;
  for (int row = 0; row < height; ++row) {
    raw.push_back(0);  // filter: none
    for (int col = 0; col < width; ++col) {
      const Color c = pixel(col, row);
      raw += {static_cast<char>(c.r), static_cast<char>(c.g), static_cast<char>(c.b)};
    }
  }
  // zlib: header, one stored block (raw is < 65536 bytes), Adler-32.
  REQUIRE(raw.size() < 65536);
  std::uint32_t a = 1, b = 0;
  for (unsigned char byte : raw) {
    a = (a + byte) % 65521;
    b = (b + a) % 65521;
  }
  const auto len = static_cast<std::uint16_t>(raw.size());
  std::string z = {0x78, 0x01, 0x01, static_cast<char>(len & 0xff), static_cast<char>(len >> 8),
                   static_cast<char>(~len & 0xff), static_cast<char>((~len >> 8) & 0xff)};
  z += raw + BigEndian((b << 16) | a);
  const std::string ihdr = BigEndian(width) + BigEndian(height) + std::string{8, 2, 0, 0, 0};
  std::ofstream out(path, std::ios::binary);
  out << std::string("\x89PNG\r\n\x1a\n", 8) << Chunk("IHDR", ihdr) << Chunk("IDAT", z) << Chunk("IEND", "");
}

}  // namespace

TEST_CASE("an image floor: a black square of pixels reads black, the rest white, outside the background") {
  NoWarnings no_warnings;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("swarmanoid_floor_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  // 20 x 20 pixels at 10 px/m: 2 m x 2 m centred on the origin. Columns 12-15 and rows 8-11
  // are black: x in [0.2, 0.6], y in [-0.2, 0.2] (row 0 is the top, +y).
  WritePng((dir / "floor.png").string(), 20, 20, [](int col, int row) {
    return col >= 12 && col <= 15 && row >= 8 && row <= 11 ? Color::Black() : Color::White();
  });
  Experiment e;
  e.controllers = "<controllers>" + WheelsConfig("c", 0, 0, "", "<footbot_motor_ground/>") + "</controllers>";
  e.arena = R"(<floor id="floor" source="image" path="floor.png" pixels_per_meter="10" color="blue"/>)" +
            FootBot("fb0", "0.4,0,0", 45, "c") + FootBot("fb1", "-0.5,0.5,0", 0, "c") + FootBot("fb2", "1.5,1.5,0", 0, "c");
  // The image path is relative to the experiment file.
  auto s = Load(e.Text(), {}, (dir / "test.xml").string());
  s->Step();
  for (const auto& r : SensorOf<CCI_FootBotMotorGroundSensor>(*s, "fb0").GetReadings()) CHECK(r.value == 0.0);
  for (const auto& r : SensorOf<CCI_FootBotMotorGroundSensor>(*s, "fb1").GetReadings()) CHECK(r.value == 1.0);
  for (const auto& r : SensorOf<CCI_FootBotMotorGroundSensor>(*s, "fb2").GetReadings())
    CHECK(r.value == Approx(0.114).margin(1e-15));  // blue, beyond the image
  std::filesystem::remove_all(dir);
  no_warnings.Check();
}
