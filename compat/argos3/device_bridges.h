#pragma once
// Bridges between an ARGoS3 controller's devices and its robot's swarmanoid devices, one per
// device the controller's XML configures, found by the device's element name (the same in
// both: footbot_proximity, leds, range_and_bearing...). A sensor bridge copies the swarmanoid
// readings into the ARGoS3 object before each control step, converting units (m to cm where
// ARGoS3 says cm); an actuator bridge passes each ARGoS3 command on as it is made.
#include <memory>
#include <string>

#include <argos3/core/control_interface/ci_actuator.h>
#include <argos3/core/control_interface/ci_sensor.h>

#include "common/configuration/config_node.h"
#include "common/control_interface/ci_controller.h"

namespace argos::compat {

class CRobotLink;

// What a bridge is made from: the swarmanoid controller hosting the ARGoS3 one (its devices
// by name), the device's XML element, the robot link (nullptr when absent).
struct BridgeContext {
  swarmanoid::CCI_Controller& host;
  const std::string& name;
  const swarmanoid::ConfigNode& xml;
  CRobotLink* link;
};

class SensorBridge {
 public:
  virtual ~SensorBridge();
  virtual CCI_Sensor& Sensor() = 0;
  // Before each control step: the swarmanoid readings into the ARGoS3 object.
  virtual void Sense() = 0;
  // Onto the swarmanoid devices of another run of the same robot (CSimulator::Reset).
  virtual void Rebind(const BridgeContext& context) = 0;
};

class ActuatorBridge {
 public:
  virtual ~ActuatorBridge();
  virtual CCI_Actuator& Actuator() = 0;
  // Onto the swarmanoid devices of another run of the same robot (CSimulator::Reset).
  virtual void Rebind(const BridgeContext& context) = 0;
};

// nullptr when the layer has no ARGoS3 interface for that device.
std::unique_ptr<SensorBridge> MakeSensorBridge(const BridgeContext& context);
std::unique_ptr<ActuatorBridge> MakeActuatorBridge(const BridgeContext& context);

}  // namespace argos::compat
