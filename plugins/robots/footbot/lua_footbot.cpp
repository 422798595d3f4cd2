// The foot-bot's Lua binding: its `robot` table and state methods (the host:
// plugins/controllers/lua/lua_robot.h). Sensor numbering and units as in the device headers
// (common/robots/footbot/): proximity sensor i (1-based here) faces (i - 0.5) * 15 degrees
// counter-clockwise from the front; angles in radians, speeds in cm/s, distances in metres.
#include "common/robots/footbot/ci_footbot_state.h"
#include "plugins/controllers/lua/lua_robot.h"

namespace swarmanoid::lua {
namespace {

enum FieldId : int {
  kTick = 1,
  kProximity,
  kLight,
  kMotorGround,
  kBaseGround,
  kPosition,
  kOrientation,
  kYaw,
  kCharge,
  kTimeLeft,
  kVelocityLeft,
  kVelocityRight,
  kDistanceLeft,
  kDistanceRight,
  kAxleLength,
  kLEDCount,
  kOmniBlobs,
  kCeilingBlobs,
  kReceived,
  kScannerShort,
  kScannerLong,
  kGripperAperture,
  kGripping,
  kGripped,
  kTurretRotation,
};

CCI_FootBotState& S(lua_State* L) { return CurrentState<CCI_FootBotState>(L); }

// ---- Device functions (on the current state) ----

int WheelsSetVelocity(lua_State* L) {
  S(L).SetWheelsVelocity(CheckFinite(L, 1), CheckFinite(L, 2));
  return 0;
}
int LEDsSetAll(lua_State* L) {
  S(L).SetAllLEDsColor(CheckColor(L, 1));
  return 0;
}
int LEDsSet(lua_State* L) {
  CCI_FootBotState& s = S(L);
  s.SetLEDColor(CheckIndex(L, 1, s.NumLEDs()), CheckColor(L, 2));
  return 0;
}
int BeaconSet(lua_State* L) {
  S(L).SetBeaconColor(CheckColor(L, 1));
  return 0;
}
int OmniEnable(lua_State* L) {
  S(L).EnableOmnidirectionalCamera(true);
  return 0;
}
int OmniDisable(lua_State* L) {
  S(L).EnableOmnidirectionalCamera(false);
  return 0;
}
int CeilingEnable(lua_State* L) {
  S(L).EnableCeilingCamera(true);
  return 0;
}
int CeilingDisable(lua_State* L) {
  S(L).EnableCeilingCamera(false);
  return 0;
}
// rab.send({bytes}) or rab.send(i, byte): what this robot broadcasts from now on.
int RabSend(lua_State* L) { return SendRangeAndBearing(L, S(L)); }
int ScannerSetRPM(lua_State* L) {
  S(L).SetDistanceScannerRPM(CheckFinite(L, 1));
  return 0;
}
int ScannerSetAngle(lua_State* L) {
  S(L).SetDistanceScannerAngle(math::Radians(CheckFinite(L, 1)));
  return 0;
}
int ScannerDisable(lua_State* L) {
  S(L).DisableDistanceScanner();
  return 0;
}
int GripperOpen(lua_State* L) {
  S(L).OpenGripper();
  return 0;
}
int GripperLock(lua_State* L) {
  S(L).LockGripper();
  return 0;
}
int GripperSetAperture(lua_State* L) {
  S(L).SetGripperAperture(math::Radians(CheckFinite(L, 1)));
  return 0;
}
int TurretSetRotation(lua_State* L) {
  S(L).SetTurretRotation(math::Radians(CheckFinite(L, 1)));
  return 0;
}
int TurretSetSpeed(lua_State* L) {
  S(L).SetTurretRotationSpeed(CheckFinite(L, 1));
  return 0;
}
int TurretSetPassive(lua_State* L) {
  S(L).SetTurretPassive();
  return 0;
}

// ---- State methods (on the state given) ----

int StateSetWheels(lua_State* L) {
  CheckFootBotState(L, 1).SetWheelsVelocity(CheckFinite(L, 2), CheckFinite(L, 3));
  return 0;
}
// state:wheels() -> left, right (cm/s) desired this tick, or nil.
int StateWheels(lua_State* L) {
  const auto w = CheckFootBotState(L, 1).GetDesiredWheels();
  if (!w) return 0;
  lua_pushnumber(L, w->left_cm_s);
  lua_pushnumber(L, w->right_cm_s);
  return 2;
}
int StateSetLEDs(lua_State* L) {
  CheckFootBotState(L, 1).SetAllLEDsColor(CheckColor(L, 2));
  return 0;
}
int StateSetLED(lua_State* L) {
  CCI_FootBotState& s = CheckFootBotState(L, 1);
  s.SetLEDColor(CheckIndex(L, 2, s.NumLEDs()), CheckColor(L, 3));
  return 0;
}
// state:led(i) -> the colour desired for LED i this tick, or nil.
int StateLED(lua_State* L) {
  CCI_FootBotState& s = CheckFootBotState(L, 1);
  const auto c = s.GetDesiredLEDColor(CheckIndex(L, 2, s.NumLEDs()));
  if (!c) return 0;
  PushColor(L, *c);
  return 1;
}
int StateSetBeacon(lua_State* L) {
  CheckFootBotState(L, 1).SetBeaconColor(CheckColor(L, 2));
  return 0;
}
int StateAnyDesire(lua_State* L) {
  lua_pushboolean(L, CheckFootBotState(L, 1).AnyDesire());
  return 1;
}


const luaL_Reg kFootBotStateMethods[] = {{"set_wheels", Guarded<StateSetWheels>},
                                         {"wheels", Guarded<StateWheels>},
                                         {"set_leds", Guarded<StateSetLEDs>},
                                         {"set_led", Guarded<StateSetLED>},
                                         {"led", Guarded<StateLED>},
                                         {"set_beacon", Guarded<StateSetBeacon>},
                                         {"any_desire", Guarded<StateAnyDesire>},
                                         {nullptr, nullptr}};

int ReadFootBotField(lua_State* L, Context&, int id) {
  const CCI_FootBotState& s = CurrentState<CCI_FootBotState>(L);
  switch (id) {
    case kTick: lua_pushinteger(L, static_cast<lua_Integer>(s.Tick())); break;
    case kProximity: PushValueAngle(L, id, s.GetProximityReadings()); break;
    case kLight: PushValueAngle(L, id, s.GetLightReadings()); break;
    case kMotorGround: PushGround(L, id, s.GetMotorGroundReadings()); break;
    case kBaseGround: PushGround(L, id, s.GetBaseGroundReadings()); break;
    case kPosition: PushPose(L, s.GetPositioningReading(), PoseField::kPosition); break;
    case kOrientation: PushPose(L, s.GetPositioningReading(), PoseField::kOrientation); break;
    case kYaw: PushPose(L, s.GetPositioningReading(), PoseField::kYaw); break;
    case kCharge: lua_pushnumber(L, s.GetBatteryReading().available_charge); break;
    case kTimeLeft: lua_pushnumber(L, s.GetBatteryReading().time_left_s); break;
    case kVelocityLeft: lua_pushnumber(L, s.GetWheelsReading().velocity_left_cm_s); break;
    case kVelocityRight: lua_pushnumber(L, s.GetWheelsReading().velocity_right_cm_s); break;
    case kDistanceLeft: lua_pushnumber(L, s.GetWheelsReading().distance_left_cm); break;
    case kDistanceRight: lua_pushnumber(L, s.GetWheelsReading().distance_right_cm); break;
    case kAxleLength: lua_pushnumber(L, s.GetWheelsReading().axle_length_cm); break;
    case kLEDCount: lua_pushinteger(L, static_cast<lua_Integer>(s.NumLEDs())); break;
    case kOmniBlobs: {
      const auto& b = s.GetOmnidirectionalCameraBlobs();
      PushBlobs(L, b.begin(), b.size());
      break;
    }
    case kCeilingBlobs: {
      const auto& b = s.GetCeilingCameraBlobs();
      PushBlobs(L, b.begin(), b.size());
      break;
    }
    case kReceived: {
      const auto& p = s.GetRangeAndBearingPackets();
      PushPackets(L, p.begin(), p.size());
      break;
    }
    case kScannerShort: PushScannerReadings(L, s.GetDistanceScannerShortRange()); break;
    case kScannerLong: PushScannerReadings(L, s.GetDistanceScannerLongRange()); break;
    case kGripperAperture: lua_pushnumber(L, s.GetGripperReading().aperture.Value()); break;
    case kGripping: lua_pushboolean(L, s.GetGripperReading().gripping); break;
    case kGripped: lua_pushboolean(L, s.GetGripperReading().gripped); break;
    case kTurretRotation: lua_pushnumber(L, s.GetTurretRotation().Value()); break;
    default: lua_pushnil(L); break;
  }
  return 1;
}

void PushFootBotTable(lua_State* L) {
  NewDeviceTable(L, nullptr,
                 {{"tick", kTick},
                  {"proximity", kProximity},
                  {"light", kLight},
                  {"motor_ground", kMotorGround},
                  {"base_ground", kBaseGround}});

  static const luaL_Reg kWheels[] = {{"set_velocity", Guarded<WheelsSetVelocity>}, {nullptr, nullptr}};
  NewDeviceTable(L, kWheels,
                 {{"velocity_left", kVelocityLeft},
                  {"velocity_right", kVelocityRight},
                  {"distance_left", kDistanceLeft},
                  {"distance_right", kDistanceRight},
                  {"axle_length", kAxleLength}});
  lua_setfield(L, -2, "wheels");

  static const luaL_Reg kLEDs[] = {{"set_all", Guarded<LEDsSetAll>}, {"set", Guarded<LEDsSet>}, {nullptr, nullptr}};
  NewDeviceTable(L, kLEDs, {{"count", kLEDCount}});
  lua_setfield(L, -2, "leds");

  static const luaL_Reg kBeacon[] = {{"set", Guarded<BeaconSet>}, {nullptr, nullptr}};
  NewDeviceTable(L, kBeacon, {});
  lua_setfield(L, -2, "beacon");

  static const luaL_Reg kOmni[] = {{"enable", Guarded<OmniEnable>}, {"disable", Guarded<OmniDisable>}, {nullptr, nullptr}};
  NewDeviceTable(L, kOmni, {{"blobs", kOmniBlobs}});
  lua_setfield(L, -2, "camera");

  static const luaL_Reg kCeiling[] = {{"enable", Guarded<CeilingEnable>},
                                      {"disable", Guarded<CeilingDisable>},
                                      {nullptr, nullptr}};
  NewDeviceTable(L, kCeiling, {{"blobs", kCeilingBlobs}});
  lua_setfield(L, -2, "ceiling_camera");

  static const luaL_Reg kRab[] = {{"send", Guarded<RabSend>}, {nullptr, nullptr}};
  NewDeviceTable(L, kRab, {{"received", kReceived}});
  lua_setfield(L, -2, "rab");

  static const luaL_Reg kScanner[] = {{"set_rpm", Guarded<ScannerSetRPM>},
                                      {"set_angle", Guarded<ScannerSetAngle>},
                                      {"disable", Guarded<ScannerDisable>},
                                      {nullptr, nullptr}};
  NewDeviceTable(L, kScanner, {{"short_range", kScannerShort}, {"long_range", kScannerLong}});
  lua_setfield(L, -2, "distance_scanner");

  static const luaL_Reg kGripper[] = {{"open", Guarded<GripperOpen>},
                                      {"lock", Guarded<GripperLock>},
                                      {"set_aperture", Guarded<GripperSetAperture>},
                                      {nullptr, nullptr}};
  NewDeviceTable(L, kGripper, {{"aperture", kGripperAperture}, {"gripping", kGripping}, {"gripped", kGripped}});
  lua_setfield(L, -2, "gripper");

  static const luaL_Reg kTurret[] = {{"set_rotation", Guarded<TurretSetRotation>},
                                     {"set_speed", Guarded<TurretSetSpeed>},
                                     {"set_passive", Guarded<TurretSetPassive>},
                                     {nullptr, nullptr}};
  NewDeviceTable(L, kTurret, {{"rotation", kTurretRotation}});
  lua_setfield(L, -2, "turret");

  NewDeviceTable(L, nullptr, {{"position", kPosition}, {"orientation", kOrientation}, {"yaw", kYaw}});
  lua_setfield(L, -2, "positioning");

  NewDeviceTable(L, nullptr, {{"charge", kCharge}, {"time_left", kTimeLeft}});
  lua_setfield(L, -2, "battery");
}

}  // namespace

SWARMANOID_LUA_ROBOT_BINDING(footbot) {
  return MakeRobotBinding<CCI_FootBotState>(PushFootBotTable, ReadFootBotField, kFootBotStateMethods);
}

}  // namespace swarmanoid::lua
