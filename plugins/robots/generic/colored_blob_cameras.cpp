// The blob cameras fixed to a robot's body (the foot-bot's two, the e-puck's omnidirectional
// one), where its CameraMountPart says (the foot-bot's: 0.288 m above the base; without one, the
// top of the body), both reading the LED medium: only the LEDs within their reach are looked
// at.
//
// colored_blob_omnidirectional_camera:default — a camera looking up into a conic mirror: it
// sees the lit LEDs around the robot that are below it, up to `range` metres away on the
// ground plane (robot's centre to LED). Side view:
//
//          camera o......                      an LED is seen when it is lower than the
//                 |      ''''......  o LED     camera, its ground distance is <= range, and
//        _________|____                        no body but the robot's own crosses the
//       |  robot       |                       segment camera-LED (a robot's body hides the
//                                              LEDs on its far side: about half its ring)
//
// colored_blob_perspective_camera:default — the ceiling camera, looking straight up with a
// cone of `field_of_view` (full angle): it sees the lit LEDs above it (lights on the ceiling,
// eye-bots' LEDs) whose direction is within field_of_view / 2 of the vertical:
//
//        LED o     o LED (outside the cone)     seen when dz > 0 and ground distance
//             \   /                             <= dz * tan(field_of_view / 2)
//              \ / <- field_of_view
//               o camera
//
// Both report each LED as a blob: its colour, its angle from the robot's front (CCW) and its
// distance from the robot's centre projected on the ground. The robot's own LEDs are not
// reported. Both start off (as the real cameras) unless enabled="true"; controllers switch them
// with Enable()/Disable(). Noise: noise_std_dev (m) of Gaussian noise added to the LED's x and y
// in the robot frame before the angle and distance are computed.
#include <cmath>
#include <vector>

#include "common/control_interface/ci_colored_blob_omnidirectional_camera_sensor.h"
#include "common/control_interface/ci_colored_blob_perspective_camera_sensor.h"
#include "simulator/entity.h"
#include "simulator/media/blob_camera.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins {
namespace {

// What both cameras share beyond sim::BlobCamera: where they are, and the occluders gathered once
// per tick.
class BodyBlobCamera : protected sim::BlobCamera {
 protected:
  // Where the robot's camera mount is (the top of its body without one). Cameras do not tilt
  // with the body: the offset is along the vertical, as the LEDs'.
  void FindMount(const sim::Entity& robot) {
    const auto* mount = robot.FindPart<sim::CameraMountPart>();
    offset_ = mount ? mount->offset_m : math::Vector3(0, 0, robot.body.shape.Height());
  }
  math::Vector3 CameraPosition() const {
    const sim::BodyPart& b = robot_->body;
    if (offset_.x() == 0.0 && offset_.y() == 0.0) return b.position + math::Vector3(0, 0, offset_.z());
    return b.position + math::Vector3(b.cos_yaw * offset_.x() - b.sin_yaw * offset_.y(),
                                      b.sin_yaw * offset_.x() + b.cos_yaw * offset_.y(), offset_.z());
  }
  bool Hidden(const math::Vector3& camera, const sim::LEDMedium::LED& led) const {
    return sim::BlobCamera::Hidden(camera, led, Self());
  }
  // The same test against the bodies gathered once per tick around the camera (every segment
  // to an LED within `reach` on the ground lies in that disc): cheaper when many LEDs are near.
  void GatherOccluders(const math::Vector3& camera, double reach) {
    occluders_.clear();
    if (!check_occlusions_) return;
    space_->GatherNear(camera.head<2>(), reach, occluders_);
    std::size_t n = 0;
    for (std::uint32_t c : occluders_)
      if (space_->Body(c).entity != Self()) occluders_[n++] = c;
    occluders_.resize(n);
  }
  bool HiddenByOccluders(const math::Vector3& camera, const sim::LEDMedium::LED& led) const {
    const math::Vector3 d = led.position_m - camera;
    const double length = d.norm();
    if (length < 1e-12) return false;
    const math::Vector3 u = d / length;
    for (std::uint32_t c : occluders_)
      if (sim::Space::RayHits3D(space_->Body(c), camera, u) < length - 1e-9) return true;
    return false;
  }
  // The LED as a blob in the robot's frame.
  ColoredBlob Blob(const sim::LEDMedium::LED& led) {
    const sim::BodyPart& b = robot_->body;
    return sim::BlobCamera::Blob(led, b.position, b.cos_yaw, b.sin_yaw);
  }

  std::vector<std::uint32_t> occluders_;
  math::Vector3 offset_ = math::Vector3::Zero();  // m, body frame
};

class OmnidirectionalCamera final : public CCI_ColoredBlobOmnidirectionalCameraSensor,
                                    public sim::SimulatedSensor,
                                    BodyBlobCamera {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    AttachCamera(robot, simulation, xml, "colored_blob_omnidirectional_camera");
    FindMount(robot);
    range_ = xml.GetPositive("range", 1.0);
    enabled_ = xml.Get<bool>("enabled", false);
    blobs_.reserve(32);
  }
  void Update() override {
    blobs_.clear();
    if (!enabled_) return;
    const math::Vector3 camera = CameraPosition();
    const std::uint32_t self = Self();
    GatherOccluders(camera, range_);
    medium_->ForEachNear(camera.head<2>(), range_, [&](const sim::LEDMedium::LED& led) {
      if (led.entity == self || led.position_m.z() >= camera.z() || HiddenByOccluders(camera, led)) return;
      blobs_.push_back(Blob(led));
    });
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  double range_ = 1.0;
};

class CeilingCamera final : public CCI_ColoredBlobPerspectiveCameraSensor, public sim::SimulatedSensor, BodyBlobCamera {
 public:
  void Attach(sim::Entity& robot, sim::Simulation& simulation, const ConfigNode& xml) override {
    AttachCamera(robot, simulation, xml, "colored_blob_perspective_camera");
    FindMount(robot);
    const double fov = xml.GetInRange<double>("field_of_view", 90.0, 1.0, 179.0);
    tan_half_ = std::tan(0.5 * math::Radians(math::Degrees(fov)).Value());
    enabled_ = xml.Get<bool>("enabled", false);
    blobs_.reserve(16);
  }
  void Update() override {
    blobs_.clear();
    if (!enabled_) return;
    const math::Vector3 camera = CameraPosition();
    const double highest = medium_->MaxHeight() - camera.z();
    if (!(highest > 0)) return;
    const std::uint32_t self = Self();
    medium_->ForEachNear(camera.head<2>(), highest * tan_half_, [&](const sim::LEDMedium::LED& led) {
      const double dz = led.position_m.z() - camera.z();
      if (led.entity == self || dz <= 0) return;
      const double ground = (led.position_m.head<2>() - camera.head<2>()).norm();
      if (ground > dz * tan_half_ || Hidden(camera, led)) return;
      blobs_.push_back(Blob(led));
    });
  }
  void Reset() override { random_.Reset(); }
  CCI_Sensor& Interface() override { return *this; }

 private:
  double tan_half_ = 1.0;
};

}  // namespace
}  // namespace swarmanoid::plugins

SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::OmnidirectionalCamera,
                           {.name = "colored_blob_omnidirectional_camera:default",
                            .short_description = "Coloured blobs of the LEDs around the robot (angle, distance)",
                            .long_description = "Lit LEDs below the camera (on the robot's camera mount: the "
                                                "foot-bot's at 0.288 m) within `range` on the ground plane, not hidden "
                                                "by bodies; off until enabled.",
                            .author = "swarmanoid",
                            .parameters = {{"range", "double", "1", "m", "ground distance up to which LEDs are seen"},
                                           {"medium", "string", "(auto)", "", "the <led> medium (default: the only one)"},
                                           {"enabled", "bool", "false", "", "whether the camera is on from the start"},
                                           {"check_occlusions", "bool", "true", "", "bodies between the camera and an LED hide it"},
                                           {"noise_std_dev", "double", "0", "m",
                                            "Gaussian noise on the LED's x and y in the robot frame"}}})
SWARMANOID_REGISTER_SENSOR(swarmanoid::plugins::CeilingCamera,
                           {.name = "colored_blob_perspective_camera:default",
                            .short_description = "The ceiling camera: blobs of the LEDs above the robot",
                            .long_description = "Looks straight up from the robot's camera mount (the foot-bot's: "
                                                "0.288 m); lit LEDs within field_of_view / 2 of the vertical, not "
                                                "hidden by bodies; angle and ground-projected distance; off until "
                                                "enabled.",
                            .author = "swarmanoid",
                            .parameters = {{"field_of_view", "double", "90", "deg", "full angle of the camera's cone"},
                                           {"medium", "string", "(auto)", "", "the <led> medium (default: the only one)"},
                                           {"enabled", "bool", "false", "", "whether the camera is on from the start"},
                                           {"check_occlusions", "bool", "true", "", "bodies between the camera and an LED hide it"},
                                           {"noise_std_dev", "double", "0", "m",
                                            "Gaussian noise on the LED's x and y in the robot frame"}}})
