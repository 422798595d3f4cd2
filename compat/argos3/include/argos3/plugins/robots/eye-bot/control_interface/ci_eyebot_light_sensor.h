#pragma once
// The eye-bot's 24 light sensors around its frame: swarmanoid's eyebot_light (readings in
// [0, 1], sensor i at (i + 0.5) * 15 deg CCW from the front).
#include <vector>

#include <argos3/core/control_interface/ci_sensor.h>
#include <argos3/core/utility/math/angles.h>

namespace argos {

class CCI_EyeBotLightSensor : public CCI_Sensor {
 public:
  struct SReading {
    Real Value = 0;
    CRadians Angle;
    SReading() = default;
    SReading(Real f_value, const CRadians& c_angle) : Value(f_value), Angle(c_angle) {}
  };
  using TReadings = std::vector<SReading>;

  ~CCI_EyeBotLightSensor() override = default;
  const TReadings& GetReadings() const { return m_tReadings; }

 protected:
  TReadings m_tReadings;
};

}  // namespace argos
