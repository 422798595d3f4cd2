#pragma once
// ARGoS3's string helpers: ToString, FromString, Tokenize, ParseValues, the case and
// whitespace utilities, ExpandEnvVariables, Replace.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <istream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <argos3/core/utility/configuration/argos_exception.h>
#include <argos3/core/utility/datatypes/datatypes.h>

namespace argos {

template <typename T>
std::string ToString(const T& t_value) {
  std::ostringstream out;
  out << t_value;
  return out.str();
}

namespace detail {
[[noreturn]] inline void ThrowBadValue(const std::string& str_value, const char* str_expected) {
  THROW_ARGOSEXCEPTION("expected " << str_expected << ", found \"" << str_value << "\"");
}
}  // namespace detail

// The whole text must be one value of T: "abc" is not a number, "3x" is not 3, "300" is not a
// UInt8 and "-1" is not unsigned.
template <typename T>
T FromString(const std::string& str_value) {
  if constexpr (std::is_same_v<T, bool>) {
    if (str_value == "true") return true;
    if (str_value == "false") return false;
    detail::ThrowBadValue(str_value, "true or false");
  } else if constexpr (std::is_integral_v<T>) {
    const char* begin = str_value.c_str();
    while (std::isspace(static_cast<unsigned char>(*begin))) ++begin;
    char* end = nullptr;
    errno = 0;
    T value{};
    bool ok;
    if constexpr (std::is_signed_v<T>) {
      const long long v = std::strtoll(begin, &end, 10);
      ok = errno == 0 && v >= static_cast<long long>(std::numeric_limits<T>::min()) &&
           v <= static_cast<long long>(std::numeric_limits<T>::max());
      value = static_cast<T>(v);
    } else {
      const unsigned long long v = std::strtoull(begin, &end, 10);
      ok = errno == 0 && *begin != '-' && v <= static_cast<unsigned long long>(std::numeric_limits<T>::max());
      value = static_cast<T>(v);
    }
    if (end == begin) ok = false;
    while (ok && std::isspace(static_cast<unsigned char>(*end))) ++end;
    if (!ok || *end != '\0') {
      const std::string expected = std::string("an integer in [") + std::to_string(+std::numeric_limits<T>::min()) +
                                   ", " + std::to_string(+std::numeric_limits<T>::max()) + "]";
      detail::ThrowBadValue(str_value, expected.c_str());
    }
    return value;
  } else if constexpr (std::is_floating_point_v<T>) {
    const char* begin = str_value.c_str();
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    while (end != begin && std::isspace(static_cast<unsigned char>(*end))) ++end;
    if (end == begin || *end != '\0' || std::isnan(v)) detail::ThrowBadValue(str_value, "a number");
    return static_cast<T>(v);
  } else {
    std::istringstream in(str_value);
    T value{};
    in >> value;
    if (in.fail()) THROW_ARGOSEXCEPTION("cannot read \"" << str_value << "\" as a value of the expected type");
    in >> std::ws;
    if (!in.eof()) THROW_ARGOSEXCEPTION("unexpected text after the value in \"" << str_value << "\"");
    return value;
  }
}
template <>
inline std::string FromString<std::string>(const std::string& str_value) {
  return str_value;
}

inline void Tokenize(const std::string& str_string, std::vector<std::string>& vec_tokens,
                     const std::string& str_delimiters = " ") {
  std::string::size_type start = str_string.find_first_not_of(str_delimiters, 0);
  std::string::size_type end = str_string.find_first_of(str_delimiters, start);
  while (start != std::string::npos || end != std::string::npos) {
    vec_tokens.push_back(str_string.substr(start, end - start));
    start = str_string.find_first_not_of(str_delimiters, end);
    end = str_string.find_first_of(str_delimiters, start);
  }
}

// Reads exactly un_num_fields values separated by ch_delimiter.
template <typename T>
void ParseValues(std::istream& c_input, UInt32 un_num_fields, T* pt_field_buffer, const char ch_delimiter) {
  std::string text;
  std::getline(c_input, text, '\0');
  std::vector<std::string> fields;
  std::string::size_type start = 0;
  while (true) {
    const std::string::size_type at = text.find(ch_delimiter, start);
    fields.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) break;
    start = at + 1;
  }
  if (fields.size() != un_num_fields)
    THROW_ARGOSEXCEPTION("expected " << un_num_fields << " values separated by '" << ch_delimiter << "', found \""
                                     << text << "\"");
  for (UInt32 i = 0; i < un_num_fields; ++i) pt_field_buffer[i] = FromString<T>(fields[i]);
}
template <typename T>
void ParseValues(const std::string& str_input, UInt32 un_num_fields, T* pt_field_buffer, const char ch_delimiter) {
  std::istringstream in(str_input);
  ParseValues<T>(in, un_num_fields, pt_field_buffer, ch_delimiter);
}

inline std::string StringToUpperCase(const std::string& str_string) {
  std::string out = str_string;
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::toupper(c); });
  return out;
}
inline std::string StringToLowerCase(const std::string& str_string) {
  std::string out = str_string;
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}
inline std::string& Trim(std::string& str_string) {
  const auto not_space = [](unsigned char c) { return !std::isspace(c); };
  str_string.erase(str_string.begin(), std::find_if(str_string.begin(), str_string.end(), not_space));
  str_string.erase(std::find_if(str_string.rbegin(), str_string.rend(), not_space).base(), str_string.end());
  return str_string;
}
inline void Replace(std::string& str_buffer, const std::string& str_original, const std::string& str_new) {
  if (str_original.empty()) return;
  std::string::size_type at = 0;
  while ((at = str_buffer.find(str_original, at)) != std::string::npos) {
    str_buffer.replace(at, str_original.size(), str_new);
    at += str_new.size();
  }
}
inline bool MatchPattern(const std::string& str_input, const std::string& str_pattern) {
  return str_input.find(str_pattern) != std::string::npos;
}
// $NAME and ${NAME} replaced by the environment's value (empty when unset).
inline std::string ExpandEnvVariables(const std::string& str_buffer) {
  std::string out;
  for (std::string::size_type i = 0; i < str_buffer.size(); ++i) {
    if (str_buffer[i] != '$' || i + 1 >= str_buffer.size()) {
      out += str_buffer[i];
      continue;
    }
    std::string name;
    std::string::size_type j = i + 1;
    if (str_buffer[j] == '{') {
      const std::string::size_type close = str_buffer.find('}', j);
      if (close == std::string::npos) {
        out += str_buffer[i];
        continue;
      }
      name = str_buffer.substr(j + 1, close - j - 1);
      i = close;
    } else {
      while (j < str_buffer.size() && (std::isalnum(static_cast<unsigned char>(str_buffer[j])) || str_buffer[j] == '_')) ++j;
      name = str_buffer.substr(i + 1, j - i - 1);
      i = j - 1;
    }
    if (const char* value = std::getenv(name.c_str())) out += value;
  }
  return out;
}

}  // namespace argos
