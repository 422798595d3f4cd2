#pragma once
// A simulation: the plugins, the space, the engines, the robots and the tick loop. Every front
// end drives it through this public API: the `swarmanoid` command and the batch runner load
// files; tests (and later the Python module and the browser viewer's server) build it in code.
//
// One tick (docs/architecture.md, "A tick"):
//   1. loop functions PreStep
//   2. sense    — every robot's sensors read the space (parallel over robots)
//   3. control  — every controller steps, then act: actuators write the robot's parts
//                 (parallel over robots)
//   4. physics  — every engine advances the entities it owns
//   5. update   — poses go back to the spatial index, the media are refreshed
//   6. loop functions PostStep, then visualizations
// Nothing in 2–3 touches another robot's data, so the result is the same for any thread count.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/configuration/config_node.h"
#include "common/control_interface/ci_controller.h"
#include "common/control_interface/controller_host.h"
#include "common/plugin/plugin.h"
#include "common/utility/random.h"
#include "simulator/output_folder.h"
#include "simulator/plugin_kinds.h"
#include "simulator/plugin_loader.h"
#include "simulator/space.h"
#include "simulator/thread_pool.h"

namespace swarmanoid::sim {

// What the command line may override.
struct RunOptions {
  std::optional<std::uint64_t> seed;
  std::optional<unsigned> threads;
  std::optional<std::uint64_t> ticks;  // overrides the experiment's length
  bool profile = false;
  // Hardware-in-the-loop (simulator/hil/): robots whose controller runs outside the simulator,
  // as (robot id, endpoint "PORT", "HOST:PORT" or "unix:PATH"); overrides <controller hil=...>.
  std::vector<std::pair<std::string, std::string>> hil;
  std::optional<double> hil_timeout_s;  // s to wait for a HIL robot to connect and to answer
  // The run's output folder (simulator/output_folder.h): outputs the file names resolve inside
  // it, and may leave it only with output_anywhere. "" = the current folder.
  std::string output_dir;
  bool output_anywhere = false;
  // Outputs the command line names (--result, render's image): checked with the file's own
  // before anything is opened (no input replaced, no path shared, the folder there and
  // writable). See simulator/output_folder.h.
  std::vector<CommandLineOutput> command_line_outputs;
  // The run must end by itself: a length of 0 without loop functions is an error at load.
  bool require_end = false;
  // One frame instead of the file's visualizations (`swarmanoid render`): drawn by
  // frame->visualization, configured by its first element in <visualization> if any.
  std::optional<FrameRequest> frame;
};

// The <framework> settings: Load reads them from the file (and the command line's overrides),
// code sets them with SetFramework.
struct Framework {
  double ticks_per_second = 10;  // Hz, in (0, 1e6]
  std::uint64_t max_ticks = 0;   // ticks, 0 = no limit (loop functions stop the run)
  std::uint64_t seed = 0;        // every random stream derives from it
  unsigned threads = 1;          // of the tick loop's pool, 1 to 256 (results do not depend on it)
};

// Time per phase, when profiling.
struct PhaseTimes {
  double loop_functions = 0, sense = 0, control = 0, physics = 0, update = 0, visualization = 0;
};

class Medium;

// How a plugin object is made (and made again by Simulation::Reset): usually the registry's
// factory for a name, Simulation::FromRegistry.
template <typename T>
using Maker = std::function<std::unique_ptr<T>()>;

// A <distribute> block, as Reset draws it again with the new seed: the same draws from the same
// stream, each entity tried against the bodies placed before it, as loading does.
struct Distribution {
  std::string stream;  // the random stream's name ("distribute/0")
  // Entity k's next trial: a position (m) and an orientation (yaw, pitch, roll, degrees).
  std::function<void(RandomStream& random, std::uint64_t k, math::Vector3& position, math::Vector3& orientation_deg)> draw;
  unsigned trials = 1;            // per entity
  std::vector<Entity*> entities;  // in drawing order
  ConfigNode xml;                 // the <distribute> element: a failed placement names it
};

class Simulation {
 public:
  // The core's own plugins (box, cylinder, the led and range_and_bearing media) are registered;
  // nothing is loaded yet.
  Simulation();
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Loads plugins and builds everything from the document through the build API below, then
  // Start: the simulation is at tick 0. Any problem is an InputError (ConfigError for the
  // file's own faults) thrown before tick 1.
  void Load(const ConfigDocument& document, const RunOptions& options = {});

  // --- Building in code (what Load does for a file), in this order: ---
  //   1. SetFramework, SetArena;
  //   2. AddEntity for every entity, AddEngine and AssignEngine for every movable one, then
  //      AddMedium (a medium may look at the entities when it is added);
  //   3. for each robot: AddSensor, AddActuator, then HostController and the host's Init; the
  //      first of these closes the world (the space is indexed);
  //   4. SetLoopFunctions, AddVisualization;
  //   5. Start: the engines set up, the media as the robots start, and every visualization's
  //      tick 0. Step follows.
  // Entities may still be added after the world closed and until Start (the loop functions'
  // Init adds robots: AddEntity, AssignEngine, then the robot's devices and HostController, or
  // AddEntityElement for all of it); they are indexed at once. Reset removes them (and makes
  // the loop functions again, whose Init adds them again).
  // A call out of order is a LogicError. Errors of input (a duplicate id, an overlap, a plugin
  // whose Init fails) are InputErrors; with a valid `xml` element, ConfigErrors naming it.
  //
  // Every call that takes a plugin object has a form that takes a Maker instead: the simulation
  // makes the object, and makes it again at Reset from the same element (so `xml` must outlive
  // the simulation: Load's elements are in the simulation's own copy of the document). A
  // simulation with a plugin given as an object cannot Reset.
  void SetFramework(const Framework& framework);
  // Time per phase, for Profile() (Load: RunOptions::profile).
  void SetProfiling(bool on) { profile_on_ = on; }
  // Size and centre of the arena (m); the floor is at z = center.z - size.z / 2.
  void SetArena(const math::Vector3& size, const math::Vector3& center);
  // A new entity of a registered type ("foot-bot", "box"...), its parts built from `xml` (the
  // type's attributes and children; invalid: its defaults, if it has them), at the arena's
  // origin. A robot type gets its ControllablePart. InputError for an unknown type.
  std::unique_ptr<Entity> MakeEntity(const std::string& type, const std::string& id, const ConfigNode& xml = {});
  // Adds it to the space. InputError when the id is taken, a movable body is not wholly inside
  // the arena (a static one: its centre) or overlaps a body, or when it is a second floor.
  // `may_overlap`: placed even where it overlaps a body (ARGoS3's AddEntity does not check;
  // the loop functions move it next).
  Entity& AddEntity(std::unique_ptr<Entity> entity, bool may_overlap = false);
  // An entity built from an element as an arena's child is (<foot-bot id="fb7"><body
  // position="1,0,0"/><controller config="fdc"/></foot-bot>), added until Start (the loop
  // functions' Init): a movable one gets the first engine that can move it (the file's
  // <entities> selectors aside), a robot its devices and controller from the loaded document's
  // <controllers>, initialised. ConfigError naming the element for any fault; `element` must
  // outlive the simulation. After Load only (experiment_loader.cpp).
  Entity& AddEntityElement(const ConfigNode& element, bool may_overlap = false);
  // An engine (created by the caller, e.g. Registry().Create<PhysicsEngine>), given its id and
  // initialised from `xml`. InputError when the id is taken.
  PhysicsEngine& AddEngine(std::unique_ptr<PhysicsEngine> engine, const std::string& id, const ConfigNode& xml = {});
  // `engine` moves `entity` from now on (a movable entity has exactly one engine). InputError
  // when the engine cannot move it.
  void AssignEngine(Entity& entity, PhysicsEngine& engine);
  // A medium, given its id and initialised from `xml` (after the entities: it may index them).
  // InputError when the id is taken.
  Medium& AddMedium(std::unique_ptr<Medium> medium, const std::string& id, const ConfigNode& xml = {});
  // A device of `robot`, attached to it and initialised from `xml` (its element in the
  // controller's <sensors>/<actuators>; `name` is the element's name, by which the controller
  // asks for it). InputError from the device when the robot lacks what it needs.
  SimulatedSensor& AddSensor(Entity& robot, const std::string& name, std::unique_ptr<SimulatedSensor> sensor,
                             const ConfigNode& xml = {});
  SimulatedActuator& AddActuator(Entity& robot, const std::string& name, std::unique_ptr<SimulatedActuator> actuator,
                                 const ConfigNode& xml = {});
  // Hosts `controller` on `robot` with the devices added so far, the stream (seed,
  // "<id>/controller") and this registry; `label` names it in errors ("controller 'fdc'").
  // Returns the host, for its Init (ControllerHost::Init: the controller's element).
  ControllerHost& HostController(Entity& robot, std::unique_ptr<CCI_Controller> controller, const std::string& label);
  // Loop functions (at most one set), initialised from `xml`: their Init's errors become
  // "the loop functions' Init failed: ..." on `xml`.
  LoopFunctions& SetLoopFunctions(std::unique_ptr<LoopFunctions> loop_functions, const ConfigNode& xml = {});
  // A visualization, initialised from `xml`.
  Visualization& AddVisualization(std::unique_ptr<Visualization> visualization, const ConfigNode& xml = {});

  // The same with Makers (see above). HostController's form also runs the host's Init with
  // `element` (the controller's element), as Reset does again.
  template <typename T>
  Maker<T> FromRegistry(const std::string& kind, const std::string& name) {
    // The entry is looked up once (entries stay where they are until the registry is cleared,
    // after every plugin object is gone): Reset makes thousands of devices from their makers.
    return [this, kind, name, entry = static_cast<const PluginRegistry::Entry*>(nullptr)]() mutable {
      if (!entry) entry = registry_.Find(kind, name);
      if (!entry) registry_.ThrowUnknown(kind, name);
      std::unique_ptr<Plugin> p = entry->factory();
      T* typed = dynamic_cast<T*>(p.get());
      if (!typed) return registry_.Create<T>(kind, name);  // the registry's message
      p.release();
      return std::unique_ptr<T>(typed);
    };
  }
  PhysicsEngine& AddEngine(Maker<PhysicsEngine> make, const std::string& id, const ConfigNode& xml = {});
  Medium& AddMedium(Maker<Medium> make, const std::string& id, const ConfigNode& xml = {});
  SimulatedSensor& AddSensor(Entity& robot, const std::string& name, Maker<SimulatedSensor> make,
                             const ConfigNode& xml = {});
  SimulatedActuator& AddActuator(Entity& robot, const std::string& name, Maker<SimulatedActuator> make,
                                 const ConfigNode& xml = {});
  ControllerHost& HostController(Entity& robot, Maker<CCI_Controller> make, const std::string& label,
                                 const ConfigNode& element);
  LoopFunctions& SetLoopFunctions(Maker<LoopFunctions> make, const ConfigNode& xml = {});
  Visualization& AddVisualization(Maker<Visualization> make, const ConfigNode& xml = {});
  // Entities placed by drawing (already added, in drawing order): Reset draws them again.
  void AddDistribution(Distribution distribution);
  // Which engine (index in Engines()) moves a movable entity, asked again at Reset when the
  // answer depends on where the entity starts (<entities region_min=...>); without it, every
  // entity keeps the engine it was given.
  void SetEngineChooser(std::function<std::size_t(const Entity&)> chooser) { engine_chooser_ = std::move(chooser); }
  // Trial `first_trial` (or a later one) of a drawn pose, as loading and Reset set it: position
  // (m; never below the floor), and for the first trial the whole orientation (yaw, pitch, roll
  // in degrees), for later ones the yaw alone.
  void SetDrawnPose(Entity& entity, const math::Vector3& position, const math::Vector3& orientation_deg,
                    bool first_trial) const;
  // Whether a drawn entity fits where it is: its whole footprint in the arena, overlapping no
  // body placed so far (`with`: what it hit).
  bool DrawnPoseFits(const Entity& entity, std::string* with) const;
  static std::string CannotPlaceMessage(const std::string& id, std::uint64_t k, std::uint64_t quantity,
                                        unsigned trials, const std::string& with);
  // The end of building: the media as the robots start (the first sense phase reads them) and
  // every visualization's frame of tick 0.
  void Start();
  bool Started() const { return stage_ == Stage::kStarted; }

  // One tick (after Start). A controller or plugin that throws stops the run with an
  // InputError naming it.
  void Step();
  // The first half of the next tick, for front ends that read the robots' readings before they
  // act (the Python module's vectorised environment): the tick starts (Tick() counts it), the
  // loop functions' PreStep and the sense phase run. The next Step finishes that tick (control
  // and act, physics, update, PostStep, visualizations): Sense then Step is exactly one Step.
  void Sense();
  bool Sensed() const { return sensed_; }
  // Ticks until the experiment's length or the loop functions' say-so.
  void Run();
  bool IsFinished() const;
  // Ends the run: loop functions, visualizations and controllers are destroyed, then the outputs
  // are settled as `end` says (a run that finished replaces earlier outputs; one that failed or
  // was interrupted keeps its own as NAME.partial). The first failure is thrown at the end.
  void Finish(RunEnd end = RunEnd::kFinished);
  // Moves a movable entity between ticks (the browser viewer's drag), checked exactly like
  // placement at load: wholly inside the arena and overlapping no body. InputError with the
  // reason when refused (nothing moves then). Its engine sees the new pose at the next tick.
  void MoveEntity(Entity& entity, const math::Vector2& position_m, math::Radians yaw);

  // Back to tick 0 with `seed`: the same state as a fresh load of the experiment with that seed,
  // without reading the file, loading libraries or building entities again. Every entity gets
  // back its pose and parts as added (the distributed ones are drawn again from the new seed);
  // every plugin object (engines, media, devices, controllers, loop functions, visualizations)
  // ends its run (Destroy, unless Finish did) and is made again from its Maker and element and
  // initialised, as Load makes it, so that its random streams derive from the new seed and no
  // state survives. Pointers to plugin objects taken before are invalid after it; entities stay
  // (same objects, same indices). After Start (or Finish). InputError when a plugin was given as
  // an object (a hardware-in-the-loop robot's bridge) or an entity has a part that cannot be
  // restored, or when a distributed entity cannot be placed with the new seed (then the
  // simulation cannot step until a Reset succeeds).
  void Reset(std::uint64_t seed);

  // --- For plugins and tools. ---
  PluginRegistry& Registry() { return registry_; }
  PluginLoader& Loader() { return loader_; }
  // Where outputs go: plugins claim theirs here while loading.
  OutputFolder& Outputs() { return *outputs_; }
  const OutputFolder& Outputs() const { return *outputs_; }
  Space& GetSpace() { return space_; }
  const Space& GetSpace() const { return space_; }
  ThreadPool& Pool() { return *pool_; }
  std::uint64_t Tick() const { return tick_; }
  std::uint64_t MaxTicks() const { return max_ticks_; }  // 0 = no limit
  double TicksPerSecond() const { return ticks_per_second_; }
  double TickLength() const { return 1.0 / ticks_per_second_; }
  std::uint64_t Seed() const { return seed_; }
  unsigned Threads() const { return pool_ ? pool_->Size() : 1; }
  // A random stream derived from the experiment seed and a stable name.
  RandomStream MakeStream(const std::string& name) const { return RandomStream(seed_, name); }
  const std::vector<std::unique_ptr<PhysicsEngine>>& Engines() const { return engines_; }
  const std::vector<std::unique_ptr<Visualization>>& Visualizations() const { return visualizations_; }
  // The media (LEDs, range and bearing...), refreshed in the update phase.
  const std::vector<std::unique_ptr<Medium>>& Media() const { return media_; }
  Medium* FindMedium(const std::string& id) const;
  LoopFunctions* GetLoopFunctions() const { return loop_functions_.get(); }
  const std::string& ExperimentFile() const { return file_; }
  const PhaseTimes& Profile() const { return profile_; }
  double SetupSeconds() const { return setup_seconds_; }

  // FSM state changes reported by the controllers in the last tick (robot index, change).
  struct RobotStateChange {
    std::size_t robot;
    CCI_Controller::StateChange change;
  };
  const std::vector<RobotStateChange>& StateChanges() const { return state_changes_; }

 private:
  // Where building is (see the build API): each call checks it is not too late.
  enum class Stage { kWorld, kRobots, kOutputs, kStarted };
  void Require(Stage latest, const char* what) const;
  // The build calls without recording how to make their object again (Reset replays them).
  PhysicsEngine& AddEngineObject(std::unique_ptr<PhysicsEngine> engine, const std::string& id, const ConfigNode& xml);
  Medium& AddMediumObject(std::unique_ptr<Medium> medium, const std::string& id, const ConfigNode& xml);
  SimulatedSensor& AddSensorObject(Entity& robot, const std::string& name, std::unique_ptr<SimulatedSensor> sensor,
                                   const ConfigNode& xml);
  SimulatedActuator& AddActuatorObject(Entity& robot, const std::string& name,
                                       std::unique_ptr<SimulatedActuator> actuator, const ConfigNode& xml);
  ControllerHost& HostControllerObject(Entity& robot, std::unique_ptr<CCI_Controller> controller,
                                       const std::string& label);
  LoopFunctions& SetLoopFunctionsObject(std::unique_ptr<LoopFunctions> loop_functions, const ConfigNode& xml);
  Visualization& AddVisualizationObject(std::unique_ptr<Visualization> visualization, const ConfigNode& xml);
  // How every plugin object was made, every entity's parts as added, the distributions.
  struct Recipes;
  std::function<std::size_t(const Entity&)> engine_chooser_;
  // The end-of-run calls (loop functions, visualizations, controllers, the outputs settled as
  // `end` says), once per run.
  void EndRun(RunEnd end);
  // Reset's parts: what cannot be made again (message), the entities placed again.
  std::string WhyNoReset() const;
  void PlaceAgain();
  // Removes the entities of index `first` and above, with their recipes (Reset: the ones the
  // loop functions added).
  void DropEntitiesFrom(std::size_t first);
  std::size_t closed_entities_ = 0;  // entities when the world closed; later ones were added by the loop functions
  // The simulation's own copy of the loaded document (Load): the elements plugins are made from.
  std::unique_ptr<ConfigDocument> document_;
  bool indexed_ = false;  // the space's index is built (once)
  bool reset_failed_ = false;  // a Reset threw half-way: nothing steps until one succeeds
  // Index the space and set the engines up, once: the world is complete.
  void CloseWorld();
  void SensePhase();
  void ControlPhase();
  // Engines step (side by side when several), then the cross-engine rules (simulation.cpp).
  void PhysicsPhase();
  struct CrossEngine;
  std::unique_ptr<CrossEngine> cross_engine_;
  // Robot errors of a parallel phase: each robot's first, with its context; the lowest index
  // is thrown once the phase is over.
  std::string RobotContext(std::size_t robot, const char* phase) const;
  void NoteRobotError(std::size_t robot);
  void ThrowFirstRobotError();

  // Declared first so that they are destroyed last: every plugin object above them must be
  // gone before the libraries are closed.
  PluginRegistry registry_;
  PluginLoader loader_{registry_};
  // Outlives the plugins that write into it; Reset replaces it with one configured the same
  // (output_config_), whose outputs the new run's plugins claim again.
  std::unique_ptr<OutputFolder> outputs_ = std::make_unique<OutputFolder>();
  struct OutputConfig {
    std::string dir;
    bool anywhere = false;
    std::vector<CommandLineOutput> command_line;
  };
  std::optional<OutputConfig> output_config_;  // as Load configured outputs_
  // How every plugin object was made, every entity's parts as added (their code is in the
  // libraries), the distributions.
  std::unique_ptr<Recipes> recipes_;

  std::string file_;
  Space space_;
  std::unique_ptr<ThreadPool> pool_;
  std::vector<std::unique_ptr<PhysicsEngine>> engines_;
  std::vector<std::unique_ptr<Medium>> media_;
  std::unique_ptr<LoopFunctions> loop_functions_;
  std::vector<std::unique_ptr<Visualization>> visualizations_;
  std::uint64_t tick_ = 0;
  std::uint64_t max_ticks_ = 0;
  double ticks_per_second_ = 10;
  std::uint64_t seed_ = 0;
  bool profile_on_ = false;
  bool finished_ = false;
  bool sensed_ = false;  // Sense ran: the tick is half done
  Stage stage_ = Stage::kWorld;
  PhaseTimes profile_;
  double setup_seconds_ = 0;
  std::vector<std::exception_ptr> robot_errors_;  // one slot per robot
  std::atomic<std::size_t> first_error_{SIZE_MAX};
  std::vector<RobotStateChange> state_changes_;
};

}  // namespace swarmanoid::sim
