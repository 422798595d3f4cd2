#pragma once
// The omnidirectional camera (swarmanoid's colored_blob_omnidirectional_camera): the coloured
// LEDs around the robot, each with its angle from the robot's front and its distance (cm). Off
// until Enable().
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


class CCI_ColoredBlobOmnidirectionalCameraSensor : public CCI_Sensor {
 public:
  struct SBlob {
    CColor Color;
    CRadians Angle;
    Real Distance = 0;  // cm
    SBlob() = default;
    SBlob(const CColor& c_color, const CRadians& c_angle, Real f_distance)
        : Color(c_color), Angle(c_angle), Distance(f_distance) {}
  };
  using TBlobList = std::vector<SBlob*>;
  struct SReadings {
    TBlobList BlobList;
    UInt64 Counter = 0;  // updates so far
  };

  CCI_ColoredBlobOmnidirectionalCameraSensor() { m_bEnabled = false; }
  ~CCI_ColoredBlobOmnidirectionalCameraSensor() override = default;
  const SReadings& GetReadings() const { return m_sReadings; }

 protected:
  SReadings m_sReadings;
};

}  // namespace argos
