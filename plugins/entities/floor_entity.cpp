// <floor>: the colour of the arena's floor, read by ground sensors. No body: it is only a
// colour function (FloorPart) over the floor's frame, which is centred on its position (the
// arena's centre unless a <body> says otherwise) and turned by its yaw. Sources:
//
//   <floor id="floor" source="color" color="white"/>                       uniform
//   <floor id="floor" source="image" path="floor.png" pixels_per_meter="50" color="white"/>
//       a PNG (needs libpng), centred on the floor's position, +y up the image; `color` outside it
//   <floor id="floor" source="pattern" color="white" checkerboard="0.5" color2="black">
//     <rectangle center="0,0" size="0.5,0.5" color="black"/>       axis-aligned, in the floor's frame
//     <circle center="1,1" radius="0.3" color="gray"/>
//   </floor>
//       `color`, then the checkerboard (squares of `checkerboard` m; the square at the origin's
//       upper right has `color`, its neighbours `color2`) if given, then the shapes in order,
//       each drawn over what is below
//
// Loop functions may replace the colour function: FloorPart::SetColorFunction (space.Floor()).
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#if SWARMANOID_HAVE_PNG
#include <png.h>
#endif

#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"

namespace swarmanoid::plugins::entities {
namespace {

// The largest floor image decoded: 16384 px a side (164 m at 100 px/m), 64 Mpx (192 MB of RGB).
constexpr std::uint32_t kMaxImageSide = 16384;
constexpr std::uint64_t kMaxImagePixels = 64'000'000;

struct Shape {
  bool circle = false;
  math::Vector2 center = {0, 0};  // m, floor frame
  math::Vector2 half = {0, 0};    // m, rectangles
  double radius = 0.0;            // m, circles
  Color color;
};

struct Pattern {
  Color background = Color::White();
  double square = 0.0;  // m, 0 = no checkerboard
  Color second = Color::Black();
  std::vector<Shape> shapes;

  Color At(const math::Vector2& q) const {
    Color c = background;
    if (square > 0) {
      const auto i = static_cast<long long>(std::floor(q.x() / square)) + static_cast<long long>(std::floor(q.y() / square));
      if (i % 2 != 0) c = second;
    }
    for (const Shape& s : shapes) {
      const math::Vector2 d = q - s.center;
      const bool inside = s.circle ? d.squaredNorm() <= s.radius * s.radius
                                   : std::abs(d.x()) <= s.half.x() && std::abs(d.y()) <= s.half.y();
      if (inside) c = s.color;
    }
    return c;
  }
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, row 0 at the top
  double pixels_per_meter = 100;
  Color outside = Color::White();

  Color At(const math::Vector2& q) const {
    const double col = std::floor(q.x() * pixels_per_meter + 0.5 * width);
    const double row = std::floor(0.5 * height - q.y() * pixels_per_meter);
    if (!(col >= 0 && col < width && row >= 0 && row < height)) return outside;
    const std::size_t k = 3 * (static_cast<std::size_t>(row) * width + static_cast<std::size_t>(col));
    return {rgb[k], rgb[k + 1], rgb[k + 2]};
  }
};

Image LoadImage(const ConfigNode& xml) {
  Image image;
  image.pixels_per_meter = xml.GetPositive("pixels_per_meter", 100.0);
  image.outside = xml.Get<Color>("color", Color::White());
  std::filesystem::path path = xml.GetText("path");
  if (path.is_relative()) path = std::filesystem::path(xml.File()).parent_path() / path;
#if SWARMANOID_HAVE_PNG
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    xml.Fail("cannot read the PNG image " + path.string() + ": " + png.message, "path");
  // The header's size is checked before anything is decoded: a 69-byte file may claim a million
  // pixels a side (and PNG_IMAGE_SIZE overflows 32 bits long before that).
  if (png.width > kMaxImageSide || png.height > kMaxImageSide ||
      static_cast<std::uint64_t>(png.width) * png.height > kMaxImagePixels) {
    const std::string size = std::to_string(png.width) + " x " + std::to_string(png.height);
    png_image_free(&png);
    xml.Fail("the PNG image " + path.string() + " is " + size + " pixels; a floor image may have at most " +
                 std::to_string(kMaxImageSide) + " pixels a side and " + std::to_string(kMaxImagePixels / 1000000) +
                 " million in all (lower pixels_per_meter and scale the image down)",
             "path");
  }
  png.format = PNG_FORMAT_RGB;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgb.resize(static_cast<std::size_t>(png.width) * png.height * 3);
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    xml.Fail("cannot decode the PNG image " + path.string() + ": " + message, "path");
  }
#else
  xml.Fail("this build has no PNG support (install libpng-dev and rebuild); use source=\"pattern\"", "source");
#endif
  return image;
}

Pattern LoadPattern(const ConfigNode& xml) {
  Pattern pattern;
  pattern.background = xml.Get<Color>("color", Color::White());
  if (xml.Has("checkerboard")) pattern.square = xml.GetPositive("checkerboard", std::nullopt);
  pattern.second = xml.Get<Color>("color2", Color::Black());
  for (const ConfigNode& child : xml.Children()) {
    if (child.Name() == "body") continue;
    Shape s;
    s.center = child.Get<math::Vector2>("center");
    s.color = child.Get<Color>("color", Color::Black());
    if (child.Name() == "rectangle") {
      child.CheckAttributes({"center", "size", "color"});
      const math::Vector2 size = child.Get<math::Vector2>("size");
      if (!(size.x() > 0 && size.y() > 0)) child.Fail("expected a size > 0 in x and y", "size");
      s.half = 0.5 * size;
    } else {
      child.CheckAttributes({"center", "radius", "color"});
      s.circle = true;
      s.radius = child.GetPositive("radius", std::nullopt);
    }
    child.CheckChildren({});
    pattern.shapes.push_back(s);
  }
  return pattern;
}

class FloorType final : public sim::EntityType {
 public:
  void Build(const ConfigNode& xml, sim::Entity& e) override {
    e.body.movable = false;
    e.body.solid = false;
    const std::string source = xml.Get<std::string>("source", "color");
    auto floor = std::make_unique<sim::FloorPart>();
    // Colours are asked for in the arena frame; the pattern lives in the floor's frame.
    const sim::Entity* self = &e;
    auto in_floor_frame = [self](const math::Vector2& p) {
      const sim::BodyPart& b = self->body;
      const math::Vector2 d = p - b.position.head<2>();
      return math::Vector2(b.cos_yaw * d.x() + b.sin_yaw * d.y(), -b.sin_yaw * d.x() + b.cos_yaw * d.y());
    };
    const auto only = [&](std::vector<std::string> allowed) {
      allowed.insert(allowed.end(), {"id", "source"});
      xml.CheckAttributes(allowed);
    };
    if (source == "color") {
      only({"color"});
      xml.CheckChildren({"body"});
      const Color c = xml.Get<Color>("color", Color::White());
      floor->SetColorFunction([c](const math::Vector2&) { return c; });
    } else if (source == "image") {
      only({"path", "pixels_per_meter", "color"});
      xml.CheckChildren({"body"});
      auto image = std::make_shared<const Image>(LoadImage(xml));
      floor->SetColorFunction([image, in_floor_frame](const math::Vector2& p) { return image->At(in_floor_frame(p)); });
    } else if (source == "pattern") {
      only({"color", "checkerboard", "color2"});
      auto pattern = std::make_shared<const Pattern>(LoadPattern(xml));
      floor->SetColorFunction([pattern, in_floor_frame](const math::Vector2& p) { return pattern->At(in_floor_frame(p)); });
    } else {
      xml.Fail("expected source color, image or pattern, found \"" + source + "\"", "source");
    }
    e.AddPart(std::move(floor));
  }
  std::vector<std::string> Children() const override { return {"rectangle", "circle"}; }
};

}  // namespace
}  // namespace swarmanoid::plugins::entities

SWARMANOID_REGISTER_ENTITY(swarmanoid::plugins::entities::FloorType,
                           {.name = "floor",
                            .short_description = "The floor's colour for ground sensors: uniform, a PNG image or a "
                                                 "pattern",
                            .long_description = "source=\"pattern\" takes <rectangle center size color/> and <circle "
                                                "center radius color/> children drawn in order; no body.",
                            .author = "swarmanoid",
                            .parameters = {{"source", "string", "color", "", "color, image or pattern"},
                                           {"color", "color", "white", "", "the floor's colour (background of image and pattern)"},
                                           {"path", "string", "", "", "image: PNG file, relative to the experiment file"},
                                           {"pixels_per_meter", "double", "100", "1/m", "image: resolution"},
                                           {"checkerboard", "double", "(none)", "m", "pattern: side of the squares (none if absent)"},
                                           {"color2", "color", "black", "", "pattern: the other squares' colour"}}})
