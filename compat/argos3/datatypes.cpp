// CColor's names and CByteArray's encoding.
#include <bit>
#include <map>

#include <argos3/core/utility/configuration/argos_exception.h>
#include <argos3/core/utility/datatypes/byte_array.h>
#include <argos3/core/utility/datatypes/color.h>
#include <argos3/core/utility/string_utilities.h>

namespace argos {
namespace {

const std::map<std::string, const CColor*>& ColorNames() {
  static const std::map<std::string, const CColor*> names = {
      {"black", &CColor::BLACK},   {"white", &CColor::WHITE},   {"red", &CColor::RED},       {"green", &CColor::GREEN},
      {"blue", &CColor::BLUE},     {"magenta", &CColor::MAGENTA}, {"cyan", &CColor::CYAN},   {"yellow", &CColor::YELLOW},
      {"orange", &CColor::ORANGE}, {"brown", &CColor::BROWN},   {"purple", &CColor::PURPLE}, {"gray10", &CColor::GRAY10},
      {"gray20", &CColor::GRAY20}, {"gray30", &CColor::GRAY30}, {"gray40", &CColor::GRAY40}, {"gray50", &CColor::GRAY50},
      {"gray60", &CColor::GRAY60}, {"gray70", &CColor::GRAY70}, {"gray80", &CColor::GRAY80}, {"gray90", &CColor::GRAY90}};
  return names;
}

}  // namespace

void CColor::Set(const std::string& str_color) {
  if (auto it = ColorNames().find(str_color); it != ColorNames().end()) {
    *this = *it->second;
    return;
  }
  std::vector<std::string> parts;
  Tokenize(str_color, parts, ",");
  if (parts.size() != 3 && parts.size() != 4)
    THROW_ARGOSEXCEPTION("expected a colour name (red, gray50, ...) or \"r,g,b[,a]\", found \"" << str_color << "\"");
  UInt8 channels[4] = {0, 0, 0, 255};
  for (size_t i = 0; i < parts.size(); ++i) channels[i] = FromString<UInt8>(Trim(parts[i]));
  Set(channels[0], channels[1], channels[2], channels[3]);
}

std::ostream& operator<<(std::ostream& c_os, const CColor& c) {
  for (const auto& [name, color] : ColorNames())
    if (*color == c) return c_os << name;
  return c_os << +c.m_unRed << "," << +c.m_unGreen << "," << +c.m_unBlue << "," << +c.m_unAlpha;
}

UInt8& CByteArray::operator[](size_t un_index) {
  if (un_index >= m_vecBuffer.size())
    THROW_ARGOSEXCEPTION("CByteArray: index " << un_index << " beyond its " << m_vecBuffer.size() << " bytes");
  return m_vecBuffer[un_index];
}

const UInt8& CByteArray::operator[](size_t un_index) const {
  if (un_index >= m_vecBuffer.size())
    THROW_ARGOSEXCEPTION("CByteArray: index " << un_index << " beyond its " << m_vecBuffer.size() << " bytes");
  return m_vecBuffer[un_index];
}

CByteArray& CByteArray::FetchBuffer(UInt8* pun_buffer, size_t un_size) {
  if (un_size > m_vecBuffer.size())
    THROW_ARGOSEXCEPTION("CByteArray: cannot fetch " << un_size << " bytes from " << m_vecBuffer.size());
  std::copy(m_vecBuffer.begin(), m_vecBuffer.begin() + static_cast<std::ptrdiff_t>(un_size), pun_buffer);
  m_vecBuffer.erase(m_vecBuffer.begin(), m_vecBuffer.begin() + static_cast<std::ptrdiff_t>(un_size));
  return *this;
}

// Big-endian: the most significant byte first.
template <typename T>
void CByteArray::Append(T value) {
  using U = std::make_unsigned_t<T>;
  const U u = static_cast<U>(value);
  for (int shift = 8 * (static_cast<int>(sizeof(T)) - 1); shift >= 0; shift -= 8)
    m_vecBuffer.push_back(static_cast<UInt8>(u >> shift));
}

template <typename T>
void CByteArray::Extract(T& value) {
  if (m_vecBuffer.size() < sizeof(T))
    THROW_ARGOSEXCEPTION("CByteArray: cannot extract " << sizeof(T) << " bytes from " << m_vecBuffer.size());
  using U = std::make_unsigned_t<T>;
  U u = 0;
  for (size_t i = 0; i < sizeof(T); ++i) u = static_cast<U>((u << 8) | m_vecBuffer[i]);
  value = static_cast<T>(u);
  m_vecBuffer.erase(m_vecBuffer.begin(), m_vecBuffer.begin() + sizeof(T));
}

CByteArray& CByteArray::operator<<(UInt8 v) { Append(v); return *this; }
CByteArray& CByteArray::operator>>(UInt8& v) { Extract(v); return *this; }
CByteArray& CByteArray::operator<<(SInt8 v) { Append(v); return *this; }
CByteArray& CByteArray::operator>>(SInt8& v) { Extract(v); return *this; }
CByteArray& CByteArray::operator<<(UInt16 v) { Append(v); return *this; }
CByteArray& CByteArray::operator>>(UInt16& v) { Extract(v); return *this; }
CByteArray& CByteArray::operator<<(SInt16 v) { Append(v); return *this; }
CByteArray& CByteArray::operator>>(SInt16& v) { Extract(v); return *this; }
CByteArray& CByteArray::operator<<(UInt32 v) { Append(v); return *this; }
CByteArray& CByteArray::operator>>(UInt32& v) { Extract(v); return *this; }
CByteArray& CByteArray::operator<<(SInt32 v) { Append(v); return *this; }
CByteArray& CByteArray::operator>>(SInt32& v) { Extract(v); return *this; }
CByteArray& CByteArray::operator<<(UInt64 v) { Append(v); return *this; }
CByteArray& CByteArray::operator>>(UInt64& v) { Extract(v); return *this; }
CByteArray& CByteArray::operator<<(SInt64 v) { Append(v); return *this; }
CByteArray& CByteArray::operator>>(SInt64& v) { Extract(v); return *this; }

CByteArray& CByteArray::operator<<(Real f_value) {
  Append(std::bit_cast<UInt64>(f_value));
  return *this;
}
CByteArray& CByteArray::operator>>(Real& f_value) {
  UInt64 bits;
  Extract(bits);
  f_value = std::bit_cast<Real>(bits);
  return *this;
}

CByteArray& CByteArray::operator<<(const std::string& str_value) {
  m_vecBuffer.insert(m_vecBuffer.end(), str_value.begin(), str_value.end());
  m_vecBuffer.push_back(0);
  return *this;
}
CByteArray& CByteArray::operator>>(std::string& str_value) {
  auto zero = std::find(m_vecBuffer.begin(), m_vecBuffer.end(), 0);
  if (zero == m_vecBuffer.end()) THROW_ARGOSEXCEPTION("CByteArray: no string (no terminating 0) to extract");
  str_value.assign(m_vecBuffer.begin(), zero);
  m_vecBuffer.erase(m_vecBuffer.begin(), zero + 1);
  return *this;
}

std::ostream& operator<<(std::ostream& c_os, const CByteArray& c) {
  c_os << "CByteArray [";
  for (size_t i = 0; i < c.m_vecBuffer.size(); ++i) c_os << (i ? " " : "") << static_cast<unsigned>(c.m_vecBuffer[i]);
  return c_os << "]";
}

}  // namespace argos
