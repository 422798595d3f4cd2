// A medium that only a plugin provides, for the tests that a new medium is a plugin: it counts
// its updates and logs every `every`-th one ("test_tally t: update 3").
#include "common/logging/log.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace {

class TallyMedium final : public swarmanoid::sim::Medium {
 public:
  const char* Kind() const override { return "test_tally"; }
  void Init(const swarmanoid::ConfigNode& xml, swarmanoid::sim::Simulation&) override {
    every_ = xml.GetInRange<unsigned>("every", 1u, 1u, 1000u);
  }
  void Update() override {
    if (++updates_ % every_ == 0) swarmanoid::LogInfo() << "test_tally " << Id() << ": update " << updates_;
  }

 private:
  unsigned every_ = 1;
  unsigned updates_ = 0;
};

}  // namespace

SWARMANOID_REGISTER_MEDIUM(TallyMedium, {.name = "test_tally",
                                         .short_description = "Counts its updates (tests)",
                                         .author = "swarmanoid tests",
                                         .parameters = {{"every", "int", "1", "updates", "log every N-th update"}}})
