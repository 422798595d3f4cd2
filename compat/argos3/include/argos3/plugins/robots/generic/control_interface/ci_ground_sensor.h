#pragma once
// Ground sensors (the e-puck's): the floor's grey level under each, 0 black to 1 white.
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


class CCI_GroundSensor : public CCI_Sensor {
 public:
  ~CCI_GroundSensor() override = default;
  const std::vector<Real>& GetReadings() const { return m_tReadings; }

 protected:
  std::vector<Real> m_tReadings;
};

}  // namespace argos
