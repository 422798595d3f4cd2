#pragma once
// The foot-bot's 8 ground sensors under the motor base (swarmanoid's footbot_motor_ground):
// Value is the floor's grey level (0 black, 1 white), Offset the sensor's position in the
// robot frame (cm).
#include <vector>

#include <argos3/core/control_interface/ci_actuator.h>
#include <argos3/core/control_interface/ci_sensor.h>
#include <argos3/core/utility/datatypes/color.h>
#include <argos3/core/utility/math/angles.h>
#include <argos3/core/utility/math/vector2.h>

namespace argos {


class CCI_FootBotMotorGroundSensor : public CCI_Sensor {
 public:
  struct SReading {
    Real Value = 0;
    CVector2 Offset;
    SReading() = default;
    SReading(Real f_value, const CVector2& c_offset) : Value(f_value), Offset(c_offset) {}
  };
  using TReadings = std::vector<SReading>;

  ~CCI_FootBotMotorGroundSensor() override = default;
  const TReadings& GetReadings() const { return m_tReadings; }

 protected:
  TReadings m_tReadings;
};

}  // namespace argos
