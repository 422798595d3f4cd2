// Noise: drawn from each device's own stream, so the same seed gives the same readings (for
// any thread count), another seed others; without noise settings the seed changes nothing.
#include <vector>

#include "common/control_interface/ci_battery_sensor.h"
#include "common/control_interface/ci_colored_blob_omnidirectional_camera_sensor.h"
#include "common/control_interface/ci_differential_steering_sensor.h"
#include "common/robots/footbot/ci_footbot_distance_scanner_actuator.h"
#include "common/robots/footbot/ci_footbot_distance_scanner_sensor.h"
#include "common/robots/footbot/ci_footbot_light_sensor.h"
#include "common/robots/footbot/ci_footbot_motor_ground_sensor.h"
#include "common/robots/footbot/ci_footbot_proximity_sensor.h"
#include "common/robots/footbot/ci_footbot_turret_actuator.h"
#include "common/control_interface/ci_positioning_sensor.h"
#include "common/control_interface/ci_range_and_bearing_sensor.h"
#include "integration/devices/devices_harness.h"

using namespace swarmanoid;
using namespace swarmanoid::testing;

namespace {

// Sixteen foot-bots in a 4 x 4 grid among lights and a patterned floor, every sensor on, for
// 8 ticks; returns every reading and pose, flattened.
std::vector<double> Run(bool noisy, std::uint64_t seed, unsigned threads) {
  const std::string n = noisy ? "0.05" : "0";
  Experiment e;
  e.framework = "<framework><system threads=\"" + std::to_string(threads) +
                "\"/><experiment length=\"0\" ticks_per_second=\"10\" random_seed=\"" + std::to_string(seed) +
                "\"/></framework>";
  const std::string actuators = "<leds/><range_and_bearing/><footbot_distance_scanner noise_std_dev=\"" + n +
                                "\"/><footbot_turret noise_std_dev=\"" + n + "\"/>";
  const std::string sensors =
      "<footbot_proximity noise_level=\"" + n + "\"/><footbot_motor_ground noise_level=\"" + n +
      "\"/><footbot_light noise_level=\"" + n + "\"/><colored_blob_omnidirectional_camera enabled=\"true\" noise_std_dev=\"" +
      n + "\"/><range_and_bearing noise_std_dev=\"" + n + "\" packet_drop_prob=\"" + (noisy ? "0.3" : "0") +
      "\"/><footbot_distance_scanner noise_std_dev=\"" + n + "\"/><differential_steering noise_std_dev=\"" + n +
      "\"/><battery noise_level=\"" + n + "\"/><positioning noise_std_dev=\"" + n + "\"/>";
  e.controllers = "<controllers>" + WheelsConfig("c", 4, 6, actuators, sensors, "green") + "</controllers>";
  e.engines = R"(<physics_engines><kinematics2d id="k2d"/></physics_engines>)";
  e.extra = R"(<media><led id="leds"/><range_and_bearing id="rab"/></media>)";
  e.arena = R"(<floor id="floor" source="pattern" checkerboard="0.3"/><light id="l0"><body position="1,1,0.3"/></light>)"
            R"(<light id="l1"><body position="-1,0.5,0.3"/></light>)";
  for (int i = 0; i < 16; ++i)
    e.arena += FootBot("fb" + std::to_string(i),
                       std::to_string(-1.2 + 0.8 * (i % 4)) + "," + std::to_string(-1.2 + 0.8 * (i / 4)) + ",0", 20 * i, "c");
  auto s = Load(e.Text());
  for (int i = 0; i < 16; ++i) ActuatorOf<CCI_FootBotDistanceScannerActuator>(*s, "fb" + std::to_string(i)).SetRPM(30);
  std::vector<double> out;
  for (int t = 0; t < 8; ++t) {
    s->Step();
    for (int i = 0; i < 16; ++i) {
      const std::string id = "fb" + std::to_string(i);
      for (const auto& r : SensorOf<CCI_FootBotProximitySensor>(*s, id).GetReadings()) out.push_back(r.value);
      for (const auto& r : SensorOf<CCI_FootBotMotorGroundSensor>(*s, id).GetReadings()) out.push_back(r.value);
      for (const auto& r : SensorOf<CCI_FootBotLightSensor>(*s, id).GetReadings()) out.push_back(r.value);
      for (const auto& b : SensorOf<CCI_ColoredBlobOmnidirectionalCameraSensor>(*s, id).GetBlobs()) {
        out.push_back(b.angle.Value());
        out.push_back(b.distance_m);
      }
      const auto& packets = SensorOf<CCI_RangeAndBearingSensor>(*s, id).GetPackets();
      out.push_back(static_cast<double>(packets.size()));
      for (const auto& p : packets) out.push_back(p.range_m);
      for (const auto& r : SensorOf<CCI_FootBotDistanceScannerSensor>(*s, id).GetLongRangeReadings()) out.push_back(r.distance_m);
      out.push_back(SensorOf<CCI_DifferentialSteeringSensor>(*s, id).GetReading().velocity_left_cm_s);
      out.push_back(SensorOf<CCI_BatterySensor>(*s, id).GetReading().available_charge);
      out.push_back(SensorOf<CCI_PositioningSensor>(*s, id).GetReading().position_m.x());
      const auto& body = RobotNamed(*s, id).body;
      out.push_back(body.position.x());
      out.push_back(body.position.y());
    }
  }
  return out;
}

}  // namespace

TEST_CASE("noise is reproducible with a seed, for any thread count, and differs with another seed") {
  const auto a = Run(true, 7, 1);
  CHECK(a == Run(true, 7, 1));
  CHECK(a == Run(true, 7, 2));
  CHECK(a != Run(true, 8, 1));
}

TEST_CASE("without noise settings the seed changes nothing and the readings are exact") {
  const auto a = Run(false, 7, 1);
  CHECK(a == Run(false, 8, 2));
  CHECK(a != Run(true, 7, 1));
}
