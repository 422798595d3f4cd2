#include "simulator/experiment_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "common/control_interface/ci_controller.h"
#include "common/logging/log.h"
#include "simulator/simulation.h"

namespace swarmanoid::sim {
namespace {

// Attributes every entity element accepts besides its type's own.
const std::vector<std::string> kEntityAttributes = {"id"};
constexpr std::uint64_t kMaxQuantity = 10'000'000;

std::vector<std::string> Concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::string FormatPosition(const math::Vector3& p) {
  std::ostringstream out;
  out << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return out.str();
}

bool ValidId(const std::string& id) {
  if (id.empty()) return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

}  // namespace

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
    const ConfigNode root = doc_.Root();
    if (root.Name() != "swarmanoid-configuration" && root.Name() != "argos-configuration")
      root.Fail("expected the root element <swarmanoid-configuration> (or <argos-configuration>)");
    root.CheckAttributes({});
    root.CheckChildren({"framework", "controllers", "loop_functions", "arena", "physics_engines",
                        "media", "visualization"});
    LoadFramework(root.RequiredChild("framework"));
    LoadControllers(root.RequiredChild("controllers"));
    LoadArena(root.RequiredChild("arena"));
    LoadEngines(root.RequiredChild("physics_engines"));
    if (auto media = root.Child("media")) LoadMedia(*media);
    sim_.space_.BuildIndex();
    for (auto& engine : sim_.engines_) engine->Setup();
    WireRobots();
    if (auto lf = root.Child("loop_functions")) LoadLoopFunctions(*lf);
    if (auto vis = root.Child("visualization")) LoadVisualizations(*vis);
  }

 private:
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
    sim_.ticks_per_second_ = experiment.GetPositive("ticks_per_second", std::nullopt);
    if (sim_.ticks_per_second_ > 1e6)
      experiment.Fail("expected at most 1000000 ticks per second, found " +
                          experiment.GetText("ticks_per_second"),
                      "ticks_per_second");
    sim_.seed_ = experiment.Get<std::uint64_t>("random_seed", 0);
    sim_.max_ticks_ = static_cast<std::uint64_t>(std::llround(length * sim_.ticks_per_second_));
    if (options_.seed) sim_.seed_ = *options_.seed;
    if (options_.threads) threads = *options_.threads;
    if (options_.ticks) sim_.max_ticks_ = *options_.ticks;
    sim_.pool_ = std::make_unique<ThreadPool>(std::max(1u, threads));
  }

  // --- <controllers> -------------------------------------------------------------------------
  void LoadControllers(const ConfigNode& controllers) {
    controllers.CheckAttributes({});
    for (const ConfigNode& c : controllers.Children()) {
      c.CheckAttributes({"id", "library"});
      const std::string id = c.GetText("id");
      if (!ValidId(id)) c.Fail("expected an id of letters, digits, '_', '-' or '.', found \"" + id + "\"", "id");
      if (controllers_.count(id))
        c.Fail("duplicate controller id '" + id + "' (first defined on line " +
                   std::to_string(controllers_[id].node.Line()) + ")",
               "id");
      std::string library;
      if (c.Has("library")) {
        try {
          library = sim_.loader_.Load(c.GetText("library"), xml_dir_);
        } catch (const InputError& e) {
          c.Fail(e.what(), "library");
        }
      }
      const auto* entry = sim_.registry_.Find("controller", c.Name());
      if (!entry) {
        std::string message = "no controller type <" + c.Name() + "> is registered";
        if (!library.empty()) {
          message += " by " + library;
          std::string names;
          for (const auto* e : sim_.registry_.All())
            if (e->info.kind == "controller" && e->info.library == library) names += " " + e->info.name;
          message += names.empty() ? " (it registers no controller)" : "; it registers:" + names;
        } else {
          message += " (is the library attribute missing?)";
        }
        const std::string near = NearestName(c.Name(), sim_.registry_.Names("controller"));
        if (!near.empty()) message += "; did you mean <" + near + ">?";
        c.Fail(message);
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
    const auto* entry = sim_.registry_.Find(kind, key);
    if (!entry) {
      // Unknown device, or a known device without that implementation?
      std::vector<std::string> devices, impls;
      for (const auto& n : sim_.registry_.Names(kind)) {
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
    sim_.space_.SetArena(size, center);
    floor_z_ = center.z() - 0.5 * size.z();

    std::vector<std::string> allowed = sim_.registry_.Names("entity");
    allowed.push_back("distribute");
    arena.CheckChildren(allowed);

    // Static entities first, so that every movable one is checked against all of them.
    std::vector<std::pair<ConfigNode, std::unique_ptr<Entity>>> movables;
    for (const ConfigNode& child : arena.Children()) {
      if (child.Name() == "distribute") continue;
      auto entity = BuildEntity(child, child.GetText("id"), std::nullopt);
      if (entity->body.movable) {
        movables.emplace_back(child, std::move(entity));
      } else {
        CheckInsideArena(child, *entity);
        sim_.space_.Add(std::move(entity));
      }
    }
    for (auto& [node, entity] : movables) {
      CheckInsideArena(node, *entity);
      std::string with;
      if (sim_.space_.ShapeOverlaps(entity->body.shape, entity->body.position.head<2>(),
                                    entity->body.yaw, UINT32_MAX, &with)) {
        node.Fail("'" + entity->Id() + "' at " + FormatPosition(entity->body.position) +
                  " overlaps '" + with + "': move it or the other body");
      }
      sim_.space_.Add(std::move(entity));
    }
    int block = 0;
    for (const ConfigNode& d : arena.Children("distribute")) Distribute(d, block++);
  }

  void CheckInsideArena(const ConfigNode& node, const Entity& e) {
    const double r = e.body.shape.BoundingRadius();
    const math::Vector2 p = e.body.position.head<2>();
    const math::Vector2 lo = sim_.space_.ArenaMin(), hi = sim_.space_.ArenaMax();
    // Static boxes (walls) may reach the border; their centre must be inside.
    const double margin = e.body.movable ? r : 0.0;
    if (p.x() - margin < lo.x() - 1e-9 || p.x() + margin > hi.x() + 1e-9 ||
        p.y() - margin < lo.y() - 1e-9 || p.y() + margin > hi.y() + 1e-9)
      node.Fail("'" + e.Id() + "' at " + FormatPosition(e.body.position) +
                " is outside the arena (x in [" + std::to_string(lo.x()) + ", " +
                std::to_string(hi.x()) + "], y in [" + std::to_string(lo.y()) + ", " +
                std::to_string(hi.y()) + "])");
  }

  struct Pose {
    math::Vector3 position;
    math::Vector3 orientation_deg;  // yaw, pitch, roll
  };

  std::unique_ptr<Entity> BuildEntity(const ConfigNode& xml, const std::string& id,
                                      const std::optional<Pose>& pose) {
    const auto* entry = sim_.registry_.Find("entity", xml.Name());
    if (!entry) sim_.registry_.ThrowUnknown("entity", xml.Name());
    auto type = entry->factory();
    auto* entity_type = dynamic_cast<EntityType*>(type.get());
    if (!entity_type) throw LogicError("entity plugin '" + xml.Name() + "' is not an EntityType");
    xml.CheckAttributes(Concat(kEntityAttributes, entry->info.ParameterNames()));
    std::vector<std::string> children = {"body"};
    if (entity_type->IsRobot()) children.push_back("controller");
    xml.CheckChildren(Concat(children, entity_type->Children()));
    if (!ValidId(id)) xml.Fail("expected an id of letters, digits, '_', '-' or '.', found \"" + id + "\"", "id");
    if (Entity* other = sim_.space_.Find(id); other || pending_ids_.count(id))
      xml.Fail("duplicate id '" + id + "'", "id");
    pending_ids_.insert({id, true});

    auto e = std::make_unique<Entity>(id, xml.Name());
    entity_type->Build(xml, *e);

    Pose p;
    if (pose) {
      p = *pose;
      if (auto body = xml.Child("body")) body->Fail("a distributed entity takes its pose from <distribute>; remove <body>");
    } else {
      const ConfigNode body = xml.RequiredChild("body");
      body.CheckAttributes({"position", "orientation"});
      body.CheckChildren({});
      p.position = body.Get<math::Vector3>("position");
      p.orientation_deg = body.Get<math::Vector3>("orientation", math::Vector3(0, 0, 0));
    }
    e->body.position = p.position;
    e->body.position.z() = std::max(e->body.position.z(), floor_z_);
    const math::Radians yaw(math::Degrees(p.orientation_deg.x()));
    e->body.SetYaw(yaw);
    e->body.orientation = math::FromEuler(yaw, math::Radians(math::Degrees(p.orientation_deg.y())),
                                          math::Radians(math::Degrees(p.orientation_deg.z())));

    if (entity_type->IsRobot()) {
      const ConfigNode controller = xml.RequiredChild("controller");
      controller.CheckAttributes({"config"});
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
      e->controllable = std::make_unique<ControllablePart>();
      e->controllable->config_id = config;
      robot_nodes_.emplace(e.get(), xml);
    }
    return e;
  }

  // --- <distribute> --------------------------------------------------------------------------
  // Draws a pose from a <position>/<orientation> generator.
  class Generator {
   public:
    Generator(const ConfigNode& node, bool is_orientation) : node_(node) {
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
        max_ = node.GetPositiveVector3("distances", std::nullopt);
        const math::Vector3 layout = node.GetPositiveVector3("layout", std::nullopt);
        for (int i = 0; i < 3; ++i) layout_[i] = static_cast<std::uint64_t>(std::llround(layout[i]));
      } else {
        node.Fail(std::string("expected method uniform, gaussian, constant") +
                      (is_orientation ? "" : " or grid") + ", found \"" + method_ + "\"",
                  "method");
      }
    }
    math::Vector3 Draw(RandomStream& random, std::uint64_t k) {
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
    ConfigNode node_;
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

    RandomStream random = sim_.MakeStream("distribute/" + std::to_string(block));
    for (std::uint64_t k = 0; k < quantity; ++k) {
      const std::string id = prefix + std::to_string(base + k);
      std::unique_ptr<Entity> entity;
      bool placed = false;
      const unsigned trials = position.Deterministic() && orientation.Deterministic() ? 1 : max_trials;
      std::string with;
      for (unsigned t = 0; t < trials && !placed; ++t) {
        Pose pose{position.Draw(random, k), orientation.Draw(random, k)};
        if (!entity) {
          entity = BuildEntity(proto, id, pose);
        } else {
          entity->body.position = pose.position;
          entity->body.position.z() = std::max(pose.position.z(), floor_z_);
          entity->body.SetYaw(math::Radians(math::Degrees(pose.orientation_deg.x())));
        }
        const double r = entity->body.shape.BoundingRadius();
        const math::Vector2 p = entity->body.position.head<2>();
        const math::Vector2 lo = sim_.space_.ArenaMin(), hi = sim_.space_.ArenaMax();
        if (p.x() - r < lo.x() || p.x() + r > hi.x() || p.y() - r < lo.y() || p.y() + r > hi.y()) {
          with = "the arena's border";
          continue;
        }
        placed = !sim_.space_.ShapeOverlaps(entity->body.shape, p, entity->body.yaw, UINT32_MAX, &with);
      }
      if (!placed)
        d.Fail("cannot place '" + id + "' (entity " + std::to_string(k + 1) + " of " +
               std::to_string(quantity) + ") after " + std::to_string(trials) +
               " trials (last one hit " + with +
               "): enlarge the area, lower the quantity or raise max_trials");
      sim_.space_.Add(std::move(entity));
    }
  }

  // --- <physics_engines> ---------------------------------------------------------------------
  void LoadEngines(const ConfigNode& engines) {
    engines.CheckAttributes({});
    engines.CheckChildren(sim_.registry_.Names("physics_engine"));
    std::map<std::string, int> ids;
    for (const ConfigNode& e : engines.Children()) {
      const auto* entry = sim_.registry_.Find("physics_engine", e.Name());
      e.CheckAttributes(Concat({"id"}, entry->info.ParameterNames()));
      const std::string id = e.GetText("id");
      if (ids.count(id)) e.Fail("duplicate engine id '" + id + "'", "id");
      ids[id] = e.Line();
      auto engine = sim_.registry_.Create<PhysicsEngine>("physics_engine", e.Name());
      engine->SetId(id);
      engine->Init(e, sim_);
      sim_.engines_.push_back(std::move(engine));
      engine_nodes_.push_back(e);
    }
    if (sim_.engines_.empty()) engines.Fail("expected at least one physics engine");
    // Every movable entity belongs to exactly one engine.
    for (const auto& entity : sim_.space_.Entities()) {
      if (!entity->body.movable) continue;
      std::vector<PhysicsEngine*> owners;
      for (auto& engine : sim_.engines_)
        if (engine->CanOwn(*entity)) owners.push_back(engine.get());
      if (owners.empty())
        engines.Fail("no physics engine can move '" + entity->Id() + "' (" + entity->Type() + ")");
      if (owners.size() > 1)
        engines.Fail("'" + entity->Id() + "' could belong to engine '" + owners[0]->Id() +
                     "' and to engine '" + owners[1]->Id() + "'; an entity belongs to exactly one");
      entity->engine = owners[0];
      owners[0]->AddEntity(*entity);
    }
  }

  // --- <media> -------------------------------------------------------------------------------
  void LoadMedia(const ConfigNode& media) {
    media.CheckAttributes({});
    media.CheckChildren({"led", "range_and_bearing"});
    for (const ConfigNode& m : media.Children()) m.CheckAttributes({"id"});
  }

  // --- robots: controllers, sensors, actuators -----------------------------------------------
  void WireRobots() {
    const auto& robots = sim_.space_.Robots();
    for (std::size_t i = 0; i < robots.size(); ++i) {
      Entity& robot = *robots[i];
      const ConfigNode& robot_node = robot_nodes_.at(&robot);
      const ControllerConfig& config = controllers_.at(robot.controllable->config_id);
      CCI_Controller::Wiring wiring;
      wiring.id = robot.Id();
      wiring.random = sim_.MakeStream(robot.Id() + "/controller");
      for (const char* section : {"sensors", "actuators"}) {
        auto devices = config.node.Child(section);
        if (!devices) continue;
        const bool sensors = std::string(section) == "sensors";
        for (const ConfigNode& d : devices->Children()) {
          const auto& entry = DeviceInfo(sensors ? "sensor" : "actuator", d);
          const auto& carriers = entry.info.robots;
          if (!carriers.empty() && std::find(carriers.begin(), carriers.end(), robot.Type()) == carriers.end()) {
            std::string list;
            for (const auto& c : carriers) list += (list.empty() ? "" : ", ") + c;
            d.Fail("the " + robot.Type() + " '" + robot.Id() + "' (line " +
                   std::to_string(robot_node.Line()) + ") has no " + (sensors ? "sensor" : "actuator") +
                   " <" + d.Name() + ">; it is a device of: " + list);
          }
          try {
            if (sensors) {
              auto s = sim_.registry_.Create<SimulatedSensor>("sensor", entry.info.name);
              s->Attach(robot, sim_, d);
              s->Interface().Init(d);
              wiring.sensors[d.Name()] = &s->Interface();
              robot.controllable->sensors.push_back(std::move(s));
            } else {
              auto a = sim_.registry_.Create<SimulatedActuator>("actuator", entry.info.name);
              a->Attach(robot, sim_, d);
              a->Interface().Init(d);
              wiring.actuators[d.Name()] = &a->Interface();
              robot.controllable->actuators.push_back(std::move(a));
            }
          } catch (const ConfigError&) {
            throw;
          } catch (const InputError& e) {
            d.Fail("robot '" + robot.Id() + "': " + e.what());
          }
        }
      }
      auto controller = sim_.registry_.Create<CCI_Controller>("controller", config.node.Name());
      controller->Wire(std::move(wiring));
      const ConfigNode params = config.node.Child("params").value_or(ConfigNode());
      Log::SetThreadPrefix(robot.Id());
      try {
        controller->Init(params);
      } catch (const ConfigError&) {
        Log::SetThreadPrefix("");
        throw;
      } catch (const std::exception& e) {
        Log::SetThreadPrefix("");
        config.node.Fail("robot '" + robot.Id() + "': the controller's Init failed: " + e.what());
      }
      Log::SetThreadPrefix("");
      robot.controllable->controller = std::move(controller);
    }
  }

  // --- <loop_functions>, <visualization> -----------------------------------------------------
  void LoadLoopFunctions(const ConfigNode& lf) {
    std::string library;
    if (lf.Has("library")) {
      try {
        library = sim_.loader_.Load(lf.GetText("library"), xml_dir_);
      } catch (const InputError& e) {
        lf.Fail(e.what(), "library");
      }
    }
    const std::string label = lf.GetText("label");
    const auto* entry = sim_.registry_.Find("loop_functions", label);
    if (!entry) {
      std::string known;
      for (const auto& n : sim_.registry_.Names("loop_functions")) known += " " + n;
      lf.Fail("no loop functions named '" + label + "' are registered" +
                  (known.empty() ? std::string() : "; known:" + known),
              "label");
    }
    lf.CheckAttributes(Concat({"library", "label"}, entry->info.ParameterNames()));
    sim_.loop_functions_ = sim_.registry_.Create<LoopFunctions>("loop_functions", label);
    try {
      sim_.loop_functions_->Init(lf, sim_);
    } catch (const ConfigError&) {
      throw;
    } catch (const std::exception& e) {
      lf.Fail(std::string("the loop functions' Init failed: ") + e.what());
    }
  }

  void LoadVisualizations(const ConfigNode& vis) {
    vis.CheckAttributes({});
    vis.CheckChildren(Concat(sim_.registry_.Names("visualization"), {"none"}));
    for (const ConfigNode& v : vis.Children()) {
      if (v.Name() == "none") continue;
      const auto* entry = sim_.registry_.Find("visualization", v.Name());
      v.CheckAttributes(entry->info.ParameterNames());
      auto visualization = sim_.registry_.Create<Visualization>("visualization", v.Name());
      visualization->Init(v, sim_);
      sim_.visualizations_.push_back(std::move(visualization));
    }
  }

  Simulation& sim_;
  const ConfigDocument& doc_;
  const RunOptions& options_;
  std::string xml_dir_;
  double floor_z_ = 0;
  std::map<std::string, ControllerConfig> controllers_;
  std::map<std::string, bool> pending_ids_;
  std::map<const Entity*, ConfigNode> robot_nodes_;
  std::vector<ConfigNode> engine_nodes_;
};

void Simulation::Load(const ConfigDocument& document, const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  file_ = document.FileName();
  profile_on_ = options.profile;
  RegisterBuiltinEntities(registry_);
  loader_.LoadCorePlugins();
  ExperimentLoader(*this, document, options).Load();
  robot_errors_.assign(space_.Robots().size(), nullptr);
  for (auto& v : visualizations_) v->Render(0);
  setup_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace swarmanoid::sim
