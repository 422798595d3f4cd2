#include "real_robot/runtime/robot_runtime.h"

#include <algorithm>
#include <chrono>

#include "common/hil/device_codec.h"
#include "common/logging/log.h"

#ifndef SWARMANOID_ROBOT_TYPE
#define SWARMANOID_ROBOT_TYPE "foot-bot"
#endif

namespace swarmanoid::robot {

const char* RobotType() { return SWARMANOID_ROBOT_TYPE; }

double StepStats::MedianS() const {
  if (samples_s.empty()) return 0;
  std::vector<float> sorted = samples_s;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  return sorted[sorted.size() / 2];
}

RobotRuntime::RobotRuntime(RuntimeOptions options) : options_(std::move(options)) {
  // The controllers linked into this executable, registered as a plugin library registers them.
  detail::RegisterLocalPlugins(registry_);
  document_ = ConfigDocument::LoadFile(options_.config_file);
  block_ = FindControllerBlock(document_.Root());

  const auto* entry = registry_.Find("controller", block_.Name());
  if (!entry) {
    std::string known;
    for (const auto& n : registry_.Names("controller")) known += " <" + n + ">";
    block_.Fail("this robot executable runs" + (known.empty() ? std::string(" no controller") : known) +
                ", not <" + block_.Name() + ">: build it with scripts/build_robot");
  }
  controller_name_ = block_.Name();
  block_.CheckAttributes({"id", "library"});
  block_.CheckChildren({"actuators", "sensors", "params"});
  if (auto params = block_.Child("params"); params && !entry->info.open_parameters)
    params->CheckAttributes(entry->info.ParameterNames());

  // The devices, in the XML's order, each made by its codec. Their attributes (implementation,
  // noise...) configure simulated devices; a real device is what it is.
  if (auto sensors = block_.Child("sensors")) {
    for (const ConfigNode& d : sensors->Children()) {
      const hil::SensorCodec* codec = hil::FindSensorCodec(d.Name());
      if (!codec)
        d.Fail("the robot runtime has no sensor <" + d.Name() + "> (it has: " + hil::SensorCodecNames() + ")");
      sensors_.push_back(codec->make());
      sensors_.back()->Init(d);
      devices_.sensors.push_back({d.Name(), sensors_.back().get(), codec});
    }
  }
  if (auto actuators = block_.Child("actuators")) {
    for (const ConfigNode& d : actuators->Children()) {
      const hil::ActuatorCodec* codec = hil::FindActuatorCodec(d.Name());
      if (!codec)
        d.Fail("the robot runtime has no actuator <" + d.Name() + "> (it has: " + hil::ActuatorCodecNames() + ")");
      actuators_.push_back(codec->make());
      actuators_.back()->Init(d);
      devices_.actuators.push_back({d.Name(), actuators_.back().get(), codec});
    }
  }
  wanted_.robot_id = options_.robot_id;
  if (options_.seed) wanted_.seed = *options_.seed;
  if (options_.ticks_per_second) wanted_.ticks_per_second = *options_.ticks_per_second;
}

RobotRuntime::~RobotRuntime() {
  // The controller holds pointers to the devices: it goes first.
  host_.reset();
}

ConfigNode RobotRuntime::FindControllerBlock(const ConfigNode& root) {
  if (root.Name() != "swarmanoid-configuration" && root.Name() != "argos-configuration") {
    // A file holding just the controller block.
    if (!options_.controller_id.empty() && root.Has("id") && root.GetText("id") != options_.controller_id)
      root.Fail("the controller block's id is '" + root.GetText("id") + "', not '" + options_.controller_id + "'", "id");
    return root;
  }
  // An experiment file: its rate and seed are the defaults on the board.
  if (auto framework = root.Child("framework"))
    if (auto experiment = framework->Child("experiment")) {
      wanted_.ticks_per_second = experiment->GetPositive("ticks_per_second", 10.0);
      wanted_.seed = experiment->Get<std::uint64_t>("random_seed", 0);
    }
  const ConfigNode controllers = root.RequiredChild("controllers");
  std::vector<ConfigNode> blocks = controllers.Children();
  std::vector<std::string> ids;
  for (const auto& b : blocks) ids.push_back(b.Has("id") ? b.GetText("id") : "");
  if (options_.controller_id.empty()) {
    if (blocks.size() == 1) return blocks.front();
    std::string list;
    for (const auto& id : ids) list += " " + id;
    controllers.Fail(blocks.empty() ? "defines no controller"
                                    : "defines " + std::to_string(blocks.size()) +
                                          " controllers; pick one with --controller ID (ids:" + list + ")");
  }
  for (std::size_t i = 0; i < blocks.size(); ++i)
    if (ids[i] == options_.controller_id) return blocks[i];
  std::string message = "has no controller with id '" + options_.controller_id + "'";
  const std::string near = NearestName(options_.controller_id, ids);
  if (!near.empty()) message += "; did you mean '" + near + "'?";
  controllers.Fail(message);
}

void RobotRuntime::Run(Transport& transport) {
  hil::Hello hello;
  hello.robot_type = RobotType();
  hello.robot_id = options_.robot_id;
  hello.controller = controller_name_;
  for (const auto& s : devices_.sensors) hello.sensors.push_back({static_cast<std::uint16_t>(s.codec->code), s.name});
  for (const auto& a : devices_.actuators)
    hello.actuators.push_back({static_cast<std::uint16_t>(a.codec->code), a.name});
  session_ = transport.Open(hello, wanted_, devices_);
  if (session_.robot_id.empty()) session_.robot_id = "robot";
  Log::SetThreadPrefix(session_.robot_id);

  try {
    // Hosted as the simulator hosts it (common/control_interface/controller_host.h).
    host_ = std::make_unique<ControllerHost>(registry_.Create<CCI_Controller>("controller", controller_name_),
                                             session_.robot_id, "controller <" + controller_name_ + ">");
    for (const auto& s : devices_.sensors) host_->AddSensor(s.name, *s.device);
    for (const auto& a : devices_.actuators) host_->AddActuator(a.name, *a.device);
    // The same stream as the simulator's in-process controller: (experiment seed, "<id>/controller").
    host_->SetRandom(RandomStream(session_.seed, session_.robot_id + "/controller"));
    host_->SetPlugins(&registry_);
    host_->Init(block_, session_.tick);

    using Clock = std::chrono::steady_clock;
    stats_.samples_s.reserve(1 << 16);
    std::uint64_t tick = session_.tick;
    while (transport.Sense(tick)) {
      const auto start = Clock::now();
      host_->Step(tick);
      const double s = std::chrono::duration<double>(Clock::now() - start).count();
      ++stats_.steps;
      stats_.total_s += s;
      if (s > stats_.max_s) stats_.max_s = s;
      stats_.samples_s.push_back(static_cast<float>(s));
      transport.Act(tick, host_->Controller().StateChanges());
    }
    host_->Destroy();
  } catch (const hil::HilError&) {
    // The link itself failed: nothing to tell the other side.
    transport.Close();
    throw;
  } catch (const std::exception& e) {
    transport.Abort(e.what());
    throw;
  }
  transport.Close();
}

}  // namespace swarmanoid::robot
