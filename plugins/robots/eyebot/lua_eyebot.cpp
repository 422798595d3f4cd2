// The eye-bot's Lua binding: its `robot` table (the host: plugins/controllers/lua/lua_robot.h).
// Positions in metres and velocities in m/s in the arena frame, angles in radians (yaw
// counter-clockwise from the arena's x axis), scanner speed in rotations per minute.
#include "common/robots/eyebot/ci_eyebot_state.h"
#include "plugins/controllers/lua/lua_robot.h"

namespace swarmanoid::lua {
namespace {

enum FieldId : int {
  kTick = 1,
  kAltitude,
  kRoll,
  kPitch,
  kYaw,
  kAttached,
  kBlobs,
  kPan,
  kTilt,
  kScannerReadings,
  kReceived,
  kPosition,
  kOrientation,
  kPoseYaw,
};

CCI_EyeBotState& S(lua_State* L) { return CurrentState<CCI_EyeBotState>(L); }

// flight.set_target(x, y, z [, yaw]): fly to that position (m) and hover, facing yaw (rad).
int FlightSetTarget(lua_State* L) {
  CCI_EyeBotState::FlightTarget t;
  t.position_m = math::Vector3(CheckFinite(L, 1), CheckFinite(L, 2), CheckFinite(L, 3));
  t.yaw = math::Radians(lua_isnoneornil(L, 4) ? 0.0 : CheckFinite(L, 4));
  S(L).SetFlightTarget(t);
  return 0;
}
// flight.set_velocity(vx, vy, vz [, yaw]): fly at that velocity (m/s), facing yaw (rad).
int FlightSetVelocity(lua_State* L) {
  const math::Vector3 v(CheckFinite(L, 1), CheckFinite(L, 2), CheckFinite(L, 3));
  S(L).SetFlightVelocity(v, math::Radians(lua_isnoneornil(L, 4) ? 0.0 : CheckFinite(L, 4)));
  return 0;
}
int CeilingAttach(lua_State* L) {
  S(L).AttachToCeiling(true);
  return 0;
}
int CeilingDetach(lua_State* L) {
  S(L).AttachToCeiling(false);
  return 0;
}
int CameraEnable(lua_State* L) {
  S(L).EnableCamera(true);
  return 0;
}
int CameraDisable(lua_State* L) {
  S(L).EnableCamera(false);
  return 0;
}
int CameraSetPanTilt(lua_State* L) {
  S(L).SetCameraPanTilt({math::Radians(CheckFinite(L, 1)), math::Radians(CheckFinite(L, 2))});
  return 0;
}
// distance_scanner.enable([rpm]) / disable().
int ScannerEnable(lua_State* L) {
  CCI_EyeBotState::ScannerCommand c;
  c.on = true;
  if (!lua_isnoneornil(L, 1)) c.rpm = CheckFinite(L, 1);
  S(L).SetDistanceScanner(c);
  return 0;
}
int ScannerDisable(lua_State* L) {
  CCI_EyeBotState::ScannerCommand c;
  c.on = false;
  S(L).SetDistanceScanner(c);
  return 0;
}
int LightSet(lua_State* L) {
  S(L).SetLightColor(CheckColor(L, 1));
  return 0;
}
int RabSend(lua_State* L) { return SendRangeAndBearing(L, S(L)); }


int ReadEyeBotField(lua_State* L, Context&, int id) {
  const CCI_EyeBotState& s = CurrentState<CCI_EyeBotState>(L);
  switch (id) {
    case kTick: lua_pushinteger(L, static_cast<lua_Integer>(s.Tick())); break;
    case kAltitude: lua_pushnumber(L, s.GetAltitude()); break;
    case kRoll: lua_pushnumber(L, s.GetAttitude().roll.Value()); break;
    case kPitch: lua_pushnumber(L, s.GetAttitude().pitch.Value()); break;
    case kYaw: lua_pushnumber(L, s.GetAttitude().yaw.Value()); break;
    case kAttached: lua_pushboolean(L, s.IsAttachedToCeiling()); break;
    case kBlobs: {
      const auto& b = s.GetCameraBlobs();
      PushBlobs(L, b.begin(), b.size());
      break;
    }
    case kPan: lua_pushnumber(L, s.GetCameraPanTilt().pan.Value()); break;
    case kTilt: lua_pushnumber(L, s.GetCameraPanTilt().tilt.Value()); break;
    case kScannerReadings: PushScannerReadings(L, s.GetDistanceScannerReadings()); break;
    case kReceived: {
      const auto& p = s.GetRangeAndBearingPackets();
      PushPackets(L, p.begin(), p.size());
      break;
    }
    case kPosition: PushPose(L, s.GetPositioning(), PoseField::kPosition); break;
    case kOrientation: PushPose(L, s.GetPositioning(), PoseField::kOrientation); break;
    case kPoseYaw: PushPose(L, s.GetPositioning(), PoseField::kYaw); break;
    default: lua_pushnil(L); break;
  }
  return 1;
}

void PushEyeBotTable(lua_State* L) {
  NewDeviceTable(L, nullptr, {{"tick", kTick}, {"altitude", kAltitude}});

  NewDeviceTable(L, nullptr, {{"roll", kRoll}, {"pitch", kPitch}, {"yaw", kYaw}});
  lua_setfield(L, -2, "attitude");

  static const luaL_Reg kFlight[] = {{"set_target", Guarded<FlightSetTarget>},
                                     {"set_velocity", Guarded<FlightSetVelocity>},
                                     {nullptr, nullptr}};
  NewDeviceTable(L, kFlight, {});
  lua_setfield(L, -2, "flight");

  static const luaL_Reg kCeiling[] = {{"attach", Guarded<CeilingAttach>},
                                      {"detach", Guarded<CeilingDetach>},
                                      {nullptr, nullptr}};
  NewDeviceTable(L, kCeiling, {{"attached", kAttached}});
  lua_setfield(L, -2, "ceiling");

  static const luaL_Reg kCamera[] = {{"enable", Guarded<CameraEnable>},
                                     {"disable", Guarded<CameraDisable>},
                                     {"set_pan_tilt", Guarded<CameraSetPanTilt>},
                                     {nullptr, nullptr}};
  NewDeviceTable(L, kCamera, {{"blobs", kBlobs}, {"pan", kPan}, {"tilt", kTilt}});
  lua_setfield(L, -2, "camera");

  static const luaL_Reg kScanner[] = {{"enable", Guarded<ScannerEnable>},
                                      {"disable", Guarded<ScannerDisable>},
                                      {nullptr, nullptr}};
  NewDeviceTable(L, kScanner, {{"readings", kScannerReadings}});
  lua_setfield(L, -2, "distance_scanner");

  static const luaL_Reg kRab[] = {{"send", Guarded<RabSend>}, {nullptr, nullptr}};
  NewDeviceTable(L, kRab, {{"received", kReceived}});
  lua_setfield(L, -2, "rab");

  static const luaL_Reg kLight[] = {{"set", Guarded<LightSet>}, {nullptr, nullptr}};
  NewDeviceTable(L, kLight, {});
  lua_setfield(L, -2, "light");

  NewDeviceTable(L, nullptr, {{"position", kPosition}, {"orientation", kOrientation}, {"yaw", kPoseYaw}});
  lua_setfield(L, -2, "positioning");
}

}  // namespace

SWARMANOID_LUA_ROBOT_BINDING(eyebot) { return MakeRobotBinding<CCI_EyeBotState>(PushEyeBotTable, ReadEyeBotField); }

}  // namespace swarmanoid::lua
