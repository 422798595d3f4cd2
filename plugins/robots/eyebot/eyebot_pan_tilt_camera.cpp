// eyebot_pan_tilt_camera:default (actuator and sensor) — the camera under the eye-bot.
//
//   side view                      The camera sits at the eye-bot's base. Tilt 0 looks straight
//        [eye-bot]                 down, tilt pi/2 looks at the horizon; pan turns it about the
//            o camera              vertical axis (from the eye-bot's front, CCW, all the way
//           /|\                    round). The actuator moves both joints at kPanTiltSpeed.
//          / | \  <- field_of_view
//         /  |  \                  A lit LED of another entity (a foot-bot's ring, a beacon,
//   _____/___|___\_____ ground     a light) is seen when it is below the camera, within `range`
//                                  (m, straight line), within field_of_view / 2 of the camera's
// axis, and no body crosses the line of sight. Each blob: its colour, the angle of the LED from
// the eye-bot's front (CCW, ground-projected) and its horizontal distance from the point below
// the eye-bot, with optional Gaussian noise (m) on its x and y. The camera reads the LED
// medium; it is off until enabled.
#include <algorithm>
#include <cmath>

#include "common/robots/eyebot/ci_eyebot_pan_tilt_camera.h"
#include "plugins/robots/eyebot/eyebot_entity.h"
#include "simulator/media/blob_camera.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins::eyebot {
namespace {

class PanTiltActuator final : public CCI_EyeBotPanTiltCameraActuator, public sim::SimulatedActuator {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode&) override {
    camera_ = &RequirePart<CameraPart>(robot, "eyebot_pan_tilt_camera");
    step_ = kPanTiltSpeed * simulation.TickLength();
  }
  void Update() override {
    // Pan the short way round; tilt within [0, pi/2].
    const double pan_error = math::AngleDifference(pan_, camera_->pan).Value();
    camera_->pan = (camera_->pan + math::Radians(std::clamp(pan_error, -step_, step_))).SignedNormalized();
    const double tilt = std::clamp(tilt_.Value(), 0.0, kMaxTilt);
    camera_->tilt = math::Radians(camera_->tilt.Value() + std::clamp(tilt - camera_->tilt.Value(), -step_, step_));
  }
  CCI_Actuator& Interface() override { return *this; }

 private:
  CameraPart* camera_ = nullptr;
  double step_ = 0.3;
};

class PanTiltSensor final : public CCI_EyeBotPanTiltCameraSensor, public sim::SimulatedSensor, sim::BlobCamera {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    AttachCamera(robot, simulation, xml, "eyebot_pan_tilt_camera");
    camera_ = &RequirePart<CameraPart>(robot, "eyebot_pan_tilt_camera");
    range_ = xml.GetPositive("range", 6.0);
    const double fov = xml.GetInRange<double>("field_of_view", 90.0, 1.0, 179.0);
    cos_half_ = std::cos(0.5 * math::Radians(math::Degrees(fov)).Value());
    enabled_ = xml.Get<bool>("enabled", false);
    blobs_.reserve(32);
  }

  void Update() override {
    pan_ = camera_->pan;
    tilt_ = camera_->tilt;
    blobs_.clear();
    if (!enabled_) return;
    const sim::BodyPart& b = robot_->body;
    const math::Vector3 eye = b.position;
    const math::Radians heading = b.yaw + pan_;
    const math::Vector3 axis(tilt_.Sin() * heading.Cos(), tilt_.Sin() * heading.Sin(), -tilt_.Cos());
    const std::uint32_t self = Self();
    medium_->ForEachNear(eye.head<2>(), range_, [&](const sim::LEDMedium::LED& led) {
      if (led.entity == self) return;
      const math::Vector3 d = led.position_m - eye;
      const double dist = d.norm();
      if (d.z() >= 0.0 || dist > range_ || axis.dot(d) < cos_half_ * dist) return;
      if (Hidden(eye, led, led.entity)) return;
      // Ground-projected, in the eye-bot's frame.
      blobs_.push_back(Blob(led, eye, b.cos_yaw, b.sin_yaw));
    });
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  const CameraPart* camera_ = nullptr;
  double range_ = 6.0, cos_half_ = 0.7;
};

}  // namespace
}  // namespace swarmanoid::plugins::eyebot

SWARMANOID_REGISTER_ACTUATOR(swarmanoid::plugins::eyebot::PanTiltActuator,
                             {.name = "eyebot_pan_tilt_camera:default",
                              .short_description = "Pans (360 degrees) and tilts (0 down to 90 degrees) the camera",
                              .long_description = "Both joints move at 3 rad/s.",
                              .author = "swarmanoid",
                              .robots = {"eye-bot"}})
SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::eyebot::PanTiltSensor,
                           {.name = "eyebot_pan_tilt_camera:default",
                            .short_description = "Coloured blobs of the LEDs below, seen by the pan-tilt camera",
                            .long_description = "Angle from the eye-bot's front and ground distance from the point "
                                                "below it; off until enabled.",
                            .author = "swarmanoid",
                            .parameters = {{"field_of_view", "double", "90", "deg", "full angle of the camera's cone"},
                                           {"range", "double", "6", "m", "farthest LED seen"},
                                           {"medium", "string", "(auto)", "", "the <led> medium (default: the only one)"},
                                           {"enabled", "bool", "false", "", "whether the camera is on from the start"},
                                           {"check_occlusions", "bool", "true", "", "bodies on the line of sight hide an LED"},
                                           {"noise_std_dev", "double", "0", "m", "Gaussian noise on the LED's x and y"}},
                            .robots = {"eye-bot"}})
