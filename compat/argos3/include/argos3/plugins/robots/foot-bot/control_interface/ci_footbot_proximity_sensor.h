#pragma once
// The foot-bot's 24 proximity sensors (swarmanoid's footbot_proximity): sensor i faces
// (i + 0.5) * 15 degrees CCW from the front; Value is 0 when nothing is in range, rising to 1
// at contact.
#include <vector>

#include <argos3/core/control_interface/ci_actuator.h>
#include <argos3/core/control_interface/ci_sensor.h>
#include <argos3/core/utility/datatypes/color.h>
#include <argos3/core/utility/math/angles.h>
#include <argos3/core/utility/math/vector2.h>

namespace argos {


class CCI_FootBotProximitySensor : public CCI_Sensor {
 public:
  struct SReading {
    Real Value = 0;
    CRadians Angle;
    SReading() = default;
    SReading(Real f_value, const CRadians& c_angle) : Value(f_value), Angle(c_angle) {}
  };
  using TReadings = std::vector<SReading>;

  CCI_FootBotProximitySensor();
  ~CCI_FootBotProximitySensor() override = default;
  const TReadings& GetReadings() const { return m_tReadings; }

 protected:
  TReadings m_tReadings;
};

std::ostream& operator<<(std::ostream& c_os, const CCI_FootBotProximitySensor::SReading& s_reading);
std::ostream& operator<<(std::ostream& c_os, const CCI_FootBotProximitySensor::TReadings& t_readings);

}  // namespace argos
