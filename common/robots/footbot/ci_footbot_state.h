#pragma once
// CCI_FootBotState: the foot-bot's sensor snapshot and actuator desires (see ci_robot_state.h).
//
// Built from a controller, it holds the devices that controller configured, found by the rows of
// the foot-bot's device table (footbot_devices.h); asking for any other is an InputError naming
// the device. Copying never allocates: variable-length readings (blobs, packets, scanner
// readings) live in fixed-capacity inline arrays, truncated at capacity (the capacities below; a
// copy is about 9 kB, one memcpy).
#include <cstddef>
#include <cstdint>
#include <optional>

#include "common/behavioral_toolkit/device_traits.h"
#include "common/behavioral_toolkit/fixed_vector.h"
#include "common/behavioral_toolkit/robot_state_of.h"
#include "common/robots/footbot/footbot_devices.h"

namespace swarmanoid {

// ---- How the state holds the foot-bot's own devices (device_traits.h) ----

struct FootBotGripperCommand {
  math::Radians aperture;  // radians, 0 closed, pi/2 open (ignored when lock)
  bool lock = false;       // close on the object in front and hold it
};
struct FootBotTurretCommand {
  CCI_FootBotTurretActuator::Mode mode = CCI_FootBotTurretActuator::Mode::kOff;
  math::Radians rotation;    // position control: radians CCW from the front
  double speed_rad_s = 0.0;  // speed control: rad/s CCW
};
struct FootBotDistanceScannerCommand {
  CCI_FootBotDistanceScannerActuator::Mode mode = CCI_FootBotDistanceScannerActuator::Mode::kOff;
  double rpm = 0.0;     // speed control: revolutions per minute
  math::Radians angle;  // position control: radians CCW from the front
};

template <>
struct SensorTraits<CCI_FootBotDistanceScannerSensor> {
  using Readings = FixedVector<CCI_FootBotDistanceScannerSensor::Reading, kStateMaxScannerReadings>;
  struct Snapshot {
    Readings short_range, long_range;
  };
  static std::size_t Read(const CCI_FootBotDistanceScannerSensor& scanner, Snapshot& into) {
    return into.short_range.assign(scanner.GetShortRangeReadings()) +
           into.long_range.assign(scanner.GetLongRangeReadings());
  }
};

template <>
struct SensorTraits<CCI_FootBotTurretEncoderSensor> {
  using Snapshot = math::Radians;
  static std::size_t Read(const CCI_FootBotTurretEncoderSensor& encoder, Snapshot& into) {
    into = encoder.GetRotation();
    return 0;
  }
};

template <>
struct ActuatorTraits<CCI_FootBotBeaconActuator> {
  using Desire = swarmanoid::Desire<Color>;
  static void Apply(CCI_FootBotBeaconActuator& beacon, const Desire& desire) {
    if (desire.set) beacon.SetColor(desire.value);
  }
};

template <>
struct ActuatorTraits<CCI_FootBotGripperActuator> {
  using Desire = swarmanoid::Desire<FootBotGripperCommand>;
  static void Apply(CCI_FootBotGripperActuator& gripper, const Desire& desire) {
    if (!desire.set) return;
    if (desire.value.lock)
      gripper.Lock();
    else
      gripper.SetAperture(desire.value.aperture);
  }
};

template <>
struct ActuatorTraits<CCI_FootBotTurretActuator> {
  using Desire = swarmanoid::Desire<FootBotTurretCommand>;
  static void Apply(CCI_FootBotTurretActuator& turret, const Desire& desire) {
    if (!desire.set) return;
    switch (desire.value.mode) {
      case CCI_FootBotTurretActuator::Mode::kOff: turret.SetPassive(); break;
      case CCI_FootBotTurretActuator::Mode::kPositionControl: turret.SetRotation(desire.value.rotation); break;
      case CCI_FootBotTurretActuator::Mode::kSpeedControl: turret.SetRotationSpeed(desire.value.speed_rad_s); break;
    }
  }
};

template <>
struct ActuatorTraits<CCI_FootBotDistanceScannerActuator> {
  using Desire = swarmanoid::Desire<FootBotDistanceScannerCommand>;
  static void Apply(CCI_FootBotDistanceScannerActuator& scanner, const Desire& desire) {
    if (!desire.set) return;
    switch (desire.value.mode) {
      case CCI_FootBotDistanceScannerActuator::Mode::kOff: scanner.Disable(); break;
      case CCI_FootBotDistanceScannerActuator::Mode::kSpeedControl: scanner.SetRPM(desire.value.rpm); break;
      case CCI_FootBotDistanceScannerActuator::Mode::kPositionControl: scanner.SetAngle(desire.value.angle); break;
    }
  }
};

extern template class RobotStateOf<FootBotDevices>;

class CCI_FootBotState : public RobotStateOf<FootBotDevices> {
 public:
  static constexpr const char* kRobot = FootBotDevices::kRobot;
  // Capacities of the variable-length readings (items beyond are dropped, counted in Dropped()).
  static constexpr std::size_t kMaxBlobs = kStateMaxBlobs;                      // per camera
  static constexpr std::size_t kMaxPackets = kStateMaxPackets;                  // range-and-bearing, per tick
  static constexpr std::size_t kMaxScannerReadings = kStateMaxScannerReadings;  // per range, per tick

  using ProximityReadings = CCI_FootBotProximitySensor::Readings;
  using MotorGroundReadings = CCI_FootBotMotorGroundSensor::Readings;
  using BaseGroundReadings = CCI_FootBotBaseGroundSensor::Readings;
  using LightReadings = CCI_FootBotLightSensor::Readings;
  using Blobs = SensorTraits<CCI_ColoredBlobOmnidirectionalCameraSensor>::Snapshot;
  using Packets = SensorTraits<CCI_RangeAndBearingSensor>::Snapshot;
  using ScannerReadings = SensorTraits<CCI_FootBotDistanceScannerSensor>::Readings;
  using WheelVelocities = swarmanoid::WheelVelocities;
  using GripperCommand = FootBotGripperCommand;
  using TurretCommand = FootBotTurretCommand;
  using DistanceScannerCommand = FootBotDistanceScannerCommand;

  // A state with no devices (every getter and setter throws), for tests that only copy states.
  CCI_FootBotState() = default;
  // The devices `controller` configured (looked up by their XML names).
  explicit CCI_FootBotState(CCI_Controller& controller) : RobotStateOf(controller) {}
  CCI_FootBotState(const CCI_FootBotState&) = default;
  CCI_FootBotState& operator=(const CCI_FootBotState&) = default;
  ~CCI_FootBotState() override;

  // ---- Sensor snapshot (as of the last ReadState) ----
  const ProximityReadings& GetProximityReadings() const { return Snapshot<Device::kProximity>(); }
  const MotorGroundReadings& GetMotorGroundReadings() const { return Snapshot<Device::kMotorGround>(); }
  const BaseGroundReadings& GetBaseGroundReadings() const { return Snapshot<Device::kBaseGround>(); }
  const LightReadings& GetLightReadings() const { return Snapshot<Device::kLight>(); }
  // Empty while the camera is disabled.
  const Blobs& GetOmnidirectionalCameraBlobs() const { return Snapshot<Device::kOmnidirectionalCamera>(); }
  const Blobs& GetCeilingCameraBlobs() const { return Snapshot<Device::kCeilingCamera>(); }
  const Packets& GetRangeAndBearingPackets() const { return Snapshot<Device::kRangeAndBearingSensor>(); }
  const ScannerReadings& GetDistanceScannerShortRange() const {
    return Snapshot<Device::kDistanceScannerSensor>().short_range;
  }
  const ScannerReadings& GetDistanceScannerLongRange() const {
    return Snapshot<Device::kDistanceScannerSensor>().long_range;
  }
  const CCI_FootBotGripperSensor::Reading& GetGripperReading() const { return Snapshot<Device::kGripperSensor>(); }
  math::Radians GetTurretRotation() const { return Snapshot<Device::kTurretEncoder>(); }
  const CCI_FootBotTurretTorqueSensor::Reading& GetTurretTorqueReading() const {
    return Snapshot<Device::kTurretTorque>();
  }
  const CCI_DifferentialSteeringSensor::Reading& GetWheelsReading() const { return Snapshot<Device::kWheelsSensor>(); }
  const CCI_BatterySensor::Reading& GetBatteryReading() const { return Snapshot<Device::kBattery>(); }
  const CCI_PositioningSensor::Reading& GetPositioningReading() const { return Snapshot<Device::kPositioning>(); }

  // ---- Actuator desires (applied by ApplyState, forgotten by ReadState) ----
  void SetWheelsVelocity(double left_cm_s, double right_cm_s) {
    DesireOf<Device::kWheels>().Set({left_cm_s, right_cm_s});
  }
  void SetLEDColor(std::size_t index, Color color) { DesireOf<Device::kLEDs>().SetSingle(index, color); }
  void SetAllLEDsColor(Color color) { DesireOf<Device::kLEDs>().SetAll(color); }
  std::size_t NumLEDs() const {
    Require(Device::kLEDs);
    return DesireOf<Device::kLEDs>().NumLEDs();
  }
  void SetBeaconColor(Color color) { DesireOf<Device::kBeacon>().Set(color); }
  void SetGripperAperture(math::Radians aperture) { DesireOf<Device::kGripper>().Set({aperture, false}); }
  void OpenGripper() { SetGripperAperture(CCI_FootBotGripperActuator::kOpen); }
  void LockGripper() { DesireOf<Device::kGripper>().Set({CCI_FootBotGripperActuator::kClosed, true}); }
  void SetTurretRotation(math::Radians rotation) {
    DesireOf<Device::kTurret>().Set({CCI_FootBotTurretActuator::Mode::kPositionControl, rotation, 0.0});
  }
  void SetTurretRotationSpeed(double rad_s) {
    DesireOf<Device::kTurret>().Set({CCI_FootBotTurretActuator::Mode::kSpeedControl, math::Radians(0), rad_s});
  }
  void SetTurretPassive() {
    DesireOf<Device::kTurret>().Set({CCI_FootBotTurretActuator::Mode::kOff, math::Radians(0), 0.0});
  }
  void SetRangeAndBearingData(const RangeAndBearingPayload& data) {
    DesireOf<Device::kRangeAndBearingActuator>().SetData(data);
  }
  void SetRangeAndBearingByte(std::size_t index, std::uint8_t value) {
    DesireOf<Device::kRangeAndBearingActuator>().SetByte(index, value);
  }
  void SetDistanceScannerRPM(double rpm) {
    DesireOf<Device::kDistanceScanner>().Set(
        {CCI_FootBotDistanceScannerActuator::Mode::kSpeedControl, rpm, math::Radians(0)});
  }
  void SetDistanceScannerAngle(math::Radians angle) {
    DesireOf<Device::kDistanceScanner>().Set({CCI_FootBotDistanceScannerActuator::Mode::kPositionControl, 0.0, angle});
  }
  void DisableDistanceScanner() {
    DesireOf<Device::kDistanceScanner>().Set({CCI_FootBotDistanceScannerActuator::Mode::kOff, 0.0, math::Radians(0)});
  }
  void EnableOmnidirectionalCamera(bool on) { SwitchOf<Device::kOmnidirectionalCamera>().Set(on); }
  void EnableCeilingCamera(bool on) { SwitchOf<Device::kCeilingCamera>().Set(on); }

  // What was desired this tick (nullopt: not set). Combiners and tests read these.
  std::optional<WheelVelocities> GetDesiredWheels() const { return DesireOf<Device::kWheels>().Desired(); }
  std::optional<Color> GetDesiredLEDColor(std::size_t index) const {
    const auto& leds = DesireOf<Device::kLEDs>();
    return leds.IsSet(index) ? std::optional(leds.Get(index)) : std::nullopt;
  }
  std::optional<Color> GetDesiredBeaconColor() const { return DesireOf<Device::kBeacon>().Desired(); }
  std::optional<GripperCommand> GetDesiredGripper() const { return DesireOf<Device::kGripper>().Desired(); }
  std::optional<TurretCommand> GetDesiredTurret() const { return DesireOf<Device::kTurret>().Desired(); }
  std::optional<std::uint8_t> GetDesiredRangeAndBearingByte(std::size_t index) const {
    const auto& rab = DesireOf<Device::kRangeAndBearingActuator>();
    if (index >= kRangeAndBearingPayloadSize || !rab.IsSet(index)) return std::nullopt;
    return rab.Get(index);
  }
  std::optional<DistanceScannerCommand> GetDesiredDistanceScanner() const {
    return DesireOf<Device::kDistanceScanner>().Desired();
  }

  // Takes every desire `later` set, keeping ours where it set nothing: how a combiner writes a
  // parallel behavior's copy back (the same rule as sequential composition).
  void OverrideDesires(const CCI_FootBotState& later) { OverrideDesiresFrom(later); }
};

}  // namespace swarmanoid
