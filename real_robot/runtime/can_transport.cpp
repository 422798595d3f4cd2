#include "real_robot/runtime/can_transport.h"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <thread>

#include "common/robots/footbot/footbot_hil.h"
#include "common/logging/log.h"

namespace swarmanoid::robot {

using namespace swarmanoid::hil;

namespace {

std::atomic<bool> stop_requested{false};
extern "C" void OnStopSignal(int) { stop_requested = true; }

}  // namespace

CanTransport::CanTransport(std::string interface, std::uint64_t ticks)
    : interface_(std::move(interface)), ticks_(ticks) {}

CanTransport::~CanTransport() { Close(); }

Session CanTransport::Open(const Hello&, const Session& wanted, Devices& devices) {
  devices_ = &devices;
  // Which report frames a tick brings: only the configured sensors' micro-controllers answer.
  for (const auto& s : devices.sensors) {
    switch (s.codec->code) {
      case HilCodec<CCI_FootBotProximitySensor>::kCode: expected_frames_ += can::kProximityFrames; break;
      case HilCodec<CCI_FootBotLightSensor>::kCode: expected_frames_ += can::kLightFrames; break;
      case HilCodec<CCI_FootBotMotorGroundSensor>::kCode: expected_frames_ += can::kMotorGroundFrames; break;
      case HilCodec<CCI_DifferentialSteeringSensor>::kCode:
      case HilCodec<CCI_BatterySensor>::kCode: expected_frames_ += 1; break;
      default:
        throw HilError("the sensor <" + s.name + "> has no CAN layout (it is not on the board's bus; see "
                       "docs/real-robot.md)");
    }
  }
  for (const auto& a : devices.actuators) {
    const auto code = a.codec->code;
    if (code != HilCodec<CCI_DifferentialSteeringActuator>::kCode && code != HilCodec<CCI_LEDsActuator>::kCode && code != HilCodec<CCI_FootBotBeaconActuator>::kCode)
      throw HilError("the actuator <" + a.name + "> has no CAN layout (see docs/real-robot.md)");
    // The foot-bot's ring: 12 LEDs (the simulator sizes it from the entity; here it is the board).
    if (code == HilCodec<CCI_LEDsActuator>::kCode) static_cast<CCI_LEDsActuator*>(a.device)->Resize(12);
  }

  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0)
    throw HilError("cannot open a SocketCAN socket: " + std::string(std::strerror(errno)) +
                   " (does this kernel have CAN_RAW? on the board: modprobe can_raw)");
  const unsigned index = if_nametoindex(interface_.c_str());
  if (index == 0)
    throw HilError("no CAN interface '" + interface_ + "': " + std::strerror(errno) +
                   " (ip link set " + interface_ + " up type can bitrate 1000000)");
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0)
    throw HilError("cannot bind to CAN interface '" + interface_ + "': " + std::strerror(errno));

  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  period_s_ = 1.0 / wanted.ticks_per_second;
  start_ = std::chrono::steady_clock::now();
  Session session = wanted;
  tick_ = session.tick;
  return session;
}

bool CanTransport::Offer(const can::Frame& frame) {
  for (const auto& s : devices_->sensors) {
    switch (s.codec->code) {
      case HilCodec<CCI_FootBotProximitySensor>::kCode:
        if (can::Decode(frame, static_cast<OpenSensor<CCI_FootBotProximitySensor>&>(*s.device))) return true;
        break;
      case HilCodec<CCI_FootBotLightSensor>::kCode:
        if (can::Decode(frame, static_cast<OpenSensor<CCI_FootBotLightSensor>&>(*s.device))) return true;
        break;
      case HilCodec<CCI_FootBotMotorGroundSensor>::kCode:
        if (can::Decode(frame, static_cast<OpenSensor<CCI_FootBotMotorGroundSensor>&>(*s.device))) return true;
        break;
      case HilCodec<CCI_DifferentialSteeringSensor>::kCode:
        if (can::Decode(frame, static_cast<OpenSensor<CCI_DifferentialSteeringSensor>&>(*s.device))) return true;
        break;
      case HilCodec<CCI_BatterySensor>::kCode:
        if (can::Decode(frame, static_cast<OpenSensor<CCI_BatterySensor>&>(*s.device))) return true;
        break;
      default: break;
    }
  }
  return false;
}

bool CanTransport::Sense(std::uint64_t& tick) {
  if (stop_requested || (ticks_ != 0 && tick_ >= ticks_)) return false;
  // The configured rate: tick k starts k periods after the start, whatever the last one took.
  const auto due = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>(period_s_ * static_cast<double>(tick_)));
  std::this_thread::sleep_until(due);
  ++tick_;
  Write(can::EncodeSync(static_cast<std::uint32_t>(tick_)));

  // Collect the reports for up to half a period; missing ones keep their last readings.
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(0.5 * period_s_));
  std::size_t received = 0;
  while (received < expected_frames_ && !stop_requested) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
    can_frame raw{};
    if (::read(fd_, &raw, sizeof raw) != static_cast<ssize_t>(sizeof raw)) continue;
    if (raw.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG)) continue;  // not ours
    can::Frame frame;
    frame.id = raw.can_id & CAN_SFF_MASK;
    frame.dlc = raw.can_dlc;
    std::memcpy(frame.data.data(), raw.data, std::min<std::size_t>(raw.can_dlc, 8));
    if (Offer(frame)) ++received;
  }
  if (received < expected_frames_ && (late_ticks_++ % 100) == 0)
    LogWarning() << "can: tick " << tick_ << ": " << received << " of " << expected_frames_
                 << " sensor reports arrived in time (" << late_ticks_ << " incomplete ticks so far)";
  tick = tick_;
  return true;
}

void CanTransport::Act(std::uint64_t, std::vector<CCI_Controller::StateChange>& changes) {
  changes.clear();  // no one to report FSM changes to on the bus
  out_.clear();
  for (const auto& a : devices_->actuators) {
    switch (a.codec->code) {
      case HilCodec<CCI_DifferentialSteeringActuator>::kCode:
        out_.push_back(can::EncodeWheels(static_cast<const CCI_DifferentialSteeringActuator&>(*a.device)));
        break;
      case HilCodec<CCI_LEDsActuator>::kCode: can::EncodeLEDs(static_cast<const CCI_LEDsActuator&>(*a.device), out_); break;
      case HilCodec<CCI_FootBotBeaconActuator>::kCode:
        out_.push_back(can::EncodeBeacon(static_cast<const CCI_FootBotBeaconActuator&>(*a.device)));
        break;
      default: break;
    }
  }
  for (const auto& f : out_) Write(f);
}

void CanTransport::Write(const can::Frame& frame) {
  can_frame raw{};
  raw.can_id = frame.id;
  raw.can_dlc = frame.dlc;
  std::memcpy(raw.data, frame.data.data(), frame.dlc);
  if (::write(fd_, &raw, sizeof raw) != static_cast<ssize_t>(sizeof raw))
    throw HilError("cannot write to CAN interface '" + interface_ + "': " + std::strerror(errno));
}

void CanTransport::Abort(const std::string&) noexcept { Close(); }

void CanTransport::Close() noexcept {
  if (fd_ < 0) return;
  // Stop the wheels whatever happened: a controller that dies must not leave the robot driving.
  try {
    CCI_DifferentialSteeringActuator stop;
    Write(can::EncodeWheels(stop));
  } catch (...) {
  }
  ::close(fd_);
  fd_ = -1;
}

}  // namespace swarmanoid::robot
