#pragma once
// CCI_Actuator: the base of the actuators an ARGoS3 controller asks for by name. In this
// layer each one writes into the robot's swarmanoid actuator as it is called.
#include <map>
#include <string>

#include <argos3/core/utility/configuration/argos_configuration.h>
#include <argos3/core/utility/configuration/base_configurable_resource.h>

struct lua_State;

namespace argos {

class CCI_Actuator : public CBaseConfigurableResource {
 public:
  using TMap = std::map<std::string, CCI_Actuator*>;

  ~CCI_Actuator() override;
  void Init(TConfigurationNode&) override {}
  void Reset() override {}
  void Destroy() override {}
  virtual void CreateLuaState(lua_State*) {}
};

}  // namespace argos
