// The Python module's native part, swarmanoid._swarmanoid: a front end beside the command line
// that drives the same public Simulation API (load, step, reset, finish). The package's Python
// files (simulator/python/swarmanoid/) give it its Pythonic shape; this file keeps the rules:
//
//   the GIL      is released while the simulation loads, steps and resets; the module's
//                controllers take it back for the Python code they call
//   threads      every call on one simulation is serialised by its mutex (taken with the GIL
//                released, so two threads never wait on each other's lock); a call from inside
//                a step (a Python controller calling its own simulation) is refused
//   errors       the core's exceptions become swarmanoid.Error, InputError, ConfigError (with
//                file, line, element, attribute) and LogicError carrying the command line's text
//   signals      Ctrl-C during a long step ends it after the current tick with KeyboardInterrupt
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <tinyxml2.h>

#include "common/control_interface/ci_colored_blob_omnidirectional_camera_sensor.h"
#include "common/control_interface/ci_colored_blob_perspective_camera_sensor.h"
#include "common/control_interface/ci_differential_steering_actuator.h"
#include "common/control_interface/ci_leds_actuator.h"
#include "common/control_interface/ci_range_and_bearing_sensor.h"
#include "simulator/compat_xml.h"
#include "simulator/entity.h"
#include "simulator/python/devices.h"
#include "simulator/python/recording.h"
#include "simulator/simulation.h"

namespace py = pybind11;

namespace swarmanoid::python {
namespace {

// --- Readings as numpy ------------------------------------------------------------------------

py::object BlobsArray(const std::vector<ColoredBlob>& blobs) {
  py::list rows;
  for (const auto& b : blobs) rows.append(py::make_tuple(b.color.r, b.color.g, b.color.b, b.angle.Value(), b.distance_m));
  py::module_ np = py::module_::import("numpy");
  py::list dtype;
  for (const char* c : {"r", "g", "b"}) dtype.append(py::make_tuple(c, "u1"));
  dtype.append(py::make_tuple("angle", "f8"));
  dtype.append(py::make_tuple("distance", "f8"));
  return np.attr("array")(rows, py::arg("dtype") = dtype);
}

// One sensor's readings: a float array for the fixed-size ones, a structured array for those
// whose readings vary in number. TypeError for a device the module does not know.
py::object Readings(const CCI_Sensor& sensor, const std::string& name, const std::string& robot) {
  const FlatSensor flat = FlatFormOf(sensor);
  if (flat.write) {
    py::array_t<double> out(static_cast<py::ssize_t>(flat.columns.size()));
    flat.write(sensor, out.mutable_data());
    return std::move(out);
  }
  if (const auto* rab = dynamic_cast<const CCI_RangeAndBearingSensor*>(&sensor)) {
    py::list rows;
    for (const auto& p : rab->GetPackets())
      rows.append(py::make_tuple(p.range_m, p.horizontal_bearing.Value(), p.vertical_bearing.Value(),
                                 py::bytes(reinterpret_cast<const char*>(p.data.data()), p.data.size())));
    py::module_ np = py::module_::import("numpy");
    py::list dtype;
    dtype.append(py::make_tuple("range", "f8"));
    dtype.append(py::make_tuple("bearing", "f8"));
    dtype.append(py::make_tuple("elevation", "f8"));
    dtype.append(py::make_tuple("data", "S" + std::to_string(kRangeAndBearingPayloadSize)));
    return np.attr("array")(rows, py::arg("dtype") = dtype);
  }
  if (const auto* c = dynamic_cast<const CCI_ColoredBlobOmnidirectionalCameraSensor*>(&sensor))
    return BlobsArray(c->GetBlobs());
  if (const auto* c = dynamic_cast<const CCI_ColoredBlobPerspectiveCameraSensor*>(&sensor))
    return BlobsArray(c->GetBlobs());
  throw py::type_error("robot '" + robot + "': the sensor <" + name + "> has no numpy form in the Python module");
}

// A Python exception's text (type, message, where), for the core's error context.
std::string PythonErrorText(py::error_already_set& e) { return e.what(); }

// Set while this thread runs a Python controller's code: its simulation is not to be called
// from there (the step holds the simulation's lock).
thread_local bool t_in_controller = false;
struct InController {
  InController() { t_in_controller = true; }
  ~InController() { t_in_controller = false; }
};

// --- What the module's controllers of one simulation share with it ----------------------------

class BatchController;
class PythonController;

struct Link {
  sim::Simulation* simulation = nullptr;
  // The vectorised environment: the <python_batch_controller> robots, in Init order (robot
  // order), and this tick's actions, row-major (rows x action columns).
  std::vector<BatchController*> rows;
  std::vector<double> actions;
  std::size_t action_columns = 0;
  // Every robot's actuators in row order, each with where its columns start in `actions`: one
  // flat array read in the order the control phase visits the robots (no pointer chase per
  // robot into its own lists: at 1,000 robots the misses were most of the step's cost).
  struct BoundActuator {
    CCI_Actuator* actuator;
    void (*apply)(CCI_Actuator& actuator, const double* row);
    std::size_t offset;
  };
  std::vector<BoundActuator> actuators;
  // Per-robot Python controllers: the class of each <python_controller> id.
  std::map<std::string, py::object> classes;
  ~Link() {
    if (!classes.empty() && Py_IsInitialized()) {
      py::gil_scoped_acquire gil;
      classes.clear();
    }
  }
};

// The devices of a robot, in the XML's order (its host's), by the controller's id.
const ControllerHost& HostOf(const Link& link, const std::string& robot_id) {
  const sim::Entity* e = link.simulation->GetSpace().Find(robot_id);
  if (!e || !e->controllable || !e->controllable->host) throw LogicError("no host for robot '" + robot_id + "'");
  return *e->controllable->host;
}

// <python_batch_controller>: its actions come from one numpy array for the whole swarm
// (Env.step), its observations go to one (the module reads its sensors after the sense phase).
class BatchController : public CCI_Controller {
 public:
  explicit BatchController(std::shared_ptr<Link> link) : link_(std::move(link)) {}
  void Init(const ConfigNode&) override { link_->rows.push_back(this); }
  void ControlStep() override {
    if (link_->actions.empty()) return;  // no environment: the robot stands still
    const double* actions = link_->actions.data();
    for (std::size_t k = first_actuator_; k < end_actuator_; ++k) {
      const Link::BoundActuator& a = link_->actuators[k];
      a.apply(*a.actuator, actions + a.offset);
    }
  }
  // This robot's actuators in link_->actuators (Core::Bind).
  std::size_t first_actuator_ = 0, end_actuator_ = 0;

 private:
  std::shared_ptr<Link> link_;
};

// A robot as a per-robot Python controller sees it: its sensors' readings, its wheels and LEDs.
struct ControllerRobot {
  PythonController* controller;
};

// <python_controller>: a Python object per robot, made from the class given for its id, whose
// step(robot) is called every tick (with the GIL: robots' Python controllers run one at a time).
class PythonController : public CCI_Controller {
 public:
  explicit PythonController(std::shared_ptr<Link> link) : link_(std::move(link)) {}
  ~PythonController() override {
    py::gil_scoped_acquire gil;
    object_ = py::object();
    robot_ = py::object();
  }
  void Init(const ConfigNode& params) override {
    const std::string config = ControllerElement().Valid() ? ControllerElement().GetText("id") : "";
    py::gil_scoped_acquire gil;
    const auto it = link_->classes.find(config);
    if (it == link_->classes.end())
      throw InputError("<python_controller id=\"" + config +
                       "\"> needs its class from Python: swarmanoid.Simulation(..., controllers={'" + config +
                       "': MyController})");
    for (const auto& [name, sensor] : HostOf(*link_, Id()).Sensors()) sensors_.emplace_back(name, sensor);
    InController inside;
    try {
      object_ = it->second();
      robot_ = py::cast(ControllerRobot{this});
      if (py::hasattr(object_, "init")) {
        py::dict p;
        if (params.Valid())
          for (const tinyxml2::XMLAttribute* a = params.Element()->FirstAttribute(); a; a = a->Next())
            p[a->Name()] = a->Value();
        object_.attr("init")(robot_, p);
      }
    } catch (py::error_already_set& e) {
      throw InputError(PythonErrorText(e));
    }
  }
  void ControlStep() override {
    py::gil_scoped_acquire gil;
    InController inside;
    try {
      object_.attr("step")(robot_);
    } catch (py::error_already_set& e) {
      throw InputError(PythonErrorText(e));
    }
  }
  void Destroy() override {
    py::gil_scoped_acquire gil;
    InController inside;
    try {
      if (object_ && py::hasattr(object_, "destroy")) object_.attr("destroy")();
    } catch (py::error_already_set& e) {
      throw InputError(PythonErrorText(e));
    }
  }
  const std::vector<std::pair<std::string, CCI_Sensor*>>& Sensors() const { return sensors_; }

 private:
  std::shared_ptr<Link> link_;
  py::object object_, robot_;
  std::vector<std::pair<std::string, CCI_Sensor*>> sensors_;
};

// --- The simulation ---------------------------------------------------------------------------

struct LoadArgs {
  std::optional<std::string> path, text;
  std::string name;
  std::optional<std::uint64_t> seed, ticks;
  std::optional<unsigned> threads;
  std::vector<std::string> overrides;
  std::optional<std::string> out;
  bool allow_output_anywhere = false;
  py::dict controllers;
  bool profile = false;
};

class Core {
 public:
  explicit Core(const LoadArgs& args) : link_(std::make_shared<Link>()) {
    for (const auto& [key, value] : args.controllers) {
      const auto id = py::cast<std::string>(key);
      if (!py::isinstance<py::type>(value) && !PyCallable_Check(value.ptr()))
        throw py::type_error("controllers['" + id + "'] must be a class (or a callable making the controller)");
      link_->classes[id] = py::reinterpret_borrow<py::object>(value);
    }
    sim::RunOptions options;
    options.seed = args.seed;
    options.threads = args.threads;
    options.ticks = args.ticks;
    options.profile = args.profile;
    // The command line's default output folder: output/NAME/ under the current folder.
    const std::string stem = std::filesystem::path(args.path ? *args.path : args.name).stem().string();
    options.output_dir = args.out ? *args.out : (std::filesystem::path("output") / stem).string();
    options.output_anywhere = args.allow_output_anywhere;
    py::gil_scoped_release release;
    ConfigDocument doc = args.path ? ConfigDocument::LoadFile(*args.path) : ConfigDocument::Parse(*args.text, args.name);
    for (const auto& o : args.overrides) doc.ApplyOverride(o);
    // An ARGoS3 file is translated as `swarmanoid argos3 -c` translates it: its relative paths
    // against the working folder, its notices logged.
    sim::TranslateArgos3AndNotify(doc);
    simulation_ = std::make_unique<sim::Simulation>();
    link_->simulation = simulation_.get();
    RegisterControllers();
    simulation_->Load(doc, options);
    Cache();
    fsm_.Reset(*simulation_);
  }

  ~Core() {
    // A simulation dropped before its end keeps its outputs as NAME.partial, as an interrupted
    // run does; one at its end replaces earlier outputs.
    try {
      Close();
    } catch (...) {
    }
    py::gil_scoped_release release;  // the controllers' destructors take the GIL themselves
    simulation_.reset();
  }

  // Ticks `n` times (fewer at the experiment's end, or when interrupted); returns the count.
  std::uint64_t Step(std::uint64_t n) {
    auto lock = Lock();
    RequireRunning();
    return Loop(n);
  }

  // To the end; the loop functions' results.
  std::map<std::string, double> Run() {
    auto lock = Lock();
    RequireRunning();
    if (simulation_->MaxTicks() == 0 && !simulation_->GetLoopFunctions())
      throw py::value_error(simulation_->ExperimentFile() +
                            ": the experiment has length 0 and no loop functions to stop it; pass ticks= or "
                            "call step(n)");
    Loop(UINT64_MAX);
    if (simulation_->IsFinished()) {
      py::gil_scoped_release release;
      simulation_->Finish(sim::RunEnd::kFinished);
    }
    auto* lf = simulation_->GetLoopFunctions();
    return lf ? lf->Results() : std::map<std::string, double>{};
  }

  void Reset(std::optional<std::uint64_t> seed) {
    auto lock = Lock();
    const std::uint64_t s = seed.value_or(simulation_->Seed());
    {
      py::gil_scoped_release release;
      // The devices go with the run: nothing may point at them, even when the reset fails.
      link_->rows.clear();
      link_->actuators.clear();
      observed_.clear();
      simulation_->Reset(s);
      fsm_.Reset(*simulation_);
      if (recorder_.On()) recorder_.Start(recorder_.Options(), *simulation_, fsm_);
    }
    Rebind();
    tick_ = 0;
  }

  void Close() {
    auto lock = Lock();
    const sim::RunEnd end = simulation_->IsFinished() ? sim::RunEnd::kFinished : sim::RunEnd::kInterrupted;
    py::gil_scoped_release release;
    simulation_->Finish(end);
  }

  void Interrupt() { interrupt_ = true; }

  // --- Reading ---
  std::uint64_t Tick() const { return tick_; }
  std::uint64_t Seed() {
    auto lock = Lock();
    return simulation_->Seed();
  }
  bool Finished() {
    auto lock = Lock();
    return simulation_->IsFinished();
  }
  bool Stepping() const { return stepping_; }
  const std::vector<std::string>& Ids() const { return ids_; }
  const std::vector<std::string>& Types() const { return types_; }
  const std::vector<std::size_t>& RobotIndices() const { return robots_; }

  py::array_t<double> Poses() {
    auto lock = Lock();
    const auto& entities = simulation_->GetSpace().Entities();
    py::array_t<double> out({static_cast<py::ssize_t>(entities.size()), py::ssize_t{4}});
    auto v = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < entities.size(); ++i) {
      const auto& b = entities[i]->body;
      v(i, 0) = b.position.x();
      v(i, 1) = b.position.y();
      v(i, 2) = b.position.z();
      v(i, 3) = b.yaw.Value();
    }
    return out;
  }

  std::vector<std::string> SensorNames(std::size_t index) {
    auto lock = Lock();
    std::vector<std::string> out;
    for (const auto& [name, sensor] : Host(index).Sensors()) out.push_back(name);
    return out;
  }
  std::vector<std::string> ActuatorNames(std::size_t index) {
    auto lock = Lock();
    std::vector<std::string> out;
    for (const auto& [name, actuator] : Host(index).Actuators()) out.push_back(name);
    return out;
  }
  py::object Sensor(std::size_t index, const std::string& name) {
    auto lock = Lock();
    for (const auto& [n, sensor] : Host(index).Sensors())
      if (n == name) return Readings(*sensor, name, ids_[index]);
    throw py::key_error("robot '" + ids_[index] + "' has no sensor <" + name + ">");
  }
  py::array_t<std::uint8_t> Leds(std::size_t index) {
    auto lock = Lock();
    const sim::Entity& e = *simulation_->GetSpace().Entities()[index];
    const std::size_t n = e.leds ? e.leds->leds.size() : 0;
    py::array_t<std::uint8_t> out({static_cast<py::ssize_t>(n), py::ssize_t{3}});
    auto v = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < n; ++i) {
      const Color c = e.leds->leds[i].color;
      v(i, 0) = c.r;
      v(i, 1) = c.g;
      v(i, 2) = c.b;
    }
    return out;
  }
  std::string ControllerLabel(std::size_t index) {
    auto lock = Lock();
    return Host(index).Label();
  }
  // The last tick's FSM state changes: (robot id, machine, from, to, label).
  std::vector<std::tuple<std::string, std::string, std::string, std::string, std::string>> StateChanges() {
    auto lock = Lock();
    std::vector<std::tuple<std::string, std::string, std::string, std::string, std::string>> out;
    const auto& robots = simulation_->GetSpace().Robots();
    for (const auto& c : simulation_->StateChanges())
      out.emplace_back(robots[c.robot]->Id(), c.change.machine, c.change.from, c.change.to, c.change.label);
    return out;
  }
  std::map<std::string, double> Results() {
    auto lock = Lock();
    auto* lf = simulation_->GetLoopFunctions();
    return lf ? lf->Results() : std::map<std::string, double>{};
  }
  std::map<std::string, double> Profile() {
    auto lock = Lock();
    const auto& p = simulation_->Profile();
    return {{"loop_functions", p.loop_functions}, {"sense", p.sense},   {"control", p.control},
            {"physics", p.physics},               {"update", p.update}, {"visualization", p.visualization}};
  }
  py::dict Info() {
    auto lock = Lock();
    py::dict d;
    d["file"] = simulation_->ExperimentFile();
    d["max_ticks"] = simulation_->MaxTicks();
    d["ticks_per_second"] = simulation_->TicksPerSecond();
    d["threads"] = simulation_->Threads();
    d["output_dir"] = simulation_->Outputs().Dir();
    d["written"] = simulation_->Outputs().Written();
    d["setup_seconds"] = simulation_->SetupSeconds();
    return d;
  }

  // --- Records (recording.h) ---
  // Robots per (machine, state) now.
  std::vector<std::tuple<std::string, std::string, std::int64_t>> FsmPopulationsNow() {
    auto lock = Lock();
    std::vector<std::tuple<std::string, std::string, std::int64_t>> out;
    for (const auto& c : fsm_.Counts()) out.emplace_back(fsm_.Machines()[c.machine], fsm_.States()[c.state], c.robots);
    return out;
  }
  // Starts recording (again) from this tick; period 0 stops.
  void Record(std::uint64_t period, bool poses, bool leds, bool results, bool fsm) {
    auto lock = Lock();
    if (period == 0) {
      recorder_.Stop();
      return;
    }
    py::gil_scoped_release release;
    recorder_.Start({.period = period, .poses = poses, .leds = leds, .results = results, .fsm = fsm}, *simulation_,
                    fsm_);
  }
  bool Recording() {
    auto lock = Lock();
    return recorder_.On();
  }
  // The record as numpy arrays (copies): see Simulation.history.
  py::dict History() {
    auto lock = Lock();
    const Recorder& r = recorder_;
    const auto rows = static_cast<py::ssize_t>(r.ticks.size());
    const auto entities = static_cast<py::ssize_t>(ids_.size());
    py::dict d;
    d["tick"] = py::array_t<std::uint64_t>(rows, r.ticks.data());
    d["period"] = r.Options().period;
    if (r.Options().poses) d["poses"] = py::array_t<double>({rows, entities, py::ssize_t{4}}, r.poses.data());
    if (r.Options().leds) {
      const auto per = static_cast<py::ssize_t>(r.leds_per_entity);
      d["leds"] = py::array_t<std::uint8_t>({rows, entities, per, py::ssize_t{3}}, r.leds.data());
      d["led_count"] = py::array_t<std::uint32_t>(entities, r.led_counts.data());
    }
    if (r.Options().results) {
      py::dict results;
      for (std::size_t k = 0; k < r.result_names.size(); ++k)
        results[py::str(r.result_names[k])] = py::array_t<double>(rows, r.results[k].data());
      d["results"] = results;
    }
    if (r.Options().fsm) {
      py::dict fsm;
      for (std::size_t k = 0; k < r.fsm_columns.size(); ++k) {
        const py::str machine(r.fsm_columns[k].first);
        if (!fsm.contains(machine)) fsm[machine] = py::dict();
        py::dict states = fsm[machine];
        states[py::str(r.fsm_columns[k].second)] = py::array_t<std::int64_t>(rows, r.fsm_counts[k].data());
      }
      d["fsm"] = fsm;
    }
    const auto& robots = simulation_->GetSpace().Robots();
    std::vector<std::string> robot_ids;
    robot_ids.reserve(r.change_robots.size());
    for (std::size_t k : r.change_robots) robot_ids.push_back(robots[k]->Id());
    py::dict changes;
    changes["tick"] = py::array_t<std::uint64_t>(static_cast<py::ssize_t>(r.change_ticks.size()), r.change_ticks.data());
    changes["id"] = robot_ids;
    changes["machine"] = r.change_machines;
    changes["from"] = r.change_from;
    changes["to"] = r.change_to;
    changes["label"] = r.change_labels;
    d["state_changes"] = changes;
    return d;
  }

  // --- The vectorised environment ---
  // Binds every <python_batch_controller> robot's devices to observation and action columns;
  // returns (robot ids, observation columns, action columns), each column "device/name".
  py::tuple BatchBind() {
    auto lock = Lock();
    Bind();
    return py::make_tuple(batch_ids_, obs_columns_, action_columns_);
  }
  // The first half of the next tick (the sense phase), then the observations.
  py::array_t<double> BatchObserve() {
    auto lock = Lock();
    RequireBound();
    {
      py::gil_scoped_release release;
      if (!simulation_->Sensed() && !simulation_->IsFinished()) simulation_->Sense();
    }
    return Observations();
  }
  // One tick with these actions (float64, rows x action columns, checked by the caller); then
  // the next tick's sense phase unless the run is over. Returns (observations, finished).
  py::tuple BatchStep(const py::array_t<double, py::array::c_style | py::array::forcecast>& actions) {
    auto lock = Lock();
    RequireRunning();
    RequireBound();
    const std::size_t rows = link_->rows.size(), cols = link_->action_columns;
    if (actions.ndim() != 2 || static_cast<std::size_t>(actions.shape(0)) != rows ||
        static_cast<std::size_t>(actions.shape(1)) != cols)
      throw py::value_error("expected actions of shape (" + std::to_string(rows) + ", " + std::to_string(cols) + ")");
    std::copy(actions.data(), actions.data() + rows * cols, link_->actions.begin());
    bool finished;
    {
      py::gil_scoped_release release;
      stepping_ = true;
      try {
        simulation_->Step();
        AfterTick();
        tick_ = simulation_->Tick();
        finished = simulation_->IsFinished();
        if (!finished) simulation_->Sense();
      } catch (...) {
        tick_ = simulation_->Tick();
        stepping_ = false;
        throw;
      }
      stepping_ = false;
    }
    return py::make_tuple(Observations(), finished);
  }

 private:
  // The simulation's lock, waited for with the GIL released; refused from inside a step.
  std::unique_lock<std::mutex> Lock() {
    if (t_in_controller)
      throw py::value_error("a simulation cannot be used from inside its own step (a Python controller's step "
                            "sees its robot only)");
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) {
      py::gil_scoped_release release;
      lock.lock();
    }
    return lock;
  }

  // After each tick: the FSM states followed, the record kept.
  void AfterTick() {
    fsm_.Note(simulation_->StateChanges());
    recorder_.AfterTick(*simulation_, fsm_);
  }

  void RequireRunning() const {
    if (simulation_->IsFinished())
      throw py::value_error(simulation_->ExperimentFile() + ": the run is over (tick " +
                            std::to_string(simulation_->Tick()) + "); reset() starts it again");
  }
  void RequireBound() const {
    if (!bound_) throw LogicError("the vectorised environment is not bound (BatchBind)");
  }

  const ControllerHost& Host(std::size_t index) const {
    const sim::Entity& e = *simulation_->GetSpace().Entities().at(index);
    if (!e.controllable || !e.controllable->host) throw py::key_error("'" + e.Id() + "' is not a robot");
    return *e.controllable->host;
  }

  std::uint64_t Loop(std::uint64_t n) {
    std::uint64_t done = 0;
    bool signalled = false;
    interrupt_ = false;
    {
      py::gil_scoped_release release;
      stepping_ = true;
      auto last_check = std::chrono::steady_clock::now();
      try {
        while (done < n && !simulation_->IsFinished() && !interrupt_) {
          simulation_->Step();
          AfterTick();
          ++done;
          tick_ = simulation_->Tick();
          // Ctrl-C: Python's handler runs only when asked, with the GIL.
          const auto now = std::chrono::steady_clock::now();
          if (now - last_check > std::chrono::milliseconds(50)) {
            last_check = now;
            py::gil_scoped_acquire gil;
            if (PyErr_CheckSignals() != 0) {
              signalled = true;
              break;
            }
          }
        }
      } catch (...) {
        tick_ = simulation_->Tick();
        stepping_ = false;
        throw;
      }
      stepping_ = false;
    }
    if (signalled) throw py::error_already_set();
    return done;
  }

  void RegisterControllers() {
    PluginRegistry& registry = simulation_->Registry();
    registry.SetCurrentLibrary("<python module>");
    std::shared_ptr<Link> link = link_;
    registry.Add({.kind = "controller",
                  .name = "python_batch_controller",
                  .short_description = "the whole swarm's actions from one numpy array per tick (swarmanoid.Env)",
                  .author = "swarmanoid"},
                 [link] { return std::unique_ptr<Plugin>(std::make_unique<BatchController>(link)); });
    registry.Add({.kind = "controller",
                  .name = "python_controller",
                  .short_description = "a Python object per robot: its step(robot) every tick",
                  .author = "swarmanoid",
                  .open_parameters = true},
                 [link] { return std::unique_ptr<Plugin>(std::make_unique<PythonController>(link)); });
  }

  void Cache() {
    for (const auto& e : simulation_->GetSpace().Entities()) {
      ids_.push_back(e->Id());
      types_.push_back(e->Type());
      if (e->IsRobot()) robots_.push_back(e->Index());
    }
  }

  void Bind() {
    batch_ids_.clear();
    obs_columns_.clear();
    action_columns_.clear();
    if (link_->rows.empty())
      throw py::value_error(simulation_->ExperimentFile() +
                            ": no robot runs <python_batch_controller>: the vectorised environment drives those");
    std::size_t obs_size = 0, action_size = 0;
    // Each robot's devices, offsets in its own row until the layout is known to be one.
    std::vector<std::vector<Observed>> sensors(link_->rows.size());
    std::vector<std::vector<Link::BoundActuator>> actuators(link_->rows.size());
    for (std::size_t r = 0; r < link_->rows.size(); ++r) {
      BatchController& c = *link_->rows[r];
      const ControllerHost& host = HostOf(*link_, c.Id());
      std::vector<std::string> obs, act;
      std::size_t offset = 0;
      for (const auto& [name, sensor] : host.Sensors()) {
        FlatSensor flat = FlatFormOf(*sensor);
        if (!flat.write)
          throw py::value_error("robot '" + c.Id() + "': the vectorised environment observes fixed-size sensors only; <" +
                                name + "> has a varying number of readings (read it with robot(id).sensors)");
        for (const auto& col : flat.columns) obs.push_back(name + "/" + col);
        sensors[r].push_back({sensor, flat.write, offset});
        offset += flat.columns.size();
      }
      offset = 0;
      for (const auto& [name, actuator] : host.Actuators()) {
        ActionColumns columns = ActionColumnsOf(*actuator);
        if (!columns.apply)
          throw py::value_error("robot '" + c.Id() + "': the vectorised environment drives differential_steering and "
                                "leds only, not <" + name + ">");
        for (const auto& col : columns.columns) act.push_back(name + "/" + col);
        actuators[r].push_back({actuator, columns.apply, offset});
        offset += columns.columns.size();
      }
      if (r == 0) {
        obs_columns_ = obs;
        action_columns_ = act;
      } else if (obs != obs_columns_ || act != action_columns_) {
        throw py::value_error("robots '" + link_->rows[0]->Id() + "' and '" + c.Id() +
                              "' run <python_batch_controller> with different sensors or actuators: the "
                              "vectorised environment needs one layout");
      }
      batch_ids_.push_back(c.Id());
      obs_size = obs.size();
      action_size = act.size();
    }
    obs_size_ = obs_size;
    link_->action_columns = action_size;
    link_->actions.assign(link_->rows.size() * action_size, 0.0);
    // The flat arrays, in row order, offsets into the whole swarm's buffers.
    observed_.clear();
    link_->actuators.clear();
    for (std::size_t r = 0; r < link_->rows.size(); ++r) {
      for (Observed o : sensors[r]) {
        o.offset += r * obs_size;
        observed_.push_back(o);
      }
      BatchController& c = *link_->rows[r];
      c.first_actuator_ = link_->actuators.size();
      for (Link::BoundActuator a : actuators[r]) {
        a.offset += r * action_size;
        link_->actuators.push_back(a);
      }
      c.end_actuator_ = link_->actuators.size();
    }
    bound_ = true;
  }
  // After a reset the controllers are new: bound again when they were.
  void Rebind() {
    if (bound_) Bind();
  }

  py::array_t<double> Observations() {
    const std::size_t rows = link_->rows.size();
    py::array_t<double> out({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(obs_size_)});
    double* data = out.mutable_data();
    for (const Observed& o : observed_) o.write(*o.sensor, data + o.offset);
    return out;
  }

  std::shared_ptr<Link> link_;
  std::unique_ptr<sim::Simulation> simulation_;
  std::mutex mutex_;
  std::atomic<std::uint64_t> tick_{0};
  std::atomic<bool> stepping_{false}, interrupt_{false};
  std::vector<std::string> ids_, types_;
  std::vector<std::size_t> robots_;
  bool bound_ = false;
  std::vector<std::string> batch_ids_, obs_columns_, action_columns_;
  std::size_t obs_size_ = 0;
  // Every robot's observed sensors in row order, each with where its columns start in the
  // observations (as Link::actuators for the actions).
  struct Observed {
    const CCI_Sensor* sensor;
    void (*write)(const CCI_Sensor& sensor, double* out);
    std::size_t offset;
  };
  std::vector<Observed> observed_;
  FsmPopulations fsm_;
  Recorder recorder_;
};

// --- Exceptions -------------------------------------------------------------------------------

PyObject* g_error = nullptr;
PyObject* g_input_error = nullptr;
PyObject* g_config_error = nullptr;
PyObject* g_logic_error = nullptr;

void RegisterExceptions(py::module_& m) {
  // Created once, never freed: the interpreter owns them through the module.
  g_error = PyErr_NewExceptionWithDoc("swarmanoid.Error", "Any error of the simulator.", PyExc_RuntimeError, nullptr);
  g_input_error = PyErr_NewExceptionWithDoc("swarmanoid.InputError",
                                            "Bad input: an experiment file, an override, a controller that fails.",
                                            g_error, nullptr);
  g_config_error = PyErr_NewExceptionWithDoc(
      "swarmanoid.ConfigError", "An error in an experiment file, with its file, line, element and attribute.",
      g_input_error, nullptr);
  g_logic_error = PyErr_NewExceptionWithDoc("swarmanoid.LogicError", "A call out of order, or a bug of the simulator.",
                                            g_error, nullptr);
  m.add_object("Error", py::handle(g_error));
  m.add_object("InputError", py::handle(g_input_error));
  m.add_object("ConfigError", py::handle(g_config_error));
  m.add_object("LogicError", py::handle(g_logic_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      py::object error = py::reinterpret_borrow<py::object>(g_config_error)(e.what());
      error.attr("file") = e.File();
      error.attr("line") = e.Line();
      error.attr("element") = e.Element();
      error.attr("attribute") = e.Attribute();
      PyErr_SetObject(g_config_error, error.ptr());
    } catch (const LogicError& e) {
      PyErr_SetString(g_logic_error, e.what());
    } catch (const InputError& e) {
      PyErr_SetString(g_input_error, e.what());
    } catch (const swarmanoid::Error& e) {
      PyErr_SetString(g_error, e.what());
    }
  });
}

}  // namespace

}  // namespace swarmanoid::python

PYBIND11_MODULE(_swarmanoid, m) {
  using namespace swarmanoid;
  using namespace swarmanoid::python;
  m.doc() = "swarmanoid's native part; use the swarmanoid package";
  RegisterExceptions(m);

  py::class_<ControllerRobot>(m, "ControllerRobot", "A robot as its Python controller sees it.")
      .def_property_readonly("id", [](const ControllerRobot& r) { return r.controller->Id(); })
      .def_property_readonly("tick", [](const ControllerRobot& r) { return r.controller->Tick(); })
      .def_property_readonly("sensors",
                             [](const ControllerRobot& r) {
                               py::dict d;
                               for (const auto& [name, sensor] : r.controller->Sensors())
                                 d[py::str(name)] = Readings(*sensor, name, r.controller->Id());
                               return d;
                             })
      .def(
          "sensor",
          [](const ControllerRobot& r, const std::string& name) {
            for (const auto& [n, sensor] : r.controller->Sensors())
              if (n == name) return Readings(*sensor, name, r.controller->Id());
            throw py::key_error("robot '" + r.controller->Id() + "' has no sensor <" + name + ">");
          },
          py::arg("name"))
      .def(
          "set_wheels",
          [](const ControllerRobot& r, double left, double right) {
            r.controller->GetActuator<CCI_DifferentialSteeringActuator>("differential_steering")
                .SetLinearVelocity(left, right);
          },
          py::arg("left"), py::arg("right"), "Wheel speeds in cm/s (needs <differential_steering>).")
      .def(
          "set_leds",
          [](const ControllerRobot& r, int red, int green, int blue) {
            auto clamp = [](int v) { return static_cast<std::uint8_t>(std::clamp(v, 0, 255)); };
            r.controller->GetActuator<CCI_LEDsActuator>("leds").SetAllColors(Color{clamp(red), clamp(green), clamp(blue)});
          },
          py::arg("r"), py::arg("g"), py::arg("b"), "Every LED of the ring, 0-255 per channel (needs <leds>).")
      .def(
          "uniform", [](const ControllerRobot& r, double low, double high) { return r.controller->Random().Uniform(low, high); },
          py::arg("low") = 0.0, py::arg("high") = 1.0, "A number from the robot's controller stream, in [low, high).");

  py::class_<Core>(m, "Core")
      .def(py::init([](std::optional<std::string> path, std::optional<std::string> text, std::string name,
                       std::optional<std::uint64_t> seed, std::optional<unsigned> threads,
                       std::optional<std::uint64_t> ticks, std::vector<std::string> overrides,
                       std::optional<std::string> out, bool allow_output_anywhere, py::dict controllers, bool profile) {
             LoadArgs a;
             a.path = std::move(path);
             a.text = std::move(text);
             a.name = std::move(name);
             a.seed = seed;
             a.threads = threads;
             a.ticks = ticks;
             a.overrides = std::move(overrides);
             a.out = std::move(out);
             a.allow_output_anywhere = allow_output_anywhere;
             a.controllers = std::move(controllers);
             a.profile = profile;
             return std::make_unique<Core>(a);
           }),
           py::arg("path"), py::arg("text"), py::arg("name"), py::arg("seed"), py::arg("threads"), py::arg("ticks"),
           py::arg("overrides"), py::arg("out"), py::arg("allow_output_anywhere"), py::arg("controllers"),
           py::arg("profile"))
      .def("step", &Core::Step, py::arg("n"))
      .def("run", &Core::Run)
      .def("reset", &Core::Reset, py::arg("seed"))
      .def("close", &Core::Close)
      .def("interrupt", &Core::Interrupt)
      .def_property_readonly("tick", &Core::Tick)
      .def_property_readonly("seed", &Core::Seed)
      .def_property_readonly("finished", &Core::Finished)
      .def_property_readonly("stepping", &Core::Stepping)
      .def_property_readonly("ids", &Core::Ids)
      .def_property_readonly("types", &Core::Types)
      .def_property_readonly("robot_indices", &Core::RobotIndices)
      .def("poses", &Core::Poses)
      .def("sensor_names", &Core::SensorNames)
      .def("actuator_names", &Core::ActuatorNames)
      .def("sensor", &Core::Sensor)
      .def("leds", &Core::Leds)
      .def("controller_label", &Core::ControllerLabel)
      .def("state_changes", &Core::StateChanges)
      .def("results", &Core::Results)
      .def("profile", &Core::Profile)
      .def("info", &Core::Info)
      .def("fsm_populations", &Core::FsmPopulationsNow)
      .def("record", &Core::Record, py::arg("period"), py::arg("poses"), py::arg("leds"), py::arg("results"),
           py::arg("fsm"))
      .def_property_readonly("recording", &Core::Recording)
      .def("history", &Core::History)
      .def("batch_bind", &Core::BatchBind)
      .def("batch_observe", &Core::BatchObserve)
      .def("batch_step", &Core::BatchStep);
}
