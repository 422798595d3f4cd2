#pragma once
// The battery (swarmanoid's battery sensor): charge left in [0, 1] and time left in s.
#include <limits>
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


class CCI_BatterySensor : public CCI_Sensor {
 public:
  struct SReading {
    Real AvailableCharge = 1;  // [0, 1]
    Real TimeLeft = std::numeric_limits<Real>::infinity();  // s
  };
  ~CCI_BatterySensor() override = default;
  const SReading& GetReading() const { return m_sReading; }

 protected:
  SReading m_sReading;
};

}  // namespace argos
