#pragma once
// Situated communication (swarmanoid's range_and_bearing sensor): the packets received during
// the last tick, each with the sender's range (cm) and bearing in the receiver's frame.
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


class CCI_RangeAndBearingSensor : public CCI_Sensor {
 public:
  struct SPacket {
    Real Range = 0;              // cm, centre to centre
    CRadians HorizontalBearing;  // CCW from the robot's front
    CRadians VerticalBearing;    // elevation
    CByteArray Data;
    SPacket() = default;
    SPacket(Real f_range, const CRadians& c_horizontal, const CRadians& c_vertical, const CByteArray& c_data)
        : Range(f_range), HorizontalBearing(c_horizontal), VerticalBearing(c_vertical), Data(c_data) {}
  };
  using TReadings = std::vector<SPacket>;

  ~CCI_RangeAndBearingSensor() override = default;
  const TReadings& GetReadings() const { return m_tReadings; }

 protected:
  TReadings m_tReadings;
};

}  // namespace argos
