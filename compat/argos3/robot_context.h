#pragma once
// The robot whose ARGoS3 controller runs on this thread, while its adapter calls it (Init,
// ControlStep, Reset): random generators it creates are named after it, so that they do not
// depend on the order robots are stepped in.
#include <cstdint>
#include <string>

namespace argos::compat {

// Makes the random number category "argos" that of `simulation` (seeded with `seed`, its
// experiment seed): a new simulation gets a fresh category, the same one keeps it.
void UseArgosCategory(const void* simulation, std::uint64_t seed);
// `simulation` is going: a later one at the same address gets a fresh category.
void ForgetArgosCategory(const void* simulation);

class CRobotContext {
 public:
  explicit CRobotContext(const std::string& str_robot_id);
  ~CRobotContext();
  CRobotContext(const CRobotContext&) = delete;
  CRobotContext& operator=(const CRobotContext&) = delete;
  // "" outside any controller (the loop functions, the embedding's main).
  static const std::string& Current();

 private:
  std::string m_strPrevious;
};

}  // namespace argos::compat
