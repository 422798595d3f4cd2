#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"
#include "common/math/angles.h"

namespace swarmanoid {

// Situated communication: every robot broadcasts a fixed-size payload; each receiver gets, with
// every payload, the sender's range and bearing in its own frame.
inline constexpr std::size_t kRangeAndBearingPayloadSize = 10;  // bytes
using RangeAndBearingPayload = std::array<std::uint8_t, kRangeAndBearingPayloadSize>;

class CCI_RangeAndBearingSensor : public CCI_Sensor {
 public:
  struct Packet {
    double range_m = 0.0;               // metres, centre to centre
    math::Radians horizontal_bearing;   // from the robot's front, counter-clockwise
    math::Radians vertical_bearing;     // elevation above the robot's horizontal plane
    RangeAndBearingPayload data{};
  };

  ~CCI_RangeAndBearingSensor() override;
  // The packets received during the last tick.
  const std::vector<Packet>& GetPackets() const { return packets_; }

 protected:
  std::vector<Packet> packets_;
};

// The robot-side RangeAndBearingSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_RangeAndBearingSensor> final : public CCI_RangeAndBearingSensor {
 public:
  std::vector<Packet>& Set() { return packets_; }
};

}  // namespace swarmanoid
