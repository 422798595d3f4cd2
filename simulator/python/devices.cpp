#include "simulator/python/devices.h"

#include <algorithm>
#include <cmath>

#include "common/control_interface/ci_battery_sensor.h"
#include "common/control_interface/ci_differential_steering_actuator.h"
#include "common/control_interface/ci_differential_steering_sensor.h"
#include "common/robots/footbot/ci_footbot_base_ground_sensor.h"
#include "common/robots/footbot/ci_footbot_light_sensor.h"
#include "common/robots/footbot/ci_footbot_motor_ground_sensor.h"
#include "common/robots/footbot/ci_footbot_proximity_sensor.h"
#include "common/control_interface/ci_leds_actuator.h"
#include "common/control_interface/ci_positioning_sensor.h"

namespace swarmanoid::python {
namespace {

template <typename T>
const T* As(const CCI_Sensor& s) {
  return dynamic_cast<const T*>(&s);
}

std::vector<std::string> Numbered(const char* prefix, std::size_t n) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(std::string(prefix) + std::to_string(i));
  return out;
}

template <typename T>
void WriteValues(const CCI_Sensor& s, double* out) {
  const auto& readings = static_cast<const T&>(s).GetReadings();
  for (std::size_t i = 0; i < readings.size(); ++i) out[i] = readings[i].value;
}

std::uint8_t Channel(double v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L)); }

}  // namespace

FlatSensor FlatFormOf(const CCI_Sensor& s) {
  if (As<CCI_FootBotProximitySensor>(s))
    return {Numbered("proximity", CCI_FootBotProximitySensor::kNumSensors), &WriteValues<CCI_FootBotProximitySensor>};
  if (As<CCI_FootBotLightSensor>(s))
    return {Numbered("light", CCI_FootBotLightSensor::kNumSensors), &WriteValues<CCI_FootBotLightSensor>};
  if (As<CCI_FootBotMotorGroundSensor>(s))
    return {Numbered("motor_ground", CCI_FootBotMotorGroundSensor::kNumSensors),
            &WriteValues<CCI_FootBotMotorGroundSensor>};
  if (As<CCI_FootBotBaseGroundSensor>(s))
    return {Numbered("base_ground", CCI_FootBotBaseGroundSensor::kNumSensors),
            &WriteValues<CCI_FootBotBaseGroundSensor>};
  if (As<CCI_PositioningSensor>(s))
    return {{"x", "y", "z", "yaw"}, [](const CCI_Sensor& sensor, double* out) {
              const auto& r = static_cast<const CCI_PositioningSensor&>(sensor).GetReading();
              out[0] = r.position_m.x();
              out[1] = r.position_m.y();
              out[2] = r.position_m.z();
              // Yaw of the quaternion (rotation about z), as the body's yaw.
              const auto& q = r.orientation;
              out[3] = std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
            }};
  if (As<CCI_DifferentialSteeringSensor>(s))
    return {{"velocity_left", "velocity_right", "distance_left", "distance_right", "axle_length"},
            [](const CCI_Sensor& sensor, double* out) {
              const auto& r = static_cast<const CCI_DifferentialSteeringSensor&>(sensor).GetReading();
              out[0] = r.velocity_left_cm_s;
              out[1] = r.velocity_right_cm_s;
              out[2] = r.distance_left_cm;
              out[3] = r.distance_right_cm;
              out[4] = r.axle_length_cm;
            }};
  if (As<CCI_BatterySensor>(s))
    return {{"available_charge", "time_left"}, [](const CCI_Sensor& sensor, double* out) {
              const auto& r = static_cast<const CCI_BatterySensor&>(sensor).GetReading();
              out[0] = r.available_charge;
              out[1] = r.time_left_s;
            }};
  return {};
}

ActionColumns ActionColumnsOf(const CCI_Actuator& a) {
  if (dynamic_cast<const CCI_DifferentialSteeringActuator*>(&a))
    return {{"left", "right"}, [](CCI_Actuator& actuator, const double* row) {
              static_cast<CCI_DifferentialSteeringActuator&>(actuator).SetLinearVelocity(row[0], row[1]);
            }};
  if (dynamic_cast<const CCI_LEDsActuator*>(&a))
    return {{"r", "g", "b"}, [](CCI_Actuator& actuator, const double* row) {
              static_cast<CCI_LEDsActuator&>(actuator).SetAllColors(Color{Channel(row[0]), Channel(row[1]), Channel(row[2])});
            }};
  return {};
}

}  // namespace swarmanoid::python
