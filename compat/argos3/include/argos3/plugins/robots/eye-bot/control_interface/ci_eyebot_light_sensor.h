#pragma once
// The eye-bot's light sensors. swarmanoid's eye-bot carries none: a controller that asks for
// eyebot_light gets an error naming what the eye-bot has instead.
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
