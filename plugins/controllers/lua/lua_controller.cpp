#include "plugins/controllers/lua/lua_controller.h"

#include "common/behavioral_toolkit/ci_eyebot_state.h"
#include "common/behavioral_toolkit/ci_footbot_state.h"
#include "common/behavioral_toolkit/ci_handbot_state.h"
#include "common/control_interface/ci_positioning_sensor.h"
#include "plugins/controllers/lua/lua_robot.h"
#include "plugins/controllers/lua/lua_toolkit.h"

namespace swarmanoid::lua {
namespace {

// Devices only one kind of robot carries (the shared ones, leds and range_and_bearing, say
// nothing).
constexpr const char* kHandBotDevices[] = {"handbot_gripper_proximity", "handbot_head_camera", "handbot_arms",
                                           "handbot_rope_launcher", "handbot_grippers"};
constexpr const char* kEyeBotDevices[] = {"eyebot_attitude",         "eyebot_altitude", "eyebot_ceiling_attachment",
                                          "eyebot_pan_tilt_camera",  "eyebot_distance_scanner",
                                          "eyebot_flight",           "eyebot_rgb_light"};

}  // namespace

LuaController::LuaController() = default;
LuaController::~LuaController() {
  // The Lua state first: its objects (behaviors) may point into the robot state.
  context_.reset();
}

std::vector<ParameterSpec> LuaController::DeclaredParameters() {
  return {{"script", "string", "", "",
           "the Lua script (an attribute of the controller element, relative to the working directory, then "
           "to the XML file's folder)"}};
}

RobotKind LuaController::DetectKind() const {
  std::string hand, eye;
  for (const char* d : kHandBotDevices)
    if (HasSensor(d) || HasActuator(d)) hand = d;
  for (const char* d : kEyeBotDevices)
    if (HasSensor(d) || HasActuator(d)) eye = d;
  if (!hand.empty() && !eye.empty())
    throw InputError("robot " + Id() + ": the controller configures hand-bot (" + hand + ") and eye-bot (" + eye +
                     ") devices; a Lua controller drives one kind of robot");
  if (!hand.empty()) return RobotKind::kHandBot;
  if (!eye.empty()) return RobotKind::kEyeBot;
  return RobotKind::kFootBot;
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

  const RobotKind kind = DetectKind();
  switch (kind) {
    case RobotKind::kFootBot: state_ = std::make_unique<CCI_FootBotState>(*this); break;
    case RobotKind::kHandBot: state_ = std::make_unique<CCI_HandBotState>(*this); break;
    case RobotKind::kEyeBot: state_ = std::make_unique<CCI_EyeBotState>(*this); break;
  }
  context_ = std::make_unique<Context>(kind, Id());
  context_->SetCurrent(state_.get());
  // The foot-bot state carries the positioning reading; the others' do not.
  if (kind != RobotKind::kFootBot && HasSensor("positioning"))
    context_->SetPositioning(&GetSensor<CCI_PositioningSensor>("positioning"));
  context_->Run(
      [&] {
        InstallRobot(*context_);
        InstallToolkit(*context_, params, HasPlugins() ? &Plugins() : nullptr);
      },
      "set-up");
  context_->RunFile(path);
  context_->CallIfDefined("init", 0);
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

}  // namespace swarmanoid::lua
