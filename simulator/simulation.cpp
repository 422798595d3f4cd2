#include "simulator/simulation.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <typeinfo>

#include "common/control_interface/ci_controller.h"
#include "common/logging/log.h"
#include "simulator/media/medium.h"

namespace swarmanoid::sim {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string FormatPosition(const math::Vector3& p) {
  std::ostringstream out;
  out << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return out.str();
}

// `message` as a ConfigError on `xml` when it is a valid element, else as an InputError.
[[noreturn]] void Fail(const ConfigNode& xml, const std::string& message) {
  if (xml.Valid()) xml.Fail(message);
  throw InputError(message);
}

}  // namespace

// How every plugin object was made, to make it again at Reset; every entity as it was added.
struct Simulation::Recipes {
  template <typename T>
  struct Made {
    Maker<T> make;  // empty: given as an object
    std::string id;
    ConfigNode xml;
  };
  struct Engine : Made<PhysicsEngine> {
    std::vector<Entity*> owned;  // in AssignEngine's order
  };
  struct Device {
    std::string name;
    Maker<SimulatedSensor> sensor;  // one of the two
    Maker<SimulatedActuator> actuator;
    bool given_as_object = false;
    ConfigNode xml;
  };
  struct Robot {
    std::vector<Device> devices;  // sensors and actuators, in the order they were added
    Maker<CCI_Controller> controller;
    bool hosted = false;
    std::string label;
    ConfigNode element;
  };
  struct Snapshot {
    BodyPart body;
    std::optional<WheelsPart> wheels;
    std::optional<LEDRingPart> leds;
    std::vector<std::unique_ptr<EntityPart>> parts;  // Clone()s, null for a part that has none
  };

  std::vector<Engine> engines;
  std::vector<Made<Medium>> media;
  std::vector<Robot> robots;  // by entity index
  std::optional<Made<LoopFunctions>> loop_functions;
  std::vector<Made<Visualization>> visualizations;
  std::vector<Snapshot> entities;  // by entity index
  std::vector<Distribution> distributions;
  std::vector<char> distributed;  // by entity index
  // Parts that devices added to their robots while attaching (FindOrAddPart), as the first
  // Start found them: Reset puts them back once the devices have attached again (which may
  // have written into them), so that they are as after a fresh load.
  std::vector<std::vector<std::unique_ptr<EntityPart>>> late_parts;  // by entity index

  Robot& RobotOf(const Entity& e) {
    if (robots.size() <= e.Index()) robots.resize(e.Index() + 1);
    return robots[e.Index()];
  }
};

void Visualization::RequestFrame(const FrameRequest& request) {
  throw InputError("the " + request.visualization + " visualization draws no frames");
}

// ---------------------------------------------------------------------------------------------
// Building.

void Simulation::Require(Stage latest, const char* what) const {
  if (stage_ > latest) throw LogicError(std::string("Simulation::") + what + " is too late: see the build order in simulation.h");
}

void Simulation::SetFramework(const Framework& framework) {
  Require(Stage::kWorld, "SetFramework");
  if (!(framework.ticks_per_second > 0) || framework.ticks_per_second > 1e6)
    throw InputError("expected ticks per second in (0, 1000000], found " + std::to_string(framework.ticks_per_second));
  if (framework.threads < 1 || framework.threads > 256)
    throw InputError("expected 1 to 256 threads, found " + std::to_string(framework.threads));
  ticks_per_second_ = framework.ticks_per_second;
  max_ticks_ = framework.max_ticks;
  seed_ = framework.seed;
  pool_ = std::make_unique<ThreadPool>(framework.threads);
}

void Simulation::SetArena(const math::Vector3& size, const math::Vector3& center) {
  Require(Stage::kWorld, "SetArena");
  if (!space_.Entities().empty()) throw LogicError("Simulation::SetArena after AddEntity");
  space_.SetArena(size, center);
}

std::unique_ptr<Entity> Simulation::MakeEntity(const std::string& type, const std::string& id, const ConfigNode& xml) {
  const auto* entry = registry_.Find("entity", type);
  if (!entry) registry_.ThrowUnknown("entity", type);
  auto entity_type = registry_.Create<EntityType>("entity", type);
  auto e = std::make_unique<Entity>(id, type);
  entity_type->Build(xml, *e);
  e->body.position.z() = std::max(e->body.position.z(), space_.FloorZ());
  if (entity_type->IsRobot()) e->controllable = std::make_unique<ControllablePart>();
  return e;
}

Entity& Simulation::AddEntity(std::unique_ptr<Entity> entity, bool may_overlap) {
  // Until Start: after the world closed (a loop functions' Init adding robots), the entity is
  // indexed at once and the media learn of it; AssignEngine and the robot's devices follow.
  Require(Stage::kOutputs, "AddEntity");
  Entity& e = *entity;
  if (space_.Find(e.Id())) throw InputError("duplicate id '" + e.Id() + "'");
  // Inside the arena: movable bodies wholly, static ones (walls reach the border) by their centre.
  const double r = e.body.shape.BoundingRadius();
  const math::Vector2 p = e.body.position.head<2>();
  const math::Vector2 lo = space_.ArenaMin(), hi = space_.ArenaMax();
  const double margin = e.body.movable ? r : 0.0;
  if (p.x() - margin < lo.x() - 1e-9 || p.x() + margin > hi.x() + 1e-9 || p.y() - margin < lo.y() - 1e-9 ||
      p.y() + margin > hi.y() + 1e-9)
    throw InputError("'" + e.Id() + "' at " + FormatPosition(e.body.position) + " is outside the arena (x in [" +
                     std::to_string(lo.x()) + ", " + std::to_string(hi.x()) + "], y in [" + std::to_string(lo.y()) +
                     ", " + std::to_string(hi.y()) + "])");
  std::string with;
  if (e.body.movable && !may_overlap &&
      space_.ShapeOverlaps(e.body.shape, p, e.body.yaw, UINT32_MAX, &with, e.body.position.z()))
    throw InputError("'" + e.Id() + "' at " + FormatPosition(e.body.position) + " overlaps '" + with +
                     "': move it or the other body");
  Entity& added = space_.Add(std::move(entity));
  if (stage_ != Stage::kWorld)
    for (auto& medium : media_) medium->EntityAdded(added);
  // As added: what Reset puts back.
  Recipes::Snapshot snapshot;
  snapshot.body = added.body;
  if (added.wheels) snapshot.wheels = *added.wheels;
  if (added.leds) snapshot.leds = *added.leds;
  for (const auto& part : added.Parts()) snapshot.parts.push_back(part->Clone());
  recipes_->entities.resize(added.Index() + 1);
  recipes_->entities[added.Index()] = std::move(snapshot);
  return added;
}

void Simulation::MoveEntity(Entity& e, const math::Vector2& p, math::Radians yaw) {
  if (!e.body.movable) throw InputError("'" + e.Id() + "' is static: it cannot be moved");
  const double r = e.body.shape.BoundingRadius();
  const math::Vector2 lo = space_.ArenaMin(), hi = space_.ArenaMax();
  if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || p.x() - r < lo.x() - 1e-9 || p.x() + r > hi.x() + 1e-9 ||
      p.y() - r < lo.y() - 1e-9 || p.y() + r > hi.y() + 1e-9)
    throw InputError("'" + e.Id() + "' at (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                     ") would leave the arena (x in [" + std::to_string(lo.x()) + ", " + std::to_string(hi.x()) +
                     "], y in [" + std::to_string(lo.y()) + ", " + std::to_string(hi.y()) + "])");
  std::string with;
  if (space_.ShapeOverlaps(e.body.shape, p, yaw, static_cast<std::uint32_t>(e.Index()), &with, e.body.position.z()))
    throw InputError("'" + e.Id() + "' at (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                     ") would overlap '" + with + "'");
  e.body.position.x() = p.x();
  e.body.position.y() = p.y();
  e.body.SetYaw(yaw);
  if (stage_ != Stage::kWorld) space_.UpdateIndex();
}

PhysicsEngine& Simulation::AddEngine(std::unique_ptr<PhysicsEngine> engine, const std::string& id, const ConfigNode& xml) {
  PhysicsEngine& added = AddEngineObject(std::move(engine), id, xml);
  recipes_->engines.push_back({{nullptr, id, xml}, {}});
  return added;
}

PhysicsEngine& Simulation::AddEngine(Maker<PhysicsEngine> make, const std::string& id, const ConfigNode& xml) {
  Require(Stage::kWorld, "AddEngine");
  PhysicsEngine& added = AddEngineObject(make(), id, xml);
  recipes_->engines.push_back({{std::move(make), id, xml}, {}});
  return added;
}

PhysicsEngine& Simulation::AddEngineObject(std::unique_ptr<PhysicsEngine> engine, const std::string& id,
                                           const ConfigNode& xml) {
  Require(Stage::kWorld, "AddEngine");
  for (const auto& other : engines_)
    if (other->Id() == id) throw InputError("duplicate engine id '" + id + "'");
  engine->SetId(id);
  engine->Init(xml, *this);
  engines_.push_back(std::move(engine));
  return *engines_.back();
}

void Simulation::AssignEngine(Entity& entity, PhysicsEngine& engine) {
  Require(Stage::kOutputs, "AssignEngine");
  if (!entity.body.movable) throw LogicError("Simulation::AssignEngine: '" + entity.Id() + "' is static");
  if (entity.engine) throw LogicError("Simulation::AssignEngine: '" + entity.Id() + "' has an engine already");
  if (!engine.CanOwn(entity))
    throw InputError("engine '" + engine.Id() + "' cannot move '" + entity.Id() + "' (" + entity.Type() + ")");
  entity.engine = &engine;
  engine.AddEntity(entity);
  for (std::size_t k = 0; k < engines_.size(); ++k)
    if (engines_[k].get() == &engine) recipes_->engines[k].owned.push_back(&entity);
}

Medium& Simulation::AddMedium(std::unique_ptr<Medium> medium, const std::string& id, const ConfigNode& xml) {
  Medium& added = AddMediumObject(std::move(medium), id, xml);
  recipes_->media.push_back({nullptr, id, xml});
  return added;
}

Medium& Simulation::AddMedium(Maker<Medium> make, const std::string& id, const ConfigNode& xml) {
  Require(Stage::kWorld, "AddMedium");
  Medium& added = AddMediumObject(make(), id, xml);
  recipes_->media.push_back({std::move(make), id, xml});
  return added;
}

Medium& Simulation::AddMediumObject(std::unique_ptr<Medium> medium, const std::string& id, const ConfigNode& xml) {
  Require(Stage::kWorld, "AddMedium");
  if (FindMedium(id)) throw InputError("duplicate medium id '" + id + "'");
  medium->SetId(id);
  medium->Init(xml, *this);
  media_.push_back(std::move(medium));
  return *media_.back();
}

void Simulation::CloseWorld() {
  if (stage_ != Stage::kWorld) return;
  if (!pool_) pool_ = std::make_unique<ThreadPool>(1);
  for (const auto& e : space_.Entities())
    if (e->body.movable && !e->engine)
      throw InputError("'" + e->Id() + "' (" + e->Type() + ") is movable but belongs to no physics engine");
  if (!indexed_) space_.BuildIndex();
  indexed_ = true;
  // The engines are set up at Start, once every entity is in (the loop functions may add some).
  closed_entities_ = space_.Entities().size();
  stage_ = Stage::kRobots;
}

SimulatedSensor& Simulation::AddSensor(Entity& robot, const std::string& name, std::unique_ptr<SimulatedSensor> sensor,
                                       const ConfigNode& xml) {
  SimulatedSensor& added = AddSensorObject(robot, name, std::move(sensor), xml);
  recipes_->RobotOf(robot).devices.push_back({name, nullptr, nullptr, true, xml});
  return added;
}

SimulatedSensor& Simulation::AddSensor(Entity& robot, const std::string& name, Maker<SimulatedSensor> make,
                                       const ConfigNode& xml) {
  Require(Stage::kOutputs, "AddSensor");
  SimulatedSensor& added = AddSensorObject(robot, name, make(), xml);
  recipes_->RobotOf(robot).devices.push_back({name, std::move(make), nullptr, false, xml});
  return added;
}

SimulatedSensor& Simulation::AddSensorObject(Entity& robot, const std::string& name,
                                             std::unique_ptr<SimulatedSensor> sensor, const ConfigNode& xml) {
  Require(Stage::kOutputs, "AddSensor");
  CloseWorld();
  if (!robot.controllable) throw LogicError("Simulation::AddSensor: '" + robot.Id() + "' is not a robot");
  if (robot.controllable->host) throw LogicError("Simulation::AddSensor after HostController ('" + robot.Id() + "')");
  sensor->Attach(robot, *this, xml);
  sensor->Interface().Init(xml);
  robot.controllable->sensors.push_back(std::move(sensor));
  robot.controllable->sensor_names.push_back(name);
  return *robot.controllable->sensors.back();
}

SimulatedActuator& Simulation::AddActuator(Entity& robot, const std::string& name,
                                           std::unique_ptr<SimulatedActuator> actuator, const ConfigNode& xml) {
  SimulatedActuator& added = AddActuatorObject(robot, name, std::move(actuator), xml);
  recipes_->RobotOf(robot).devices.push_back({name, nullptr, nullptr, true, xml});
  return added;
}

SimulatedActuator& Simulation::AddActuator(Entity& robot, const std::string& name, Maker<SimulatedActuator> make,
                                           const ConfigNode& xml) {
  Require(Stage::kOutputs, "AddActuator");
  SimulatedActuator& added = AddActuatorObject(robot, name, make(), xml);
  recipes_->RobotOf(robot).devices.push_back({name, nullptr, std::move(make), false, xml});
  return added;
}

SimulatedActuator& Simulation::AddActuatorObject(Entity& robot, const std::string& name,
                                                 std::unique_ptr<SimulatedActuator> actuator, const ConfigNode& xml) {
  Require(Stage::kOutputs, "AddActuator");
  CloseWorld();
  if (!robot.controllable) throw LogicError("Simulation::AddActuator: '" + robot.Id() + "' is not a robot");
  if (robot.controllable->host) throw LogicError("Simulation::AddActuator after HostController ('" + robot.Id() + "')");
  actuator->Attach(robot, *this, xml);
  actuator->Interface().Init(xml);
  robot.controllable->actuators.push_back(std::move(actuator));
  robot.controllable->actuator_names.push_back(name);
  return *robot.controllable->actuators.back();
}

ControllerHost& Simulation::HostController(Entity& robot, std::unique_ptr<CCI_Controller> controller,
                                           const std::string& label) {
  ControllerHost& host = HostControllerObject(robot, std::move(controller), label);
  Recipes::Robot& r = recipes_->RobotOf(robot);
  r.hosted = true;
  r.label = label;
  return host;
}

ControllerHost& Simulation::HostController(Entity& robot, Maker<CCI_Controller> make, const std::string& label,
                                           const ConfigNode& element) {
  Require(Stage::kOutputs, "HostController");
  ControllerHost& host = HostControllerObject(robot, make(), label);
  Recipes::Robot& r = recipes_->RobotOf(robot);
  r.hosted = true;
  r.controller = std::move(make);
  r.label = label;
  r.element = element;
  host.Init(element);
  return host;
}

ControllerHost& Simulation::HostControllerObject(Entity& robot, std::unique_ptr<CCI_Controller> controller,
                                                 const std::string& label) {
  Require(Stage::kOutputs, "HostController");
  CloseWorld();
  ControllablePart* part = robot.controllable.get();
  if (!part) throw LogicError("Simulation::HostController: '" + robot.Id() + "' is not a robot");
  if (part->host) throw LogicError("Simulation::HostController twice for '" + robot.Id() + "'");
  part->host = std::make_unique<ControllerHost>(std::move(controller), robot.Id(), label);
  for (std::size_t i = 0; i < part->sensors.size(); ++i)
    part->host->AddSensor(part->sensor_names[i], part->sensors[i]->Interface());
  for (std::size_t i = 0; i < part->actuators.size(); ++i)
    part->host->AddActuator(part->actuator_names[i], part->actuators[i]->Interface());
  part->host->SetRandom(MakeStream(robot.Id() + "/controller"));
  part->host->SetPlugins(&registry_);
  return *part->host;
}

LoopFunctions& Simulation::SetLoopFunctions(std::unique_ptr<LoopFunctions> loop_functions, const ConfigNode& xml) {
  LoopFunctions& set = SetLoopFunctionsObject(std::move(loop_functions), xml);
  recipes_->loop_functions = Recipes::Made<LoopFunctions>{nullptr, "", xml};
  return set;
}

LoopFunctions& Simulation::SetLoopFunctions(Maker<LoopFunctions> make, const ConfigNode& xml) {
  Require(Stage::kOutputs, "SetLoopFunctions");
  if (loop_functions_) throw LogicError("Simulation::SetLoopFunctions twice");
  LoopFunctions& set = SetLoopFunctionsObject(make(), xml);
  recipes_->loop_functions = Recipes::Made<LoopFunctions>{std::move(make), "", xml};
  return set;
}

LoopFunctions& Simulation::SetLoopFunctionsObject(std::unique_ptr<LoopFunctions> loop_functions, const ConfigNode& xml) {
  Require(Stage::kOutputs, "SetLoopFunctions");
  if (loop_functions_) throw LogicError("Simulation::SetLoopFunctions twice");
  CloseWorld();
  stage_ = Stage::kOutputs;
  loop_functions_ = std::move(loop_functions);
  std::string failure;
  try {
    loop_functions_->Init(xml, *this);
    return *loop_functions_;
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    failure = std::string("the loop functions' Init failed: ") + e.what();
  }
  Fail(xml, failure);
}

Visualization& Simulation::AddVisualization(std::unique_ptr<Visualization> visualization, const ConfigNode& xml) {
  Visualization& added = AddVisualizationObject(std::move(visualization), xml);
  recipes_->visualizations.push_back({nullptr, "", xml});
  return added;
}

Visualization& Simulation::AddVisualization(Maker<Visualization> make, const ConfigNode& xml) {
  Require(Stage::kOutputs, "AddVisualization");
  Visualization& added = AddVisualizationObject(make(), xml);
  recipes_->visualizations.push_back({std::move(make), "", xml});
  return added;
}

Visualization& Simulation::AddVisualizationObject(std::unique_ptr<Visualization> visualization, const ConfigNode& xml) {
  Require(Stage::kOutputs, "AddVisualization");
  CloseWorld();
  stage_ = Stage::kOutputs;
  visualization->Init(xml, *this);
  visualizations_.push_back(std::move(visualization));
  return *visualizations_.back();
}

void Simulation::AddDistribution(Distribution distribution) {
  Require(Stage::kWorld, "AddDistribution");
  for (const Entity* e : distribution.entities) {
    if (space_.Find(e->Id()) != e) throw LogicError("Simulation::AddDistribution: '" + e->Id() + "' is not in the space");
    recipes_->distributed.resize(space_.Entities().size(), 0);
    recipes_->distributed[e->Index()] = 1;
  }
  recipes_->distributions.push_back(std::move(distribution));
}

void Simulation::SetDrawnPose(Entity& entity, const math::Vector3& position, const math::Vector3& orientation_deg,
                              bool first_trial) const {
  entity.body.position = position;
  entity.body.position.z() = std::max(position.z(), space_.FloorZ());
  const math::Radians yaw(math::Degrees(orientation_deg.x()));
  entity.body.SetYaw(yaw);
  if (first_trial)
    entity.body.orientation = math::FromEuler(yaw, math::Radians(math::Degrees(orientation_deg.y())),
                                              math::Radians(math::Degrees(orientation_deg.z())));
}

bool Simulation::DrawnPoseFits(const Entity& entity, std::string* with) const {
  const double r = entity.body.shape.BoundingRadius();
  const math::Vector2 p = entity.body.position.head<2>();
  const math::Vector2 lo = space_.ArenaMin(), hi = space_.ArenaMax();
  if (p.x() - r < lo.x() || p.x() + r > hi.x() || p.y() - r < lo.y() || p.y() + r > hi.y()) {
    if (with) *with = "the arena's border";
    return false;
  }
  return !space_.ShapeOverlaps(entity.body.shape, p, entity.body.yaw, UINT32_MAX, with, entity.body.position.z());
}

std::string Simulation::CannotPlaceMessage(const std::string& id, std::uint64_t k, std::uint64_t quantity,
                                           unsigned trials, const std::string& with) {
  return "cannot place '" + id + "' (entity " + std::to_string(k + 1) + " of " + std::to_string(quantity) +
         ") after " + std::to_string(trials) + " trials (last one hit " + with +
         "): enlarge the area, lower the quantity or raise max_trials";
}

void Simulation::Start() {
  Require(Stage::kOutputs, "Start");
  CloseWorld();
  // Entities added after the world closed (by the loop functions) need an engine too.
  for (std::size_t i = closed_entities_; i < space_.Entities().size(); ++i) {
    const Entity& e = *space_.Entities()[i];
    if (e.body.movable && !e.engine)
      throw InputError("'" + e.Id() + "' (" + e.Type() + ") is movable but belongs to no physics engine");
  }
  for (auto& engine : engines_) engine->Setup();
  // The parts the devices added (FindOrAddPart), of every entity not seen by an earlier Start.
  for (std::size_t i = recipes_->late_parts.size(); i < space_.Entities().size(); ++i) {
    const Entity& e = *space_.Entities()[i];
    std::vector<std::unique_ptr<EntityPart>> late;
    for (std::size_t k = recipes_->entities[i].parts.size(); k < e.Parts().size(); ++k)
      late.push_back(e.Parts()[k]->Clone());
    recipes_->late_parts.push_back(std::move(late));
  }
  for (const auto& robot : space_.Robots())
    if (!robot->controllable->host) throw InputError("robot '" + robot->Id() + "' has no controller");
  robot_errors_.assign(space_.Robots().size(), nullptr);
  stage_ = Stage::kStarted;
  for (auto& medium : media_) medium->Update();
  for (auto& v : visualizations_) v->Render(0);
}

// ---------------------------------------------------------------------------------------------
// The tick.

void Simulation::SensePhase() {
  const auto& robots = space_.Robots();
  pool_->ParallelFor(robots.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      try {
        try {
          for (auto& sensor : robots[i]->controllable->sensors) sensor->Update();
        } catch (...) {
          RethrowWithContext(RobotContext(i, "sensing"));
        }
      } catch (...) {
        NoteRobotError(i);
      }
    }
  });
  ThrowFirstRobotError();
}

void Simulation::ControlPhase() {
  const auto& robots = space_.Robots();
  const std::uint64_t tick = tick_;
  pool_->ParallelFor(robots.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      ControllablePart& part = *robots[i]->controllable;
      try {
        // The host names the robot and the controller in the step's errors.
        part.host->Step(tick);
        try {
          for (auto& actuator : part.actuators) actuator->Update();
        } catch (...) {
          RethrowWithContext(RobotContext(i, "control step"));
        }
      } catch (...) {
        NoteRobotError(i);
      }
    }
  });
  ThrowFirstRobotError();
}

std::string Simulation::RobotContext(std::size_t robot, const char* phase) const {
  const Entity& e = *space_.Robots()[robot];
  return "tick " + std::to_string(tick_) + ", robot " + e.Id() + " (" + e.controllable->host->Label() + "), " + phase;
}

void Simulation::NoteRobotError(std::size_t robot) {
  robot_errors_[robot] = std::current_exception();
  std::size_t expected = first_error_.load();
  while (robot < expected && !first_error_.compare_exchange_weak(expected, robot)) {}
}

void Simulation::ThrowFirstRobotError() {
  const std::size_t i = first_error_.load();
  if (i == SIZE_MAX) return;
  // The lowest robot index wins, whatever thread saw it first: the message is deterministic.
  std::rethrow_exception(robot_errors_[i]);
}

void Simulation::Sense() {
  if (finished_) throw LogicError("Simulation::Sense after Finish");
  if (reset_failed_) throw LogicError("Simulation::Sense after a failed Reset");
  if (stage_ != Stage::kStarted) throw LogicError("Simulation::Sense before Start (or Load)");
  if (sensed_) throw LogicError("Simulation::Sense twice in one tick (Step finishes the tick)");
  ++tick_;
  Clock::time_point t = Clock::now();
  auto lap = [&](double& slot) {
    if (!profile_on_) return;
    slot += Since(t);
    t = Clock::now();
  };
  if (loop_functions_) {
    try {
      loop_functions_->PreStep();
    } catch (...) {
      RethrowWithContext("tick " + std::to_string(tick_) + ", loop functions PreStep");
    }
  }
  lap(profile_.loop_functions);
  SensePhase();
  lap(profile_.sense);
  sensed_ = true;
}

void Simulation::Step() {
  if (finished_) throw LogicError("Simulation::Step after Finish");
  if (reset_failed_) throw LogicError("Simulation::Step after a failed Reset");
  if (stage_ != Stage::kStarted) throw LogicError("Simulation::Step before Start (or Load)");
  if (!sensed_) Sense();
  sensed_ = false;
  Clock::time_point t = Clock::now();
  auto lap = [&](double& slot) {
    if (!profile_on_) return;
    slot += Since(t);
    t = Clock::now();
  };

  ControlPhase();
  // Collect the state machines' reports in robot order (deterministic).
  state_changes_.clear();
  const auto& robots = space_.Robots();
  for (std::size_t i = 0; i < robots.size(); ++i) {
    auto& changes = robots[i]->controllable->host->Controller().StateChanges();
    if (changes.empty()) continue;
    for (auto& c : changes) state_changes_.push_back({i, std::move(c)});
    changes.clear();
  }
  lap(profile_.control);
  PhysicsPhase();
  lap(profile_.physics);
  space_.UpdateIndex();
  for (auto& medium : media_) medium->Update();
  lap(profile_.update);
  if (loop_functions_) {
    try {
      loop_functions_->PostStep();
    } catch (...) {
      RethrowWithContext("tick " + std::to_string(tick_) + ", loop functions PostStep");
    }
  }
  lap(profile_.loop_functions);
  for (auto& v : visualizations_) v->Render(tick_);
  lap(profile_.visualization);
}

// ---------------------------------------------------------------------------------------------
// The physics phase with several engines.
//
// Stepping. An engine owning many entities (kLargeEngine or more) splits its own work over the
// pool, so large engines step one after another with the whole pool; the others step side by
// side, one engine per pool task, each with a one-thread pool of its own. Engines read the
// space's records (the poses at the end of the last tick) and write only the entities they
// own, so neither the order nor the threads change the result.
//
// Cross-engine rules, applied after every engine has stepped (sequential, in entity order):
//
//  1. Carrying. A link across engines (a foot-bot of kinematics2d gripping a hand-bot of ode)
//     makes the gripped entity follow its holders, never the other way round: the holders'
//     mean rotation (yaw) about their centroid and the motion of that centroid are applied to
//     the gripped entity's pose from the start of the tick. Its own engine's motion of it in
//     the horizontal plane is overridden (its height is kept); the engine sees the external
//     move and follows it. The holders' own engine still treats the gripped body as an
//     obstacle (kinematics2d checks footprints only within its compounds): holders that pull
//     or move sideways carry it; holders that push into it are stopped by their engine.
//
//  2. Contacts. Each engine keeps its own bodies apart and treats the others' as obstacles
//     where they were at the start of the tick; as they all move at once, two bodies of
//     different engines may still end a tick overlapping. Then every body that moved this tick
//     and overlaps (by more than kContactTolerance, in 3D: footprint and height range) a body
//     it may not overlap goes back to its pose at the start of the tick, and so does the whole
//     compound it belongs to. A body may not overlap: a body of another engine, a body that
//     went back, a carried body (other than through its own links). Going back repeats until
//     nothing changes; each body goes back at most once, to where it overlapped nothing.
//
//     Bodies of one engine overlapping each other are that engine's business (ode's contacts
//     are soft: a millimetre of penetration is normal there).

namespace {

constexpr std::size_t kLargeEngine = 256;  // owned entities above which an engine steps alone
constexpr double kContactTolerance = 0.002;  // m of penetration that counts as touching

struct SavedPose {
  math::Vector3 position;
  math::Quaternion orientation;
  math::Radians yaw;
};

bool SamePose(const BodyPart& b, const SavedPose& p) {
  return b.position == p.position && b.yaw == p.yaw && b.orientation.coeffs() == p.orientation.coeffs();
}

// Heading and a full orientation (possibly tilted), keeping the yaw's cached cosine and sine.
void SetAttitude(BodyPart& b, math::Radians yaw, const math::Quaternion& orientation) {
  b.yaw = yaw.SignedNormalized();
  b.cos_yaw = b.yaw.Cos();
  b.sin_yaw = b.yaw.Sin();
  b.orientation = orientation;
}

void Restore(BodyPart& b, const SavedPose& p) {
  b.position = p.position;
  SetAttitude(b, p.yaw, p.orientation);
}

}  // namespace

struct Simulation::CrossEngine {
  std::vector<std::size_t> large, small;  // engine indices, in declaration order
  std::vector<Entity*> movable;           // every movable entity, in entity order
  std::vector<int> slot;                  // entity index -> index in movable, -1 if static
  std::vector<SavedPose> before;          // poses at the start of the physics phase
  std::vector<Entity*> link_owners;       // entities with a gripper link, in entity order
  std::vector<GripperLinkPart*> links;
  // This tick's links across engines, grouped by gripped entity: compound c carries
  // carried[c], held by holders[holder_begin[c] .. holder_begin[c + 1]).
  std::vector<Entity*> carried;
  std::vector<std::size_t> holder_begin;
  std::vector<Entity*> holders;
  std::vector<int> compound_of;           // movable slot -> compound index, -1 if none
  std::vector<char> carried_now, reverted, flag;
  std::vector<std::exception_ptr> errors;

  void Build(const Space& space, const std::vector<std::unique_ptr<PhysicsEngine>>& engines) {
    std::vector<std::size_t> owned(engines.size(), 0);
    slot.assign(space.Entities().size(), -1);
    for (const auto& e : space.Entities()) {
      if (auto* link = e->FindPart<GripperLinkPart>()) {
        link_owners.push_back(e.get());
        links.push_back(link);
      }
      if (!e->body.movable || !e->body.solid) continue;
      slot[e->Index()] = static_cast<int>(movable.size());
      movable.push_back(e.get());
      for (std::size_t k = 0; k < engines.size(); ++k)
        if (e->engine == engines[k].get()) ++owned[k];
    }
    for (std::size_t k = 0; k < engines.size(); ++k) (owned[k] >= kLargeEngine ? large : small).push_back(k);
    before.resize(movable.size());
    compound_of.assign(movable.size(), -1);
    carried_now.assign(movable.size(), 0);
    reverted.assign(movable.size(), 0);
    flag.assign(movable.size(), 0);
    errors.assign(engines.size(), nullptr);
  }

  void CollectLinks() {
    for (std::size_t c = 0; c < carried.size(); ++c) {
      compound_of[slot[carried[c]->Index()]] = -1;
      for (std::size_t h = holder_begin[c]; h < holder_begin[c + 1]; ++h) compound_of[slot[holders[h]->Index()]] = -1;
    }
    carried.clear();
    holder_begin.clear();
    holders.clear();
    std::vector<std::pair<Entity*, Entity*>>& pairs = pairs_;  // (gripped, holder)
    pairs.clear();
    for (std::size_t i = 0; i < links.size(); ++i) {
      Entity* g = links[i]->gripped;
      Entity* h = link_owners[i];
      if (!g || g == h || slot[g->Index()] < 0 || slot[h->Index()] < 0 || g->engine == h->engine) continue;
      pairs.emplace_back(g, h);
    }
    std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) {
      return a.first->Index() != b.first->Index() ? a.first->Index() < b.first->Index()
                                                  : a.second->Index() < b.second->Index();
    });
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      if (i == 0 || pairs[i].first != pairs[i - 1].first) {
        holder_begin.push_back(holders.size());
        carried.push_back(pairs[i].first);
      }
      holders.push_back(pairs[i].second);
    }
    holder_begin.push_back(holders.size());
    for (std::size_t c = 0; c < carried.size(); ++c) {
      compound_of[slot[carried[c]->Index()]] = static_cast<int>(c);
      for (std::size_t h = holder_begin[c]; h < holder_begin[c + 1]; ++h)
        compound_of[slot[holders[h]->Index()]] = static_cast<int>(c);
    }
  }

  // Rule 1: the gripped entity follows the rigid motion of its holders.
  void Carry() {
    std::fill(carried_now.begin(), carried_now.end(), 0);
    for (std::size_t c = 0; c < carried.size(); ++c) {
      const std::size_t first = holder_begin[c], last = holder_begin[c + 1];
      math::Vector2 centre_before(0, 0), centre_after(0, 0);
      double turn = 0.0;
      bool moved = false;
      for (std::size_t h = first; h < last; ++h) {
        const Entity& holder = *holders[h];
        const SavedPose& b = before[slot[holder.Index()]];
        centre_before += b.position.head<2>();
        centre_after += holder.body.position.head<2>();
        turn += math::AngleDifference(holder.body.yaw, b.yaw).Value();
        moved = moved || !SamePose(holder.body, b);
      }
      if (!moved) continue;
      const double k = 1.0 / static_cast<double>(last - first);
      centre_before *= k;
      centre_after *= k;
      const math::Radians dtheta(turn * k);
      Entity& x = *carried[c];
      const std::size_t sx = slot[x.Index()];
      const SavedPose& xb = before[sx];
      const math::Vector2 p = centre_after + math::Rotate(xb.position.head<2>() - centre_before, dtheta);
      x.body.position = math::Vector3(p.x(), p.y(), x.body.position.z());
      SetAttitude(x.body, xb.yaw + dtheta,
                  math::Quaternion(Eigen::AngleAxisd(dtheta.Value(), math::Vector3::UnitZ())) * xb.orientation);
      carried_now[sx] = 1;
    }
  }

  // Goes back to the start of the tick, with the whole compound.
  void Revert(std::size_t i) {
    auto back = [&](std::size_t j) {
      if (reverted[j]) return;
      reverted[j] = 1;
      Restore(movable[j]->body, before[j]);
    };
    back(i);
    const int c = compound_of[i];
    if (c < 0) return;
    back(slot[carried[c]->Index()]);
    for (std::size_t h = holder_begin[c]; h < holder_begin[c + 1]; ++h) back(slot[holders[h]->Index()]);
  }

  // Rule 2: no overlaps across engines.
  void Resolve(Space& space, ThreadPool& pool) {
    CollectLinks();
    Carry();
    std::fill(reverted.begin(), reverted.end(), 0);
    const auto& entities = space.Entities();
    while (true) {
      space.UpdateIndex();
      pool.ParallelFor(movable.size(), [&](std::size_t begin, std::size_t end) {
        thread_local std::vector<std::uint32_t> candidates;
        for (std::size_t i = begin; i < end; ++i) {
          flag[i] = 0;
          const Entity& e = *movable[i];
          if (reverted[i] || SamePose(e.body, before[i])) continue;
          const BodyRecord& r = space.Body(space.BodyOf(e));
          candidates.clear();
          space.GatherNear(r.center, r.radius, candidates);
          for (std::uint32_t c : candidates) {
            const BodyRecord& o = space.Body(c);
            if (o.entity == r.entity) continue;
            const Entity& other = *entities[o.entity];
            const int j = slot[o.entity];
            bool forbidden;
            if (j < 0) {
              forbidden = carried_now[i];  // engines keep their own bodies off static ones
            } else {
              if (compound_of[i] >= 0 && compound_of[i] == compound_of[j]) continue;
              forbidden = other.engine != e.engine || reverted[j] || carried_now[i] || carried_now[j];
            }
            if (forbidden && Space::PrismsOverlap(r, o, kContactTolerance)) {
              flag[i] = 1;
              break;
            }
          }
        }
      });
      bool any = false;
      for (std::size_t i = 0; i < movable.size(); ++i)
        if (flag[i]) {
          Revert(i);
          any = true;
        }
      if (!any) break;
    }
  }

 private:
  std::vector<std::pair<Entity*, Entity*>> pairs_;
};

void Simulation::PhysicsPhase() {
  if (engines_.empty()) return;  // a world built in code may have nothing that moves
  const double dt = TickLength();
  auto context = [&](std::size_t k) {
    return "tick " + std::to_string(tick_) + ", physics engine '" + engines_[k]->Id() + "'";
  };
  if (engines_.size() == 1) {
    try {
      engines_[0]->Step(dt, *pool_);
    } catch (...) {
      RethrowWithContext(context(0));
    }
    return;
  }
  if (!cross_engine_) {
    cross_engine_ = std::make_unique<CrossEngine>();
    cross_engine_->Build(space_, engines_);
  }
  CrossEngine& x = *cross_engine_;
  for (std::size_t i = 0; i < x.movable.size(); ++i) {
    const BodyPart& b = x.movable[i]->body;
    x.before[i] = {b.position, b.orientation, b.yaw};
  }

  // Large engines one after another with the whole pool, then the small ones side by side.
  for (std::size_t k : x.large) {
    try {
      engines_[k]->Step(dt, *pool_);
    } catch (...) {
      RethrowWithContext(context(k));
    }
  }
  if (!x.small.empty()) {
    // The pool runs fewer than 64 items on the calling thread and hands out chunks of at least
    // 16: with 64 items per engine, engine j's item 64 j lands in a chunk of its own, which
    // any thread may take. (Whatever the chunks, each item 64 j lies in exactly one of them.)
    constexpr std::size_t kStride = 64;
    std::fill(x.errors.begin(), x.errors.end(), nullptr);
    pool_->ParallelFor(x.small.size() * kStride, [&](std::size_t begin, std::size_t end) {
      for (std::size_t item = (begin + kStride - 1) / kStride * kStride; item < end; item += kStride) {
        const std::size_t k = x.small[item / kStride];
        ThreadPool own(1);
        try {
          engines_[k]->Step(dt, own);
        } catch (...) {
          x.errors[k] = std::current_exception();
        }
      }
    });
    for (std::size_t k = 0; k < x.errors.size(); ++k) {
      if (!x.errors[k]) continue;
      try {
        std::rethrow_exception(x.errors[k]);
      } catch (...) {
        RethrowWithContext(context(k));
      }
    }
  }
  x.Resolve(space_, *pool_);
}

Medium* Simulation::FindMedium(const std::string& id) const {
  for (const auto& m : media_)
    if (m->Id() == id) return m.get();
  return nullptr;
}

bool Simulation::IsFinished() const {
  if (finished_) return true;
  // Ticks done: a tick whose first half ran (Sense) is not done yet.
  if (max_ticks_ != 0 && tick_ - (sensed_ ? 1 : 0) >= max_ticks_) return true;
  return loop_functions_ && loop_functions_->IsExperimentFinished();
}

void Simulation::Run() {
  while (!IsFinished()) Step();
}

void Simulation::Finish(RunEnd end) {
  if (finished_) return;
  finished_ = true;
  EndRun(end);
}

void Simulation::EndRun(RunEnd end) {
  // Every part ends even when one fails; the first failure is the one reported, and a run whose
  // ending failed did not finish.
  std::exception_ptr first;
  auto guarded = [&](const auto& step) {
    try {
      step();
    } catch (...) {
      if (!first) first = std::current_exception();
    }
  };
  if (loop_functions_) guarded([&] { loop_functions_->Destroy(); });
  for (auto& v : visualizations_) guarded([&] { v->Destroy(); });
  for (const auto& robot : space_.Robots())
    if (robot->controllable && robot->controllable->host)
      guarded([&] { robot->controllable->host->Destroy(); });
  const RunEnd settled = first && end == RunEnd::kFinished ? RunEnd::kFailed : end;
  guarded([&] { outputs_->Settle(settled); });
  if (first) std::rethrow_exception(first);
}

// ---------------------------------------------------------------------------------------------
// Reset: back to tick 0 with a new seed. The entities stay and get their poses and parts back;
// every plugin object is made again, in Load's order, from how it was made the first time.

std::string Simulation::WhyNoReset() const {
  const auto object = [](const std::string& what) {
    return what + " was given as an object, not with a Maker: Reset cannot make it again";
  };
  for (const auto& e : recipes_->engines)
    if (!e.make) return object("physics engine '" + e.id + "'");
  for (const auto& m : recipes_->media)
    if (!m.make) return object("medium '" + m.id + "'");
  for (const Entity* robot : space_.Robots()) {
    const std::size_t i = robot->Index();
    if (i >= recipes_->robots.size()) return "robot '" + robot->Id() + "' has no controller";
    const Recipes::Robot& r = recipes_->robots[i];
    for (const auto& d : r.devices)
      if (d.given_as_object) return object("robot '" + robot->Id() + "''s device <" + d.name + ">");
    if (!r.controller)
      return "robot '" + robot->Id() + "''s " + r.label +
             " was hosted as an object, not with a Maker (a hardware-in-the-loop robot's is): Reset cannot "
             "make it again";
  }
  if (recipes_->loop_functions && !recipes_->loop_functions->make) return object("the loop functions");
  for (const auto& v : recipes_->visualizations)
    if (!v.make) return object("a visualization");
  for (const auto& e : space_.Entities()) {
    const auto& parts = recipes_->entities[e->Index()].parts;
    for (std::size_t k = 0; k < parts.size(); ++k)
      if (!parts[k])
        return "entity '" + e->Id() + "' has a part (" + typeid(*e->Parts()[k]).name() +
               ") that cannot be restored: derive it from sim::ValuePart";
    if (e->Index() >= recipes_->late_parts.size()) continue;
    const auto& late = recipes_->late_parts[e->Index()];
    for (std::size_t k = 0; k < late.size(); ++k)
      if (!late[k])
        return "entity '" + e->Id() + "' has a part (" + typeid(*e->Parts()[parts.size() + k]).name() +
               ") that cannot be restored: derive it from sim::ValuePart";
  }
  return "";
}

void Simulation::PlaceAgain() {
  // As loading placed them: every body that is not drawn first, then each block's entities in
  // order, each against what is placed before it, with the same draws from the same streams.
  space_.BeginPlacement();
  const auto& distributed = recipes_->distributed;
  for (const auto& e : space_.Entities())
    if (e->Index() >= distributed.size() || !distributed[e->Index()]) space_.Place(*e);
  for (const Distribution& d : recipes_->distributions) {
    RandomStream random = MakeStream(d.stream);
    for (std::size_t k = 0; k < d.entities.size(); ++k) {
      Entity& e = *d.entities[k];
      std::string with;
      bool placed = false;
      for (unsigned t = 0; t < d.trials && !placed; ++t) {
        math::Vector3 position, orientation;
        d.draw(random, k, position, orientation);
        SetDrawnPose(e, position, orientation, t == 0);
        placed = DrawnPoseFits(e, &with);
      }
      if (!placed) {
        space_.EndPlacement();
        Fail(d.xml, "with seed " + std::to_string(seed_) + ", " +
                        CannotPlaceMessage(e.Id(), k, d.entities.size(), d.trials, with));
      }
      space_.Place(e);
    }
  }
  space_.EndPlacement();
}

void Simulation::Reset(std::uint64_t seed) {
  if (stage_ != Stage::kStarted && !reset_failed_)
    throw LogicError("Simulation::Reset before Start (or Load)");
  if (const std::string why = WhyNoReset(); !why.empty()) throw InputError("cannot reset: " + why);

  // The run ends as Finish ends it (its outputs settled: replacing earlier ones when it had
  // reached its end, as NAME.partial when the reset cut it short); its plugin objects go, in the
  // destructor's order (their code is in libraries that stay loaded).
  if (!finished_ && !reset_failed_) {
    const RunEnd end = IsFinished() ? RunEnd::kFinished : RunEnd::kInterrupted;
    finished_ = true;
    EndRun(end);
  }
  cross_engine_.reset();
  visualizations_.clear();
  loop_functions_.reset();
  for (Entity* robot : space_.Robots()) {
    ControllablePart& part = *robot->controllable;
    part.host.reset();
    part.sensors.clear();
    part.actuators.clear();
    part.sensor_names.clear();
    part.actuator_names.clear();
  }
  media_.clear();
  engines_.clear();
  // A new output folder, configured as Load configured the first: the new run's plugins claim
  // their outputs again, and they are opened when all are claimed, as loading opens them.
  const bool outputs_open = outputs_->IsOpen();
  outputs_ = std::make_unique<OutputFolder>();
  if (output_config_)
    outputs_->Configure(output_config_->dir, output_config_->anywhere, output_config_->command_line);

  tick_ = 0;
  seed_ = seed;
  finished_ = false;
  sensed_ = false;
  profile_ = PhaseTimes{};
  state_changes_.clear();
  first_error_ = SIZE_MAX;
  reset_failed_ = true;  // until the end
  stage_ = Stage::kWorld;

  // The entities the loop functions added go (their Init adds them again); the others as they
  // were added, then the drawn ones drawn again.
  DropEntitiesFrom(closed_entities_);
  for (const auto& e : space_.Entities()) {
    const Recipes::Snapshot& saved = recipes_->entities[e->Index()];
    e->body = saved.body;
    if (saved.wheels) *e->wheels = *saved.wheels;
    if (saved.leds) *e->leds = *saved.leds;
    for (std::size_t k = 0; k < saved.parts.size(); ++k) e->Parts()[k]->Restore(*saved.parts[k]);
    e->engine = nullptr;
  }
  PlaceAgain();

  // The plugin objects again, as Load made them.
  for (const auto& r : recipes_->engines) AddEngineObject(r.make(), r.id, r.xml);
  auto own = [&](Entity& entity, std::size_t k) {
    PhysicsEngine& engine = *engines_.at(k);
    if (!engine.CanOwn(entity))
      throw InputError("with seed " + std::to_string(seed) + ", '" + entity.Id() + "' starts where engine '" +
                       engine.Id() + "' selects it, but that engine cannot move it");
    entity.engine = &engine;
    engine.AddEntity(entity);
  };
  if (engine_chooser_) {
    for (const auto& e : space_.Entities())
      if (e->body.movable) own(*e, engine_chooser_(*e));
  } else {
    for (std::size_t k = 0; k < recipes_->engines.size(); ++k)
      for (Entity* e : recipes_->engines[k].owned) own(*e, k);
  }
  for (const auto& r : recipes_->media) AddMediumObject(r.make(), r.id, r.xml);
  for (Entity* robot : space_.Robots()) {
    const Recipes::Robot& r = recipes_->robots[robot->Index()];
    for (const auto& d : r.devices) {
      if (d.sensor) AddSensorObject(*robot, d.name, d.sensor(), d.xml);
      else AddActuatorObject(*robot, d.name, d.actuator(), d.xml);
    }
    HostControllerObject(*robot, r.controller(), r.label).Init(r.element);
  }
  if (const auto& lf = recipes_->loop_functions) SetLoopFunctionsObject(lf->make(), lf->xml);
  for (const auto& v : recipes_->visualizations) AddVisualizationObject(v.make(), v.xml);
  // The parts the devices added, as after a fresh load (their Attach ran again on them).
  for (const auto& e : space_.Entities()) {
    if (e->Index() >= recipes_->late_parts.size()) continue;  // added again by the loop functions
    const std::size_t first = recipes_->entities[e->Index()].parts.size();
    const auto& late = recipes_->late_parts[e->Index()];
    for (std::size_t k = 0; k < late.size() && first + k < e->Parts().size(); ++k)
      e->Parts()[first + k]->Restore(*late[k]);
  }
  if (outputs_open && document_) outputs_->Open(*document_, loader_.Loaded());
  reset_failed_ = false;
  Start();
}

void Simulation::DropEntitiesFrom(std::size_t first) {
  if (space_.Entities().size() <= first) return;
  Recipes& r = *recipes_;
  if (r.entities.size() > first) r.entities.resize(first);
  if (r.robots.size() > first) r.robots.resize(first);
  if (r.distributed.size() > first) r.distributed.resize(first);
  if (r.late_parts.size() > first) r.late_parts.resize(first);
  for (auto& engine : r.engines)
    engine.owned.erase(std::remove_if(engine.owned.begin(), engine.owned.end(),
                                      [first](const Entity* e) { return e->Index() >= first; }),
                       engine.owned.end());
  space_.Truncate(first);
}

// Defined here, where CrossEngine is complete.
Simulation::Simulation() : recipes_(std::make_unique<Recipes>()) {
  // The core's own entity types and media, registered as a plugin library registers its own.
  registry_.SetCurrentLibrary("<core>");
  detail::RegisterLocalPlugins(registry_);
  registry_.SetCurrentLibrary("");
}

Simulation::~Simulation() {
  cross_engine_.reset();
  // Plugin objects first (their code lives in the libraries), in reverse order of creation.
  visualizations_.clear();
  loop_functions_.reset();
  for (const auto& robot : space_.Robots()) robot->controllable.reset();
  engines_.clear();
  space_ = Space();
}

}  // namespace swarmanoid::sim
