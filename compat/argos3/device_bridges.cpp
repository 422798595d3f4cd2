#include "compat/argos3/device_bridges.h"

#include <argos3/plugins/robots/foot-bot/control_interface/ci_footbot_base_ground_sensor.h>
#include <argos3/plugins/robots/foot-bot/control_interface/ci_footbot_gripper_actuator.h>
#include <argos3/plugins/robots/eye-bot/control_interface/ci_eyebot_light_sensor.h>
#include <argos3/plugins/robots/foot-bot/control_interface/ci_footbot_light_sensor.h>
#include <argos3/plugins/robots/generic/control_interface/ci_proximity_sensor.h>
#include <argos3/plugins/robots/foot-bot/control_interface/ci_footbot_motor_ground_sensor.h>
#include <argos3/plugins/robots/foot-bot/control_interface/ci_footbot_proximity_sensor.h>
#include <argos3/plugins/robots/foot-bot/control_interface/ci_footbot_turret_actuator.h>
#include <argos3/plugins/robots/foot-bot/control_interface/ci_footbot_turret_encoder_sensor.h>
#include <argos3/plugins/robots/generic/control_interface/ci_battery_sensor.h>
#include <argos3/plugins/robots/generic/control_interface/ci_colored_blob_omnidirectional_camera_sensor.h>
#include <argos3/plugins/robots/generic/control_interface/ci_differential_steering_actuator.h>
#include <argos3/plugins/robots/generic/control_interface/ci_differential_steering_sensor.h>
#include <argos3/plugins/robots/generic/control_interface/ci_leds_actuator.h>
#include <argos3/plugins/robots/generic/control_interface/ci_positioning_sensor.h>
#include <argos3/plugins/robots/generic/control_interface/ci_quadrotor_position_actuator.h>
#include <argos3/plugins/robots/generic/control_interface/ci_range_and_bearing_actuator.h>
#include <argos3/plugins/robots/generic/control_interface/ci_range_and_bearing_sensor.h>

#include <functional>
#include <limits>
#include <map>

#include "common/control_interface/ci_battery_sensor.h"
#include "common/control_interface/ci_colored_blob_omnidirectional_camera_sensor.h"
#include "common/control_interface/ci_differential_steering_actuator.h"
#include "common/control_interface/ci_differential_steering_sensor.h"
#include "common/robots/eyebot/ci_eyebot_flight_actuator.h"
#include "common/robots/eyebot/ci_eyebot_light_sensor.h"
#include "common/robots/epuck/ci_epuck_proximity_sensor.h"
#include "common/robots/footbot/ci_footbot_base_ground_sensor.h"
#include "common/robots/footbot/ci_footbot_gripper_actuator.h"
#include "common/robots/footbot/ci_footbot_light_sensor.h"
#include "common/robots/footbot/ci_footbot_motor_ground_sensor.h"
#include "common/robots/footbot/ci_footbot_proximity_sensor.h"
#include "common/robots/footbot/ci_footbot_turret_actuator.h"
#include "common/control_interface/ci_leds_actuator.h"
#include "common/control_interface/ci_positioning_sensor.h"
#include "common/control_interface/ci_range_and_bearing_actuator.h"
#include "common/control_interface/ci_range_and_bearing_sensor.h"
#include "compat/argos3/robot_link.h"
#include "simulator/entity.h"

namespace argos::compat {

SensorBridge::~SensorBridge() = default;
ActuatorBridge::~ActuatorBridge() = default;

namespace {

namespace sw = swarmanoid;

constexpr Real kCentimetres = 100.0;  // per metre

CRadians Angle(sw::math::Radians r) { return CRadians(r.Value()); }
CColor ToArgos(const sw::Color& c) { return CColor(c.r, c.g, c.b); }
sw::Color ToSwarmanoid(const CColor& c) { return {c.GetRed(), c.GetGreen(), c.GetBlue()}; }

// --- Sensors -----------------------------------------------------------------------------------

// An ARGoS3 sensor object TArgos filled from the swarmanoid sensor TSwarmanoid.
template <typename TArgos, typename TSwarmanoid>
class BridgedSensor : public TArgos, public SensorBridge {
 public:
  explicit BridgedSensor(const BridgeContext& context) { BridgedSensor::Rebind(context); }
  CCI_Sensor& Sensor() override { return *this; }
  void Rebind(const BridgeContext& context) override {
    source_ = &context.host.GetSensor<TSwarmanoid>(context.name);
    this->m_bEnabled = source_->IsEnabled();
  }
  void Enable() override {
    TArgos::Enable();
    source_->Enable();
  }
  void Disable() override {
    TArgos::Disable();
    source_->Disable();
  }

 protected:
  TSwarmanoid* source_ = nullptr;
};

// Rings of values with their angles (proximity, light).
template <typename TArgos, typename TSwarmanoid>
class RingSensor final : public BridgedSensor<TArgos, TSwarmanoid> {
 public:
  using BridgedSensor<TArgos, TSwarmanoid>::BridgedSensor;
  void Sense() override {
    const auto& in = this->source_->GetReadings();
    this->m_tReadings.resize(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
      this->m_tReadings[i].Value = in[i].value;
      this->m_tReadings[i].Angle = Angle(in[i].angle);
    }
  }
};

// ARGoS3's generic proximity sensor: the values of the robot's own ring, in ARGoS3's order
// (sensor i at (i + 0.5) * 360 / N deg CCW from the front). The foot-bot's ring is laid out so
// already; the e-puck's IR0..IR7 run clockwise from the front-right, so ARGoS3's sensor i is
// IR(7 - i), each within 22.5 deg of ARGoS3's angle for it.
class GenericProximity final : public CCI_ProximitySensor, public SensorBridge {
 public:
  explicit GenericProximity(const BridgeContext& context) { GenericProximity::Rebind(context); }
  CCI_Sensor& Sensor() override { return *this; }
  void Rebind(const BridgeContext& context) override {
    auto& own = context.host.GetSensor<sw::CCI_Sensor>(context.name);
    footbot_ = dynamic_cast<sw::CCI_FootBotProximitySensor*>(&own);
    epuck_ = dynamic_cast<sw::CCI_EPuckProximitySensor*>(&own);
    source_ = &own;
    m_bEnabled = own.IsEnabled();
  }
  void Sense() override {
    if (footbot_) {
      const auto& in = footbot_->GetReadings();
      m_tReadings.resize(in.size());
      for (std::size_t i = 0; i < in.size(); ++i) m_tReadings[i] = in[i].value;
    } else if (epuck_) {
      const auto& in = epuck_->GetReadings();
      m_tReadings.resize(in.size());
      for (std::size_t i = 0; i < in.size(); ++i) m_tReadings[i] = in[in.size() - 1 - i].value;
    }
  }
  void Enable() override {
    CCI_ProximitySensor::Enable();
    source_->Enable();
  }
  void Disable() override {
    CCI_ProximitySensor::Disable();
    source_->Disable();
  }

 private:
  sw::CCI_Sensor* source_ = nullptr;
  sw::CCI_FootBotProximitySensor* footbot_ = nullptr;
  sw::CCI_EPuckProximitySensor* epuck_ = nullptr;
};

// Ground sensors: value, and offset in cm.
template <typename TArgos, typename TSwarmanoid>
class GroundSensor final : public BridgedSensor<TArgos, TSwarmanoid> {
 public:
  using BridgedSensor<TArgos, TSwarmanoid>::BridgedSensor;
  void Sense() override {
    const auto& in = this->source_->GetReadings();
    this->m_tReadings.resize(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
      this->m_tReadings[i].Value = in[i].value;
      this->m_tReadings[i].Offset = CVector2(in[i].offset_m.x() * kCentimetres, in[i].offset_m.y() * kCentimetres);
    }
  }
};

class OmnidirectionalCamera final
    : public BridgedSensor<CCI_ColoredBlobOmnidirectionalCameraSensor, sw::CCI_ColoredBlobOmnidirectionalCameraSensor> {
 public:
  using BridgedSensor::BridgedSensor;
  void Sense() override {
    const auto& in = source_->GetBlobs();
    // The blobs live here; the list points at them (ARGoS3's readings are a list of pointers).
    blobs_.resize(in.size());
    m_sReadings.BlobList.resize(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
      blobs_[i] = SBlob(ToArgos(in[i].color), Angle(in[i].angle), in[i].distance_m * kCentimetres);
      m_sReadings.BlobList[i] = &blobs_[i];
    }
    if (source_->IsEnabled()) ++m_sReadings.Counter;
  }

 private:
  std::vector<SBlob> blobs_;
};

class RangeAndBearingSensor final : public BridgedSensor<CCI_RangeAndBearingSensor, sw::CCI_RangeAndBearingSensor> {
 public:
  RangeAndBearingSensor(const BridgeContext& context, unsigned payload) : BridgedSensor(context), payload_(payload) {}
  void Sense() override {
    const auto& in = source_->GetPackets();
    m_tReadings.resize(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
      SPacket& p = m_tReadings[i];
      p.Range = in[i].range_m * kCentimetres;
      p.HorizontalBearing = Angle(in[i].horizontal_bearing);
      p.VerticalBearing = Angle(in[i].vertical_bearing);
      p.Data = CByteArray(in[i].data.data(), payload_);
    }
  }

 private:
  unsigned payload_;
};

class PositioningSensor final : public BridgedSensor<CCI_PositioningSensor, sw::CCI_PositioningSensor> {
 public:
  using BridgedSensor::BridgedSensor;
  void Sense() override {
    const auto& in = source_->GetReading();
    m_sReading.Position.Set(in.position_m.x(), in.position_m.y(), in.position_m.z());
    m_sReading.Orientation.Set(in.orientation.w(), in.orientation.x(), in.orientation.y(), in.orientation.z());
  }
};

class DifferentialSteeringSensor final
    : public BridgedSensor<CCI_DifferentialSteeringSensor, sw::CCI_DifferentialSteeringSensor> {
 public:
  using BridgedSensor::BridgedSensor;
  void Sense() override {
    const auto& in = source_->GetReading();
    m_sReading.VelocityLeftWheel = in.velocity_left_cm_s;
    m_sReading.VelocityRightWheel = in.velocity_right_cm_s;
    m_sReading.CoveredDistanceLeftWheel = in.distance_left_cm;
    m_sReading.CoveredDistanceRightWheel = in.distance_right_cm;
    m_sReading.WheelAxisLength = in.axle_length_cm;
  }
};

class BatterySensor final : public BridgedSensor<CCI_BatterySensor, sw::CCI_BatterySensor> {
 public:
  using BridgedSensor::BridgedSensor;
  void Sense() override {
    const auto& in = source_->GetReading();
    m_sReading.AvailableCharge = in.available_charge;
    m_sReading.TimeLeft = in.time_left_s < 0 ? std::numeric_limits<Real>::infinity() : in.time_left_s;
  }
};

class TurretEncoder final : public BridgedSensor<CCI_FootBotTurretEncoderSensor, sw::CCI_FootBotTurretEncoderSensor> {
 public:
  using BridgedSensor::BridgedSensor;
  void Sense() override { m_cRotation = Angle(source_->GetRotation()); }
};

// --- Actuators -------------------------------------------------------------------------------

class DifferentialSteering final : public CCI_DifferentialSteeringActuator, public ActuatorBridge {
 public:
  explicit DifferentialSteering(const BridgeContext& c)
      : target_(&c.host.GetActuator<sw::CCI_DifferentialSteeringActuator>(c.name)) {}
  CCI_Actuator& Actuator() override { return *this; }
  void Rebind(const BridgeContext& c) override {
    target_ = &c.host.GetActuator<sw::CCI_DifferentialSteeringActuator>(c.name);
  }
  void SetLinearVelocity(Real left, Real right) override { target_->SetLinearVelocity(left, right); }

 private:
  sw::CCI_DifferentialSteeringActuator* target_;
};

// The robot's LED ring, then (foot-bot) its beacon: ARGoS3's LED 12.
class LEDs final : public CCI_LEDsActuator, public ActuatorBridge {
 public:
  explicit LEDs(const BridgeContext& c)
      : target_(&c.host.GetActuator<sw::CCI_LEDsActuator>(c.name)), link_(c.link), ring_(target_->NumLEDs()) {
    m_tSettings.assign(ring_ + (link_ && link_->HasBeacon() ? 1 : 0), CColor::BLACK);
  }
  CCI_Actuator& Actuator() override { return *this; }
  void Rebind(const BridgeContext& c) override {
    target_ = &c.host.GetActuator<sw::CCI_LEDsActuator>(c.name);
    link_ = c.link;
  }
  void SetSingleColor(UInt32 index, const CColor& color) override {
    CCI_LEDsActuator::SetSingleColor(index, color);
    if (index < ring_)
      target_->SetSingleColor(index, ToSwarmanoid(color));
    else
      link_->SetBeacon(ToSwarmanoid(color));
  }

 private:
  sw::CCI_LEDsActuator* target_;
  CRobotLink* link_;
  std::size_t ring_;
};

class RangeAndBearingActuator final : public CCI_RangeAndBearingActuator, public ActuatorBridge {
 public:
  RangeAndBearingActuator(const BridgeContext& c, unsigned payload)
      : target_(&c.host.GetActuator<sw::CCI_RangeAndBearingActuator>(c.name)) {
    m_cData.Resize(payload, 0);
  }
  CCI_Actuator& Actuator() override { return *this; }
  void Rebind(const BridgeContext& c) override {
    target_ = &c.host.GetActuator<sw::CCI_RangeAndBearingActuator>(c.name);
  }
  void SetData(const CByteArray& data) override {
    CCI_RangeAndBearingActuator::SetData(data);
    Push();
  }
  void SetData(UInt32 index, UInt8 value) override {
    CCI_RangeAndBearingActuator::SetData(index, value);
    Push();
  }
  void ClearData() override {
    CCI_RangeAndBearingActuator::ClearData();
    Push();
  }

 private:
  void Push() {
    sw::RangeAndBearingPayload payload{};
    for (std::size_t i = 0; i < m_cData.Size(); ++i) payload[i] = m_cData[i];
    target_->SetData(payload);
  }
  sw::CCI_RangeAndBearingActuator* target_;
};

// ARGoS3: unlocked at aperture 0, locked at +-90 degrees.
class Gripper final : public CCI_FootBotGripperActuator, public ActuatorBridge {
 public:
  explicit Gripper(const BridgeContext& c) : target_(&c.host.GetActuator<sw::CCI_FootBotGripperActuator>(c.name)) {}
  CCI_Actuator& Actuator() override { return *this; }
  void Rebind(const BridgeContext& c) override {
    target_ = &c.host.GetActuator<sw::CCI_FootBotGripperActuator>(c.name);
  }
  void SetAperture(const CRadians& aperture) override {
    CCI_FootBotGripperActuator::SetAperture(aperture);
    if (aperture.GetAbsoluteValue() > 1e-6)
      target_->Lock();
    else
      target_->Unlock();
  }

 private:
  sw::CCI_FootBotGripperActuator* target_;
};

class Turret final : public CCI_FootBotTurretActuator, public ActuatorBridge {
 public:
  explicit Turret(const BridgeContext& c) : target_(&c.host.GetActuator<sw::CCI_FootBotTurretActuator>(c.name)) {}
  CCI_Actuator& Actuator() override { return *this; }
  void Rebind(const BridgeContext& c) override {
    target_ = &c.host.GetActuator<sw::CCI_FootBotTurretActuator>(c.name);
  }
  void SetRotation(const CRadians& angle) override { target_->SetRotation(sw::math::Radians(angle.GetValue())); }
  void SetRotationSpeed(SInt32 speed) override { target_->SetRotationSpeed(static_cast<double>(speed)); }
  void SetMode(ETurretModes mode) override {
    switch (mode) {
      case MODE_OFF:
      case MODE_PASSIVE: target_->SetPassive(); break;
      case MODE_SPEED_CONTROL: target_->SetRotationSpeed(0.0); break;
      case MODE_POSITION_CONTROL: target_->SetRotation(target_->GetRotation()); break;
    }
  }

 private:
  sw::CCI_FootBotTurretActuator* target_;
};

// ARGoS3's position controller of a flying robot on swarmanoid's eye-bot flight actuator.
// Relative targets are from where the robot is now (the link's robot body).
class QuadRotorPosition final : public CCI_QuadRotorPositionActuator, public ActuatorBridge {
 public:
  explicit QuadRotorPosition(const BridgeContext& c)
      : target_(&c.host.GetActuator<sw::CCI_EyeBotFlightActuator>(c.name)), link_(c.link) {}
  CCI_Actuator& Actuator() override { return *this; }
  void Rebind(const BridgeContext& c) override {
    target_ = &c.host.GetActuator<sw::CCI_EyeBotFlightActuator>(c.name);
    link_ = c.link;
  }
  void SetAbsolutePosition(const CVector3& p) override {
    target_->SetTargetPosition(sw::math::Vector3(p.GetX(), p.GetY(), p.GetZ()));
  }
  void SetRelativePosition(const CVector3& p) override {
    const sw::math::Vector3 here = link_ && link_->Robot() ? link_->Robot()->body.position : sw::math::Vector3::Zero();
    target_->SetTargetPosition(here + sw::math::Vector3(p.GetX(), p.GetY(), p.GetZ()));
  }
  void SetAbsoluteYaw(const CRadians& yaw) override { target_->SetTargetYaw(sw::math::Radians(yaw.GetValue())); }
  void SetRelativeYaw(const CRadians& yaw) override {
    const double here = link_ && link_->Robot() ? link_->Robot()->body.yaw.Value() : 0.0;
    target_->SetTargetYaw(sw::math::Radians(here + yaw.GetValue()));
  }

 private:
  sw::CCI_EyeBotFlightActuator* target_;
  CRobotLink* link_;
};

unsigned Payload(const BridgeContext& c) { return c.link ? c.link->RabDataSize() : 10u; }

using SensorMaker = std::function<std::unique_ptr<SensorBridge>(const BridgeContext&)>;
using ActuatorMaker = std::function<std::unique_ptr<ActuatorBridge>(const BridgeContext&)>;

template <typename T>
SensorMaker MakeSensor() {
  return [](const BridgeContext& c) { return std::unique_ptr<SensorBridge>(new T(c)); };
}
template <typename T>
ActuatorMaker MakeActuator() {
  return [](const BridgeContext& c) { return std::unique_ptr<ActuatorBridge>(new T(c)); };
}

const std::map<std::string, SensorMaker>& Sensors() {
  static const std::map<std::string, SensorMaker> sensors = {
      {"footbot_proximity", MakeSensor<RingSensor<CCI_FootBotProximitySensor, sw::CCI_FootBotProximitySensor>>()},
      {"footbot_light", MakeSensor<RingSensor<CCI_FootBotLightSensor, sw::CCI_FootBotLightSensor>>()},
      {"eyebot_light", MakeSensor<RingSensor<CCI_EyeBotLightSensor, sw::CCI_EyeBotLightSensor>>()},
      {"proximity", MakeSensor<GenericProximity>()},
      {"footbot_motor_ground",
       MakeSensor<GroundSensor<CCI_FootBotMotorGroundSensor, sw::CCI_FootBotMotorGroundSensor>>()},
      {"footbot_base_ground", MakeSensor<GroundSensor<CCI_FootBotBaseGroundSensor, sw::CCI_FootBotBaseGroundSensor>>()},
      {"colored_blob_omnidirectional_camera", MakeSensor<OmnidirectionalCamera>()},
      {"range_and_bearing",
       [](const BridgeContext& c) {
         return std::unique_ptr<SensorBridge>(new RangeAndBearingSensor(c, Payload(c)));
       }},
      {"positioning", MakeSensor<PositioningSensor>()},
      {"differential_steering", MakeSensor<DifferentialSteeringSensor>()},
      {"battery", MakeSensor<BatterySensor>()},
      {"footbot_turret_encoder", MakeSensor<TurretEncoder>()},
  };
  return sensors;
}

const std::map<std::string, ActuatorMaker>& Actuators() {
  static const std::map<std::string, ActuatorMaker> actuators = {
      {"differential_steering", MakeActuator<DifferentialSteering>()},
      {"leds", MakeActuator<LEDs>()},
      {"range_and_bearing",
       [](const BridgeContext& c) {
         return std::unique_ptr<ActuatorBridge>(new RangeAndBearingActuator(c, Payload(c)));
       }},
      {"footbot_gripper", MakeActuator<Gripper>()},
      {"footbot_turret", MakeActuator<Turret>()},
      {"quadrotor_position", MakeActuator<QuadRotorPosition>()},
  };
  return actuators;
}

}  // namespace

std::unique_ptr<SensorBridge> MakeSensorBridge(const BridgeContext& context) {
  auto it = Sensors().find(context.name);
  return it == Sensors().end() ? nullptr : it->second(context);
}

std::unique_ptr<ActuatorBridge> MakeActuatorBridge(const BridgeContext& context) {
  auto it = Actuators().find(context.name);
  return it == Actuators().end() ? nullptr : it->second(context);
}

}  // namespace argos::compat
