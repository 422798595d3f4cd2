#pragma once
// The log prefix of a controller's step (ControllerHost::Step): the robot's id, by pointer, so
// that naming the robot costs no string copy per robot per tick. While one is set it is the
// thread's prefix (Log::ThreadPrefix); nullptr goes back to the one of Log::SetThreadPrefix.
#include <string>

namespace swarmanoid::log_detail {

// Sets the step prefix of this thread and returns the previous one (to restore).
const std::string* SwapStepPrefix(const std::string* prefix);

}  // namespace swarmanoid::log_detail
