#pragma once
// The robot's pose in the arena frame (swarmanoid's positioning sensor): position in m.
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


class CCI_PositioningSensor : public CCI_Sensor {
 public:
  struct SReading {
    CVector3 Position;
    CQuaternion Orientation;
  };
  ~CCI_PositioningSensor() override = default;
  const SReading& GetReading() const { return m_sReading; }

 protected:
  SReading m_sReading;
};

}  // namespace argos
