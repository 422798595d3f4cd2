#pragma once
// LuaController: a controller written in Lua 5.4. Each tick is that of a behavior controller,
//
//   state.ReadState();  step(robot.state);  state.ApplyState();
//
// with the script's step() in place of the root behavior. The robot's kind follows from the
// devices the XML configures (its robot binding, lua_robot.h); each robot has its own Lua state.
//
//   <lua_controller id="lc" script="user/controllers/wander.lua">
//     <actuators> ... </actuators>  <sensors> ... </sensors>
//     <params any="attribute" the="script reads as params.any"/>
//   </lua_controller>
//
// script is resolved against the working directory, then the XML file's folder; on the robot
// (no controller element) <params script="..."> names it instead. See README.md for the API.
#include <memory>
#include <vector>

#include "common/behavioral_toolkit/ci_robot_state.h"
#include "common/control_interface/ci_controller.h"
#include "plugins/controllers/lua/lua_context.h"

namespace swarmanoid::lua {

class LuaController : public CCI_Controller {
 public:
  LuaController();
  ~LuaController() override;

  void Init(const ConfigNode& params) override;
  void ControlStep() override;
  void Reset() override;
  void Destroy() override;
  // The script's fsm{} machines' current states.
  void CurrentStates(std::vector<MachineState>& out) const override;

  static std::vector<ParameterSpec> DeclaredParameters();
  // The kind of robot the configured devices belong to; InputError when they mix kinds.
  const RobotBinding& DetectKind() const;

  Context& GetContext() { return *context_; }
  CCI_RobotState& State() { return *state_; }

 private:
  std::unique_ptr<CCI_RobotState> state_;
  std::unique_ptr<Context> context_;
};

}  // namespace swarmanoid::lua
