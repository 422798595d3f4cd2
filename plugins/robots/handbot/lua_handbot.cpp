// The hand-bot's Lua binding: its `robot` table (the host: plugins/controllers/lua/lua_robot.h).
// Angles in radians, extensions in metres, rope speed in m/s; the arms and grippers as drawn in
// ci_handbot_arms_actuator.h; sides are "left" and "right".
#include "common/robots/handbot/ci_handbot_state.h"
#include "plugins/controllers/lua/lua_robot.h"

#include <cmath>
#include <cstring>

namespace swarmanoid::lua {
namespace {

enum FieldId : int {
  kTick = 1,
  kLeftProximity,
  kRightProximity,
  kHeadBlobs,
  kHeadRotation,
  kLeftAperture,
  kRightAperture,
  kLeftExtension,
  kRightExtension,
  kRopeState,
  kRopeLength,
  kClimbed,
  kPosition,
  kOrientation,
  kYaw,
  kReceived,
};

CCI_HandBotState& S(lua_State* L) { return CurrentState<CCI_HandBotState>(L); }

CCI_HandBotState::Side CheckSide(lua_State* L, int arg) {
  const char* side = luaL_checkstring(L, arg);
  if (std::strcmp(side, "left") == 0) return CCI_HandBotState::Side::kLeft;
  if (std::strcmp(side, "right") == 0) return CCI_HandBotState::Side::kRight;
  luaL_argerror(L, arg, lua_pushfstring(L, "expected \"left\" or \"right\", found \"%s\"", side));
  return CCI_HandBotState::Side::kLeft;
}

// A number field of the table at `index`, or `fallback` when absent.
double OptField(lua_State* L, int index, const char* name, double fallback) {
  lua_getfield(L, index, name);
  double v = fallback;
  if (!lua_isnil(L, -1)) {
    int ok = 0;
    v = lua_tonumberx(L, -1, &ok);
    if (!ok || !std::isfinite(v)) luaL_error(L, "arms.set: '%s' must be a finite number", name);
  }
  lua_pop(L, 1);
  return v;
}

// arms.set{head_rotation=, left_aperture=, right_aperture=, left_extension=, right_extension=}:
// a field left out keeps this tick's desire, else where the joint is (when the arms sensor is
// configured), else 0.
int ArmsSet(lua_State* L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  CCI_HandBotState& s = S(L);
  CCI_HandBotState::ArmsCommand c;
  if (auto desired = s.GetDesiredArms()) {
    c = *desired;
  } else if (s.Has(CCI_HandBotState::Device::kArmsSensor)) {
    const auto& r = s.GetArms();
    c = {r.head_rotation, r.left_aperture, r.right_aperture, r.left_extension_m, r.right_extension_m};
  }
  c.head_rotation = math::Radians(OptField(L, 1, "head_rotation", c.head_rotation.Value()));
  c.left_aperture = math::Radians(OptField(L, 1, "left_aperture", c.left_aperture.Value()));
  c.right_aperture = math::Radians(OptField(L, 1, "right_aperture", c.right_aperture.Value()));
  c.left_extension_m = OptField(L, 1, "left_extension", c.left_extension_m);
  c.right_extension_m = OptField(L, 1, "right_extension", c.right_extension_m);
  s.SetArms(c);
  return 0;
}

// grippers.set(side, rotation, aperture): radians about the arm's axis; aperture 0 closed, pi/2 open.
int GrippersSet(lua_State* L) {
  const auto side = CheckSide(L, 1);
  CCI_HandBotState::GripperCommand c;
  c.rotation = math::Radians(CheckFinite(L, 2));
  c.aperture = math::Radians(CheckFinite(L, 3));
  S(L).SetGripper(side, c);
  return 0;
}
int RopeLaunch(lua_State* L) {
  S(L).LaunchRope();
  return 0;
}
int RopeWind(lua_State* L) {
  S(L).WindRope(CheckFinite(L, 1));
  return 0;
}
int RopeRelease(lua_State* L) {
  S(L).ReleaseRope();
  return 0;
}
int LEDsSetAll(lua_State* L) {
  S(L).SetAllLEDsColor(CheckColor(L, 1));
  return 0;
}
int LEDsSet(lua_State* L) {
  const lua_Integer i = luaL_checkinteger(L, 1);
  luaL_argcheck(L, i >= 1, 1, "LEDs are numbered from 1");
  S(L).SetLEDColor(static_cast<std::size_t>(i - 1), CheckColor(L, 2));
  return 0;
}
// rab.send({bytes}) or rab.send(i, byte): what this robot broadcasts from now on.
int RabSend(lua_State* L) { return SendRangeAndBearing(L, S(L)); }
int CameraEnable(lua_State* L) {
  S(L).EnableHeadCamera(true);
  return 0;
}
int CameraDisable(lua_State* L) {
  S(L).EnableHeadCamera(false);
  return 0;
}

const char* RopeStateName(CCI_HandBotRopeLauncherSensor::State state) {
  using State = CCI_HandBotRopeLauncherSensor::State;
  switch (state) {
    case State::kRewound: return "rewound";
    case State::kLaunching: return "launching";
    case State::kAttached: return "attached";
    case State::kRewinding: return "rewinding";
  }
  return "?";
}

void PushGripperReadings(lua_State* L, int id, const CCI_HandBotState::GripperReadings& readings) {
  PushPersistentArray(L, id, static_cast<int>(readings.size()));
  for (std::size_t i = 0; i < readings.size(); ++i) {
    lua_rawgeti(L, -1, static_cast<lua_Integer>(i + 1));
    lua_pushnumber(L, readings[i].value);
    lua_setfield(L, -2, "value");
    lua_pushnumber(L, readings[i].angle.Value());
    lua_setfield(L, -2, "angle");
    lua_pop(L, 1);
  }
}


int ReadHandBotField(lua_State* L, Context&, int id) {
  const CCI_HandBotState& s = CurrentState<CCI_HandBotState>(L);
  switch (id) {
    case kTick: lua_pushinteger(L, static_cast<lua_Integer>(s.Tick())); break;
    case kLeftProximity: PushGripperReadings(L, id, s.GetGripperProximity(CCI_HandBotState::Side::kLeft)); break;
    case kRightProximity: PushGripperReadings(L, id, s.GetGripperProximity(CCI_HandBotState::Side::kRight)); break;
    case kHeadBlobs: {
      const auto& b = s.GetHeadCameraBlobs();
      PushBlobs(L, b.begin(), b.size());
      break;
    }
    case kHeadRotation: lua_pushnumber(L, s.GetArms().head_rotation.Value()); break;
    case kLeftAperture: lua_pushnumber(L, s.GetArms().left_aperture.Value()); break;
    case kRightAperture: lua_pushnumber(L, s.GetArms().right_aperture.Value()); break;
    case kLeftExtension: lua_pushnumber(L, s.GetArms().left_extension_m); break;
    case kRightExtension: lua_pushnumber(L, s.GetArms().right_extension_m); break;
    case kRopeState: lua_pushstring(L, RopeStateName(s.GetRope().state)); break;
    case kRopeLength: lua_pushnumber(L, s.GetRope().rope_length_m); break;
    case kClimbed: lua_pushnumber(L, s.GetRope().climbed_m); break;
    case kPosition: PushPose(L, s.GetPositioning(), PoseField::kPosition); break;
    case kOrientation: PushPose(L, s.GetPositioning(), PoseField::kOrientation); break;
    case kYaw: PushPose(L, s.GetPositioning(), PoseField::kYaw); break;
    case kReceived: {
      const auto& p = s.GetRangeAndBearingPackets();
      PushPackets(L, p.begin(), p.size());
      break;
    }
    default: lua_pushnil(L); break;
  }
  return 1;
}

void PushHandBotTable(lua_State* L) {
  NewDeviceTable(L, nullptr, {{"tick", kTick}});

  NewDeviceTable(L, nullptr, {{"left", kLeftProximity}, {"right", kRightProximity}});
  lua_setfield(L, -2, "gripper_proximity");

  static const luaL_Reg kCamera[] = {{"enable", Guarded<CameraEnable>},
                                     {"disable", Guarded<CameraDisable>},
                                     {nullptr, nullptr}};
  NewDeviceTable(L, kCamera, {{"blobs", kHeadBlobs}});
  lua_setfield(L, -2, "head_camera");

  static const luaL_Reg kArms[] = {{"set", Guarded<ArmsSet>}, {nullptr, nullptr}};
  NewDeviceTable(L, kArms,
                 {{"head_rotation", kHeadRotation},
                  {"left_aperture", kLeftAperture},
                  {"right_aperture", kRightAperture},
                  {"left_extension", kLeftExtension},
                  {"right_extension", kRightExtension}});
  lua_setfield(L, -2, "arms");

  static const luaL_Reg kGrippers[] = {{"set", Guarded<GrippersSet>}, {nullptr, nullptr}};
  NewDeviceTable(L, kGrippers, {});
  lua_setfield(L, -2, "grippers");

  static const luaL_Reg kRope[] = {{"launch", Guarded<RopeLaunch>},
                                   {"wind", Guarded<RopeWind>},
                                   {"release", Guarded<RopeRelease>},
                                   {nullptr, nullptr}};
  NewDeviceTable(L, kRope, {{"state", kRopeState}, {"length", kRopeLength}, {"climbed", kClimbed}});
  lua_setfield(L, -2, "rope");

  static const luaL_Reg kLEDs[] = {{"set_all", Guarded<LEDsSetAll>}, {"set", Guarded<LEDsSet>}, {nullptr, nullptr}};
  NewDeviceTable(L, kLEDs, {});
  lua_setfield(L, -2, "leds");

  NewDeviceTable(L, nullptr, {{"position", kPosition}, {"orientation", kOrientation}, {"yaw", kYaw}});
  lua_setfield(L, -2, "positioning");

  static const luaL_Reg kRab[] = {{"send", Guarded<RabSend>}, {nullptr, nullptr}};
  NewDeviceTable(L, kRab, {{"received", kReceived}});
  lua_setfield(L, -2, "rab");
}

}  // namespace

SWARMANOID_LUA_ROBOT_BINDING(handbot) { return MakeRobotBinding<CCI_HandBotState>(PushHandBotTable, ReadHandBotField); }

}  // namespace swarmanoid::lua
