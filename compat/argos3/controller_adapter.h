#pragma once
// The swarmanoid controller that hosts an ARGoS3 controller (registered under the ARGoS3
// label by REGISTER_CONTROLLER): at Init it makes a bridge for each device of the XML, hands
// them to the ARGoS3 controller, and calls its Init with the <params> element; every tick it
// fills the sensor bridges, then calls ControlStep (the actuator bridges pass the commands on
// as they come).
#include <argos3/core/control_interface/ci_controller.h>
#include <argos3/core/utility/plugins/factory.h>

#include <memory>
#include <vector>

#include "common/control_interface/ci_controller.h"
#include "compat/argos3/device_bridges.h"

namespace argos::compat {

class CRobotLink;
class CSession;

class ControllerAdapter final : public swarmanoid::CCI_Controller {
 public:
  explicit ControllerAdapter(const SRegistration& registration);
  ~ControllerAdapter() override;

  void Init(const swarmanoid::ConfigNode& params) override;
  void ControlStep() override;
  void Reset() override;
  void Destroy() override;

  // The ARGoS3 controller itself (loop functions dynamic_cast it to its class).
  argos::CCI_Controller& Controller() const { return *controller_; }
  // The link to the robot (nullptr when the XML had no <argos3_robot>).
  CRobotLink* Link() const { return link_; }

 private:
  void Sense();
  // The session keeping ARGoS3 objects across a CSimulator::Reset (nullptr: none is).
  CSession* Keeper() const;

  SRegistration registration_;
  std::unique_ptr<argos::CCI_Controller> controller_;
  std::vector<std::unique_ptr<SensorBridge>> sensors_;
  std::vector<std::unique_ptr<ActuatorBridge>> actuators_;
  TConfigurationNode params_;  // keeps the document's nodes alive for the controller
  CRobotLink* link_ = nullptr;
  const void* simulation_ = nullptr;  // its robot's simulation (for the "argos" random category)
};

// The loop functions of swarmanoid that host ARGoS3 loop functions (REGISTER_LOOP_FUNCTIONS).
class LoopFunctionsAdapter;

}  // namespace argos::compat
