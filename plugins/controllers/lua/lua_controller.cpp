#include "plugins/controllers/lua/lua_controller.h"

#include "common/behavioral_toolkit/fsm.h"

#include "plugins/controllers/lua/lua_argos3.h"
#include "plugins/controllers/lua/lua_robot.h"
#include "plugins/controllers/lua/lua_toolkit.h"

namespace swarmanoid::lua {

LuaController::LuaController() = default;
LuaController::~LuaController() {
  // The Lua state first: its objects (behaviors) may point into the robot state.
  context_.reset();
}

std::vector<ParameterSpec> LuaController::DeclaredParameters() {
  return {{"script", "string", "", "",
           "the Lua script (an attribute of the controller element, relative to the working directory, then "
           "to the XML file's folder)"},
          {"api", "string", "swarmanoid", "",
           "the names the script uses: swarmanoid's, or argos3 (ARGoS3's Lua API on top: robot.leds.set_all_colors, "
           "robot.range_and_bearing, ARGoS3's robot.random; the translation of an ARGoS3 file sets it)"}};
}

const RobotBinding& LuaController::DetectKind() const {
  // A robot's own devices (those no other robot's binding lists) say which robot this is; a
  // controller of shared devices only drives the first robot of the list (the foot-bot).
  const auto& bindings = RobotBindings();
  if (bindings.empty()) throw LogicError("the Lua host has no robot bindings");
  const RobotBinding* found = nullptr;
  std::string found_device;
  for (const RobotBinding& b : bindings) {
    for (const std::string& device : b.devices) {
      bool shared = false;
      for (const RobotBinding& other : bindings)
        if (&other != &b)
          for (const std::string& d : other.devices) shared = shared || d == device;
      if (shared || !(HasSensor(device) || HasActuator(device))) continue;
      if (found && found != &b)
        throw InputError("robot " + Id() + ": the controller configures " + found->type + " (" + found_device +
                         ") and " + b.type + " (" + device + ") devices; a Lua controller drives one kind of robot");
      found = &b;
      found_device = device;
    }
  }
  return found ? *found : bindings.front();
}

void LuaController::Init(const ConfigNode& params) {
  // Where the script is named: the controller element, or (on the robot) <params script>.
  const ConfigNode& element = ControllerElement();
  ConfigNode where;
  if (element.Valid() && element.Has("script"))
    where = element;
  else if (params.Valid() && params.Has("script"))
    where = params;
  if (!where.Valid()) {
    const std::string message = "a Lua controller needs its script: script=\"path/to/controller.lua\"";
    if (element.Valid()) element.Fail(message);
    throw InputError("robot " + Id() + ": " + message);
  }
  std::string path;
  try {
    path = ResolveScript(where.GetText("script"), where.File());
  } catch (const ConfigError&) {
    throw;
  } catch (const InputError& e) {
    where.Fail(e.what(), "script");
  }

  bool argos3 = false;
  if (element.Valid() && element.Has("api")) {
    const std::string api = element.GetText("api");
    if (api != "swarmanoid" && api != "argos3")
      element.Fail("expected api=\"swarmanoid\" or api=\"argos3\", found \"" + api + "\"", "api");
    argos3 = api == "argos3";
  }

  const RobotBinding& kind = DetectKind();
  state_ = kind.make_state(*this);
  context_ = std::make_unique<Context>(kind, Id());
  context_->SetCurrent(state_.get());
  context_->Run(
      [&] {
        InstallRobot(*context_);
        InstallToolkit(*context_, params, HasPlugins() ? &Plugins() : nullptr);
      },
      "set-up");
  if (argos3) InstallArgos3Api(*context_);
  context_->RunFile(path);
  context_->CallIfDefined("init", 0);
  // Devices are ready in init(): what it asked for (a camera enabled, LEDs) reaches the
  // actuators now, before the first tick senses, not at the first step's ReadState, which
  // starts every tick's desires afresh.
  state_->ApplyState();
}

void LuaController::ControlStep() {
  if (!context_) [[unlikely]]
    throw LogicError("Lua controller stepped before Init");
  state_->ReadState();
  context_->NextGeneration();
  context_->CallStep();
  state_->ApplyState();
}

void LuaController::Reset() {
  // A script stopped at a limit is not called again (the run failed with its message).
  if (context_ && !context_->Stopped()) context_->CallIfDefined("reset", 0);
}

void LuaController::Destroy() {
  if (context_ && !context_->Stopped()) context_->CallIfDefined("destroy", 0);
}

void LuaController::CurrentStates(std::vector<MachineState>& out) const {
  if (!context_) return;
  for (const FSM* machine : context_->Machines()) out.push_back({machine->Name(), machine->GetStateName()});
}

}  // namespace swarmanoid::lua
