#pragma once
// CCI_Sensor: the base of the sensors an ARGoS3 controller asks for by name. In this layer
// each one is filled from the robot's swarmanoid sensor before every control step.
#include <map>
#include <string>

#include <argos3/core/utility/configuration/argos_configuration.h>
#include <argos3/core/utility/configuration/base_configurable_resource.h>

struct lua_State;

namespace argos {

class CCI_Sensor : public CBaseConfigurableResource {
 public:
  using TMap = std::map<std::string, CCI_Sensor*>;

  ~CCI_Sensor() override;
  void Init(TConfigurationNode&) override {}
  void Reset() override {}
  void Destroy() override {}
  virtual void Enable() { m_bEnabled = true; }
  virtual void Disable() { m_bEnabled = false; }
  bool IsEnabled() const { return m_bEnabled; }
  bool IsDisabled() const { return !m_bEnabled; }

  // The Lua binding (the layer's Lua controller, not ARGoS3's lua_State API).
  virtual void CreateLuaState(lua_State*) {}
  virtual void ReadingsToLuaState(lua_State*) {}

 protected:
  bool m_bEnabled = true;
};

}  // namespace argos
