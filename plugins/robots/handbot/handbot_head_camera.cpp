// handbot_head_camera:default — the fish-eye camera in the hand-bot's head, as coloured blobs.
//
//   top view                                  The camera sits on the head's axis at kHeadHeight
//                    . LED (seen)             and looks along the head's front (the body's yaw
//          \ fov/2  /                         plus the head's rotation). A lit LED of another
//           \      /                          entity is seen when the angle between that axis
//            \    /                           and the direction to it is at most field_of_view
//             [H]---> head front              / 2, it is within `range` (m, straight line) and
//                                             no body crosses the line of sight.
//
// Each blob: the LED's colour, its angle from the head's front (CCW, ground-projected) and its
// distance from the robot's centre on the ground plane. Optional Gaussian noise (m) on the
// LED's x and y in the head frame. The camera reads the LED medium (<media><led .../>).
// Off until enabled (enabled="true" or Enable()).
#include <cmath>

#include "common/robots/handbot/ci_handbot_head_camera_sensor.h"
#include "plugins/robots/handbot/handbot_entity.h"
#include "simulator/media/blob_camera.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins::handbot {
namespace {

class HeadCamera final : public CCI_HandBotHeadCameraSensor, public sim::SimulatedSensor, sim::BlobCamera {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    AttachCamera(robot, simulation, xml, "handbot_head_camera");
    joints_ = &RequirePart<JointsPart>(robot, "handbot_head_camera");
    range_ = xml.GetPositive("range", 3.0);
    const double fov = xml.GetInRange<double>("field_of_view", 180.0, 1.0, 360.0);
    cos_half_ = std::cos(0.5 * math::Radians(math::Degrees(fov)).Value());
    enabled_ = xml.Get<bool>("enabled", false);
    blobs_.reserve(32);
  }

  void Update() override {
    blobs_.clear();
    if (!enabled_) return;
    const sim::BodyPart& b = robot_->body;
    const math::Vector3 camera = b.position + math::Vector3(0, 0, kHeadHeight);
    const math::Radians head = b.yaw + joints_->head_rotation;
    const double c = head.Cos(), s = head.Sin();
    const std::uint32_t self = Self();
    medium_->ForEachNear(camera.head<2>(), range_, [&](const sim::LEDMedium::LED& led) {
      if (led.entity == self) return;
      const math::Vector3 d = led.position_m - camera;
      const double dist = d.norm();
      if (dist > range_ || dist == 0.0) return;
      // The angle from the camera's axis (horizontal, along the head's front).
      if ((c * d.x() + s * d.y()) / dist < cos_half_) return;
      if (Hidden(camera, led, led.entity)) return;
      blobs_.push_back(Blob(led, b.position, c, s));
    });
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  const JointsPart* joints_ = nullptr;
  double range_ = 3.0, cos_half_ = 0.0;
};

}  // namespace
}  // namespace swarmanoid::plugins::handbot

SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::handbot::HeadCamera,
                           {.name = "handbot_head_camera:default",
                            .short_description = "The head's fish-eye camera: coloured blobs of the LEDs in front",
                            .long_description = "Looks along the head's front from 0.24 m; lit LEDs within "
                                                "field_of_view / 2 of that axis and within range, not hidden by "
                                                "bodies; angle from the head's front and ground distance from the "
                                                "robot's centre; off until enabled.",
                            .author = "swarmanoid",
                            .parameters = {{"field_of_view", "double", "180", "deg", "full angle of the fish-eye"},
                                           {"range", "double", "3", "m", "farthest LED seen"},
                                           {"medium", "string", "(auto)", "", "the <led> medium (default: the only one)"},
                                           {"enabled", "bool", "false", "", "whether the camera is on from the start"},
                                           {"check_occlusions", "bool", "true", "", "bodies on the line of sight hide an LED"},
                                           {"noise_std_dev", "double", "0", "m", "Gaussian noise on the LED's x and y"}},
                            .robots = {"hand-bot"}})
