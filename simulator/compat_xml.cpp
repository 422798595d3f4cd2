#include "simulator/compat_xml.h"

#include <tinyxml2.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "common/logging/log.h"

namespace swarmanoid::sim {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

// ARGoS3's named colours (its CColor constants), as "r,g,b": swarmanoid's own names differ in
// a few values (orange) and lack some (gray10..gray90, brown, purple).
const std::map<std::string, std::string> kArgosColors = {
    {"black", "0,0,0"},       {"white", "255,255,255"}, {"red", "255,0,0"},       {"green", "0,255,0"},
    {"blue", "0,0,255"},      {"magenta", "255,0,255"}, {"cyan", "0,255,255"},    {"yellow", "255,255,0"},
    {"orange", "255,140,0"},  {"brown", "165,42,42"},   {"purple", "160,32,240"}, {"gray10", "26,26,26"},
    {"gray20", "51,51,51"},   {"gray30", "77,77,77"},   {"gray40", "102,102,102"}, {"gray50", "127,127,127"},
    {"gray60", "153,153,153"}, {"gray70", "179,179,179"}, {"gray80", "204,204,204"}, {"gray90", "229,229,229"}};

// ARGoS3's names for the implementations of the devices swarmanoid has as "default".
const std::set<std::string> kArgosImplementations = {"default", "rot_z_only", "medium"};

// The foot-bot's omnidirectional camera, m above the floor (swarmanoid's and ARGoS3's).
constexpr double kOmnicamHeight = 0.288;
constexpr double kArgosOmnicamApertureDeg = 70.0;  // ARGoS3's default
constexpr int kMaxPayload = 10;                    // bytes of swarmanoid's range-and-bearing payload

// Robot types of ARGoS3 that swarmanoid lacks, with what to use instead.
const std::map<std::string, std::string> kMissingRobots = {
    {"pi-puck", "no pi-puck robot: use foot-bot (the closest wheeled robot)"},
    {"builderbot", "no builderbot robot: use foot-bot (wheels) or hand-bot (manipulation)"},
    {"drone", "no drone robot: use eye-bot (a flying robot)"},
    {"spiri", "no spiri robot: use eye-bot (a flying robot)"},
    {"block", "no block entity: use box"},
    {"prototype", "no prototype entity (ARGoS3's robot construction kit): use foot-bot, hand-bot or eye-bot"}};

// ARGoS3 devices swarmanoid lacks, with what to use instead.
const std::map<std::string, std::string> kMissingDevices = {
    {"eyebot_proximity", "the eye-bot has no proximity sensor here: use eyebot_distance_scanner"},
    {"colored_blob_perspective_camera",
     "ARGoS3's perspective camera looks ahead of the robot; swarmanoid's colored_blob_perspective_camera is the "
     "foot-bot's ceiling camera and has no counterpart: use colored_blob_omnidirectional_camera"},
    {"footbot_encoder", "use differential_steering (the wheels' speeds and distances)"},
    {"quadrotor_speed", "use quadrotor_position (position targets) or the eye-bot's eyebot_flight"},
    {"simple_radios", "use range_and_bearing"},
    {"tags", "use leds (and a camera)"},
    {"directional_leds", "use leds"},
    {"magnets", "use footbot_gripper"},
    {"pan_tilt_camera", "use eyebot_pan_tilt_camera"},
    {"camera", "use colored_blob_omnidirectional_camera (blobs), or render frames with <osmesa>"}};

struct RobotSettings {
  std::optional<double> rab_range;
  std::optional<int> rab_data_size;
  std::optional<double> omnicam_aperture_deg;
  std::set<std::string> robot_types;
  // Where each value came from, for conflicts: attribute -> line.
  std::map<std::string, int> lines;
};

std::vector<XMLElement*> Children(XMLElement* e, const char* name = nullptr) {
  std::vector<XMLElement*> out;
  if (!e) return out;
  for (XMLElement* c = e->FirstChildElement(name); c; c = c->NextSiblingElement(name)) out.push_back(c);
  return out;
}

int LineOf(const tinyxml2::XMLNode* e) {
  for (; e; e = e->Parent())
    if (e->GetLineNum() != 0) return e->GetLineNum();
  return 0;
}

std::string Text(const XMLElement* e, const char* attribute) {
  const char* v = e->Attribute(attribute);
  return v ? v : "";
}

class Translator {
 public:
  Translator(ConfigDocument& doc, std::string working_dir)
      : doc_(doc), file_(doc.FileName()), cwd_(std::move(working_dir)) {}

  Argos3Translation Run() {
    XMLElement* root = doc_.Xml().RootElement();
    result_.translated = true;
    for (XMLElement* c : Children(root)) {
      const std::string name = c->Name();
      if (name == "profiling") {
        Notice(c, "", "ARGoS3's profiler is not here; swarmanoid run --profile prints the time per tick phase");
        root->DeleteChild(c);
      }
    }
    if (XMLElement* framework = root->FirstChildElement("framework")) Framework(framework);
    // The arena first: the robots' ARGoS3 attributes become settings of their controllers.
    if (XMLElement* arena = root->FirstChildElement("arena")) Arena(arena);
    if (XMLElement* controllers = root->FirstChildElement("controllers")) Controllers(controllers);
    if (XMLElement* lf = root->FirstChildElement("loop_functions")) ResolvePath(lf, "library", true);
    if (XMLElement* engines = root->FirstChildElement("physics_engines")) Engines(engines);
    if (XMLElement* media = root->FirstChildElement("media")) Media(media);
    if (XMLElement* vis = root->FirstChildElement("visualization")) Visualization(vis);
    return std::move(result_);
  }

 private:
  // --- messages ------------------------------------------------------------------------------
  std::string Where(const XMLElement* e, const std::string& attribute) const {
    std::ostringstream out;
    out << file_ << ":" << LineOf(e) << ": <" << e->Name() << ">";
    if (!attribute.empty()) out << " attribute '" << attribute << "'";
    return out.str();
  }
  // One line per distinct thing: the first place it occurs, and how many more there are.
  void Notice(const XMLElement* e, const std::string& attribute, const std::string& message) {
    const std::string key = std::string(e->Name()) + "/" + attribute + "/" + message;
    auto it = notice_index_.find(key);
    if (it != notice_index_.end()) {
      ++notice_repeats_[it->second];
      RewriteNotice(it->second);
      return;
    }
    notice_index_[key] = result_.notices.size();
    notice_text_.push_back(Where(e, attribute) + ": " + message);
    notice_repeats_.push_back(0);
    result_.notices.push_back(notice_text_.back());
  }
  void RewriteNotice(std::size_t i) {
    result_.notices[i] = notice_text_[i] + " (and " + std::to_string(notice_repeats_[i]) + " more)";
  }
  [[noreturn]] void Fail(const XMLElement* e, const std::string& attribute, const std::string& message) const {
    throw ConfigError(file_, LineOf(e), e->Name(), attribute, message);
  }
  void Drop(XMLElement* e, const char* attribute, const std::string& message) {
    if (!e->Attribute(attribute)) return;
    Notice(e, attribute, message);
    e->DeleteAttribute(attribute);
  }
  double Number(const XMLElement* e, const char* attribute) const {
    const std::string text = Text(e, attribute);
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    while (end && *end == ' ') ++end;
    if (text.empty() || !end || *end != '\0' || !std::isfinite(v))
      Fail(e, attribute, "expected a number, found \"" + text + "\"");
    return v;
  }

  // A relative path ARGoS3 resolves against the working folder becomes absolute when it names
  // a file there (libraries: also with .so appended). Otherwise it is left for the loader,
  // whose error lists every place it looked.
  void ResolvePath(XMLElement* e, const char* attribute, bool library) {
    const char* value = e->Attribute(attribute);
    if (!value || !*value) return;
    const fs::path p(value);
    if (p.is_absolute()) return;
    std::vector<fs::path> candidates = {fs::path(cwd_) / p};
    if (library && p.extension() != ".so") candidates.push_back(fs::path(cwd_) / (p.string() + ".so"));
    for (const fs::path& c : candidates) {
      std::error_code ec;
      if (fs::is_regular_file(c, ec)) {
        e->SetAttribute(attribute, fs::weakly_canonical(c, ec).string().c_str());
        return;
      }
    }
  }

  // Controllers read their input files in Init with the working folder set to the run's output
  // folder: a <params> attribute (at any depth) naming an existing file inside the working folder,
  // as ARGoS3 would open it, is given as its absolute path. Nothing else is touched (an output
  // name does not exist yet; a name climbing out of the working folder stays relative).
  void InputFiles(XMLElement* e) {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const std::string value = a->Value();
      if (value.empty() || value.size() > 4096 || fs::path(value).is_absolute()) continue;
      // Within the working folder only: a name that climbs out of it ("../x") stays as it is.
      const fs::path relative = fs::path(value).lexically_normal();
      if (relative.empty() || *relative.begin() == "..") continue;
      std::error_code ec;
      const fs::path candidate = fs::path(cwd_) / value;
      if (!fs::is_regular_file(candidate, ec)) continue;
      const std::string absolute = fs::weakly_canonical(candidate, ec).string();
      Notice(e, a->Name(), "names a file of the working folder: read from " + absolute +
                               " (ARGoS3 code runs in the run's output folder here)");
      e->SetAttribute(a->Name(), absolute.c_str());
    }
    for (XMLElement* child : Children(e)) InputFiles(child);
  }

  // --- <framework> ---------------------------------------------------------------------------
  void Framework(XMLElement* framework) {
    if (XMLElement* system = framework->FirstChildElement("system")) {
      for (const char* a : {"method", "pin_threads"})
        Drop(system, a, "ARGoS3's thread scheduling option; swarmanoid spreads robots over the threads itself "
                        "(results do not depend on the thread count)");
    }
    if (XMLElement* experiment = framework->FirstChildElement("experiment")) {
      for (const char* a : {"real_time", "real_time_factor"})
        Drop(experiment, a, "ARGoS3 GUI pacing; swarmanoid runs as fast as it can");
      Drop(experiment, "visualization", "swarmanoid has no GUI to switch off");
      const std::string seed = Text(experiment, "random_seed");
      if (seed.empty() || seed == "0") {
        Notice(experiment, "random_seed",
               "ARGoS3 draws a seed from the clock when it is 0 or absent; swarmanoid runs are reproducible: "
               "seed 0 is used (pass --seed N for another)");
        experiment->SetAttribute("random_seed", "0");
      }
      const std::string length = Text(experiment, "length");
      if (length.empty() || std::strtod(length.c_str(), nullptr) == 0.0) result_.unbounded_length = true;
    }
  }

  // --- <arena> -------------------------------------------------------------------------------
  void Arena(XMLElement* arena) {
    Drop(arena, "positional_grid_size", "ARGoS3's spatial index setting; swarmanoid sizes its grids itself");
    {
      std::istringstream in(Text(arena, "size"));
      double x = 0, y = 0;
      char comma = 0;
      in >> x >> comma >> y;
      arena_diagonal_ = std::hypot(x, y);
    }
    for (XMLElement* e : Children(arena)) {
      const std::string name = e->Name();
      if (name == "distribute") {
        if (XMLElement* entity = e->FirstChildElement("entity"))
          for (XMLElement* proto : Children(entity)) Entity(proto, true);
      } else {
        Entity(e, false);
      }
    }
  }

  void Entity(XMLElement* e, bool distributed) {
    const std::string type = e->Name();
    if (auto it = kMissingRobots.find(type); it != kMissingRobots.end())
      Fail(e, "", "ARGoS3's <" + type + ">: swarmanoid has " + it->second);
    if (type == "foot-bot" || type == "eye-bot" || type == "e-puck" || type == "hand-bot") {
      Robot(e, type);
    } else if (type == "light") {
      Light(e, distributed);
    } else if (type == "floor") {
      Floor(e);
    } else if (type == "box" || type == "cylinder") {
      if (XMLElement* leds = e->FirstChildElement("leds"))
        Fail(leds, "", "ARGoS3's LEDs on a " + type + " are not here: place <light> entities at the LEDs' positions");
      const std::string movable = Text(e, "movable");
      if (movable == "true" && pushed_object_.empty())
        pushed_object_ = type + " '" + Text(e, "id") + "' (line " + std::to_string(LineOf(e)) + ")";
    }
  }

  void Robot(XMLElement* e, const std::string& type) {
    XMLElement* controller = e->FirstChildElement("controller");
    const std::string config = controller ? Text(controller, "config") : "";
    if (type == "eye-bot")
      flying_ = true;
    else
      ground_types_.insert(type);
    RobotSettings& s = settings_[config];
    s.robot_types.insert(type);
    auto take = [&](const char* attribute, auto& slot, auto value) {
      if (!e->Attribute(attribute)) return;
      if (slot && *slot != value)
        Fail(e, attribute,
             "robots running controller '" + config + "' differ in " + attribute + " (" + Text(e, attribute) +
                 " here, another value on line " + std::to_string(s.lines[attribute]) +
                 "): swarmanoid sets it on the controller's devices; give these robots a controller of their own");
      slot = value;
      s.lines[attribute] = LineOf(e);
      e->DeleteAttribute(attribute);
    };
    if (e->Attribute("rab_range")) take("rab_range", s.rab_range, Number(e, "rab_range"));
    if (e->Attribute("rab_data_size")) {
      const double n = Number(e, "rab_data_size");
      if (n < 1 || n > kMaxPayload || n != std::floor(n))
        Fail(e, "rab_data_size",
             "swarmanoid's range-and-bearing payload holds at most " + std::to_string(kMaxPayload) +
                 " bytes; use an integer from 1 to " + std::to_string(kMaxPayload) + ", found \"" +
                 Text(e, "rab_data_size") + "\"");
      take("rab_data_size", s.rab_data_size, static_cast<int>(n));
    }
    if (e->Attribute("omnidirectional_camera_aperture"))
      take("omnidirectional_camera_aperture", s.omnicam_aperture_deg, Number(e, "omnidirectional_camera_aperture"));
    for (const char* a : {"perspective_camera_front", "perspective_camera_aperture", "perspective_camera_focal_length",
                          "perspective_camera_range"})
      Drop(e, a, "ARGoS3's front perspective camera is not modelled here (no colored_blob_perspective_camera of that "
                 "kind)");
    for (const char* a : {"battery_model", "bat_model", "battery_capacity"})
      Drop(e, a, "swarmanoid's battery takes its settings on the battery sensor of the controller");
  }

  void Light(XMLElement* e, bool distributed) {
    Drop(e, "medium", "lights are in every <led> medium here (cameras see them through it); no medium needed");
    if (const char* color = e->Attribute("color")) {
      if (auto it = kArgosColors.find(color); it != kArgosColors.end()) e->SetAttribute("color", it->second.c_str());
    }
    // ARGoS3 places a light with attributes; swarmanoid with a <body> child (or <distribute>).
    const char* position = e->Attribute("position");
    const char* orientation = e->Attribute("orientation");
    if (position && !distributed) {
      if (e->FirstChildElement("body")) Fail(e, "position", "give the position once: as an attribute or in <body>");
      XMLElement* body = e->InsertNewChildElement("body");
      body->SetAttribute("position", position);
      if (orientation) body->SetAttribute("orientation", orientation);
    }
    e->DeleteAttribute("position");
    e->DeleteAttribute("orientation");
  }

  void Floor(XMLElement* e) {
    const std::string source = Text(e, "source");
    if (source == "loop_functions") {
      Drop(e, "pixels_per_meter",
           "ARGoS3's texture resolution for its GUI; ground sensors ask the loop functions' GetFloorColor directly, "
           "as in ARGoS3");
    } else if (source == "image") {
      ResolvePath(e, "path", false);
    }
  }

  // --- <controllers> -------------------------------------------------------------------------
  void Controllers(XMLElement* controllers) {
    for (XMLElement* c : Children(controllers)) {
      ResolvePath(c, "library", true);
      const std::string name = c->Name();
      if (name == "lua_controller") {
        LuaController(c);
        continue;
      }
      const RobotSettings& s = settings_[Text(c, "id")];
      if (XMLElement* params = c->FirstChildElement("params")) InputFiles(params);
      uses_gripper_ = uses_gripper_ || Device(c, "actuators", "footbot_gripper") != nullptr;
      for (const char* section : {"sensors", "actuators"})
        for (XMLElement* d : Children(c->FirstChildElement(section))) DeviceElement(d, section);
      // The layer's link to the robot: ARGoS3's LED 12 of a foot-bot (its beacon), and the
      // size of the range-and-bearing payload.
      XMLElement* actuators = c->FirstChildElement("actuators");
      if (!actuators) actuators = c->InsertNewChildElement("actuators");
      XMLElement* link = doc_.Xml().NewElement("argos3_robot");
      actuators->InsertFirstChild(link);
      link->SetAttribute("implementation", "default");
      if (s.rab_data_size) link->SetAttribute("rab_data_size", *s.rab_data_size);
      // Robot settings become device settings.
      if (XMLElement* rab = Device(c, "actuators", "range_and_bearing"); rab && s.rab_range && !rab->Attribute("range"))
        rab->SetAttribute("range", *s.rab_range);
      if (XMLElement* camera = Device(c, "sensors", "colored_blob_omnidirectional_camera");
          camera && !camera->Attribute("range")) {
        const double aperture = s.omnicam_aperture_deg.value_or(kArgosOmnicamApertureDeg);
        double range = aperture >= 89.9 ? arena_diagonal_ : kOmnicamHeight * std::tan(aperture * M_PI / 180.0);
        if (arena_diagonal_ > 0) range = std::min(range, arena_diagonal_);
        camera->SetAttribute("range", range);
      }
      for (const char* ring : {"footbot_light", "eyebot_light"})
        if (XMLElement* light = Device(c, "sensors", ring); light && !light->Attribute("range") && arena_diagonal_ > 0)
          light->SetAttribute("range", arena_diagonal_);
    }
  }

  static XMLElement* Device(XMLElement* controller, const char* section, const char* name) {
    XMLElement* devices = controller->FirstChildElement(section);
    return devices ? devices->FirstChildElement(name) : nullptr;
  }

  void DeviceElement(XMLElement* d, const char* section) {
    const std::string name = d->Name();
    if (auto it = kMissingDevices.find(name); it != kMissingDevices.end())
      Fail(d, "", std::string("ARGoS3's ") + (std::string(section) == "sensors" ? "sensor" : "actuator") + " <" + name +
                      "> has no counterpart here: " + it->second);
    const std::string impl = Text(d, "implementation");
    if (!impl.empty() && impl != "default" && kArgosImplementations.count(impl)) {
      Notice(d, "implementation", "ARGoS3's implementation '" + impl + "' runs as swarmanoid's 'default'");
      d->SetAttribute("implementation", "default");
    }
    Drop(d, "show_rays", "ARGoS3 GUI-only (draws the rays); ignored");
    // ARGoS3's foot-bot gripper grips movable boxes and cylinders too, not only robots.
    if (name == "footbot_gripper" && std::string(section) == "actuators" && !d->Attribute("objects"))
      d->SetAttribute("objects", true);
    if (name == "leds" && std::string(section) == "actuators")
      Drop(d, "medium", "every robot's LEDs are in the <led> media here (cameras see them); no medium needed");
  }

  // ARGoS3's <lua_controller> takes its script in <params script=...>; swarmanoid's on the
  // controller element.
  void LuaController(XMLElement* c) {
    XMLElement* params = c->FirstChildElement("params");
    if (params && params->Attribute("script")) {
      if (c->Attribute("script")) Fail(params, "script", "give the script once: on <lua_controller> or in <params>");
      c->SetAttribute("script", params->Attribute("script"));
      params->DeleteAttribute("script");
      ResolvePath(c, "script", false);
    }
    for (const char* section : {"sensors", "actuators"})
      for (XMLElement* d : Children(c->FirstChildElement(section))) DeviceElement(d, section);
    // The script was written for ARGoS3's robot table: its names are added to swarmanoid's.
    if (!c->Attribute("api")) c->SetAttribute("api", "argos3");
  }

  // --- <physics_engines> ---------------------------------------------------------------------
  void Engines(XMLElement* engines) {
    std::vector<XMLElement*> all = Children(engines);
    const bool several = all.size() > 1;
    const std::set<std::string>& ground = ground_types_;
    for (XMLElement* e : all) {
      const std::string name = e->Name();
      if (name == "dynamics2d") {
        const bool ode = !pushed_object_.empty() || uses_gripper_;
        const std::string why = !pushed_object_.empty() ? "the arena has an object robots push, " + pushed_object_
                                                         : "robots grip (footbot_gripper)";
        Notice(e, "", ode ? "ARGoS3's 2D dynamics engine runs on swarmanoid's ode (3D rigid bodies): " + why
                          : "ARGoS3's 2D dynamics engine runs on swarmanoid's kinematics2d (2D kinematics: a robot "
                            "that would overlap a body does not move that tick; nothing is pushed)");
        // (the notices name the file's own element: dropped before the rename)
        for (const char* a : {"iterations", "elasticity", "damping"})
          Drop(e, a, "an ARGoS3 dynamics2d solver setting; the engine here has its own");
        e->SetName(ode ? "ode" : "kinematics2d");
        XMLElement* boundaries = e->FirstChildElement("boundaries");
        if (boundaries) {
          Boundaries(e, boundaries, ground);
        } else if (several) {
          // Each ARGoS3 engine takes only the robots it has models for.
          for (const auto& t : ground) Select(e, t, nullptr);
          if (!pushed_object_.empty())
            for (const char* t : {"box", "cylinder"}) Select(e, t, nullptr);
        }
      } else if (name == "dynamics3d") {
        Notice(e, "", "ARGoS3's 3D dynamics engine runs on swarmanoid's ode");
        e->SetName("ode");
        e->DeleteChildren();
        for (const char* a : {"iterations", "default_friction", "gravity"}) e->DeleteAttribute(a);
      } else if (name == "pointmass3d") {
        Drop(e, "iterations", "an ARGoS3 solver setting; swarmanoid's pointmass3d steps once per tick");
        if (several && flying_ && !e->FirstChildElement("entities")) Select(e, "eye-bot", nullptr);
      }
    }
  }

  void Select(XMLElement* engine, const std::string& type, const std::string* region) {
    XMLElement* s = engine->InsertNewChildElement("entities");
    s->SetAttribute("type", type.c_str());
    if (region) {
      s->SetAttribute("region_min", region[0].c_str());
      s->SetAttribute("region_max", region[1].c_str());
    }
  }

  // ARGoS3's <boundaries>: a prism over a polygon. A rectangle maps onto swarmanoid's regions.
  void Boundaries(XMLElement* engine, XMLElement* boundaries, const std::set<std::string>& ground) {
    std::vector<std::pair<double, double>> points;
    XMLElement* sides = boundaries->FirstChildElement("sides");
    for (XMLElement* v : Children(sides, "vertex")) {
      std::istringstream in(Text(v, "point"));
      double x, y;
      char comma;
      if (!(in >> x >> comma >> y) || comma != ',') Fail(v, "point", "expected \"x,y\", found \"" + Text(v, "point") + "\"");
      points.emplace_back(x, y);
    }
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const auto& [x, y] : points) {
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    }
    bool rectangle = points.size() == 4;
    for (const auto& [x, y] : points) rectangle = rectangle && (x == x0 || x == x1) && (y == y0 || y == y1);
    if (!rectangle)
      Fail(sides ? sides : boundaries, "",
           "only rectangular ARGoS3 boundaries (4 vertices, sides along x and y) map onto swarmanoid's engine "
           "regions; select the engine's entities with <entities type=.. id=.. region_min=.. region_max=../>");
    Notice(boundaries, "",
           "ARGoS3's engine boundaries: swarmanoid gives an engine the entities inside its region when the experiment "
           "loads; they stay with it when they leave (ARGoS3 hands them over)");
    std::ostringstream lo, hi;
    lo << x0 << "," << y0;
    hi << x1 << "," << y1;
    const std::string region[2] = {lo.str(), hi.str()};
    engine->DeleteChild(boundaries);
    for (const auto& t : ground) Select(engine, t, region);
    for (const char* t : {"box", "cylinder"})
      if (!pushed_object_.empty()) Select(engine, t, region);
  }

  // --- <media>, <visualization> --------------------------------------------------------------
  void Media(XMLElement* media) {
    for (XMLElement* m : Children(media)) {
      const std::string name = m->Name();
      if (name == "led" || name == "range_and_bearing") {
        for (const char* a : {"index", "grid_size"})
          Drop(m, a, "ARGoS3's spatial index setting; swarmanoid's media index their points themselves");
      } else if (name == "tag" || name == "directional_led" || name == "simple_radio" || name == "radio") {
        Fail(m, "", "ARGoS3's <" + name + "> medium has no counterpart here: swarmanoid has <led> and <range_and_bearing>");
      }
    }
  }

  void Visualization(XMLElement* vis) {
    for (XMLElement* v : Children(vis)) {
      const std::string name = v->Name();
      if (name == "qt-opengl") {
        Notice(v, "", std::string("ARGoS3's GUI is not built here (no Qt): the run is headless") +
                          (v->FirstChildElement("user_functions") ? ", and its Qt user functions are not loaded" : "") +
                          "; run with --serve PORT to watch it in the browser viewer, or add <osmesa> for frames");
        vis->DeleteChild(v);
      }
    }
  }

  ConfigDocument& doc_;
  std::string file_;
  std::string cwd_;
  Argos3Translation result_;
  std::map<std::string, std::size_t> notice_index_;
  std::vector<std::string> notice_text_;
  std::vector<int> notice_repeats_;
  std::map<std::string, RobotSettings> settings_;  // controller id -> its robots' settings
  std::set<std::string> ground_types_;
  std::string pushed_object_;  // the first movable box or cylinder, for the notice
  bool uses_gripper_ = false;
  bool flying_ = false;
  double arena_diagonal_ = 0;
};

}  // namespace

bool IsArgos3Document(const ConfigDocument& document) {
  return document.Root().Valid() && document.Root().Name() == "argos-configuration";
}

Argos3Translation TranslateArgos3(ConfigDocument& document, const std::string& working_dir) {
  if (!IsArgos3Document(document)) return {};
  Argos3Translation t = Translator(document, working_dir).Run();
  // A simulation keeps a copy of the document (Clone): the copy is translated the same way.
  document.RecordRewrite([working_dir](ConfigDocument& d) { Translator(d, working_dir).Run(); });
  return t;
}

Argos3Translation TranslateArgos3AndNotify(ConfigDocument& document, bool notify) {
  std::error_code ec;
  const std::string cwd = fs::current_path(ec).string();
  Argos3Translation t = TranslateArgos3(document, cwd);
  if (notify)
    for (const auto& n : t.notices) LogInfo() << "ARGoS3: " << n;
  return t;
}

}  // namespace swarmanoid::sim
