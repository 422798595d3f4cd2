#pragma once
#include "common/control_interface/ci_sensor.h"
#include "common/control_interface/open_sensor.h"

namespace swarmanoid {

// The hand-bot's rope launcher: shoots a magnet up to the ceiling, then winds the rope in to
// climb, or lets it out to descend.
class CCI_HandBotRopeLauncherActuator : public CCI_Actuator {
 public:
  enum class Command { kIdle, kLaunch, kWind, kRelease };

  ~CCI_HandBotRopeLauncherActuator() override;
  void Launch() { command_ = Command::kLaunch; }
  // Winds the rope at `speed_m_s` (> 0 climbs, < 0 descends).
  void Wind(double speed_m_s) { command_ = Command::kWind; speed_m_s_ = speed_m_s; }
  void Release() { command_ = Command::kRelease; }
  Command GetCommand() const { return command_; }
  double GetSpeed() const { return speed_m_s_; }  // m/s, rope winding speed
  void Reset() override { command_ = Command::kIdle; speed_m_s_ = 0; }

 protected:
  Command command_ = Command::kIdle;
  double speed_m_s_ = 0.0;
};

// What the rope launcher is doing. A launch sends the magnet up; when it reaches the
// (ferro-magnetic) ceiling it attaches and the rope can be wound (climb) or let out (descend);
// a release lets go of the ceiling and rewinds the rope, after which it can launch again.
//
//   kRewound --Launch--> kLaunching --(ceiling reached)--> kAttached --Release--> kRewinding
//      ^                      |                                                     |
//      +----(no ceiling within reach: the magnet falls back)-----+-----(rewound)----+
class CCI_HandBotRopeLauncherSensor : public CCI_Sensor {
 public:
  enum class State { kRewound, kLaunching, kAttached, kRewinding };
  struct Reading {
    State state = State::kRewound;
    double rope_length_m = 0.0;  // m, from the launcher to the magnet (0 when rewound)
    double climbed_m = 0.0;      // m, height gained since the magnet attached (< 0 below it)
  };
  ~CCI_HandBotRopeLauncherSensor() override;
  const Reading& GetReading() const { return reading_; }

 protected:
  Reading reading_;
};

// The robot-side HandBotRopeLauncherSensor: its readings, written by the transports and by tests
// (common/control_interface/open_sensor.h).
template <>
class OpenSensor<CCI_HandBotRopeLauncherSensor> final : public CCI_HandBotRopeLauncherSensor {
 public:
  Reading& Set() { return reading_; }
};

}  // namespace swarmanoid
