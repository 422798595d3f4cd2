#pragma once
// The board's transport: the sensor and actuator micro-controllers on the CAN bus, through
// Linux SocketCAN (a raw CAN socket bound to one interface, can0 on the robots). The frame
// layouts are common/robots/footbot/footbot_can_frames.h (and docs/real-robot.md). The runtime sets the pace:
// at each tick it sends SYNC, collects the reports of the configured sensors for up to half a
// tick, steps the controller, and sends the commands. When the run ends (--ticks, SIGINT,
// SIGTERM) the wheels are stopped before the socket closes.
//
// A skeleton: the layouts and the loop are complete, but no board firmware speaks them yet, and
// this machine has no CAN (not even vcan), so it is tested frame by frame (tests/integration/
// real_robot/can_frames_test.cpp), not on a bus.
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "common/robots/footbot/footbot_can_frames.h"
#include "real_robot/runtime/transport.h"

namespace swarmanoid::robot {

class CanTransport final : public Transport {
 public:
  // `interface`: "can0"; `ticks`: how many ticks to run (0 = until SIGINT/SIGTERM).
  CanTransport(std::string interface, std::uint64_t ticks);
  ~CanTransport() override;

  Session Open(const hil::Hello& hello, const Session& wanted, Devices& devices) override;
  bool Sense(std::uint64_t& tick) override;
  void Act(std::uint64_t tick, std::vector<CCI_Controller::StateChange>& changes) override;
  void Abort(const std::string& text) noexcept override;
  void Close() noexcept override;

 private:
  void Write(const hil::can::Frame& frame);
  bool Offer(const hil::can::Frame& frame);

  std::string interface_;
  std::uint64_t ticks_;
  int fd_ = -1;
  Devices* devices_ = nullptr;
  double period_s_ = 0.1;
  std::chrono::steady_clock::time_point start_;
  std::uint64_t tick_ = 0;
  std::size_t expected_frames_ = 0;  // report frames per tick of the configured sensors
  std::uint64_t late_ticks_ = 0;     // ticks whose reports were incomplete
  std::vector<hil::can::Frame> out_;
};

}  // namespace swarmanoid::robot
