#pragma once
// What an experiment may ask of the machine's memory: an estimate of what its entities will
// take, checked before they are built, against what the process may still allocate. An
// experiment that cannot fit is refused with the element and the estimate instead of ending in
// std::bad_alloc (or the OOM killer) half-way through loading.
#include <cstdint>
#include <string>

namespace swarmanoid::sim {

// Bytes one entity is expected to take once built and wired: its Entity, parts, index records,
// and for a robot its controller, sensors and actuators (measured on the foot-bot diffusion
// experiments, rounded up; `devices` is how many sensors and actuators its controller
// configures).
std::uint64_t EstimateEntityBytes(bool robot, std::size_t devices);

// Bytes the process may still allocate: the smallest of the memory the system reports
// available (MemAvailable) and what the address-space and data limits (ulimit -v, -d) leave.
// UINT64_MAX when nothing can be told.
std::uint64_t AvailableMemoryBytes();

// "3.9 GB", "512 KB".
std::string FormatBytes(std::uint64_t bytes);

}  // namespace swarmanoid::sim
