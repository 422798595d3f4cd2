// The e-puck's Lua binding: its `robot` table (the host: plugins/controllers/lua/lua_robot.h).
// Sensor numbering and units as in the device headers (common/robots/epuck/): proximity sensor
// i (1-based here) is IR(i-1), clockwise from the front-right; ground sensor 1 is the left one;
// LEDs 1-8 the ring (LED i at -(i-1) * 45 degrees), LED 9 the body LED; speeds in cm/s.
//
//   robot.proximity[i] = {value, angle}    robot.ground[i] = {value, x, y}
//   robot.wheels.set_velocity(l, r)        robot.wheels.velocity_left ... axle_length
//   robot.leds.set_all(c), set(i, c), count
//   robot.camera.enable(), disable(), blobs     robot.rab.send(...), received
//   robot.positioning.position, orientation, yaw     robot.battery.charge, time_left
#include "common/robots/epuck/ci_epuck_state.h"
#include "plugins/controllers/lua/lua_robot.h"

namespace swarmanoid::lua {
namespace {

enum FieldId : int {
  kTick = 1,
  kProximity,
  kGround,
  kVelocityLeft,
  kVelocityRight,
  kDistanceLeft,
  kDistanceRight,
  kAxleLength,
  kLEDCount,
  kBlobs,
  kReceived,
  kPosition,
  kOrientation,
  kYaw,
  kCharge,
  kTimeLeft,
};

CCI_EPuckState& S(lua_State* L) { return CurrentState<CCI_EPuckState>(L); }

int WheelsSetVelocity(lua_State* L) {
  S(L).SetWheelsVelocity(CheckFinite(L, 1), CheckFinite(L, 2));
  return 0;
}
int LEDsSetAll(lua_State* L) {
  S(L).SetAllLEDsColor(CheckColor(L, 1));
  return 0;
}
int LEDsSet(lua_State* L) {
  CCI_EPuckState& s = S(L);
  s.SetLEDColor(CheckIndex(L, 1, s.NumLEDs()), CheckColor(L, 2));
  return 0;
}
int CameraEnable(lua_State* L) {
  S(L).EnableOmnidirectionalCamera(true);
  return 0;
}
int CameraDisable(lua_State* L) {
  S(L).EnableOmnidirectionalCamera(false);
  return 0;
}
// rab.send({bytes}) or rab.send(i, byte): what this robot broadcasts from now on.
int RabSend(lua_State* L) { return SendRangeAndBearing(L, S(L)); }

int ReadEPuckField(lua_State* L, Context&, int id) {
  const CCI_EPuckState& s = CurrentState<CCI_EPuckState>(L);
  switch (id) {
    case kTick: lua_pushinteger(L, static_cast<lua_Integer>(s.Tick())); break;
    case kProximity: PushValueAngle(L, id, s.GetProximityReadings()); break;
    case kGround: PushGround(L, id, s.GetGroundReadings()); break;
    case kVelocityLeft: lua_pushnumber(L, s.GetWheelsReading().velocity_left_cm_s); break;
    case kVelocityRight: lua_pushnumber(L, s.GetWheelsReading().velocity_right_cm_s); break;
    case kDistanceLeft: lua_pushnumber(L, s.GetWheelsReading().distance_left_cm); break;
    case kDistanceRight: lua_pushnumber(L, s.GetWheelsReading().distance_right_cm); break;
    case kAxleLength: lua_pushnumber(L, s.GetWheelsReading().axle_length_cm); break;
    case kLEDCount: lua_pushinteger(L, static_cast<lua_Integer>(s.NumLEDs())); break;
    case kBlobs: {
      const auto& b = s.GetOmnidirectionalCameraBlobs();
      PushBlobs(L, b.begin(), b.size());
      break;
    }
    case kReceived: {
      const auto& p = s.GetRangeAndBearingPackets();
      PushPackets(L, p.begin(), p.size());
      break;
    }
    case kPosition: PushPose(L, s.GetPositioningReading(), PoseField::kPosition); break;
    case kOrientation: PushPose(L, s.GetPositioningReading(), PoseField::kOrientation); break;
    case kYaw: PushPose(L, s.GetPositioningReading(), PoseField::kYaw); break;
    case kCharge: lua_pushnumber(L, s.GetBatteryReading().available_charge); break;
    case kTimeLeft: lua_pushnumber(L, s.GetBatteryReading().time_left_s); break;
    default: lua_pushnil(L); break;
  }
  return 1;
}

void PushEPuckTable(lua_State* L) {
  NewDeviceTable(L, nullptr, {{"tick", kTick}, {"proximity", kProximity}, {"ground", kGround}});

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

  static const luaL_Reg kCamera[] = {{"enable", Guarded<CameraEnable>},
                                     {"disable", Guarded<CameraDisable>},
                                     {nullptr, nullptr}};
  NewDeviceTable(L, kCamera, {{"blobs", kBlobs}});
  lua_setfield(L, -2, "camera");

  static const luaL_Reg kRab[] = {{"send", Guarded<RabSend>}, {nullptr, nullptr}};
  NewDeviceTable(L, kRab, {{"received", kReceived}});
  lua_setfield(L, -2, "rab");

  NewDeviceTable(L, nullptr, {{"position", kPosition}, {"orientation", kOrientation}, {"yaw", kYaw}});
  lua_setfield(L, -2, "positioning");

  NewDeviceTable(L, nullptr, {{"charge", kCharge}, {"time_left", kTimeLeft}});
  lua_setfield(L, -2, "battery");
}

}  // namespace

SWARMANOID_LUA_ROBOT_BINDING(epuck) { return MakeRobotBinding<CCI_EPuckState>(PushEPuckTable, ReadEPuckField); }

}  // namespace swarmanoid::lua
