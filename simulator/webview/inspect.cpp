#include "simulator/webview/inspect.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "common/configuration/config_node.h"
#include "common/control_interface/ci_battery_sensor.h"
#include "common/control_interface/ci_colored_blob_omnidirectional_camera_sensor.h"
#include "common/control_interface/ci_colored_blob_perspective_camera_sensor.h"
#include "common/control_interface/ci_differential_steering_actuator.h"
#include "common/control_interface/ci_differential_steering_sensor.h"
#include "common/control_interface/ci_leds_actuator.h"
#include "common/control_interface/ci_positioning_sensor.h"
#include "common/control_interface/ci_range_and_bearing_actuator.h"
#include "common/control_interface/ci_range_and_bearing_sensor.h"
#include "common/control_interface/controller_host.h"
#include "common/robots/epuck/ci_epuck_ground_sensor.h"
#include "common/robots/epuck/ci_epuck_proximity_sensor.h"
#include "common/robots/eyebot/ci_eyebot_distance_scanner_sensor.h"
#include "common/robots/eyebot/ci_eyebot_rgb_light_actuator.h"
#include "common/robots/footbot/ci_footbot_base_ground_sensor.h"
#include "common/robots/footbot/ci_footbot_beacon_actuator.h"
#include "common/robots/footbot/ci_footbot_gripper_actuator.h"
#include "common/robots/footbot/ci_footbot_light_sensor.h"
#include "common/robots/footbot/ci_footbot_motor_ground_sensor.h"
#include "common/robots/footbot/ci_footbot_proximity_sensor.h"
#include "common/robots/footbot/ci_footbot_turret_actuator.h"
#include "common/utility/csv.h"
#include "simulator/entity.h"
#include "simulator/simulation.h"

namespace swarmanoid::webview {
namespace {

std::string Num(double v) {
  if (!std::isfinite(v)) return "null";
  char b[32];
  auto [end, ec] = std::to_chars(b, b + sizeof b, v);
  return std::string(b, end);
}
// Readings to 4 decimals: enough to read, a fraction of the bytes.
std::string Short(double v) { return Num(std::round(v * 1e4) / 1e4); }
std::string Str(const std::string& s) { return "\"" + JsonEscape(s) + "\""; }
std::string ColorText(const Color& c) {
  return "\"" + std::to_string(c.r) + ":" + std::to_string(c.g) + ":" + std::to_string(c.b) + "\"";
}
std::string Point(const math::Vector3& p) { return "[" + Short(p.x()) + "," + Short(p.y()) + "," + Short(p.z()) + "]"; }

// The readings of sensors whose readings are a fixed list of values (rings of proximity, light
// and ground sensors): "values":[...].
template <typename T>
bool Values(const CCI_Sensor& s, std::string& j) {
  const auto* t = dynamic_cast<const T*>(&s);
  if (!t) return false;
  j += "\"values\":[";
  bool first = true;
  for (const auto& r : t->GetReadings()) {
    if (!first) j += ',';
    first = false;
    if constexpr (requires { r.value; })
      j += Short(r.value);
    else if constexpr (requires { r.distance_m; })
      j += Short(r.distance_m);
    else
      j += "null";
  }
  j += "]";
  return true;
}

void Blobs(const std::vector<ColoredBlob>& blobs, std::string& j) {
  j += "\"blobs\":[";
  for (std::size_t i = 0; i < blobs.size(); ++i)
    j += (i ? ",{" : "{") + std::string("\"color\":") + ColorText(blobs[i].color) + ",\"angle\":" +
         Short(blobs[i].angle.Value()) + ",\"distance\":" + Short(blobs[i].distance_m) + "}";
  j += "]";
}

// One sensor's readings, as fields of its JSON object; false for a sensor the viewer cannot read.
bool SensorReadings(const CCI_Sensor& s, std::string& j) {
  if (Values<CCI_FootBotProximitySensor>(s, j) || Values<CCI_FootBotLightSensor>(s, j) ||
      Values<CCI_FootBotMotorGroundSensor>(s, j) || Values<CCI_FootBotBaseGroundSensor>(s, j) ||
      Values<CCI_EPuckProximitySensor>(s, j) || Values<CCI_EPuckGroundSensor>(s, j) ||
      Values<CCI_EyeBotDistanceScannerSensor>(s, j))
    return true;
  if (const auto* p = dynamic_cast<const CCI_PositioningSensor*>(&s)) {
    const auto& r = p->GetReading();
    j += "\"position\":" + Point(r.position_m);
    return true;
  }
  if (const auto* d = dynamic_cast<const CCI_DifferentialSteeringSensor*>(&s)) {
    const auto& r = d->GetReading();
    j += "\"velocity_cm_s\":[" + Short(r.velocity_left_cm_s) + "," + Short(r.velocity_right_cm_s) + "],\"distance_cm\":[" +
         Short(r.distance_left_cm) + "," + Short(r.distance_right_cm) + "]";
    return true;
  }
  if (const auto* b = dynamic_cast<const CCI_BatterySensor*>(&s)) {
    j += "\"available_charge\":" + Short(b->GetReading().available_charge) + ",\"time_left_s\":" +
         Short(b->GetReading().time_left_s);
    return true;
  }
  if (const auto* r = dynamic_cast<const CCI_RangeAndBearingSensor*>(&s)) {
    j += "\"packets\":[";
    const auto& packets = r->GetPackets();
    for (std::size_t i = 0; i < packets.size(); ++i) {
      const auto& p = packets[i];
      j += (i ? ",{" : "{") + std::string("\"range\":") + Short(p.range_m) + ",\"bearing\":" +
           Short(p.horizontal_bearing.Value()) + ",\"elevation\":" + Short(p.vertical_bearing.Value()) + ",\"data\":[";
      for (std::size_t k = 0; k < p.data.size(); ++k) j += (k ? "," : "") + std::to_string(p.data[k]);
      j += "]}";
    }
    j += "]";
    return true;
  }
  if (const auto* c = dynamic_cast<const CCI_ColoredBlobOmnidirectionalCameraSensor*>(&s)) {
    Blobs(c->GetBlobs(), j);
    return true;
  }
  if (const auto* c = dynamic_cast<const CCI_ColoredBlobPerspectiveCameraSensor*>(&s)) {
    Blobs(c->GetBlobs(), j);
    return true;
  }
  return false;
}

// One actuator's last values (what the controller last set), as fields; false when unknown.
bool ActuatorValues(const CCI_Actuator& a, std::string& j) {
  if (const auto* d = dynamic_cast<const CCI_DifferentialSteeringActuator*>(&a)) {
    j += "\"velocity_cm_s\":[" + Short(d->LeftVelocity()) + "," + Short(d->RightVelocity()) + "]";
    return true;
  }
  if (const auto* l = dynamic_cast<const CCI_LEDsActuator*>(&a)) {
    j += "\"colors\":[";
    for (std::size_t i = 0; i < l->Colors().size(); ++i) j += (i ? "," : "") + ColorText(l->Colors()[i]);
    j += "]";
    return true;
  }
  if (const auto* r = dynamic_cast<const CCI_RangeAndBearingActuator*>(&a)) {
    j += "\"data\":[";
    for (std::size_t k = 0; k < r->GetData().size(); ++k) j += (k ? "," : "") + std::to_string(r->GetData()[k]);
    j += "]";
    return true;
  }
  if (const auto* b = dynamic_cast<const CCI_FootBotBeaconActuator*>(&a)) {
    j += "\"color\":" + ColorText(b->GetColor());
    return true;
  }
  if (const auto* l = dynamic_cast<const CCI_EyeBotRGBLightActuator*>(&a)) {
    j += "\"color\":" + ColorText(l->GetColor());
    return true;
  }
  if (const auto* g = dynamic_cast<const CCI_FootBotGripperActuator*>(&a)) {
    j += "\"aperture_rad\":" + Short(g->GetAperture().Value());
    return true;
  }
  if (const auto* t = dynamic_cast<const CCI_FootBotTurretActuator*>(&a)) {
    j += "\"rotation_rad\":" + Short(t->GetRotation().Value()) + ",\"speed_rad_s\":" + Short(t->GetRotationSpeed());
    return true;
  }
  return false;
}

// The world point of a body-frame point of `e`.
math::Vector3 World(const sim::Entity& e, const math::Vector3& local) { return e.body.position + e.body.orientation * local; }

// The overlay: segments in the world, each {"kind", "a", "b", "color"}.
struct Overlay {
  std::string json;
  void Line(const char* kind, const math::Vector3& a, const math::Vector3& b, const std::string& color) {
    json += (json.empty() ? "{" : ",{") + std::string("\"kind\":\"") + kind + "\",\"a\":" + Point(a) + ",\"b\":" + Point(b) +
            ",\"color\":" + color + "}";
  }
};

// The LED nearest to `guess` (m, horizontally) among those of colour `c`, within 0.25 m: where a
// camera's blob comes from.
std::optional<math::Vector3> LedNear(const sim::Simulation& s, const sim::Entity& self, const math::Vector3& guess,
                                     const Color& c) {
  std::optional<math::Vector3> best;
  double best_d = 0.25;
  auto consider = [&](const math::Vector3& p) {
    const double d = std::hypot(p.x() - guess.x(), p.y() - guess.y());
    if (d < best_d) best_d = d, best = p;
  };
  for (const auto& e : s.GetSpace().Entities()) {
    if (e.get() == &self || std::hypot(e->body.position.x() - guess.x(), e->body.position.y() - guess.y()) > 0.6) continue;
    if (e->leds)
      for (const auto& led : e->leds->leds)
        if (led.color == c) consider(World(*e, led.offset));
    if (const auto* beacon = e->FindPart<sim::SingleLEDPart>(); beacon && beacon->color == c)
      consider(World(*e, beacon->offset_m));
  }
  return best;
}

void DrawPerception(const sim::Simulation& s, const sim::Entity& e, Overlay& o) {
  const double height = e.body.shape.Height();
  if (const auto* perception = e.FindPart<sim::PerceptionPart>()) {
    // The proximity rays, each to where it hit (red) or to its range (grey).
    for (const auto& r : perception->rays) {
      const double c = std::cos(r.angle.Value()), sn = std::sin(r.angle.Value());
      const math::Vector3 a(r.start_m * c, r.start_m * sn, r.height_m);
      const double length = r.value > 0 ? r.range_m * (1.0 - r.value) : r.range_m;
      o.Line("ray", World(e, a), World(e, a + length * math::Vector3(c, sn, 0)), r.value > 0 ? "\"255:60:60\"" : "\"150:150:160\"");
    }
    // Range-and-bearing: a line to each robot heard.
    const math::Vector3 centre(0, 0, 0.5 * height);
    for (const auto& m : perception->messages) {
      const double h = m.horizontal_bearing.Value(), v = m.vertical_bearing.Value();
      o.Line("rab", World(e, centre),
             World(e, centre + m.range_m * math::Vector3(std::cos(h) * std::cos(v), std::sin(h) * std::cos(v), std::sin(v))),
             "\"80:200:255\"");
    }
  }
  // The cameras' blobs: a line from the camera to the LED seen, in the LED's colour.
  if (!e.controllable || !e.controllable->host) return;
  const auto* mount = e.FindPart<sim::CameraMountPart>();
  const math::Vector3 camera = World(e, mount ? mount->offset_m : math::Vector3(0, 0, height));
  for (const auto& [name, sensor] : e.controllable->host->Sensors()) {
    const std::vector<ColoredBlob>* blobs = nullptr;
    if (const auto* c = dynamic_cast<const CCI_ColoredBlobOmnidirectionalCameraSensor*>(sensor)) blobs = &c->GetBlobs();
    if (const auto* c = dynamic_cast<const CCI_ColoredBlobPerspectiveCameraSensor*>(sensor)) blobs = &c->GetBlobs();
    if (!blobs) continue;
    for (const auto& b : *blobs) {
      const double a = e.body.yaw.Value() + b.angle.Value();
      const math::Vector3 guess(e.body.position.x() + b.distance_m * std::cos(a), e.body.position.y() + b.distance_m * std::sin(a),
                                camera.z());
      o.Line("blob", camera, LedNear(s, e, guess, b.color).value_or(guess), ColorText(b.color));
    }
  }
}

}  // namespace

void RobotNotes::Reset(const sim::Simulation& simulation) {
  const auto& robots = simulation.GetSpace().Robots();
  fsm_.assign(robots.size(), {});
  transitions_.assign(robots.size(), {});
  population_.clear();
  labels_.clear();
  label_ids_.clear();
  changed_.clear();
  // Each robot's machines are where its controller says they are (a behavior controller's: its
  // behaviors' start states), so that a robot counts in its state from tick 0, not only from its
  // first transition. Transitions keep them up to date from then on.
  std::vector<CCI_Controller::MachineState> states;
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const auto& part = robots[r]->controllable;
    if (!part || !part->host) continue;
    states.clear();
    part->host->Controller().CurrentStates(states);
    for (const auto& m : states)
      if (fsm_[r].try_emplace(m.machine, m.state).second) ++population_[m.machine + ":" + m.state];
    if (!states.empty()) changed_.push_back(r);
  }
  std::lock_guard lock(log_mutex_);
  logs_.clear();
}

void RobotNotes::Note(const sim::Simulation& s) {
  for (const auto& c : s.StateChanges()) {
    if (c.robot >= fsm_.size()) continue;
    auto [it, added] = fsm_[c.robot].try_emplace(c.change.machine, c.change.to);
    // A machine its controller did not report at the start (Reset) counts from its first
    // transition (its state before it is the transition's `from`, unknown until then).
    if (!added) {
      auto old = population_.find(c.change.machine + ":" + it->second);
      if (old != population_.end() && old->second > 0 && --old->second == 0) population_.erase(old);
      it->second = c.change.to;
    }
    ++population_[c.change.machine + ":" + c.change.to];
    changed_.push_back(c.robot);
    auto& t = transitions_[c.robot];
    t.push_back({c.change.tick, c.change.machine, c.change.from, c.change.to, c.change.label});
    if (t.size() > kKeptTransitions) t.pop_front();
  }
}

void RobotNotes::Logged(const std::string& prefix, const std::string& line) {
  if (prefix.empty()) return;
  std::lock_guard lock(log_mutex_);
  // Only robots' prefixes are kept, and only so many robots' lines (a prefix is an id).
  if (logs_.size() >= 100'000 && !logs_.count(prefix)) return;
  auto& lines = logs_[prefix];
  lines.push_back(line.size() > kMaxLogLineBytes ? line.substr(0, kMaxLogLineBytes) + "…" : line);
  if (lines.size() > kKeptLogLines) lines.pop_front();
}

std::vector<std::string> RobotNotes::Logs(const std::string& robot_id) const {
  std::lock_guard lock(log_mutex_);
  auto it = logs_.find(robot_id);
  if (it == logs_.end()) return {};
  return {it->second.begin(), it->second.end()};
}

std::string RobotNotes::FsmJson(const sim::Simulation& s, bool full) {
  if (!full && changed_.empty()) return {};
  std::vector<std::size_t> robots;
  if (full) {
    for (std::size_t r = 0; r < fsm_.size(); ++r)
      if (!fsm_[r].empty()) robots.push_back(r);
  } else {
    robots.swap(changed_);
    std::sort(robots.begin(), robots.end());
    robots.erase(std::unique(robots.begin(), robots.end()), robots.end());
  }
  changed_.clear();
  const auto& entities = s.GetSpace().Robots();
  std::string pairs;
  for (std::size_t r : robots) {
    if (r >= entities.size() || fsm_[r].empty()) continue;
    const auto& [machine, state] = *fsm_[r].begin();
    const std::string label = machine + ":" + state;
    auto [it, added] = label_ids_.try_emplace(label, labels_.size());
    if (added) labels_.push_back(label);
    pairs += (pairs.empty() ? "" : ",") + std::to_string(entities[r]->Index()) + "," + std::to_string(it->second);
  }
  std::string j = "{\"type\":\"fsm\",\"full\":" + std::string(full ? "true" : "false") + ",\"labels\":[";
  for (std::size_t i = 0; i < labels_.size(); ++i) j += (i ? "," : "") + Str(labels_[i]);
  j += "],\"changed\":[" + pairs + "],\"population\":{";
  bool first = true;
  for (const auto& [label, count] : population_) {
    j += (first ? "" : ",") + Str(label) + ":" + std::to_string(count);
    first = false;
  }
  return j + "}}";
}

std::map<std::string, std::string> ControllerParams(const ConfigDocument& document) {
  std::map<std::string, std::string> out;
  const auto controllers = document.Root().Child("controllers");
  if (!controllers) return out;
  for (const auto& c : controllers->Children()) {
    if (!c.Has("id")) continue;
    std::string j = "{";
    if (const auto params = c.Child("params"))
      for (const auto& name : params->AttributeNames())
        j += (j.size() > 1 ? "," : "") + Str(name) + ":" + Str(params->GetText(name));
    out[c.GetText("id")] = j + "}";
  }
  return out;
}

std::string InspectJson(const sim::Simulation& s, const RobotNotes& notes, const std::map<std::string, std::string>& params,
                        const std::string& id) {
  const sim::Entity* e = s.GetSpace().Find(id);
  if (!e) return "{\"type\":\"inspect_error\",\"text\":" + Str("no entity '" + id + "' in this run") + "}";
  const auto& p = e->body.position;
  std::string j = "{\"type\":\"inspect\",\"id\":" + Str(id) + ",\"entity_type\":" + Str(e->Type()) +
                  ",\"tick\":" + std::to_string(s.Tick()) + ",\"pose\":{\"x\":" + Num(p.x()) + ",\"y\":" + Num(p.y()) +
                  ",\"z\":" + Num(p.z()) + ",\"yaw\":" + Num(e->body.yaw.Value()) + "},\"leds\":[";
  if (e->leds)
    for (std::size_t i = 0; i < e->leds->leds.size(); ++i) j += (i ? "," : "") + ColorText(e->leds->leds[i].color);
  j += "]";
  if (e->wheels) j += ",\"wheels_cm_s\":[" + Num(e->wheels->left_cm_s) + "," + Num(e->wheels->right_cm_s) + "]";
  Overlay overlay;
  DrawPerception(s, *e, overlay);
  if (e->controllable) {
    const auto& c = *e->controllable;
    j += ",\"controller\":" + Str(c.config_id);
    if (auto it = params.find(c.config_id); it != params.end()) j += ",\"params\":" + it->second;
    // Every sensor with its readings, every actuator with its last values (the names alone
    // for a device the viewer cannot read).
    j += ",\"sensors\":[";
    for (std::size_t i = 0; i < c.sensor_names.size(); ++i) j += (i ? "," : "") + Str(c.sensor_names[i]);
    j += "],\"actuators\":[";
    for (std::size_t i = 0; i < c.actuator_names.size(); ++i) j += (i ? "," : "") + Str(c.actuator_names[i]);
    j += "]";
    if (c.host) {
      j += ",\"readings\":[";
      bool first = true;
      for (const auto& [name, sensor] : c.host->Sensors()) {
        j += std::string(first ? "" : ",") + "{\"name\":" + Str(name) + ",";
        first = false;
        if (!SensorReadings(*sensor, j)) j += "\"shown\":false";
        j += "}";
      }
      j += "],\"actuator_values\":[";
      first = true;
      for (const auto& [name, actuator] : c.host->Actuators()) {
        j += std::string(first ? "" : ",") + "{\"name\":" + Str(name) + ",";
        first = false;
        if (!ActuatorValues(*actuator, j)) j += "\"shown\":false";
        j += "}";
      }
      j += "]";
    }
    const auto& robots = s.GetSpace().Robots();
    for (std::size_t r = 0; r < robots.size() && r < notes.Robots(); ++r) {
      if (robots[r] != e) continue;
      j += ",\"fsm\":{";
      bool first = true;
      for (const auto& [machine, state] : notes.States(r)) {
        j += (first ? "" : ",") + Str(machine) + ":" + Str(state);
        first = false;
      }
      j += "},\"transitions\":[";
      first = true;
      for (const auto& t : notes.Transitions(r)) {
        j += std::string(first ? "" : ",") + "{\"tick\":" + std::to_string(t.tick) + ",\"machine\":" + Str(t.machine) +
             ",\"from\":" + Str(t.from) + ",\"to\":" + Str(t.to) + ",\"label\":" + Str(t.label) + "}";
        first = false;
      }
      j += "]";
      break;
    }
    j += ",\"log\":[";
    const auto lines = notes.Logs(id);
    for (std::size_t i = 0; i < lines.size(); ++i) j += (i ? "," : "") + Str(lines[i]);
    j += "]";
  }
  return j + ",\"overlay\":[" + overlay.json + "]}";
}

}  // namespace swarmanoid::webview
