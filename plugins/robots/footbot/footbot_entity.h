#pragma once
// The foot-bot's geometry, shared by its entity type and its devices.
namespace swarmanoid::plugins::footbot {

inline constexpr double kBodyRadius = 0.085;        // m
inline constexpr double kBodyHeight = 0.146;        // m
inline constexpr double kInterwheelDistance = 0.14; // m
inline constexpr double kWheelRadius = 0.029;       // m
inline constexpr double kMaxSpeed = 30.0;           // cm/s
inline constexpr double kMass = 1.6;                // kg
inline constexpr int kNumLEDs = 12;
inline constexpr double kLEDRingRadius = 0.085;     // m
inline constexpr double kLEDRingHeight = 0.1;       // m above the floor

}  // namespace swarmanoid::plugins::footbot
