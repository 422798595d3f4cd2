#include "simulator/experiment_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "common/control_interface/ci_controller.h"
#include "common/logging/log.h"
#include "simulator/hil/hil_bridge.h"
#include "simulator/media/medium.h"
#include "simulator/memory_budget.h"
#include "simulator/simulation.h"

namespace swarmanoid::sim {
namespace {

// Attributes every entity element accepts besides its type's own.
const std::vector<std::string> kEntityAttributes = {"id"};
constexpr std::uint64_t kMaxQuantity = 10'000'000;
// The longest run accepted (length x ticks_per_second, or --ticks): 31 years at 10 ticks per
// second. More is a mistake (length="1e12" at 1e6 ticks/s), not an experiment.
constexpr double kMaxTicks = 1e10;

std::vector<std::string> Concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// 1e18 as "1e+18", 600 as "600".
std::string FormatCount(double n) {
  std::ostringstream out;
  if (n < 1e15) out << static_cast<std::uint64_t>(n);
  else out << n;
  return out.str();
}

bool ValidId(const std::string& id) {
  if (id.empty()) return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

// The loader walks the document once, section by section, filling the simulation.
class ExperimentLoader {
 public:
  ExperimentLoader(Simulation& sim, const ConfigDocument& doc, const RunOptions& options)
      : sim_(sim), doc_(doc), options_(options) {
    const std::string file = doc.FileName();
    std::error_code ec;
    xml_dir_ = std::filesystem::path(file).parent_path().string();
    if (xml_dir_.empty()) xml_dir_ = ".";
  }

  void Load() {
    // An allocation that fails anywhere in here is an error naming what was being built.
    try {
      LoadSections();
    } catch (const std::bad_alloc&) {
      throw InputError(doc_.FileName() + ": out of memory while loading " + phase_ +
                       (estimated_bytes_ > 0 ? " (the entities were estimated at " + FormatBytes(estimated_bytes_) + ")" : ""));
    }
  }

 private:
  void LoadSections() {
    const ConfigNode root = doc_.Root();
    if (root.Name() != "swarmanoid-configuration" && root.Name() != "argos-configuration")
      root.Fail("expected the root element <swarmanoid-configuration> (or <argos-configuration>)");
    root.CheckAttributes({});
    root.CheckChildren({"framework", "controllers", "loop_functions", "arena", "physics_engines",
                        "media", "visualization"});
    // Section by section, through the simulation's build API (simulation.h), in its order.
    phase_ = "<framework>";
    LoadFramework(root.RequiredChild("framework"));
    phase_ = "<controllers>";
    LoadControllers(root.RequiredChild("controllers"));
    phase_ = "<arena>";
    LoadArena(root.RequiredChild("arena"));
    phase_ = "<physics_engines>";
    LoadEngines(root.RequiredChild("physics_engines"));
    phase_ = "<media>";
    if (auto media = root.Child("media")) LoadMedia(*media);
    phase_ = "the robots' controllers, sensors and actuators";
    WireRobots();
    phase_ = "<loop_functions>";
    if (auto lf = root.Child("loop_functions")) LoadLoopFunctions(*lf);
    phase_ = "<visualization>";
    if (options_.frame) LoadFrame(root.Child("visualization"));
    else if (auto vis = root.Child("visualization")) LoadVisualizations(*vis);
    if (options_.require_end && sim_.MaxTicks() == 0 && !sim_.GetLoopFunctions())
      throw InputError(doc_.FileName() + ": the experiment has length 0 and no loop functions to stop it; set "
                       "<experiment length> or pass --ticks");
    // Outputs are opened only now that the whole file has loaded: a fault anywhere in it leaves
    // earlier results as they were.
    phase_ = "the outputs";
    sim_.Outputs().Open(doc_, sim_.Loader().Loaded());
    phase_ = "the spatial index, the engines' set-up and the media";
    sim_.Start();
  }

  struct ControllerConfig {
    ConfigNode node;
    const PluginInfo* info = nullptr;
  };

  // --- <framework> ---------------------------------------------------------------------------
  void LoadFramework(const ConfigNode& framework) {
    framework.CheckAttributes({});
    framework.CheckChildren({"system", "experiment"});
    unsigned threads = 1;
    if (auto system = framework.Child("system")) {
      system->CheckAttributes({"threads"});
      threads = system->GetInRange<unsigned>("threads", 1u, 0u, 256u);
    }
    const ConfigNode experiment = framework.RequiredChild("experiment");
    experiment.CheckAttributes({"length", "ticks_per_second", "random_seed"});
    const double length = experiment.GetInRange<double>("length", 0.0, 0.0, 1e12);
    Framework f;
    f.ticks_per_second = experiment.GetPositive("ticks_per_second", std::nullopt);
    if (f.ticks_per_second > 1e6)
      experiment.Fail("expected at most 1000000 ticks per second, found " +
                          experiment.GetText("ticks_per_second"),
                      "ticks_per_second");
    f.seed = experiment.Get<std::uint64_t>("random_seed", 0);
    const double ticks = std::round(length * f.ticks_per_second);
    if (ticks > kMaxTicks && !options_.ticks)
      experiment.Fail("expected at most " + FormatCount(kMaxTicks) + " ticks (length x ticks_per_second), found " +
                          experiment.GetText("length") + " s x " + experiment.GetText("ticks_per_second") +
                          " ticks per second = " + FormatCount(ticks) + " ticks",
                      "length");
    f.max_ticks = static_cast<std::uint64_t>(std::llround(length * f.ticks_per_second));
    if (options_.seed) f.seed = *options_.seed;
    if (options_.threads) threads = *options_.threads;
    if (options_.ticks) {
      if (static_cast<double>(*options_.ticks) > kMaxTicks)
        throw InputError("--ticks " + std::to_string(*options_.ticks) + ": expected at most " + FormatCount(kMaxTicks) +
                         " ticks");
      f.max_ticks = *options_.ticks;
    }
    f.threads = std::max(1u, threads);
    sim_.SetFramework(f);
    sim_.SetProfiling(options_.profile);
  }

  // --- <controllers> -------------------------------------------------------------------------
  void LoadControllers(const ConfigNode& controllers) {
    controllers.CheckAttributes({});
    for (const ConfigNode& c : controllers.Children()) {
      // script="..." (and api="...") belong to scripted controllers (checked below, once the type
      // is known).
      c.CheckAttributes({"id", "library", "script", "api"});
      const std::string id = c.GetText("id");
      if (!ValidId(id)) c.Fail("expected an id of letters, digits, '_', '-' or '.', found \"" + id + "\"", "id");
      if (controllers_.count(id))
        c.Fail("duplicate controller id '" + id + "' (first defined on line " +
                   std::to_string(controllers_[id].node.Line()) + ")",
               "id");
      std::string library;
      if (c.Has("library")) {
        try {
          library = sim_.Loader().Load(c.GetText("library"), xml_dir_);
        } catch (const InputError& e) {
          c.Fail(e.what(), "library");
        }
      }
      const auto* entry = sim_.Registry().Find("controller", c.Name());
      if (!entry) {
        std::string message = "no controller type <" + c.Name() + "> is registered";
        if (!library.empty()) {
          message += " by " + library;
          std::string names;
          for (const auto* e : sim_.Registry().All())
            if (e->info.kind == "controller" && e->info.library == library) names += " " + e->info.name;
          message += names.empty() ? " (it registers no controller)" : "; it registers:" + names;
        } else {
          message += " (is the library attribute missing?)";
        }
        const std::string near = NearestName(c.Name(), sim_.Registry().Names("controller"));
        if (!near.empty()) message += "; did you mean <" + near + ">?";
        c.Fail(message);
      }
      {
        const auto declared = entry->info.ParameterNames();
        const bool scripted = std::find(declared.begin(), declared.end(), "script") != declared.end();
        for (const char* a : {"script", "api"})
          if (c.Has(a) && (!scripted || std::find(declared.begin(), declared.end(), a) == declared.end()))
            c.Fail("<" + c.Name() + "> takes no " + a + " (only scripted controllers such as <lua_controller> do)", a);
      }
      c.CheckChildren({"actuators", "sensors", "params"});
      for (const char* section : {"actuators", "sensors"}) {
        auto devices = c.Child(section);
        if (!devices) continue;
        devices->CheckAttributes({});
        const std::string kind = std::string(section) == "sensors" ? "sensor" : "actuator";
        for (const ConfigNode& d : devices->Children()) DeviceInfo(kind, d);
      }
      if (auto params = c.Child("params"); params && !entry->info.open_parameters)
        params->CheckAttributes(entry->info.ParameterNames());
      controllers_[id] = ControllerConfig{c, &entry->info};
    }
  }

  // The registry entry of a device element, checking its name and attributes.
  const PluginRegistry::Entry& DeviceInfo(const std::string& kind, const ConfigNode& d) {
    const std::string impl = d.Get<std::string>("implementation", "default");
    const std::string key = d.Name() + ":" + impl;
    const auto* entry = sim_.Registry().Find(kind, key);
    if (!entry) {
      // Unknown device, or a known device without that implementation?
      std::vector<std::string> devices, impls;
      for (const auto& n : sim_.Registry().Names(kind)) {
        const std::string dev = n.substr(0, n.find(':'));
        if (std::find(devices.begin(), devices.end(), dev) == devices.end()) devices.push_back(dev);
        if (dev == d.Name()) impls.push_back(n.substr(n.find(':') + 1));
      }
      if (!impls.empty()) {
        std::string known;
        for (const auto& i : impls) known += " " + i;
        d.Fail("the " + kind + " <" + d.Name() + "> has no implementation '" + impl +
                   "'; available:" + known,
               "implementation");
      }
      std::string message = "unknown " + kind + " <" + d.Name() + ">";
      const std::string near = NearestName(d.Name(), devices);
      if (!near.empty()) message += "; did you mean <" + near + ">?";
      d.Fail(message);
    }
    d.CheckAttributes(Concat({"implementation"}, entry->info.ParameterNames()));
    return *entry;
  }

  // --- <arena> -------------------------------------------------------------------------------
  void LoadArena(const ConfigNode& arena) {
    arena.CheckAttributes({"size", "center"});
    const math::Vector3 size = arena.GetPositiveVector3("size", std::nullopt);
    const math::Vector3 center = arena.Get<math::Vector3>("center", math::Vector3(0, 0, 0.5 * size.z()));
    sim_.SetArena(size, center);
    floor_z_ = center.z() - 0.5 * size.z();

    std::vector<std::string> allowed = sim_.Registry().Names("entity");
    allowed.push_back("distribute");
    arena.CheckChildren(allowed);

    // Static entities first, so that every movable one is checked against all of them (the
    // simulation checks the arena's bounds and the overlaps).
    std::vector<std::pair<ConfigNode, std::unique_ptr<Entity>>> movables;
    for (const ConfigNode& child : arena.Children()) {
      if (child.Name() == "distribute") continue;
      auto entity = BuildEntity(child, child.GetText("id"), std::nullopt);
      if (entity->body.movable) movables.emplace_back(child, std::move(entity));
      else Add(child, std::move(entity));
    }
    for (auto& [node, entity] : movables) Add(node, std::move(entity));
    int block = 0;
    for (const ConfigNode& d : arena.Children("distribute")) Distribute(d, block++);
  }

  // The memory a distributed entity is expected to take (simulator/memory_budget.h).
  std::uint64_t EstimateBytes(const ConfigNode& proto) {
    const auto* entry = sim_.Registry().Find("entity", proto.Name());
    if (!entry) sim_.Registry().ThrowUnknown("entity", proto.Name());
    const auto type = entry->factory();
    const auto* entity_type = dynamic_cast<const EntityType*>(type.get());
    const bool robot = entity_type && entity_type->IsRobot();
    std::size_t devices = 0;
    if (auto controller = proto.Child("controller"); robot && controller && controller->Has("config")) {
      if (auto it = controllers_.find(controller->GetText("config")); it != controllers_.end())
        for (const char* section : {"sensors", "actuators"})
          if (auto list = it->second.node.Child(section)) devices += list->Children().size();
    }
    return EstimateEntityBytes(robot, devices);
  }

  Entity& Add(const ConfigNode& node, std::unique_ptr<Entity> entity) {
    try {
      return sim_.AddEntity(std::move(entity), may_overlap_);
    } catch (const ConfigError&) {
      throw;
    } catch (const InputError& e) {
      node.Fail(e.what());
    }
  }

  struct Pose {
    math::Vector3 position;
    math::Vector3 orientation_deg;  // yaw, pitch, roll
  };

  std::unique_ptr<Entity> BuildEntity(const ConfigNode& xml, const std::string& id,
                                      const std::optional<Pose>& pose) {
    const auto* entry = sim_.Registry().Find("entity", xml.Name());
    if (!entry) sim_.Registry().ThrowUnknown("entity", xml.Name());
    const auto entity_type = sim_.Registry().Create<EntityType>("entity", xml.Name());
    xml.CheckAttributes(Concat(kEntityAttributes, entry->info.ParameterNames()));
    std::vector<std::string> children = {"body"};
    if (entity_type->IsRobot()) children.push_back("controller");
    xml.CheckChildren(Concat(children, entity_type->Children()));
    if (!ValidId(id)) xml.Fail("expected an id of letters, digits, '_', '-' or '.', found \"" + id + "\"", "id");
    if (Entity* other = sim_.GetSpace().Find(id); other || pending_ids_.count(id))
      xml.Fail("duplicate id '" + id + "'", "id");
    pending_ids_.insert({id, true});

    auto e = sim_.MakeEntity(xml.Name(), id, xml);
    entity_nodes_.emplace(e.get(), xml);

    Pose p;
    if (pose) {
      p = *pose;
      if (auto body = xml.Child("body")) body->Fail("a distributed entity takes its pose from <distribute>; remove <body>");
    } else if (e->FindPart<FloorPart>() && !xml.Child("body")) {
      // The floor may leave its pose out: the arena's centre, on the floor.
      p.position = sim_.GetSpace().ArenaCenter();
      p.position.z() = floor_z_;
      p.orientation_deg = math::Vector3(0, 0, 0);
    } else {
      const ConfigNode body = xml.RequiredChild("body");
      body.CheckAttributes({"position", "orientation"});
      body.CheckChildren({});
      p.position = body.Get<math::Vector3>("position");
      p.orientation_deg = body.Get<math::Vector3>("orientation", math::Vector3(0, 0, 0));
    }
    sim_.SetDrawnPose(*e, p.position, p.orientation_deg, true);

    if (entity_type->IsRobot()) {
      const ConfigNode controller = xml.RequiredChild("controller");
      controller.CheckAttributes({"config", "hil"});
      controller.CheckChildren({});
      const std::string config = controller.GetText("config");
      auto it = controllers_.find(config);
      if (it == controllers_.end()) {
        std::vector<std::string> ids;
        for (const auto& [cid, c] : controllers_) ids.push_back(cid);
        std::string message = "unknown controller config '" + config + "'";
        const std::string near = NearestName(config, ids);
        if (!near.empty()) message += "; did you mean '" + near + "'?";
        else if (ids.empty()) message += "; <controllers> defines none";
        controller.Fail(message, "config");
      }
      e->controllable->config_id = config;
      // hil="PORT": this robot's controller runs outside (simulator/hil/); checked when wired.
      if (controller.Has("hil")) hil_nodes_.emplace(id, controller);
      robot_nodes_.emplace(e.get(), xml);
    }
    return e;
  }

  // --- <distribute> --------------------------------------------------------------------------
  // Draws a pose from a <position>/<orientation> generator.
  class Generator {
   public:
    Generator(const ConfigNode& node, bool is_orientation) {
      method_ = node.GetText("method");
      if (method_ == "uniform") {
        node.CheckAttributes({"method", "min", "max"});
        min_ = node.Get<math::Vector3>("min");
        max_ = node.Get<math::Vector3>("max");
        for (int i = 0; i < 3; ++i)
          if (min_[i] > max_[i]) node.Fail("expected min <= max in every component", "max");
      } else if (method_ == "gaussian") {
        node.CheckAttributes({"method", "mean", "std_dev"});
        min_ = node.Get<math::Vector3>("mean");
        max_ = node.Get<math::Vector3>("std_dev");
        for (int i = 0; i < 3; ++i)
          if (max_[i] < 0) node.Fail("expected non-negative standard deviations", "std_dev");
      } else if (method_ == "constant") {
        node.CheckAttributes({"method", "values"});
        min_ = node.Get<math::Vector3>("values");
      } else if (method_ == "grid" && !is_orientation) {
        node.CheckAttributes({"method", "center", "distances", "layout"});
        min_ = node.Get<math::Vector3>("center");
        max_ = node.Get<math::Vector3>("distances");
        if (max_.minCoeff() < 0) node.Fail("expected 3 non-negative distances, found \"" + node.GetText("distances") + "\"", "distances");
        const math::Vector3 layout = node.GetPositiveVector3("layout", std::nullopt);
        for (int i = 0; i < 3; ++i) layout_[i] = static_cast<std::uint64_t>(std::llround(layout[i]));
      } else {
        node.Fail(std::string("expected method uniform, gaussian, constant") +
                      (is_orientation ? "" : " or grid") + ", found \"" + method_ + "\"",
                  "method");
      }
    }
    math::Vector3 Draw(RandomStream& random, std::uint64_t k) const {
      math::Vector3 v;
      if (method_ == "uniform") {
        for (int i = 0; i < 3; ++i) v[i] = random.Uniform(min_[i], max_[i]);
      } else if (method_ == "gaussian") {
        for (int i = 0; i < 3; ++i) v[i] = random.Gaussian(min_[i], max_[i]);
      } else if (method_ == "constant") {
        v = min_;
      } else {  // grid: fills x first, then y, then z, centred on `center`
        const std::uint64_t ix = k % layout_[0], iy = (k / layout_[0]) % layout_[1],
                            iz = k / (layout_[0] * layout_[1]);
        const std::uint64_t idx[3] = {ix, iy, iz};
        for (int i = 0; i < 3; ++i)
          v[i] = min_[i] + (static_cast<double>(idx[i]) - 0.5 * static_cast<double>(layout_[i] - 1)) * max_[i];
      }
      return v;
    }
    bool Deterministic() const { return method_ == "constant" || method_ == "grid"; }
    std::uint64_t Capacity() const { return method_ == "grid" ? layout_[0] * layout_[1] * layout_[2] : UINT64_MAX; }

   private:
    std::string method_;
    math::Vector3 min_ = {0, 0, 0}, max_ = {0, 0, 0};
    std::uint64_t layout_[3] = {1, 1, 1};
  };

  void Distribute(const ConfigNode& d, int block) {
    d.CheckAttributes({});
    d.CheckChildren({"position", "orientation", "entity"});
    Generator position(d.RequiredChild("position"), false);
    Generator orientation(d.RequiredChild("orientation"), true);
    const ConfigNode spec = d.RequiredChild("entity");
    spec.CheckAttributes({"quantity", "max_trials", "base_num"});
    const auto quantity = spec.Get<std::uint64_t>("quantity");
    if (quantity == 0 || quantity > kMaxQuantity)
      spec.Fail("expected a quantity in [1, " + std::to_string(kMaxQuantity) + "], found " +
                    spec.GetText("quantity"),
                "quantity");
    if (quantity > position.Capacity())
      spec.Fail("the grid layout holds " + std::to_string(position.Capacity()) +
                    " positions but quantity is " + std::to_string(quantity),
                "quantity");
    const auto max_trials = spec.GetInRange<unsigned>("max_trials", 100u, 1u, 1000000u);
    const auto base = spec.Get<std::uint64_t>("base_num", 0);
    const auto prototypes = spec.Children();
    if (prototypes.size() != 1)
      spec.Fail("expected exactly one entity element inside <entity>, found " + std::to_string(prototypes.size()));
    const ConfigNode& proto = prototypes.front();
    const std::string prefix = proto.GetText("id");

    // What the entities will take, before a single one is built: refused when it cannot fit.
    const std::uint64_t each = EstimateBytes(proto);
    const std::uint64_t needed = estimated_bytes_ + quantity * each;
    const std::uint64_t available = AvailableMemoryBytes();
    if (needed > available)
      spec.Fail(std::to_string(quantity) + " <" + proto.Name() + "> need about " + FormatBytes(quantity * each) +
                    " (about " + FormatBytes(each) + " each" +
                    (estimated_bytes_ > 0 ? ", after " + FormatBytes(estimated_bytes_) + " for the entities before" : "") +
                    "), more than the " + FormatBytes(available) +
                    " of memory this process may still allocate: lower the quantity",
                "quantity");
    estimated_bytes_ = needed;
    phase_ = "the <distribute> on line " + std::to_string(d.Line()) + " (" + std::to_string(quantity) + " <" +
             proto.Name() + ">)";

    // The draws are kept: Simulation::Reset draws the block again with its new seed.
    Distribution distribution;
    distribution.stream = "distribute/" + std::to_string(block);
    distribution.draw = [position, orientation](RandomStream& random, std::uint64_t k, math::Vector3& p,
                                                math::Vector3& o) {
      p = position.Draw(random, k);
      o = orientation.Draw(random, k);
    };
    distribution.trials = position.Deterministic() && orientation.Deterministic() ? 1 : max_trials;
    distribution.xml = d;
    RandomStream random = sim_.MakeStream(distribution.stream);
    for (std::uint64_t k = 0; k < quantity; ++k) {
      const std::string id = prefix + std::to_string(base + k);
      std::unique_ptr<Entity> entity;
      bool placed = false;
      std::string with;
      for (unsigned t = 0; t < distribution.trials && !placed; ++t) {
        Pose pose;
        distribution.draw(random, k, pose.position, pose.orientation_deg);
        if (!entity) entity = BuildEntity(proto, id, pose);
        else sim_.SetDrawnPose(*entity, pose.position, pose.orientation_deg, false);
        placed = sim_.DrawnPoseFits(*entity, &with);
      }
      if (!placed) d.Fail(Simulation::CannotPlaceMessage(id, k, quantity, distribution.trials, with));
      distribution.entities.push_back(&Add(proto, std::move(entity)));
    }
    sim_.AddDistribution(std::move(distribution));
  }

  // --- <physics_engines> ---------------------------------------------------------------------
  // Several engines may run at once; each says what it owns with <entities> children:
  //
  //   <kinematics2d id="k2d"><entities type="foot-bot"/></kinematics2d>
  //   <ode id="ode"><entities id="hb*"/><entities type="box" region_min="-1,-1" region_max="1,1"/></ode>
  //   <pointmass3d id="pm"><entities type="eye-bot"/></pointmass3d>
  //
  // One <entities> selects the movable entities that match all of its attributes: `type` (the
  // entity's element name), `id` (a pattern: '*' any run of characters, '?' one character) and
  // `region_min`/`region_max` (x,y in m: the body's position at load time, bounds included).
  // Several <entities> of one engine add up. An engine with no <entities> is a default engine:
  // it takes each movable entity that no engine selects and that it can move (CanOwn), so a
  // one-engine experiment needs no selection. Every movable entity belongs to exactly one
  // engine; otherwise loading fails: selected by two engines (at the second selection, naming
  // the first), selected by an engine that cannot move it, claimed by two default engines, or
  // owned by none (at the entity's element). Static entities are never owned.
  struct Selector {
    ConfigNode node;
    std::string type, id_pattern;
    bool has_region = false;
    math::Vector2 region_min = {0, 0}, region_max = {0, 0};
    std::size_t matched = 0;
  };

  static bool MatchPattern(const char* pattern, const char* text) {
    // '*' matches any run (backtracking on the last star), '?' one character.
    const char* star = nullptr;
    const char* resume = nullptr;
    while (*text) {
      if (*pattern == '?' || *pattern == *text) {
        ++pattern;
        ++text;
      } else if (*pattern == '*') {
        star = pattern++;
        resume = text;
      } else if (star) {
        pattern = star + 1;
        text = ++resume;
      } else {
        return false;
      }
    }
    while (*pattern == '*') ++pattern;
    return *pattern == '\0';
  }

  std::vector<Selector> ReadSelectors(const ConfigNode& engine) {
    std::vector<Selector> selectors;
    const std::vector<std::string> types = sim_.Registry().Names("entity");
    for (const ConfigNode& e : engine.Children("entities")) {
      e.CheckAttributes({"type", "id", "region_min", "region_max"});
      e.CheckChildren({});
      Selector sel;
      sel.node = e;
      if (e.Has("type")) {
        sel.type = e.GetText("type");
        if (std::find(types.begin(), types.end(), sel.type) == types.end()) {
          std::string message = "unknown entity type '" + sel.type + "'";
          const std::string near = NearestName(sel.type, types);
          if (!near.empty()) message += "; did you mean '" + near + "'?";
          e.Fail(message, "type");
        }
      }
      if (e.Has("id")) {
        sel.id_pattern = e.GetText("id");
        if (sel.id_pattern.empty()) e.Fail("expected an id or an id pattern ('*', '?'), found \"\"", "id");
      }
      if (e.Has("region_min") || e.Has("region_max")) {
        sel.has_region = true;
        sel.region_min = e.Get<math::Vector2>("region_min");
        sel.region_max = e.Get<math::Vector2>("region_max");
        if (sel.region_min.x() > sel.region_max.x() || sel.region_min.y() > sel.region_max.y())
          e.Fail("expected region_min <= region_max in x and y", "region_max");
      }
      if (sel.type.empty() && sel.id_pattern.empty() && !sel.has_region)
        e.Fail("expected at least one of type, id, or region_min and region_max");
      selectors.push_back(std::move(sel));
    }
    return selectors;
  }

  static bool Selects(const Selector& sel, const Entity& entity) {
    if (!sel.type.empty() && entity.Type() != sel.type) return false;
    if (!sel.id_pattern.empty() && !MatchPattern(sel.id_pattern.c_str(), entity.Id().c_str())) return false;
    if (sel.has_region) {
      const math::Vector2 p = entity.body.position.head<2>();
      if (p.x() < sel.region_min.x() || p.x() > sel.region_max.x() || p.y() < sel.region_min.y() ||
          p.y() > sel.region_max.y())
        return false;
    }
    return true;
  }

  void LoadEngines(const ConfigNode& engines) {
    engines.CheckAttributes({});
    engines.CheckChildren(sim_.Registry().Names("physics_engine"));
    std::map<std::string, int> ids;
    std::vector<std::vector<Selector>> selectors;
    for (const ConfigNode& e : engines.Children()) {
      const auto* entry = sim_.Registry().Find("physics_engine", e.Name());
      e.CheckAttributes(Concat({"id"}, entry->info.ParameterNames()));
      const std::string id = e.GetText("id");
      if (ids.count(id)) e.Fail("duplicate engine id '" + id + "'", "id");
      ids[id] = e.Line();
      selectors.push_back(ReadSelectors(e));
      engines_.push_back(&sim_.AddEngine(sim_.FromRegistry<PhysicsEngine>("physics_engine", e.Name()), id, e));
      engine_nodes_.push_back(e);
    }
    if (engines_.empty()) engines.Fail("expected at least one physics engine");
    const std::size_t n = engines_.size();
    auto describe = [&](std::size_t k) {
      return "engine '" + engines_[k]->Id() + "' (<" + engine_nodes_[k].Name() + "> on line " +
             std::to_string(engine_nodes_[k].Line()) + ")";
    };
    // Every movable entity belongs to exactly one engine.
    for (const auto& entity : sim_.GetSpace().Entities()) {
      if (!entity->body.movable) continue;
      const ConfigNode& where = EntityNode(*entity, engines);
      const std::string who = "'" + entity->Id() + "' (" + entity->Type() + ")";
      std::size_t owner = n;
      const Selector* chosen = nullptr;
      for (std::size_t k = 0; k < n; ++k) {
        for (Selector& sel : selectors[k]) {
          if (!Selects(sel, *entity)) continue;
          ++sel.matched;
          if (owner != n && owner != k)
            sel.node.Fail(who + " is selected by " + describe(owner) + " on line " +
                          std::to_string(chosen->node.Line()) + " and by " + describe(k) +
                          "; an entity belongs to exactly one engine");
          if (owner == n && !engines_[k]->CanOwn(*entity))
            sel.node.Fail(describe(k) + " selects " + who + " but cannot move it");
          if (owner == n) chosen = &sel;
          owner = k;
        }
      }
      if (owner == n) {
        // No selection: the default engines (no <entities>) that can move it.
        for (std::size_t k = 0; k < n; ++k) {
          if (!selectors[k].empty() || !engines_[k]->CanOwn(*entity)) continue;
          if (owner != n)
            where.Fail(who + " could belong to " + describe(owner) + " and to " + describe(k) +
                       "; an entity belongs to exactly one: select it with <entities> in one of them");
          owner = k;
        }
      }
      if (owner == n) {
        std::string engines_list;
        for (std::size_t k = 0; k < n; ++k) engines_list += (k ? ", " : "") + describe(k);
        where.Fail(who + " is movable but belongs to no physics engine (engines: " + engines_list +
                   "); select it with <entities type=\"" + entity->Type() + "\"/> (or id=, region_min/region_max=) "
                   "in the engine that should move it");
      }
      sim_.AssignEngine(*entity, *engines_[owner]);
    }
    // Selection by region depends on where an entity starts: Reset asks again.
    bool by_region = false;
    for (const auto& list : selectors)
      for (const Selector& sel : list) by_region = by_region || sel.has_region;
    if (by_region) {
      sim_.SetEngineChooser([selectors, &sim = sim_](const Entity& entity) {
        const auto& engines = sim.Engines();
        const std::size_t n = engines.size();
        const std::string who = "'" + entity.Id() + "' (" + entity.Type() + ")";
        std::size_t owner = n;
        for (std::size_t k = 0; k < n; ++k)
          for (const Selector& sel : selectors[k]) {
            if (!Selects(sel, entity)) continue;
            if (owner != n && owner != k)
              throw InputError("with seed " + std::to_string(sim.Seed()) + ", " + who + " starts where engines '" +
                               engines[owner]->Id() + "' and '" + engines[k]->Id() + "' both select it");
            owner = k;
          }
        for (std::size_t k = 0; k < n && owner == n; ++k)
          if (selectors[k].empty() && engines[k]->CanOwn(entity)) owner = k;
        if (owner == n)
          throw InputError("with seed " + std::to_string(sim.Seed()) + ", " + who +
                           " starts where no physics engine selects it");
        return owner;
      });
    }
    for (const auto& list : selectors)
      for (const Selector& sel : list)
        if (sel.matched == 0)
          LogWarning() << sel.node.File() << ":" << sel.node.Line() << ": <entities> selects no movable entity";
  }

  // The element an entity came from (its <distribute> prototype for distributed ones).
  const ConfigNode& EntityNode(const Entity& entity, const ConfigNode& fallback) const {
    auto it = entity_nodes_.find(&entity);
    return it == entity_nodes_.end() ? fallback : it->second;
  }

  // --- <media> -------------------------------------------------------------------------------
  // Each child is a medium plugin by its registered name: <led id="leds" cell="1"/>,
  // <range_and_bearing id="rab" cell="2"/>, or one a plugin library adds. Devices name theirs
  // with medium="..." (or use the only one of its kind).
  void LoadMedia(const ConfigNode& media) {
    media.CheckAttributes({});
    media.CheckChildren(sim_.Registry().Names("medium"));
    for (const ConfigNode& m : media.Children()) {
      const auto* entry = sim_.Registry().Find("medium", m.Name());
      m.CheckAttributes(Concat({"id"}, entry->info.ParameterNames()));
      m.CheckChildren({});
      const std::string id = m.GetText("id");
      if (!ValidId(id)) m.Fail("expected an id of letters, digits, '_', '-' or '.', found \"" + id + "\"", "id");
      if (sim_.FindMedium(id)) m.Fail("duplicate medium id '" + id + "'", "id");
      sim_.AddMedium(sim_.FromRegistry<Medium>("medium", m.Name()), id, m);
    }
  }

  // --- robots: controllers, sensors, actuators -----------------------------------------------
  void WireRobots() {
    const auto& robots = sim_.GetSpace().Robots();
    const std::map<std::string, std::string> hil = HilEndpoints();
    for (std::size_t i = 0; i < robots.size(); ++i) WireRobot(*robots[i], hil);
  }

  // Its devices and its controller (or the bridge to its hardware-in-the-loop controller).
  void WireRobot(Entity& robot, const std::map<std::string, std::string>& hil) {
    {
      const ConfigNode& robot_node = robot_nodes_.at(&robot);
      const ControllerConfig& config = controllers_.at(robot.controllable->config_id);
      for (const char* section : {"sensors", "actuators"}) {
        auto devices = config.node.Child(section);
        if (!devices) continue;
        const bool sensors = std::string(section) == "sensors";
        for (const ConfigNode& d : devices->Children()) {
          const auto& entry = DeviceInfo(sensors ? "sensor" : "actuator", d);
          const auto carriers = sim_.Registry().Carriers(entry.info);
          if (!carriers.empty() && std::find(carriers.begin(), carriers.end(), robot.Type()) == carriers.end()) {
            std::string list;
            for (const auto& c : carriers) list += (list.empty() ? "" : ", ") + c;
            d.Fail("the " + robot.Type() + " '" + robot.Id() + "' (line " +
                   std::to_string(robot_node.Line()) + ") has no " + (sensors ? "sensor" : "actuator") +
                   " <" + d.Name() + ">; it is a device of: " + list);
          }
          try {
            if (sensors)
              sim_.AddSensor(robot, d.Name(), sim_.FromRegistry<SimulatedSensor>("sensor", entry.info.name), d);
            else
              sim_.AddActuator(robot, d.Name(), sim_.FromRegistry<SimulatedActuator>("actuator", entry.info.name), d);
          } catch (const ConfigError&) {
            throw;
          } catch (const InputError& e) {
            d.Fail("robot '" + robot.Id() + "': " + e.what());
          }
        }
      }
      const std::string label = "controller '" + robot.controllable->config_id + "'";
      const auto hil_it = hil.find(robot.Id());
      if (hil_it != hil.end()) {
        // Hardware-in-the-loop: a bridge stands in for the controller, which runs outside.
        try {
          const ControllablePart& part = *robot.controllable;
          std::vector<std::pair<std::string, CCI_Sensor*>> sensor_list;  // in the XML's order
          std::vector<std::pair<std::string, CCI_Actuator*>> actuator_list;
          for (std::size_t k = 0; k < part.sensors.size(); ++k)
            sensor_list.emplace_back(part.sensor_names[k], &part.sensors[k]->Interface());
          for (std::size_t k = 0; k < part.actuators.size(); ++k)
            actuator_list.emplace_back(part.actuator_names[k], &part.actuators[k]->Interface());
          auto bridge = std::make_unique<hil::HilBridge>(robot, sim_, config.node.Name(), std::move(sensor_list),
                                                         std::move(actuator_list), hil_it->second, HilTimeout());
          ControllerHost& host = sim_.HostController(robot, std::move(bridge), label);
          host.Wire();
          host.Controller().Init(ConfigNode());
        } catch (const ConfigError&) {
          throw;
        } catch (const InputError& e) {
          auto node = hil_nodes_.find(robot.Id());
          // The bridge's link errors name the robot and the endpoint already.
          const std::string what = e.what();
          const std::string message = what.rfind("robot " + robot.Id() + " ", 0) == 0
                                          ? what
                                          : "robot " + robot.Id() + " over HIL: " + what;
          if (node != hil_nodes_.end()) node->second.Fail(message, "hil");
          throw InputError(message);
        }
        return;
      }
      sim_.HostController(robot, sim_.FromRegistry<CCI_Controller>("controller", config.node.Name()), label,
                          config.node);
    }
  }

  // An entity added by the loop functions' Init (Simulation::AddEntityElement).
 public:
  Entity& AddLate(const ConfigNode& element, bool may_overlap) {
    may_overlap_ = may_overlap;
    // The controllers as loading checked them (their libraries are loaded).
    if (auto controllers = doc_.Root().Child("controllers"))
      for (const ConfigNode& c : controllers->Children())
        if (const auto* entry = sim_.Registry().Find("controller", c.Name()))
          controllers_[c.GetText("id")] = ControllerConfig{c, &entry->info};
    floor_z_ = sim_.GetSpace().FloorZ();
    Entity& e = Add(element, BuildEntity(element, element.GetText("id"), std::nullopt));
    if (hil_nodes_.count(e.Id()))
      hil_nodes_.at(e.Id()).Fail("a robot added by the loop functions cannot run over HIL; declare it in <arena>",
                                 "hil");
    if (e.body.movable) {
      PhysicsEngine* engine = nullptr;
      for (const auto& candidate : sim_.Engines())
        if (!engine && candidate->CanOwn(e)) engine = candidate.get();
      if (!engine) element.Fail("no physics engine of the experiment can move '" + e.Id() + "' (" + e.Type() + ")");
      sim_.AssignEngine(e, *engine);
    }
    if (e.IsRobot()) WireRobot(e, {});
    return e;
  }

 private:

  // Robot id -> endpoint of every HIL robot: the XML's hil= attributes, then the command line's
  // --hil (which wins). A --hil naming no robot is an error. An experiment file may only listen
  // on loopback (or a Unix-domain socket): other addresses take the command line, with a warning.
  std::map<std::string, std::string> HilEndpoints() const {
    std::map<std::string, std::string> endpoints;
    for (const auto& [id, node] : hil_nodes_) {
      const std::string text = node.GetText("hil");
      const std::string& robot_id = id;  // (a structured binding cannot be captured before C++20's clang 16)
      if (options_.hil.end() != std::find_if(options_.hil.begin(), options_.hil.end(),
                                             [&](const auto& h) { return h.first == robot_id; }))
        continue;  // the command line's wins
      ::swarmanoid::hil::Endpoint endpoint;
      try {
        endpoint = ::swarmanoid::hil::Endpoint::Parse(text);
      } catch (const InputError& e) {
        node.Fail("robot " + id + " over HIL: " + e.what(), "hil");
      }
      if (endpoint.kind == ::swarmanoid::hil::Endpoint::Kind::kTcp && !IsLoopback(endpoint.host))
        node.Fail("robot " + id + ": an experiment file may listen on loopback only (127.0.0.1, localhost or "
                  "unix:PATH), found \"" + text + "\"; to serve the robot on " + endpoint.host +
                  ", name it on the command line: --hil " + id + "@" + text,
                  "hil");
      endpoints[id] = text;
    }
    for (const auto& [id, endpoint] : options_.hil) {
      Entity* robot = sim_.GetSpace().Find(id);
      if (!robot || !robot->IsRobot()) {
        std::vector<std::string> ids;
        for (const auto& r : sim_.GetSpace().Robots()) ids.push_back(r->Id());
        std::string message = "--hil " + id + "@" + endpoint + ": the experiment has no robot '" + id + "'";
        const std::string near = NearestName(id, ids);
        if (!near.empty()) message += "; did you mean '" + near + "'?";
        throw InputError(message);
      }
      if (auto parsed = ::swarmanoid::hil::Endpoint::Parse(endpoint);
          parsed.kind == ::swarmanoid::hil::Endpoint::Kind::kTcp && !IsLoopback(parsed.host))
        LogWarning() << "hil: robot " << id << " listens on " << parsed.ToString()
                     << ", reachable from other machines (the link carries no authentication)";
      endpoints[id] = endpoint;
    }
    return endpoints;
  }
  // 127.0.0.0/8.
  static bool IsLoopback(const std::string& host) { return host.rfind("127.", 0) == 0; }
  double HilTimeout() const { return options_.hil_timeout_s.value_or(hil::kDefaultTimeoutS); }

  // --- <loop_functions>, <visualization> -----------------------------------------------------
  void LoadLoopFunctions(const ConfigNode& lf) {
    std::string library;
    if (lf.Has("library")) {
      try {
        library = sim_.Loader().Load(lf.GetText("library"), xml_dir_);
      } catch (const InputError& e) {
        lf.Fail(e.what(), "library");
      }
    }
    const std::string label = lf.GetText("label");
    const auto* entry = sim_.Registry().Find("loop_functions", label);
    if (!entry) {
      std::string known;
      for (const auto& n : sim_.Registry().Names("loop_functions")) known += " " + n;
      lf.Fail("no loop functions named '" + label + "' are registered" +
                  (known.empty() ? std::string() : "; known:" + known),
              "label");
    }
    if (!entry->info.open_parameters) lf.CheckAttributes(Concat({"library", "label"}, entry->info.ParameterNames()));
    sim_.SetLoopFunctions(sim_.FromRegistry<LoopFunctions>("loop_functions", label), lf);
  }

  void LoadVisualizations(const ConfigNode& vis) {
    vis.CheckAttributes({});
    vis.CheckChildren(Concat(sim_.Registry().Names("visualization"), {"none"}));
    for (const ConfigNode& v : vis.Children()) {
      if (v.Name() == "none") continue;
      const auto* entry = sim_.Registry().Find("visualization", v.Name());
      v.CheckAttributes(entry->info.ParameterNames());
      sim_.AddVisualization(sim_.FromRegistry<Visualization>("visualization", v.Name()), v);
    }
  }

  // A front end's frame: the file's other outputs are left out; the first element of the
  // visualization that draws it configures it (style, cameras), or its defaults when none.
  void LoadFrame(const std::optional<ConfigNode>& vis) {
    const FrameRequest& frame = *options_.frame;
    const auto* entry = sim_.Registry().Find("visualization", frame.visualization);
    if (!entry) sim_.Registry().ThrowUnknown("visualization", frame.visualization);
    ConfigNode element;
    if (vis)
      if (auto first = vis->Child(frame.visualization)) element = *first;
    if (element.Valid()) element.CheckAttributes(entry->info.ParameterNames());
    Maker<Visualization> make = [&registry = sim_.Registry(), frame] {
      auto visualization = registry.Create<Visualization>("visualization", frame.visualization);
      visualization->RequestFrame(frame);
      return visualization;
    };
    sim_.AddVisualization(std::move(make), element);
  }

  Simulation& sim_;
  const ConfigDocument& doc_;
  const RunOptions& options_;
  std::string xml_dir_;
  std::string phase_ = "the file";       // what is being built, for an allocation failure
  std::uint64_t estimated_bytes_ = 0;    // the distributed entities so far

  double floor_z_ = 0;
  std::map<std::string, ControllerConfig> controllers_;
  std::map<std::string, bool> pending_ids_;
  bool may_overlap_ = false;  // AddLate's
  std::map<const Entity*, ConfigNode> robot_nodes_;
  std::map<std::string, ConfigNode> hil_nodes_;  // robot id -> its <controller hil=...>
  std::vector<PhysicsEngine*> engines_;  // as added, with their elements
  std::vector<ConfigNode> engine_nodes_;
  std::map<const Entity*, ConfigNode> entity_nodes_;
};

}  // namespace

Entity& Simulation::AddEntityElement(const ConfigNode& element, bool may_overlap) {
  if (!document_) throw LogicError("Simulation::AddEntityElement before Load");
  Require(Stage::kOutputs, "AddEntityElement");
  return ExperimentLoader(*this, *document_, RunOptions{}).AddLate(element, may_overlap);
}

void Simulation::Load(const ConfigDocument& document, const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  file_ = document.FileName();
  outputs_->Configure(options.output_dir, options.output_anywhere, options.command_line_outputs);
  output_config_ = OutputConfig{options.output_dir, options.output_anywhere, options.command_line_outputs};
  // A copy of its own: the elements the plugins are made from must outlive the caller's (Reset
  // makes the plugins again from them).
  document_ = std::make_unique<ConfigDocument>(document.Clone());
  loader_.LoadCorePlugins();
  ExperimentLoader(*this, *document_, options).Load();
  setup_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace swarmanoid::sim
