#pragma once
// The e-puck's geometry, shared by its entity type, its devices and its drawing. Heights are
// above the floor (the body's base), radii from the body's vertical axis, angles CCW.
//
// The figures are the e-puck's published ones: e-puck.org, "Mechanics of the e-puck" (a body of
// 70 mm diameter; wheels of about 41 mm diameter, about 53 mm apart; at most 1000 motor steps
// per second, one wheel turn per second: pi x 41 mm = 12.9 cm/s; the IR sensors' page gives
// 1000 steps = 12.8 cm); Cyberbotics' e-puck model (Webots user guide, "e-puck": 4.5 cm high,
// 150 g, IR sensors reaching about 4 cm; webots_ros2_epuck/driver.py: the sensors 0.035 m from
// the axis at +-15, +-45, +-90, +-150 degrees).
//
//   side view (m)                              top view (x = front)
//
//   0.070   (o)  omnidirectional camera             ring LED i at -i * 45 deg
//   0.045 __(8)__________ top, body LED (8)           7   0   1      (clockwise, as the
//   0.038 o  o  o  o  o  o  ring LEDs 0-7, rim      6 (8)     2       IR sensors; LED 8 is
//   0.034 |  IR 0 ... 7  |  proximity sensors         5   4   3       the body LED)
//   0.020 |              |  wheel axis
//   0.000 |_____[===]____|  base; ground sensors under the front
#include "common/math/angles.h"

namespace swarmanoid::plugins::epuck {

inline constexpr double kBodyRadius = 0.035;          // m
inline constexpr double kBodyHeight = 0.045;          // m
inline constexpr double kMass = 0.15;                 // kg
inline constexpr double kInterwheelDistance = 0.053;  // m
inline constexpr double kWheelRadius = 0.0205;        // m
inline constexpr double kMaxSpeed = 12.8;             // cm/s
inline constexpr int kNumRingLEDs = 8;                // and LED 8, the body LED
inline constexpr double kLEDRingRadius = 0.035;       // m: on the rim, where cameras see them
inline constexpr double kLEDRingHeight = 0.038;       // m
inline constexpr double kBodyLEDX = -0.02;            // m: the body LED, at the back of the top
inline constexpr double kBodyLEDHeight = 0.045;       // m  (it lights the body; seen from above)
inline constexpr double kProximityHeight = 0.034;     // m: the IR sensors
inline constexpr double kProximityRange = 0.04;       // m: how far they see (default)
inline constexpr double kCameraHeight = 0.07;         // m: the omnidirectional camera on top

}  // namespace swarmanoid::plugins::epuck
