#pragma once
// A ring of proximity sensors (the e-puck's, swarmanoid's proximity sensor of that robot):
// one value per sensor, 0 nothing in range, rising to 1 at contact.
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


class CCI_ProximitySensor : public CCI_Sensor {
 public:
  ~CCI_ProximitySensor() override = default;
  const std::vector<Real>& GetReadings() const { return m_tReadings; }

 protected:
  std::vector<Real> m_tReadings;
};

}  // namespace argos
