#pragma once
// CCI_HandBotState: the hand-bot's sensor snapshot and actuator desires (see ci_robot_state.h),
// over the devices of its table (handbot_devices.h). Copying never allocates (head-camera blobs
// and range-and-bearing packets live in fixed-capacity inline arrays).
#include <cstddef>
#include <cstdint>
#include <optional>

#include "common/behavioral_toolkit/device_traits.h"
#include "common/behavioral_toolkit/robot_state_of.h"
#include "common/robots/handbot/handbot_devices.h"

namespace swarmanoid {

// ---- How the state holds the hand-bot's own devices (device_traits.h) ----

struct HandBotArmsCommand {
  math::Radians head_rotation;                             // radians CCW from the body's front
  math::Radians left_aperture, right_aperture;             // radians, [0, pi/2]
  double left_extension_m = 0.0, right_extension_m = 0.0;  // m, [0, kMaxExtension]
};
struct HandBotRopeCommand {
  CCI_HandBotRopeLauncherActuator::Command command = CCI_HandBotRopeLauncherActuator::Command::kIdle;
  double speed_m_s = 0.0;  // m/s, winding speed (> 0 climbs)
};

template <>
struct SensorTraits<CCI_HandBotGripperProximitySensor> {
  struct Snapshot {
    CCI_HandBotGripperProximitySensor::GripperReadings left{}, right{};
  };
  static std::size_t Read(const CCI_HandBotGripperProximitySensor& sensor, Snapshot& into) {
    into.left = sensor.GetLeftReadings();
    into.right = sensor.GetRightReadings();
    return 0;
  }
};

template <>
struct SensorTraits<CCI_HandBotHeadCameraSensor> : BlobCameraTraits<CCI_HandBotHeadCameraSensor> {};

template <>
struct ActuatorTraits<CCI_HandBotArmsActuator> {
  using Desire = swarmanoid::Desire<HandBotArmsCommand>;
  // Nothing here moves the robot across the floor: untouched joints hold their last command.
  static void Apply(CCI_HandBotArmsActuator& arms, const Desire& desire) {
    if (!desire.set) return;
    arms.SetHeadRotation(desire.value.head_rotation);
    arms.SetArmsAperture(desire.value.left_aperture, desire.value.right_aperture);
    arms.SetArmsExtension(desire.value.left_extension_m, desire.value.right_extension_m);
  }
};

// Each gripper's command, desired on its own.
struct HandBotGrippersDesire {
  swarmanoid::Desire<CCI_HandBotGrippersActuator::Command> side[2];

  void Override(const HandBotGrippersDesire& later) {
    side[0].Override(later.side[0]);
    side[1].Override(later.side[1]);
  }
  void Clear() { side[0].Clear(), side[1].Clear(); }
  bool Any() const { return side[0].Any() || side[1].Any(); }
};

template <>
struct ActuatorTraits<CCI_HandBotGrippersActuator> {
  using Desire = HandBotGrippersDesire;
  static void Apply(CCI_HandBotGrippersActuator& grippers, const Desire& desire) {
    for (int s = 0; s < 2; ++s)
      if (desire.side[s].set) grippers.SetGripper(static_cast<CCI_HandBotGrippersActuator::Side>(s), desire.side[s].value);
  }
};

template <>
struct ActuatorTraits<CCI_HandBotRopeLauncherActuator> {
  using Desire = swarmanoid::Desire<HandBotRopeCommand>;
  static void Apply(CCI_HandBotRopeLauncherActuator& rope, const Desire& desire) {
    if (!desire.set) return;
    using Command = CCI_HandBotRopeLauncherActuator::Command;
    switch (desire.value.command) {
      case Command::kIdle: break;
      case Command::kLaunch: rope.Launch(); break;
      case Command::kWind: rope.Wind(desire.value.speed_m_s); break;
      case Command::kRelease: rope.Release(); break;
    }
  }
};

extern template class RobotStateOf<HandBotDevices>;

class CCI_HandBotState : public RobotStateOf<HandBotDevices> {
 public:
  static constexpr const char* kRobot = HandBotDevices::kRobot;
  static constexpr std::size_t kMaxBlobs = kStateMaxBlobs;
  static constexpr std::size_t kMaxPackets = kStateMaxPackets;

  using Side = CCI_HandBotGrippersActuator::Side;
  using GripperReadings = CCI_HandBotGripperProximitySensor::GripperReadings;
  using GripperCommand = CCI_HandBotGrippersActuator::Command;
  using Blobs = SensorTraits<CCI_HandBotHeadCameraSensor>::Snapshot;
  using Packets = SensorTraits<CCI_RangeAndBearingSensor>::Snapshot;
  using ArmsCommand = HandBotArmsCommand;
  using ArmsReading = CCI_HandBotArmsSensor::Reading;
  using RopeReading = CCI_HandBotRopeLauncherSensor::Reading;
  using RopeCommand = HandBotRopeCommand;

  CCI_HandBotState() = default;
  explicit CCI_HandBotState(CCI_Controller& controller) : RobotStateOf(controller) {}
  CCI_HandBotState(const CCI_HandBotState&) = default;
  CCI_HandBotState& operator=(const CCI_HandBotState&) = default;
  ~CCI_HandBotState() override;

  // Snapshot.
  const GripperReadings& GetGripperProximity(Side side) const {
    const auto& s = Snapshot<Device::kGripperProximity>();
    return side == Side::kLeft ? s.left : s.right;
  }
  const Blobs& GetHeadCameraBlobs() const { return Snapshot<Device::kHeadCamera>(); }  // empty while off
  const ArmsReading& GetArms() const { return Snapshot<Device::kArmsSensor>(); }
  const RopeReading& GetRope() const { return Snapshot<Device::kRopeSensor>(); }
  const Packets& GetRangeAndBearingPackets() const { return Snapshot<Device::kRangeAndBearingSensor>(); }
  const CCI_PositioningSensor::Reading& GetPositioning() const { return Snapshot<Device::kPositioning>(); }
  const CCI_BatterySensor::Reading& GetBatteryReading() const { return Snapshot<Device::kBattery>(); }

  // Desires.
  void SetArms(const ArmsCommand& command) { DesireOf<Device::kArms>().Set(command); }
  void SetGripper(Side side, const GripperCommand& command) {
    DesireOf<Device::kGrippers>().side[static_cast<int>(side)].Set(command);
  }
  void LaunchRope() { DesireOf<Device::kRopeLauncher>().Set({CCI_HandBotRopeLauncherActuator::Command::kLaunch, 0.0}); }
  void WindRope(double speed_m_s) {
    DesireOf<Device::kRopeLauncher>().Set({CCI_HandBotRopeLauncherActuator::Command::kWind, speed_m_s});
  }
  void ReleaseRope() {
    DesireOf<Device::kRopeLauncher>().Set({CCI_HandBotRopeLauncherActuator::Command::kRelease, 0.0});
  }
  void SetLEDColor(std::size_t index, Color color) { DesireOf<Device::kLEDs>().SetSingle(index, color); }
  void SetAllLEDsColor(Color color) { DesireOf<Device::kLEDs>().SetAll(color); }
  std::size_t NumLEDs() const {
    Require(Device::kLEDs);
    return DesireOf<Device::kLEDs>().NumLEDs();
  }
  void EnableHeadCamera(bool on) { SwitchOf<Device::kHeadCamera>().Set(on); }
  void SetRangeAndBearingData(const RangeAndBearingPayload& data) {
    DesireOf<Device::kRangeAndBearingActuator>().SetData(data);
  }
  void SetRangeAndBearingByte(std::size_t index, std::uint8_t value) {
    DesireOf<Device::kRangeAndBearingActuator>().SetByte(index, value);
  }

  std::optional<ArmsCommand> GetDesiredArms() const { return DesireOf<Device::kArms>().Desired(); }
  std::optional<GripperCommand> GetDesiredGripper(Side side) const {
    return DesireOf<Device::kGrippers>().side[static_cast<int>(side)].Desired();
  }
  std::optional<RopeCommand> GetDesiredRope() const { return DesireOf<Device::kRopeLauncher>().Desired(); }
  std::optional<Color> GetDesiredLEDColor(std::size_t index) const {
    const auto& leds = DesireOf<Device::kLEDs>();
    return leds.IsSet(index) ? std::optional(leds.Get(index)) : std::nullopt;
  }
  std::optional<std::uint8_t> GetDesiredRangeAndBearingByte(std::size_t index) const {
    const auto& rab = DesireOf<Device::kRangeAndBearingActuator>();
    if (index >= kRangeAndBearingPayloadSize || !rab.IsSet(index)) return std::nullopt;
    return rab.Get(index);
  }

  void OverrideDesires(const CCI_HandBotState& later) { OverrideDesiresFrom(later); }
};

}  // namespace swarmanoid
