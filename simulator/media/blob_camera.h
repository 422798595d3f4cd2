#pragma once
// What the robots' blob cameras share (the foot-bot's omnidirectional and ceiling cameras, the
// eye-bot's pan-tilt camera, the hand-bot's head camera): the LED medium they read, occlusion by
// bodies and the noise on each blob. Each camera adds its own field of view.
#include <cstdint>
#include <string>

#include "common/configuration/config_node.h"
#include "common/utility/random.h"
#include "simulator/entity.h"
#include "simulator/media/led_medium.h"
#include "simulator/simulation.h"
#include "simulator/space.h"

namespace swarmanoid::sim {

class BlobCamera {
 protected:
  // Reads `medium`, `check_occlusions` (default true) and `noise_std_dev` (m, default 0); the
  // noise stream is named "<robot id>/<device>".
  void AttachCamera(Entity& robot, Simulation& simulation, const ConfigNode& xml, const std::string& device) {
    robot_ = &robot;
    space_ = &simulation.GetSpace();
    medium_ = &LEDMedium::For(simulation, xml);
    check_occlusions_ = xml.Get<bool>("check_occlusions", true);
    noise_std_dev_ = xml.GetInRange<double>("noise_std_dev", 0.0, 0.0, 10.0);
    random_ = simulation.MakeStream(robot.Id() + "/" + device);
  }
  std::uint32_t Self() const { return static_cast<std::uint32_t>(robot_->Index()); }
  // Whether a body other than the robot's own and entity `ignore`'s stands between `from` and
  // the LED (false when occlusions are not checked).
  bool Hidden(const math::Vector3& from, const LEDMedium::LED& led, std::uint32_t ignore) const {
    return check_occlusions_ && space_->SegmentBlocked(from, led.position_m, Self(), ignore);
  }
  // The LED as a blob seen from `origin` in the frame of heading (c, s), with the camera's noise.
  ColoredBlob Blob(const LEDMedium::LED& led, const math::Vector3& origin, double c, double s) {
    return LEDMedium::Blob(led, origin, c, s, noise_std_dev_, random_);
  }

  const Entity* robot_ = nullptr;
  const Space* space_ = nullptr;
  const LEDMedium* medium_ = nullptr;
  bool check_occlusions_ = true;
  double noise_std_dev_ = 0.0;
  RandomStream random_;
};

}  // namespace swarmanoid::sim
