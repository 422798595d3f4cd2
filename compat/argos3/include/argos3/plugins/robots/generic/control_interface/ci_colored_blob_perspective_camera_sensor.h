#pragma once
// A perspective camera's coloured blobs (swarmanoid's colored_blob_perspective_camera, the foot-bot's
// ceiling camera): X and Y are the blob's pixel in the image.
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


class CCI_ColoredBlobPerspectiveCameraSensor : public CCI_Sensor {
 public:
  struct SBlob {
    CColor Color;
    SInt32 X = 0;
    SInt32 Y = 0;
    SBlob() = default;
    SBlob(const CColor& c_color, SInt32 f_x, SInt32 f_y) : Color(c_color), X(f_x), Y(f_y) {}
  };
  using TBlobList = std::vector<SBlob*>;
  struct SReadings {
    TBlobList BlobList;
    UInt64 Counter = 0;
  };

  CCI_ColoredBlobPerspectiveCameraSensor() { m_bEnabled = false; }
  ~CCI_ColoredBlobPerspectiveCameraSensor() override = default;
  const SReadings& GetReadings() const { return m_sReadings; }

 protected:
  SReadings m_sReadings;
};

}  // namespace argos
