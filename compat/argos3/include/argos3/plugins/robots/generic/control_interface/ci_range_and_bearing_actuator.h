#pragma once
// The payload this robot broadcasts (swarmanoid's range_and_bearing actuator). Its size is the
// robot's rab_data_size (10 bytes by default, the most swarmanoid carries).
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


class CCI_RangeAndBearingActuator : public CCI_Actuator {
 public:
  ~CCI_RangeAndBearingActuator() override = default;
  size_t GetSize() const { return m_cData.Size(); }
  // CARGoSException unless c_data has the payload's size.
  virtual void SetData(const CByteArray& c_data);
  // CARGoSException for an index beyond the payload.
  virtual void SetData(UInt32 un_idx, UInt8 un_value);
  virtual void ClearData();
  const CByteArray& GetData() const { return m_cData; }

 protected:
  CByteArray m_cData;
};

}  // namespace argos
