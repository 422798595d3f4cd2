// swarmanoid new controller NAME: a foot-bot controller, its CMake file and a whole experiment
// that runs it, written into a swarmanoid source tree (user/controllers/NAME/, experiments/).
#include "simulator/cli/new_controller.h"

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "common/utility/errors.h"

namespace swarmanoid::cli {

const char* const kNewHelp = R"(  new controller NAME [--root DIR] [--force]
                         write a foot-bot controller that runs at once: the controller
                         user/controllers/NAME/NAME.cpp (drives, turns away from obstacles,
                         LEDs green or red), its CMakeLists.txt and experiments/NAME.xml,
                         under DIR (default: the current folder, a swarmanoid source tree).
                         Then: scripts/build --sim && build/bin/swarmanoid run experiments/NAME.xml
                         (behavior controllers: scripts/create_behavior_controller.sh)
      --root DIR         the source tree to write into
      --force            overwrite the files if they exist
)";

namespace {

namespace fs = std::filesystem;

// @NAME@ and @CLASS@ are replaced.
constexpr const char* kController = R"(// @NAME@: a foot-bot that drives straight and turns away from what its proximity ring sees,
// its LEDs green while it drives and red while it turns. Written by `swarmanoid new controller`;
// build it with scripts/build --sim, run it with build/bin/swarmanoid run experiments/@NAME@.xml
#include <algorithm>

#include "common/control_interface/ci_controller.h"
#include "common/control_interface/ci_differential_steering_actuator.h"
#include "common/robots/footbot/ci_footbot_proximity_sensor.h"
#include "common/control_interface/ci_leds_actuator.h"

using namespace swarmanoid;

class @CLASS@ : public CCI_Controller {
 public:
  void Init(const ConfigNode& params) override {
    wheels_ = &GetActuator<CCI_DifferentialSteeringActuator>("differential_steering");
    leds_ = &GetActuator<CCI_LEDsActuator>("leds");
    proximity_ = &GetSensor<CCI_FootBotProximitySensor>("footbot_proximity");
    speed_ = params.GetInRange<double>("speed", 10.0, 0.0, 30.0);       // cm/s
    threshold_ = params.GetInRange<double>("threshold", 0.1, 0.0, 1.0);  // a proximity reading
  }

  void ControlStep() override {
    // The strongest reading on each side of the front: sensors 0-5 face front-left, 18-23
    // front-right (see ci_footbot_proximity_sensor.h).
    const auto& r = proximity_->GetReadings();
    double left = 0.0, right = 0.0;
    for (std::size_t i = 0; i < 6; ++i) {
      left = std::max(left, r[i].value);
      right = std::max(right, r[23 - i].value);
    }
    if (std::max(left, right) < threshold_) {
      wheels_->SetLinearVelocity(speed_, speed_);
      leds_->SetAllColors(Color::Green());
    } else {
      // Turn in place, away from the nearer side.
      const double turn = left > right ? -1.0 : 1.0;
      wheels_->SetLinearVelocity(-turn * speed_, turn * speed_);
      leds_->SetAllColors(Color::Red());
    }
  }

 private:
  CCI_DifferentialSteeringActuator* wheels_ = nullptr;
  CCI_LEDsActuator* leds_ = nullptr;
  CCI_FootBotProximitySensor* proximity_ = nullptr;
  double speed_ = 10.0;
  double threshold_ = 0.1;
};

SWARMANOID_REGISTER_CONTROLLER(@CLASS@,
    {.name = "@NAME@",
     .short_description = "Drives straight, turns away from obstacles",
     .parameters = {{"speed", "double", "10", "cm/s", "wheel speed"},
                    {"threshold", "double", "0.1", "", "proximity reading that makes it turn"}}})
)";

constexpr const char* kCMake = R"(# Built with every other folder of user/controllers/ by scripts/build: lib@NAME@.so in the
# plugin folder. Add sources after the first; a behavior controller links the behavior
# repository by the same call (see docs/controllers.md).
swarmanoid_add_controller(@NAME@ @NAME@.cpp)
)";

constexpr const char* kExperiment = R"(<?xml version="1.0"?>
<!-- Five foot-bots running @NAME@ for 30 s in a walled 3 x 3 m arena; written by
     `swarmanoid new controller`. Run: build/bin/swarmanoid run experiments/@NAME@.xml
     Outputs: output/@NAME@/poses.csv (every entity's pose and LEDs, once a second). -->
<swarmanoid-configuration>
  <framework>
    <system threads="1"/>
    <experiment length="30" ticks_per_second="10" random_seed="1"/>
  </framework>
  <controllers>
    <@NAME@ id="ctrl" library="lib@NAME@">
      <actuators><differential_steering/><leds/></actuators>
      <sensors><footbot_proximity/></sensors>
      <params speed="10" threshold="0.1"/>
    </@NAME@>
  </controllers>
  <arena size="3,3,1" center="0,0,0.5">
    <box id="wall_n" size="3,0.1,0.5" movable="false"><body position="0,1.45,0"/></box>
    <box id="wall_s" size="3,0.1,0.5" movable="false"><body position="0,-1.45,0"/></box>
    <box id="wall_e" size="0.1,3,0.5" movable="false"><body position="1.45,0,0"/></box>
    <box id="wall_w" size="0.1,3,0.5" movable="false"><body position="-1.45,0,0"/></box>
    <distribute>
      <position method="uniform" min="-1.2,-1.2,0" max="1.2,1.2,0"/>
      <orientation method="uniform" min="0,0,0" max="360,0,0"/>
      <entity quantity="5" max_trials="100">
        <foot-bot id="fb"><controller config="ctrl"/></foot-bot>
      </entity>
    </distribute>
  </arena>
  <physics_engines><kinematics2d id="k2d"/></physics_engines>
  <media><led id="leds"/></media>
  <visualization><text file="poses.csv" period="10"/></visualization>
</swarmanoid-configuration>
)";

std::string Fill(std::string text, const std::string& name, const std::string& cls) {
  text = std::regex_replace(text, std::regex("@NAME@"), name);
  return std::regex_replace(text, std::regex("@CLASS@"), cls);
}

// my_robot -> MyRobot
std::string ClassName(const std::string& name) {
  std::string cls;
  bool upper = true;
  for (char c : name) {
    if (c == '_') {
      upper = true;
      continue;
    }
    cls += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    upper = false;
  }
  return cls;
}

// Written beside, then renamed: an interrupted write leaves no half file.
void Write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  const fs::path tmp = path.parent_path() / (".tmp-" + path.filename().string());
  {
    std::ofstream file(tmp, std::ios::binary);
    file << text;
    if (!file.flush()) throw InputError("new controller: cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

}  // namespace

int NewCommand(const std::vector<std::string>& args, std::FILE* out) {
  std::string what, name, root = ".";
  bool force = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--root") {
      if (i + 1 >= args.size()) throw NewUsageError("new: --root needs a value");
      root = args[++i];
    } else if (a == "--force") {
      force = true;
    } else if (!a.empty() && a[0] == '-') {
      throw NewUsageError("new: unknown option " + a + " (see swarmanoid new --help)");
    } else if (what.empty()) {
      what = a;
    } else if (name.empty()) {
      name = a;
    } else {
      throw NewUsageError("new: one NAME only");
    }
  }
  if (what != "controller")
    throw NewUsageError("new: expected `new controller NAME`" + (what.empty() ? std::string() : ", found '" + what + "'"));
  if (!std::regex_match(name, std::regex("[a-z][a-z0-9_]*")))
    throw NewUsageError("new controller: NAME must be lower case letters, digits and '_', starting with a letter" +
                     (name.empty() ? std::string() : " (found '" + name + "')"));
  const fs::path tree(root);
  if (!fs::is_directory(tree / "user" / "controllers"))
    throw InputError("new controller: " + (tree / "user" / "controllers").string() +
                     " is not a folder: run it from the swarmanoid source tree, or give --root DIR");
  const fs::path dir = tree / "user" / "controllers" / name;
  const fs::path source = dir / (name + ".cpp"), cmake = dir / "CMakeLists.txt";
  const fs::path experiment = tree / "experiments" / (name + ".xml");
  if (!force)
    for (const auto& p : {source, cmake, experiment})
      if (fs::exists(p)) throw InputError("new controller: " + p.string() + " exists already (--force overwrites it)");
  const std::string cls = ClassName(name);
  Write(source, Fill(kController, name, cls));
  Write(cmake, Fill(kCMake, name, cls));
  Write(experiment, Fill(kExperiment, name, cls));
  std::fprintf(out, "swarmanoid: wrote\n  %s\n  %s\n  %s\nnext: scripts/build --sim && build/bin/swarmanoid run %s\n",
               source.string().c_str(), cmake.string().c_str(), experiment.string().c_str(),
               (fs::path("experiments") / (name + ".xml")).string().c_str());
  return 0;
}

}  // namespace swarmanoid::cli
