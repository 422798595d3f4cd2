#pragma once
// OpenSensor<I>: a CCI sensor whose readings its host writes. A CCI sensor keeps its readings
// in protected members that only its implementations fill: the simulator's devices (which
// derive from the interface), and, on the robot, the transports (HIL, CAN) that receive them;
// tests play the transports. OpenSensor<I> is that robot-side implementation of interface I,
// written once next to the interface (its specialization opens the interface's data with
// Set() and the like). Actuators need none: their CCI classes are complete, and hosts read the
// commands through their public getters.
namespace swarmanoid {

template <typename Interface>
class OpenSensor;

}  // namespace swarmanoid
