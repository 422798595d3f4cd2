#pragma once
// CLightEntity: a light of the arena: a position, a colour seen by cameras and an intensity
// read by light sensors. Loop functions may move it and change both between ticks.
#include <argos3/core/simulator/entity/positional_entity.h>
#include <argos3/core/utility/datatypes/color.h>

namespace argos {

class CLightEntity : public CPositionalEntity {
 public:
  CLightEntity(const std::string& str_id, const CVector3& c_position, const CColor& c_color, Real f_intensity);
  std::string GetTypeDescription() const override { return "light"; }
  CColor GetColor() const;
  void SetColor(const CColor& c_color);
  Real GetIntensity() const;
  void SetIntensity(Real f_intensity);

 private:
  CColor m_cInitColor;
  Real m_fInitIntensity;
};

}  // namespace argos
