#pragma once
// How a robot state (robot_state_of.h) holds each kind of device, said once per CCI interface:
//
//   SensorTraits<I>    using Snapshot: what ReadState copies out of sensor I, with no heap (a
//                      copy of a state must not allocate: variable-length readings go into
//                      FixedVectors, truncated at capacity);
//                      static std::size_t Read(const I&, Snapshot&): the copy; returns how many
//                      items did not fit
//   ActuatorTraits<I>  using Desire: what behaviors ask of actuator I this tick, with
//                      Override(later), Clear() and Any();
//                      static void Apply(I&, const Desire&): ApplyState's write (called also
//                      when nothing was desired: that is when the wheels stop);
//                      optionally static void Bind(const I&, Desire&): fits the desire to the
//                      device (an LED ring's size), at construction and at every ReadState
//
// The primary SensorTraits serves every sensor whose reading is one fixed-size value, returned
// by GetReading() or GetReadings(). The others are specialized: here for the devices several
// robots share, in common/robots/<robot>/ for a robot's own.
#include <cstddef>
#include <type_traits>
#include <vector>

#include "common/behavioral_toolkit/ci_robot_state.h"
#include "common/behavioral_toolkit/fixed_vector.h"
#include "common/control_interface/ci_colored_blob.h"
#include "common/control_interface/ci_colored_blob_omnidirectional_camera_sensor.h"
#include "common/control_interface/ci_colored_blob_perspective_camera_sensor.h"
#include "common/control_interface/ci_differential_steering_actuator.h"
#include "common/control_interface/ci_leds_actuator.h"
#include "common/control_interface/ci_range_and_bearing_actuator.h"
#include "common/control_interface/ci_range_and_bearing_sensor.h"

namespace swarmanoid {

// Capacities of the variable-length readings a state keeps (items beyond are dropped and
// counted: RobotStateOf::Dropped()).
inline constexpr std::size_t kStateMaxBlobs = 64;            // per camera
inline constexpr std::size_t kStateMaxPackets = 64;          // range-and-bearing, per tick
inline constexpr std::size_t kStateMaxScannerReadings = 32;  // per scanner range, per tick

namespace detail {
template <typename T>
inline constexpr bool kIsStdVector = false;
template <typename T, typename A>
inline constexpr bool kIsStdVector<std::vector<T, A>> = true;
}  // namespace detail

template <typename I>
struct SensorTraits {
  static const auto& Get(const I& sensor) {
    if constexpr (requires { sensor.GetReading(); })
      return sensor.GetReading();
    else
      return sensor.GetReadings();
  }
  using Snapshot = std::remove_cvref_t<decltype(Get(std::declval<const I&>()))>;
  static_assert(!detail::kIsStdVector<Snapshot>,
                "a sensor with variable-length readings needs a SensorTraits specialization (a FixedVector "
                "snapshot): copies of a state must not allocate");
  static std::size_t Read(const I& sensor, Snapshot& into) {
    into = Get(sensor);
    return 0;
  }
};

template <typename I>
struct ActuatorTraits;  // every actuator interface specializes it

// ---- Readings shared by several sensors ----

// A blob camera: its blobs while it is on, none while it is off.
template <typename Camera>
struct BlobCameraTraits {
  using Snapshot = FixedVector<ColoredBlob, kStateMaxBlobs>;
  static std::size_t Read(const Camera& camera, Snapshot& into) {
    if (!camera.IsEnabled()) {
      into.clear();
      return 0;
    }
    return into.assign(camera.GetBlobs());
  }
};

template <>
struct SensorTraits<CCI_ColoredBlobOmnidirectionalCameraSensor>
    : BlobCameraTraits<CCI_ColoredBlobOmnidirectionalCameraSensor> {};
template <>
struct SensorTraits<CCI_ColoredBlobPerspectiveCameraSensor> : BlobCameraTraits<CCI_ColoredBlobPerspectiveCameraSensor> {};

template <>
struct SensorTraits<CCI_RangeAndBearingSensor> {
  using Snapshot = FixedVector<CCI_RangeAndBearingSensor::Packet, kStateMaxPackets>;
  static std::size_t Read(const CCI_RangeAndBearingSensor& sensor, Snapshot& into) {
    return into.assign(sensor.GetPackets());
  }
};

// ---- Actuators shared by several robots ----

struct WheelVelocities {
  double left_cm_s = 0.0;   // cm/s
  double right_cm_s = 0.0;  // cm/s
};

// Wheels nobody drove this tick stop: a robot never keeps moving on a stale command.
template <>
struct ActuatorTraits<CCI_DifferentialSteeringActuator> {
  using Desire = swarmanoid::Desire<WheelVelocities>;
  static void Apply(CCI_DifferentialSteeringActuator& wheels, const Desire& desire) {
    if (desire.set)
      wheels.SetLinearVelocity(desire.value.left_cm_s, desire.value.right_cm_s);
    else
      wheels.SetLinearVelocity(0.0, 0.0);
  }
};

// LEDs keep their colours unless set; the host may size the ring after the state was built.
template <>
struct ActuatorTraits<CCI_LEDsActuator> {
  using Desire = LEDsDesire;
  static void Bind(const CCI_LEDsActuator& leds, Desire& desire) {
    if (leds.NumLEDs() != desire.NumLEDs()) desire.Bind(leds.NumLEDs());
  }
  static void Apply(CCI_LEDsActuator& leds, const Desire& desire) { desire.Apply(leds); }
};

template <>
struct ActuatorTraits<CCI_RangeAndBearingActuator> {
  using Desire = RangeAndBearingDesire;
  static void Apply(CCI_RangeAndBearingActuator& actuator, const Desire& desire) { desire.Apply(actuator); }
};

}  // namespace swarmanoid
