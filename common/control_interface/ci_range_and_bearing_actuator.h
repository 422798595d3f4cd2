#pragma once
#include <cstddef>
#include <cstdint>

#include "common/control_interface/ci_range_and_bearing_sensor.h"
#include "common/control_interface/ci_sensor.h"

namespace swarmanoid {

// The payload this robot broadcasts every tick until changed.
class CCI_RangeAndBearingActuator : public CCI_Actuator {
 public:
  ~CCI_RangeAndBearingActuator() override;
  void SetData(const RangeAndBearingPayload& data) { data_ = data; }
  void SetData(std::size_t index, std::uint8_t value);  // InputError when index >= payload size
  void ClearData() { data_.fill(0); }
  const RangeAndBearingPayload& GetData() const { return data_; }
  void Reset() override { ClearData(); }

 protected:
  RangeAndBearingPayload data_{};
};

}  // namespace swarmanoid
