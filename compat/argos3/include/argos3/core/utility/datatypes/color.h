#pragma once
// CColor: an RGBA colour with 8-bit channels and ARGoS3's named colours. Read from text as a
// name ("red", "gray50") or as "r,g,b" / "r,g,b,a".
#include <istream>
#include <ostream>
#include <string>

#include <argos3/core/utility/datatypes/datatypes.h>

namespace argos {

class CColor {
 public:
  static const CColor BLACK, WHITE, RED, GREEN, BLUE, MAGENTA, CYAN, YELLOW, ORANGE, BROWN, PURPLE, GRAY10, GRAY20,
      GRAY30, GRAY40, GRAY50, GRAY60, GRAY70, GRAY80, GRAY90;

  constexpr CColor() : m_unRed(0), m_unGreen(0), m_unBlue(0), m_unAlpha(255) {}
  constexpr CColor(UInt8 un_red, UInt8 un_green, UInt8 un_blue, UInt8 un_alpha = 255)
      : m_unRed(un_red), m_unGreen(un_green), m_unBlue(un_blue), m_unAlpha(un_alpha) {}

  UInt8 GetRed() const { return m_unRed; }
  UInt8 GetGreen() const { return m_unGreen; }
  UInt8 GetBlue() const { return m_unBlue; }
  UInt8 GetAlpha() const { return m_unAlpha; }
  void SetRed(UInt8 un) { m_unRed = un; }
  void SetGreen(UInt8 un) { m_unGreen = un; }
  void SetBlue(UInt8 un) { m_unBlue = un; }
  void SetAlpha(UInt8 un) { m_unAlpha = un; }
  void Set(UInt8 un_red, UInt8 un_green, UInt8 un_blue, UInt8 un_alpha = 255) {
    m_unRed = un_red;
    m_unGreen = un_green;
    m_unBlue = un_blue;
    m_unAlpha = un_alpha;
  }
  // A name or "r,g,b[,a]"; CARGoSException otherwise.
  void Set(const std::string& str_color);

  // The luminance in [0, 255] (ITU-R BT.601 weights); ground sensors read it divided by 255.
  Real ToGrayScale() const { return 0.299 * m_unRed + 0.587 * m_unGreen + 0.114 * m_unBlue; }

  // 0xRRGGBBAA.
  operator UInt32() const {
    return (static_cast<UInt32>(m_unRed) << 24) | (static_cast<UInt32>(m_unGreen) << 16) |
           (static_cast<UInt32>(m_unBlue) << 8) | m_unAlpha;
  }
  bool operator==(const CColor& c) const {
    return m_unRed == c.m_unRed && m_unGreen == c.m_unGreen && m_unBlue == c.m_unBlue && m_unAlpha == c.m_unAlpha;
  }
  bool operator!=(const CColor& c) const { return !(*this == c); }

  // The name when it has one, "r,g,b,a" otherwise.
  friend std::ostream& operator<<(std::ostream& c_os, const CColor& c);
  friend std::istream& operator>>(std::istream& c_is, CColor& c) {
    std::string text;
    c_is >> text;
    c.Set(text);
    return c_is;
  }

 private:
  UInt8 m_unRed, m_unGreen, m_unBlue, m_unAlpha;
};

inline const CColor CColor::BLACK(0, 0, 0);
inline const CColor CColor::WHITE(255, 255, 255);
inline const CColor CColor::RED(255, 0, 0);
inline const CColor CColor::GREEN(0, 255, 0);
inline const CColor CColor::BLUE(0, 0, 255);
inline const CColor CColor::MAGENTA(255, 0, 255);
inline const CColor CColor::CYAN(0, 255, 255);
inline const CColor CColor::YELLOW(255, 255, 0);
inline const CColor CColor::ORANGE(255, 140, 0);
inline const CColor CColor::BROWN(165, 42, 42);
inline const CColor CColor::PURPLE(160, 32, 240);
inline const CColor CColor::GRAY10(26, 26, 26);
inline const CColor CColor::GRAY20(51, 51, 51);
inline const CColor CColor::GRAY30(77, 77, 77);
inline const CColor CColor::GRAY40(102, 102, 102);
inline const CColor CColor::GRAY50(127, 127, 127);
inline const CColor CColor::GRAY60(153, 153, 153);
inline const CColor CColor::GRAY70(179, 179, 179);
inline const CColor CColor::GRAY80(204, 204, 204);
inline const CColor CColor::GRAY90(229, 229, 229);

}  // namespace argos
