#pragma once
// The plugin interfaces of the simulator, one per kind, each with its registration macro (the
// medium's interface is in simulator/media/medium.h).
//
// Reset(), where a kind has it, returns the plugin to what it was when the simulation started
// (Simulation::Start): the contract a reset to tick 0 with a new seed will rely on. A plugin that
// keeps a random stream derives it again there (Simulation::MakeStream: the seed may be new).
// A plugin library registers any number of these; the core loads it with dlopen and creates
// instances by the name the XML uses.
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/configuration/config_node.h"
#include "common/control_interface/ci_sensor.h"
#include "common/plugin/plugin.h"
#include "simulator/media/medium.h"

namespace swarmanoid::sim {

class Entity;
class Simulation;
class ThreadPool;

// A sensor as the simulator implements it: reads the space in the sense phase into the
// readings of its CCI interface. Implementations derive from both this and their CCI sensor.
class SimulatedSensor : public Plugin {
 public:
  // Binds the device to its robot at load time; `xml` is its element in <sensors>. Throws
  // InputError when the robot lacks what the device needs.
  virtual void Attach(Entity& robot, Simulation& simulation, const ConfigNode& xml) = 0;
  // The sense phase: the space as it was at the end of the last tick.
  virtual void Update() = 0;
  virtual void Reset() {}
  virtual CCI_Sensor& Interface() = 0;
};

// An actuator: in the act phase, writes its CCI interface's commands into the robot's parts.
class SimulatedActuator : public Plugin {
 public:
  virtual void Attach(Entity& robot, Simulation& simulation, const ConfigNode& xml) = 0;
  virtual void Update() = 0;
  virtual void Reset() {}
  virtual CCI_Actuator& Interface() = 0;
};

// A physics engine: owns some movable entities and is the only one to move them.
class PhysicsEngine : public Plugin {
 public:
  // `xml` is the engine's element in <physics_engines>.
  virtual void Init(const ConfigNode& xml, Simulation& simulation) = 0;
  // Whether this engine can move such an entity at all.
  virtual bool CanOwn(const Entity& entity) const = 0;
  virtual void AddEntity(Entity& entity) = 0;
  // Called once all entities are added and the space is indexed.
  virtual void Setup() {}
  // The physics phase: advance the owned entities by dt and write their poses to their bodies.
  virtual void Step(double dt_s, ThreadPool& pool) = 0;
  virtual void Reset() {}
  const std::string& Id() const { return id_; }
  void SetId(std::string id) { id_ = std::move(id); }

 private:
  std::string id_;
};

// An entity type (<foot-bot>, <box>, ...): fills an entity's parts from its XML element. The
// core has already read the id, the <body> child (pose) and the <controller> child.
class EntityType : public Plugin {
 public:
  virtual void Build(const ConfigNode& xml, Entity& entity) = 0;
  // Child elements the type reads itself (besides <body> and <controller>).
  virtual std::vector<std::string> Children() const { return {}; }
  // Whether this type needs a <controller> child.
  virtual bool IsRobot() const { return false; }
};

// Experiment-specific logic around the tick loop: set-up, metrics, stopping conditions.
class LoopFunctions : public Plugin {
 public:
  virtual void Init(const ConfigNode& xml, Simulation& simulation) { (void)xml, (void)simulation; }
  virtual void Reset() {}
  virtual void PreStep() {}
  virtual void PostStep() {}
  virtual bool IsExperimentFinished() { return false; }
  virtual void Destroy() {}
  // The run's measured outcomes ("ticks_to_assemble" -> 412): written into the result file of
  // `swarmanoid run --result` and the columns of a batch's summary.csv.
  virtual std::map<std::string, double> Results() const { return {}; }
};

// One frame a front end asks of a visualization instead of its own outputs (`swarmanoid render`;
// a viewer's still image): the visualization writes that frame and nothing else (no series, no
// video, no other file).
struct FrameRequest {
  std::string visualization = "osmesa";  // the plugin that draws it
  std::string file;                      // the image to write
  std::uint64_t tick = 0;                // ticks; the last tick instead when the run ends before
  unsigned width_px = 0, height_px = 0;  // px; 0: the element's own size (or the plugin's default)
  std::string camera;                    // the camera's id ("camera1": by position); "" = the first
  // Overlays to switch on or set, as the visualization's <overlays> attributes take them
  // ("ids" -> "true", "trails" -> "20").
  std::vector<std::pair<std::string, std::string>> overlays;
};

// Output of a run: text files, frames. Called after load (tick 0) and after every tick; it
// decides itself when it is due.
class Visualization : public Plugin {
 public:
  // Front ends that want one frame call this before Init (the element still configures the
  // rest: style, cameras). InputError for a visualization that draws no frames (the default).
  virtual void RequestFrame(const FrameRequest& request);
  virtual void Init(const ConfigNode& xml, Simulation& simulation) = 0;
  virtual void Render(std::uint64_t tick) = 0;
  virtual void Destroy() {}
  // One line for the run's summary ("poses in /abs/path/poses.csv").
  virtual std::string Describe() const { return ""; }
};

}  // namespace swarmanoid::sim

#define SWARMANOID_REGISTER_SENSOR(CLASS, ...) \
  SWARMANOID_REGISTER_PLUGIN("sensor", ::swarmanoid::sim::SimulatedSensor, CLASS, __VA_ARGS__)
#define SWARMANOID_REGISTER_ACTUATOR(CLASS, ...) \
  SWARMANOID_REGISTER_PLUGIN("actuator", ::swarmanoid::sim::SimulatedActuator, CLASS, __VA_ARGS__)
#define SWARMANOID_REGISTER_PHYSICS_ENGINE(CLASS, ...) \
  SWARMANOID_REGISTER_PLUGIN("physics_engine", ::swarmanoid::sim::PhysicsEngine, CLASS, __VA_ARGS__)
#define SWARMANOID_REGISTER_ENTITY(CLASS, ...) \
  SWARMANOID_REGISTER_PLUGIN("entity", ::swarmanoid::sim::EntityType, CLASS, __VA_ARGS__)
#define SWARMANOID_REGISTER_LOOP_FUNCTIONS(CLASS, ...) \
  SWARMANOID_REGISTER_PLUGIN("loop_functions", ::swarmanoid::sim::LoopFunctions, CLASS, __VA_ARGS__)
#define SWARMANOID_REGISTER_MEDIUM(CLASS, ...) \
  SWARMANOID_REGISTER_PLUGIN("medium", ::swarmanoid::sim::Medium, CLASS, __VA_ARGS__)
#define SWARMANOID_REGISTER_VISUALIZATION(CLASS, ...) \
  SWARMANOID_REGISTER_PLUGIN("visualization", ::swarmanoid::sim::Visualization, CLASS, __VA_ARGS__)
