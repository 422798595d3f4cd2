#pragma once
// The foot-bot's 24 light sensors (swarmanoid's footbot_light), laid out as the proximity ring;
// Value in [0, 1], brighter when a light is nearer and more in front of the sensor.
#include <vector>

#include <argos3/core/control_interface/ci_actuator.h>
#include <argos3/core/control_interface/ci_sensor.h>
#include <argos3/core/utility/datatypes/color.h>
#include <argos3/core/utility/math/angles.h>
#include <argos3/core/utility/math/vector2.h>

namespace argos {


class CCI_FootBotLightSensor : public CCI_Sensor {
 public:
  struct SReading {
    Real Value = 0;
    CRadians Angle;
    SReading() = default;
    SReading(Real f_value, const CRadians& c_angle) : Value(f_value), Angle(c_angle) {}
  };
  using TReadings = std::vector<SReading>;

  CCI_FootBotLightSensor();
  ~CCI_FootBotLightSensor() override = default;
  const TReadings& GetReadings() const { return m_tReadings; }

 protected:
  TReadings m_tReadings;
};

std::ostream& operator<<(std::ostream& c_os, const CCI_FootBotLightSensor::SReading& s_reading);
std::ostream& operator<<(std::ostream& c_os, const CCI_FootBotLightSensor::TReadings& t_readings);

}  // namespace argos
