#pragma once
// Wheel odometry (swarmanoid's differential_steering sensor): speeds in cm/s, distances in cm
// covered during the last tick.
#include <vector>

#include <argos3/core/control_interface/ci_actuator.h>
#include <argos3/core/control_interface/ci_sensor.h>
#include <argos3/core/utility/datatypes/byte_array.h>
#include <argos3/core/utility/datatypes/color.h>
#include <argos3/core/utility/math/angles.h>
#include <argos3/core/utility/math/quaternion.h>
#include <argos3/core/utility/math/vector2.h>
#include <argos3/core/utility/math/vector3.h>

namespace argos {


class CCI_DifferentialSteeringSensor : public CCI_Sensor {
 public:
  struct SReading {
    Real VelocityLeftWheel = 0;          // cm/s
    Real VelocityRightWheel = 0;         // cm/s
    Real CoveredDistanceLeftWheel = 0;   // cm
    Real CoveredDistanceRightWheel = 0;  // cm
    Real WheelAxisLength = 0;            // cm
  };
  ~CCI_DifferentialSteeringSensor() override = default;
  const SReading& GetReading() const { return m_sReading; }

 protected:
  SReading m_sReading;
};

}  // namespace argos
