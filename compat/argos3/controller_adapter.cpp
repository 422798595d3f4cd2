#include "compat/argos3/controller_adapter.h"

#include <tinyxml2.h>

#include "compat/argos3/robot_context.h"
#include "compat/argos3/robot_link.h"
#include "compat/argos3/session.h"
#include "simulator/simulation.h"

#include <argos3/core/utility/math/rng.h>

namespace argos::compat {

ControllerAdapter::ControllerAdapter(const SRegistration& registration) : registration_(registration) {}

// The ARGoS3 controller goes before the bridges it points to; during CSimulator::Reset the
// session keeps them both for the next run's adapter.
ControllerAdapter::~ControllerAdapter() {
  if (CSession* session = Keeper(); session && controller_) {
    session->KeepController(Id(), CSession::SKeptController{std::move(controller_), std::move(sensors_),
                                                            std::move(actuators_), params_});
    return;
  }
  controller_.reset();
  // (the robot link, an actuator, may be gone already)
  if (simulation_) ForgetArgosCategory(simulation_);
}

CSession* ControllerAdapter::Keeper() const {
  CSession* session = simulation_ ? CSession::Find(static_cast<const swarmanoid::sim::Simulation*>(simulation_)) : nullptr;
  return session && session->Keeping() ? session : nullptr;
}

void ControllerAdapter::Init(const swarmanoid::ConfigNode& params) {
  const swarmanoid::ConfigNode& element = ControllerElement();
  if (!params.Valid())
    element.Fail("an ARGoS3 controller takes its parameters from a <params> child, which it lacks (it may be empty: "
                 "<params/>)");
  if (HasActuator("argos3_robot")) link_ = &GetActuator<CRobotLink>("argos3_robot");
  // The random numbers of CRandom's "argos" category come from the experiment's seed.
  if (link_ && link_->Simulation()) {
    simulation_ = link_->Simulation();
    UseArgosCategory(simulation_, link_->Simulation()->Seed());
  }
  if (!simulation_ && !CRandom::ExistsCategory("argos")) UseArgosCategory(nullptr, Random().Seed());

  // CSimulator::Reset: the ARGoS3 controller of the last run, on this run's devices, is reset.
  if (CSession* session = Keeper()) {
    CSession::SKeptController kept;
    if (session->TakeController(Id(), kept)) {
      controller_ = std::move(kept.Controller);
      sensors_ = std::move(kept.Sensors);
      actuators_ = std::move(kept.Actuators);
      params_ = kept.Params;
      std::size_t next_sensor = 0, next_actuator = 0;
      for (const char* section : {"sensors", "actuators"}) {
        const auto devices = element.Child(section);
        if (!devices) continue;
        const bool sensors = std::string(section) == "sensors";
        for (const swarmanoid::ConfigNode& d : devices->Children()) {
          const std::string name = d.Name();
          if (name == "argos3_robot") continue;
          const BridgeContext context{*this, name, d, link_};
          // The same element makes the same bridges, in the same order.
          if (sensors && next_sensor < sensors_.size() && controller_->HasSensor(name))
            sensors_[next_sensor++]->Rebind(context);
          else if (!sensors && next_actuator < actuators_.size() && controller_->HasActuator(name))
            actuators_[next_actuator++]->Rebind(context);
        }
      }
      Reset();
      return;
    }
  }

  // A bridge for each device of the XML that the layer knows; others are the robot's
  // swarmanoid devices that no ARGoS3 interface reaches.
  controller_.reset(static_cast<argos::CCI_Controller*>(registration_.Maker()));
  for (const char* section : {"sensors", "actuators"}) {
    const auto devices = element.Child(section);
    if (!devices) continue;
    for (const swarmanoid::ConfigNode& d : devices->Children()) {
      const std::string name = d.Name();
      if (name == "argos3_robot") continue;
      const BridgeContext context{*this, name, d, link_};
      if (std::string(section) == "sensors") {
        if (auto bridge = MakeSensorBridge(context)) {
          controller_->AddSensor(name, &bridge->Sensor());
          sensors_.push_back(std::move(bridge));
        }
      } else if (auto bridge = MakeActuatorBridge(context)) {
        controller_->AddActuator(name, &bridge->Actuator());
        actuators_.push_back(std::move(bridge));
      }
    }
  }
  controller_->SetId(Id());
  params_ = CConfigurationNode::Of(params.Element(), params.File());
  const CRobotContext context(Id());
  Sense();
  controller_->Init(params_);
}

void ControllerAdapter::Sense() {
  for (auto& s : sensors_) s->Sense();
}

void ControllerAdapter::ControlStep() {
  const CRobotContext context(Id());
  Sense();
  controller_->ControlStep();
}

void ControllerAdapter::Reset() {
  const CRobotContext context(Id());
  for (auto& s : sensors_) s->Sensor().Reset();
  for (auto& a : actuators_) a->Actuator().Reset();
  Sense();
  controller_->Reset();
}

void ControllerAdapter::Destroy() {
  if (!controller_ || Keeper()) return;  // ARGoS3's Reset does not destroy its controllers
  const CRobotContext context(Id());
  controller_->Destroy();
}

}  // namespace argos::compat

