#pragma once
// The robot runtime: hosts one controller on the robot's board as the simulator hosts it in a
// run. It reads the same XML controller block (<actuators>, <sensors>, <params>), creates the
// CCI devices through their codecs (common/hil/device_codec.h), instantiates the controller that
// is linked statically into this executable (no dlopen on the robot), then Init and a
// ControlStep per tick, with the devices served by a transport (HIL or CAN).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/configuration/config_node.h"
#include "common/control_interface/ci_controller.h"
#include "common/control_interface/controller_host.h"
#include "common/plugin/plugin.h"
#include "real_robot/runtime/transport.h"

namespace swarmanoid::robot {

// The robot type this executable was built for ("foot-bot"; scripts/build_robot --robot).
const char* RobotType();

struct RuntimeOptions {
  std::string config_file;    // the experiment file, or a file whose root is the controller block
  std::string controller_id;  // which <controllers> entry ("" = the only one)
  std::string robot_id;       // "" = as the transport says (HIL: the simulator's)
  std::optional<std::uint64_t> seed;      // CAN: overrides the experiment's random_seed
  std::optional<double> ticks_per_second;  // CAN: overrides the experiment's rate (Hz)
};

// Per-tick statistics of ControlStep, for the summary line.
struct StepStats {
  std::uint64_t steps = 0;
  double total_s = 0, max_s = 0;  // s
  std::vector<float> samples_s;   // each step's time, s (the median resists preemption spikes)
  double MedianS() const;
};

class RobotRuntime {
 public:
  // Loads the configuration and creates the devices: ConfigError (file:line) on a bad block.
  explicit RobotRuntime(RuntimeOptions options);
  ~RobotRuntime();

  // Connects the transport, creates the controller, runs Init then the ticks until the
  // transport ends the run. Errors are reported to the other side before they propagate.
  void Run(Transport& transport);

  const StepStats& Stats() const { return stats_; }
  const Session& GetSession() const { return session_; }
  const std::string& ControllerName() const { return controller_name_; }

 private:
  ConfigNode FindControllerBlock(const ConfigNode& root);

  RuntimeOptions options_;
  PluginRegistry registry_;
  ConfigDocument document_;
  ConfigNode block_;
  std::string controller_name_;
  Session wanted_;
  Session session_;
  std::vector<std::unique_ptr<CCI_Sensor>> sensors_;
  std::vector<std::unique_ptr<CCI_Actuator>> actuators_;
  Devices devices_;
  std::unique_ptr<ControllerHost> host_;
  StepStats stats_;
};

}  // namespace swarmanoid::robot
