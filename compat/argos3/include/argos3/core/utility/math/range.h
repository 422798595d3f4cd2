#pragma once
// CRange<T>: a closed interval [min, max] with the tests, truncation, normalisation, mapping
// and wrapping ARGoS3 controllers use. Written and read as "min:max".
#include <ostream>
#include <istream>

#include <argos3/core/utility/configuration/argos_exception.h>
#include <argos3/core/utility/datatypes/datatypes.h>
#include <argos3/core/utility/string_utilities.h>

namespace argos {

template <typename T>
class CRange {
 public:
  constexpr CRange(const T& t_min = T(), const T& t_max = T()) : m_tMin(t_min), m_tMax(t_max) {}

  T GetMin() const { return m_tMin; }
  void SetMin(const T& t_min) { m_tMin = t_min; }
  T GetMax() const { return m_tMax; }
  void SetMax(const T& t_max) { m_tMax = t_max; }
  T GetSpan() const { return m_tMax - m_tMin; }
  void Set(const T& t_min, const T& t_max) {
    m_tMin = t_min;
    m_tMax = t_max;
  }

  bool WithinMinBoundIncludedMaxBoundIncluded(const T& t_value) const { return !(t_value < m_tMin) && !(m_tMax < t_value); }
  bool WithinMinBoundIncludedMaxBoundExcluded(const T& t_value) const { return !(t_value < m_tMin) && t_value < m_tMax; }
  bool WithinMinBoundExcludedMaxBoundIncluded(const T& t_value) const { return m_tMin < t_value && !(m_tMax < t_value); }
  bool WithinMinBoundExcludedMaxBoundExcluded(const T& t_value) const { return m_tMin < t_value && t_value < m_tMax; }

  // Clamps t_value into the range.
  void TruncValue(T& t_value) const {
    if (m_tMax < t_value) t_value = m_tMax;
    if (t_value < m_tMin) t_value = m_tMin;
  }
  // Where t_value lies, truncated: 0 at min, 1 at max.
  Real NormalizeValue(const T& t_value) const {
    T v = t_value;
    TruncValue(v);
    return (v - m_tMin) / (m_tMax - m_tMin);
  }
  // The value of c_range at the place t_value (truncated) has in this range.
  template <typename U>
  void MapValueIntoRange(U& t_output_value, const T& t_input_value, const CRange<U>& c_range) const {
    t_output_value = c_range.GetMin() + c_range.GetSpan() * NormalizeValue(t_input_value);
  }
  // Brings t_value into [min, max) by adding or subtracting the span.
  void WrapValue(T& t_value) const {
    const T span = m_tMax - m_tMin;
    while (m_tMax < t_value) t_value = t_value - span;
    while (t_value < m_tMin) t_value = t_value + span;
  }

  friend std::ostream& operator<<(std::ostream& c_os, const CRange& c_range) {
    return c_os << c_range.m_tMin << ":" << c_range.m_tMax;
  }
  friend std::istream& operator>>(std::istream& c_is, CRange& c_range) {
    T values[2];
    ParseValues<T>(c_is, 2, values, ':');
    c_range.Set(values[0], values[1]);
    return c_is;
  }

 private:
  T m_tMin;
  T m_tMax;
};

}  // namespace argos
