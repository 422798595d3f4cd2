#pragma once
// CCI_EyeBotState: the eye-bot's sensor snapshot and actuator desires (see ci_robot_state.h),
// over the devices of its table (eyebot_devices.h). Copying never allocates (blobs, scanner
// readings and packets live in inline arrays).
#include <cstddef>
#include <cstdint>
#include <optional>

#include "common/behavioral_toolkit/device_traits.h"
#include "common/behavioral_toolkit/fixed_vector.h"
#include "common/behavioral_toolkit/robot_state_of.h"
#include "common/robots/eyebot/eyebot_devices.h"

namespace swarmanoid {

// ---- How the state holds the eye-bot's own devices (device_traits.h) ----

struct EyeBotFlightTarget {
  math::Vector3 position_m = math::Vector3::Zero();    // metres, arena frame
  math::Radians yaw;                                   // radians CCW from the arena's x axis
  bool velocity_mode = false;                          // fly at velocity_m_s instead
  math::Vector3 velocity_m_s = math::Vector3::Zero();  // m/s, arena frame
};
struct EyeBotScannerCommand {
  bool on = false;
  double rpm = 60.0;  // rotations per minute
};
struct EyeBotPanTilt {
  math::Radians pan;   // about the vertical axis, CCW
  math::Radians tilt;  // from straight down
};

template <>
struct SensorTraits<CCI_EyeBotAltitudeSensor> {
  using Snapshot = double;  // m
  static std::size_t Read(const CCI_EyeBotAltitudeSensor& sensor, Snapshot& into) {
    into = sensor.GetAltitude();
    return 0;
  }
};

template <>
struct SensorTraits<CCI_EyeBotCeilingAttachmentSensor> {
  using Snapshot = bool;
  static std::size_t Read(const CCI_EyeBotCeilingAttachmentSensor& sensor, Snapshot& into) {
    into = sensor.IsAttached();
    return 0;
  }
};

// The camera's blobs (none while it is off) and where it points.
template <>
struct SensorTraits<CCI_EyeBotPanTiltCameraSensor> {
  struct Snapshot {
    BlobCameraTraits<CCI_EyeBotPanTiltCameraSensor>::Snapshot blobs;
    EyeBotPanTilt pan_tilt;
  };
  static std::size_t Read(const CCI_EyeBotPanTiltCameraSensor& camera, Snapshot& into) {
    into.pan_tilt = {camera.GetPan(), camera.GetTilt()};
    return BlobCameraTraits<CCI_EyeBotPanTiltCameraSensor>::Read(camera, into.blobs);
  }
};

template <>
struct SensorTraits<CCI_EyeBotDistanceScannerSensor> {
  using Snapshot = FixedVector<CCI_EyeBotDistanceScannerSensor::Reading, kStateMaxScannerReadings>;
  static std::size_t Read(const CCI_EyeBotDistanceScannerSensor& scanner, Snapshot& into) {
    return into.assign(scanner.GetReadings());
  }
};

// An eye-bot nobody steers keeps its last flight target: it hovers where it was sent.
template <>
struct ActuatorTraits<CCI_EyeBotFlightActuator> {
  using Desire = swarmanoid::Desire<EyeBotFlightTarget>;
  static void Apply(CCI_EyeBotFlightActuator& flight, const Desire& desire) {
    if (!desire.set) return;
    if (desire.value.velocity_mode)
      flight.SetTargetVelocity(desire.value.velocity_m_s);
    else
      flight.SetTargetPosition(desire.value.position_m);
    flight.SetTargetYaw(desire.value.yaw);
  }
};

template <>
struct ActuatorTraits<CCI_EyeBotCeilingAttachmentActuator> {
  using Desire = swarmanoid::Desire<bool>;
  static void Apply(CCI_EyeBotCeilingAttachmentActuator& ceiling, const Desire& desire) {
    if (!desire.set) return;
    if (desire.value)
      ceiling.Attach();
    else
      ceiling.Detach();
  }
};

template <>
struct ActuatorTraits<CCI_EyeBotPanTiltCameraActuator> {
  using Desire = swarmanoid::Desire<EyeBotPanTilt>;
  static void Apply(CCI_EyeBotPanTiltCameraActuator& camera, const Desire& desire) {
    if (!desire.set) return;
    camera.SetPan(desire.value.pan);
    camera.SetTilt(desire.value.tilt);
  }
};

template <>
struct ActuatorTraits<CCI_EyeBotRGBLightActuator> {
  using Desire = swarmanoid::Desire<Color>;
  static void Apply(CCI_EyeBotRGBLightActuator& light, const Desire& desire) {
    if (desire.set) light.SetColor(desire.value);
  }
};

template <>
struct ActuatorTraits<CCI_EyeBotDistanceScannerActuator> {
  using Desire = swarmanoid::Desire<EyeBotScannerCommand>;
  static void Apply(CCI_EyeBotDistanceScannerActuator& scanner, const Desire& desire) {
    if (!desire.set) return;
    if (desire.value.on)
      scanner.Enable();
    else
      scanner.Disable();
    scanner.SetRPM(desire.value.rpm);
  }
};

extern template class RobotStateOf<EyeBotDevices>;

class CCI_EyeBotState : public RobotStateOf<EyeBotDevices> {
 public:
  static constexpr const char* kRobot = EyeBotDevices::kRobot;
  static constexpr std::size_t kMaxBlobs = kStateMaxBlobs;
  static constexpr std::size_t kMaxPackets = kStateMaxPackets;
  static constexpr std::size_t kMaxScannerReadings = kStateMaxScannerReadings;

  using Blobs = BlobCameraTraits<CCI_EyeBotPanTiltCameraSensor>::Snapshot;
  using Packets = SensorTraits<CCI_RangeAndBearingSensor>::Snapshot;
  using ScannerReadings = SensorTraits<CCI_EyeBotDistanceScannerSensor>::Snapshot;
  using FlightTarget = EyeBotFlightTarget;
  using ScannerCommand = EyeBotScannerCommand;
  using PanTilt = EyeBotPanTilt;

  CCI_EyeBotState() = default;
  explicit CCI_EyeBotState(CCI_Controller& controller) : RobotStateOf(controller) {}
  CCI_EyeBotState(const CCI_EyeBotState&) = default;
  CCI_EyeBotState& operator=(const CCI_EyeBotState&) = default;
  ~CCI_EyeBotState() override;

  // Snapshot.
  const CCI_EyeBotAttitudeSensor::Reading& GetAttitude() const { return Snapshot<Device::kAttitude>(); }
  double GetAltitude() const { return Snapshot<Device::kAltitude>(); }  // metres
  bool IsAttachedToCeiling() const { return Snapshot<Device::kCeilingAttachmentSensor>(); }
  // Empty while the camera is off.
  const Blobs& GetCameraBlobs() const { return Snapshot<Device::kPanTiltCameraSensor>().blobs; }
  PanTilt GetCameraPanTilt() const { return Snapshot<Device::kPanTiltCameraSensor>().pan_tilt; }
  const ScannerReadings& GetDistanceScannerReadings() const { return Snapshot<Device::kDistanceScanner>(); }
  const Packets& GetRangeAndBearingPackets() const { return Snapshot<Device::kRangeAndBearingSensor>(); }
  const CCI_PositioningSensor::Reading& GetPositioning() const { return Snapshot<Device::kPositioning>(); }
  const CCI_BatterySensor::Reading& GetBatteryReading() const { return Snapshot<Device::kBattery>(); }

  // Desires.
  void SetFlightTarget(const FlightTarget& target) { DesireOf<Device::kFlight>().Set(target); }
  void SetFlightVelocity(const math::Vector3& velocity_m_s, math::Radians yaw) {
    FlightTarget target;
    target.yaw = yaw;
    target.velocity_mode = true;
    target.velocity_m_s = velocity_m_s;
    DesireOf<Device::kFlight>().Set(target);
  }
  void SetDistanceScanner(const ScannerCommand& command) { DesireOf<Device::kDistanceScannerActuator>().Set(command); }
  void AttachToCeiling(bool attach) { DesireOf<Device::kCeilingAttachment>().Set(attach); }
  void SetCameraPanTilt(const PanTilt& pan_tilt) { DesireOf<Device::kPanTiltCamera>().Set(pan_tilt); }
  void EnableCamera(bool on) { SwitchOf<Device::kPanTiltCameraSensor>().Set(on); }
  void SetLightColor(Color color) { DesireOf<Device::kRGBLight>().Set(color); }
  void SetRangeAndBearingData(const RangeAndBearingPayload& data) {
    DesireOf<Device::kRangeAndBearingActuator>().SetData(data);
  }
  void SetRangeAndBearingByte(std::size_t index, std::uint8_t value) {
    DesireOf<Device::kRangeAndBearingActuator>().SetByte(index, value);
  }

  std::optional<FlightTarget> GetDesiredFlightTarget() const { return DesireOf<Device::kFlight>().Desired(); }
  std::optional<bool> GetDesiredCeilingAttachment() const { return DesireOf<Device::kCeilingAttachment>().Desired(); }
  std::optional<PanTilt> GetDesiredCameraPanTilt() const { return DesireOf<Device::kPanTiltCamera>().Desired(); }
  std::optional<Color> GetDesiredLightColor() const { return DesireOf<Device::kRGBLight>().Desired(); }
  std::optional<ScannerCommand> GetDesiredDistanceScanner() const {
    return DesireOf<Device::kDistanceScannerActuator>().Desired();
  }

  void OverrideDesires(const CCI_EyeBotState& later) { OverrideDesiresFrom(later); }
};

}  // namespace swarmanoid
