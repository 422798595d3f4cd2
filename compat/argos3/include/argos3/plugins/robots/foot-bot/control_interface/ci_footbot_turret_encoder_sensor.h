#pragma once
// The turret's rotation from the robot's front, CCW (swarmanoid's footbot_turret_encoder).
#include <vector>

#include <argos3/core/control_interface/ci_actuator.h>
#include <argos3/core/control_interface/ci_sensor.h>
#include <argos3/core/utility/datatypes/color.h>
#include <argos3/core/utility/math/angles.h>
#include <argos3/core/utility/math/vector2.h>

namespace argos {


class CCI_FootBotTurretEncoderSensor : public CCI_Sensor {
 public:
  ~CCI_FootBotTurretEncoderSensor() override = default;
  const CRadians& GetRotation() const { return m_cRotation; }

 protected:
  CRadians m_cRotation;
};

}  // namespace argos
