// Loop functions for the reliability tests and the soak run (scripts/soak).
//
//   test_throwing_loop_functions  throws at tick `throw_at` from `where` (init, pre_step,
//                                 post_step, destroy): a loop function failing during a run;
//                                 with `only_seed`, only in the run of that seed (a batch with
//                                 one failing run).
//   test_adding_loop_functions    adds each of its child elements (entities, as an arena's
//                                 children) in Init (Simulation::AddEntityElement); with
//                                 `add_at`, tries to add a foot-bot at that tick too.
//   soak_check                    every `period` ticks: checks, the slow way (every movable body
//                                 against every body, not through the grid it checks), that no
//                                 two bodies overlap, and logs the resident memory. At the end
//                                 it logs the first and last measurement and fails when memory
//                                 grew by more than `max_rss_growth` MB.
#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "common/logging/log.h"
#include "simulator/entity.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"
#include "simulator/space.h"

namespace {

using namespace swarmanoid;

class ThrowingLoopFunctions : public sim::LoopFunctions {
 public:
  void Init(const ConfigNode& xml, sim::Simulation& simulation) override {
    simulation_ = &simulation;
    throw_at_ = xml.Get<std::uint64_t>("throw_at", 5);
    where_ = xml.Get<std::string>("where", "post_step");
    if (where_ != "init" && where_ != "pre_step" && where_ != "post_step" && where_ != "destroy")
      xml.Fail("expected init, pre_step, post_step or destroy, found \"" + where_ + "\"", "where");
    if (xml.Has("only_seed") && xml.Get<std::uint64_t>("only_seed") != simulation.Seed()) where_ = "nowhere";
    if (where_ == "init") throw std::runtime_error("cannot initialise (on purpose)");
  }
  void PreStep() override { Maybe("pre_step"); }
  void PostStep() override { Maybe("post_step"); }
  void Destroy() override {
    if (where_ == "destroy") throw std::runtime_error("cannot write the metrics (on purpose)");
  }

 private:
  void Maybe(const char* here) {
    if (where_ == here && simulation_->Tick() == throw_at_)
      throw std::logic_error("loop functions failed at tick " + std::to_string(throw_at_) + " (on purpose)");
  }
  sim::Simulation* simulation_ = nullptr;
  std::uint64_t throw_at_ = 5;
  std::string where_;
};

class AddingLoopFunctions : public sim::LoopFunctions {
 public:
  void Init(const ConfigNode& xml, sim::Simulation& simulation) override {
    simulation_ = &simulation;
    add_at_ = xml.Get<std::uint64_t>("add_at", 0);
    for (const ConfigNode& child : xml.Children()) simulation.AddEntityElement(child);
    late_ = ConfigDocument::Parse(R"(<foot-bot id="too_late"><body position="0,0,0"/><controller config="wc"/></foot-bot>)",
                                  "too_late.xml");
  }
  void PostStep() override {
    if (add_at_ > 0 && simulation_->Tick() == add_at_) simulation_->AddEntityElement(late_.Root());
  }

 private:
  sim::Simulation* simulation_ = nullptr;
  std::uint64_t add_at_ = 0;
  ConfigDocument late_;
};

// Resident set size from /proc/self/statm (KiB); 0 where it cannot be read.
long ResidentKiB() {
  long pages_total = 0, pages_resident = 0;
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  const int n = std::fscanf(f, "%ld %ld", &pages_total, &pages_resident);
  std::fclose(f);
  if (n != 2) return 0;
  return pages_resident * (sysconf(_SC_PAGESIZE) / 1024);
}

class SoakCheck : public sim::LoopFunctions {
 public:
  void Init(const ConfigNode& xml, sim::Simulation& simulation) override {
    simulation_ = &simulation;
    period_ = xml.GetInRange<std::uint64_t>("period", 1000, 1, UINT64_MAX);
    max_growth_mb_ = xml.GetInRange<double>("max_rss_growth", 0.0, 0.0, 1e6);
    Check();
  }

  void PostStep() override {
    if (simulation_->Tick() % period_ == 0) Check();
  }

  void Destroy() override {
    if (simulation_->Tick() != last_tick_) Check();
    // The first measurement is taken once everything is built; the swarm's buffers reach their
    // size during the first period, so growth is counted from the second measurement on.
    const long base = second_kib_ ? second_kib_ : first_kib_;
    LogInfo() << "soak_check: " << checks_ << " checks, no overlap; resident memory " << first_kib_
              << " KiB at tick 0, " << base << " KiB at tick " << second_tick_ << ", " << last_kib_
              << " KiB at tick " << last_tick_;
    if (max_growth_mb_ > 0 && static_cast<double>(last_kib_ - base) > max_growth_mb_ * 1024.0)
      throw InputError("soak_check: resident memory grew from " + std::to_string(base) + " KiB to " +
                       std::to_string(last_kib_) + " KiB, more than max_rss_growth = " +
                       std::to_string(max_growth_mb_) + " MB");
  }

 private:
  void Check() {
    const sim::Space& space = simulation_->GetSpace();
    const auto& entities = space.Entities();
    for (const auto& a : entities) {
      if (!a->body.movable || !a->body.solid) continue;
      const sim::BodyRecord& ra = space.Body(space.BodyOf(*a));
      for (const auto& b : entities) {
        if (a.get() == b.get() || !b->body.solid) continue;
        const sim::BodyRecord& rb = space.Body(space.BodyOf(*b));
        // A movable pair is checked once; 1 nm of slack for rounding at contact.
        if (b->body.movable && b->Index() < a->Index()) continue;
        if (sim::Space::PrismsOverlap(ra, rb, 1e-9))
          throw InputError("soak_check: at tick " + std::to_string(simulation_->Tick()) + ", '" + a->Id() +
                           "' overlaps '" + b->Id() + "'");
      }
    }
    const long kib = ResidentKiB();
    if (checks_ == 0) first_kib_ = kib;
    if (checks_ == 1) {
      second_kib_ = kib;
      second_tick_ = simulation_->Tick();
    }
    last_kib_ = kib;
    last_tick_ = simulation_->Tick();
    ++checks_;
    LogInfo() << "soak_check: tick " << last_tick_ << ", resident memory " << kib << " KiB, no overlap";
  }

  sim::Simulation* simulation_ = nullptr;
  std::uint64_t period_ = 1000;
  double max_growth_mb_ = 0;
  std::uint64_t checks_ = 0, second_tick_ = 0, last_tick_ = 0;
  long first_kib_ = 0, second_kib_ = 0, last_kib_ = 0;
};

}  // namespace

SWARMANOID_REGISTER_LOOP_FUNCTIONS(ThrowingLoopFunctions,
                                   {.name = "test_throwing_loop_functions",
                                    .short_description = "Test: throws at a given tick",
                                    .parameters = {{"throw_at", "int", "5", "ticks", "the tick to throw at"},
                                                   {"where", "string", "post_step", "",
                                                    "init, pre_step, post_step or destroy"},
                                                   {"only_seed", "int", "", "", "throw only in the run of this seed"}}})
SWARMANOID_REGISTER_LOOP_FUNCTIONS(AddingLoopFunctions,
                                   {.name = "test_adding_loop_functions",
                                    .short_description = "Test: adds its child elements' entities in Init",
                                    .parameters = {{"add_at", "int", "0", "ticks",
                                                    "tick at which to add one more (0: never)"}}})
SWARMANOID_REGISTER_LOOP_FUNCTIONS(SoakCheck,
                                   {.name = "soak_check",
                                    .short_description = "Soak run: no overlap, flat memory",
                                    .parameters = {{"period", "int", "1000", "ticks", "ticks between checks"},
                                                   {"max_rss_growth", "double", "0", "MB",
                                                    "fail when memory grows more (0: only report)"}}})
