#pragma once
#include <vector>

#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"
#include "common/math/angles.h"

namespace swarmanoid {

// The foot-bot's rotating distance scanner: two short-range and two long-range infrared sensors
// on a rotating platform. Each tick yields the readings taken during that tick, keyed by the
// angle the sensor faced.
class CCI_FootBotDistanceScannerSensor : public CCI_Sensor {
 public:
  // Distance when nothing was in range.
  static constexpr double kNoObstacle = -1.0;
  struct Reading {
    math::Radians angle;       // from the robot's front, counter-clockwise
    double distance_m = kNoObstacle;  // metres, or kNoObstacle
  };

  ~CCI_FootBotDistanceScannerSensor() override;
  const std::vector<Reading>& GetShortRangeReadings() const { return short_range_; }
  const std::vector<Reading>& GetLongRangeReadings() const { return long_range_; }

 protected:
  std::vector<Reading> short_range_;  // range about 4-30 cm
  std::vector<Reading> long_range_;   // range about 20-150 cm
};

// The robot-side FootBotDistanceScannerSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_FootBotDistanceScannerSensor> final : public CCI_FootBotDistanceScannerSensor {
 public:
  std::vector<Reading>& SetShort() { return short_range_; }
  std::vector<Reading>& SetLong() { return long_range_; }
};

}  // namespace swarmanoid
