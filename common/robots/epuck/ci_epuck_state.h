#pragma once
// CCI_EPuckState: the e-puck's sensor snapshot and actuator desires (see ci_robot_state.h), over
// the devices of its table (epuck_devices.h). Copying never allocates (camera blobs and
// range-and-bearing packets live in fixed-capacity inline arrays).
#include <cstddef>
#include <cstdint>
#include <optional>

#include "common/behavioral_toolkit/device_traits.h"
#include "common/behavioral_toolkit/robot_state_of.h"
#include "common/robots/epuck/epuck_devices.h"

namespace swarmanoid {

// Every e-puck device reads with the shared traits (device_traits.h): its own sensors' readings
// are fixed-size arrays.
extern template class RobotStateOf<EPuckDevices>;

class CCI_EPuckState : public RobotStateOf<EPuckDevices> {
 public:
  static constexpr const char* kRobot = EPuckDevices::kRobot;
  static constexpr std::size_t kMaxBlobs = kStateMaxBlobs;
  static constexpr std::size_t kMaxPackets = kStateMaxPackets;

  using ProximityReadings = CCI_EPuckProximitySensor::Readings;
  using GroundReadings = CCI_EPuckGroundSensor::Readings;
  using Blobs = SensorTraits<CCI_ColoredBlobOmnidirectionalCameraSensor>::Snapshot;
  using Packets = SensorTraits<CCI_RangeAndBearingSensor>::Snapshot;
  using WheelVelocities = swarmanoid::WheelVelocities;

  CCI_EPuckState() = default;
  explicit CCI_EPuckState(CCI_Controller& controller) : RobotStateOf(controller) {}
  CCI_EPuckState(const CCI_EPuckState&) = default;
  CCI_EPuckState& operator=(const CCI_EPuckState&) = default;
  ~CCI_EPuckState() override;

  // ---- Sensor snapshot (as of the last ReadState) ----
  const ProximityReadings& GetProximityReadings() const { return Snapshot<Device::kProximity>(); }
  const GroundReadings& GetGroundReadings() const { return Snapshot<Device::kGround>(); }
  // Empty while the camera is off.
  const Blobs& GetOmnidirectionalCameraBlobs() const { return Snapshot<Device::kOmnidirectionalCamera>(); }
  const Packets& GetRangeAndBearingPackets() const { return Snapshot<Device::kRangeAndBearingSensor>(); }
  const CCI_DifferentialSteeringSensor::Reading& GetWheelsReading() const { return Snapshot<Device::kWheelsSensor>(); }
  const CCI_PositioningSensor::Reading& GetPositioningReading() const { return Snapshot<Device::kPositioning>(); }
  const CCI_BatterySensor::Reading& GetBatteryReading() const { return Snapshot<Device::kBattery>(); }

  // ---- Actuator desires (applied by ApplyState, forgotten by ReadState) ----
  void SetWheelsVelocity(double left_cm_s, double right_cm_s) {
    DesireOf<Device::kWheels>().Set({left_cm_s, right_cm_s});
  }
  // LEDs 0-7: the ring, LED i at -i * 45 degrees (clockwise from the front, as the proximity
  // sensors); LED 8: the body LED.
  void SetLEDColor(std::size_t index, Color color) { DesireOf<Device::kLEDs>().SetSingle(index, color); }
  void SetAllLEDsColor(Color color) { DesireOf<Device::kLEDs>().SetAll(color); }
  std::size_t NumLEDs() const {
    Require(Device::kLEDs);
    return DesireOf<Device::kLEDs>().NumLEDs();
  }
  void SetRangeAndBearingData(const RangeAndBearingPayload& data) {
    DesireOf<Device::kRangeAndBearingActuator>().SetData(data);
  }
  void SetRangeAndBearingByte(std::size_t index, std::uint8_t value) {
    DesireOf<Device::kRangeAndBearingActuator>().SetByte(index, value);
  }
  void EnableOmnidirectionalCamera(bool on) { SwitchOf<Device::kOmnidirectionalCamera>().Set(on); }

  // What was desired this tick (nullopt: not set).
  std::optional<WheelVelocities> GetDesiredWheels() const { return DesireOf<Device::kWheels>().Desired(); }
  std::optional<Color> GetDesiredLEDColor(std::size_t index) const {
    const auto& leds = DesireOf<Device::kLEDs>();
    return leds.IsSet(index) ? std::optional(leds.Get(index)) : std::nullopt;
  }
  std::optional<std::uint8_t> GetDesiredRangeAndBearingByte(std::size_t index) const {
    const auto& rab = DesireOf<Device::kRangeAndBearingActuator>();
    if (index >= kRangeAndBearingPayloadSize || !rab.IsSet(index)) return std::nullopt;
    return rab.Get(index);
  }

  void OverrideDesires(const CCI_EPuckState& later) { OverrideDesiresFrom(later); }
};

}  // namespace swarmanoid
