#include "simulator/simulation.h"

#include "common/control_interface/ci_controller.h"
#include "common/logging/log.h"

namespace swarmanoid::sim {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

Simulation::Simulation() = default;

Simulation::~Simulation() {
  // Plugin objects first (their code lives in the libraries), in reverse order of creation.
  visualizations_.clear();
  loop_functions_.reset();
  for (const auto& robot : space_.Robots()) robot->controllable.reset();
  engines_.clear();
  space_ = Space();
}

void Simulation::SensePhase() {
  const auto& robots = space_.Robots();
  pool_->ParallelFor(robots.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      try {
        for (auto& sensor : robots[i]->controllable->sensors) sensor->Update();
      } catch (...) {
        robot_errors_[i] = std::current_exception();
        std::size_t expected = first_error_.load();
        while (i < expected && !first_error_.compare_exchange_weak(expected, i)) {}
      }
    }
  });
  ThrowFirstRobotError("sensing");
}

void Simulation::ControlPhase() {
  const auto& robots = space_.Robots();
  const std::uint64_t tick = tick_;
  pool_->ParallelFor(robots.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      ControllablePart& part = *robots[i]->controllable;
      try {
        part.controller->SetTick(tick);
        part.controller->ControlStep();
        for (auto& actuator : part.actuators) actuator->Update();
      } catch (...) {
        robot_errors_[i] = std::current_exception();
        std::size_t expected = first_error_.load();
        while (i < expected && !first_error_.compare_exchange_weak(expected, i)) {}
      }
    }
  });
  ThrowFirstRobotError("control step");
}

void Simulation::ThrowFirstRobotError(const char* phase) {
  const std::size_t i = first_error_.load();
  if (i == SIZE_MAX) return;
  // The lowest robot index wins, whatever thread saw it first: the message is deterministic.
  const Entity& robot = *space_.Robots()[i];
  const std::string context = "tick " + std::to_string(tick_) + ", robot " + robot.Id() +
                              " (controller '" + robot.controllable->config_id + "'), " + phase;
  try {
    std::rethrow_exception(robot_errors_[i]);
  } catch (...) {
    RethrowWithContext(context);
  }
}

void Simulation::Step() {
  if (finished_) throw LogicError("Simulation::Step after Finish");
  ++tick_;
  Clock::time_point t = Clock::now();
  auto lap = [&](double& slot) {
    if (!profile_on_) return;
    slot += Since(t);
    t = Clock::now();
  };

  if (loop_functions_) {
    try {
      loop_functions_->PreStep();
    } catch (...) {
      RethrowWithContext("tick " + std::to_string(tick_) + ", loop functions PreStep");
    }
  }
  lap(profile_.loop_functions);
  SensePhase();
  lap(profile_.sense);
  ControlPhase();
  // Collect the state machines' reports in robot order (deterministic).
  state_changes_.clear();
  const auto& robots = space_.Robots();
  for (std::size_t i = 0; i < robots.size(); ++i) {
    auto& changes = robots[i]->controllable->controller->StateChanges();
    if (changes.empty()) continue;
    for (auto& c : changes) state_changes_.push_back({i, std::move(c)});
    changes.clear();
  }
  lap(profile_.control);
  const double dt = TickLength();
  for (auto& engine : engines_) {
    try {
      engine->Step(dt, *pool_);
    } catch (...) {
      RethrowWithContext("tick " + std::to_string(tick_) + ", physics engine '" + engine->Id() + "'");
    }
  }
  lap(profile_.physics);
  space_.UpdateIndex();
  lap(profile_.update);
  if (loop_functions_) {
    try {
      loop_functions_->PostStep();
    } catch (...) {
      RethrowWithContext("tick " + std::to_string(tick_) + ", loop functions PostStep");
    }
  }
  lap(profile_.loop_functions);
  for (auto& v : visualizations_) v->Render(tick_);
  lap(profile_.visualization);
}

bool Simulation::IsFinished() const {
  if (finished_) return true;
  if (max_ticks_ != 0 && tick_ >= max_ticks_) return true;
  return loop_functions_ && loop_functions_->IsExperimentFinished();
}

void Simulation::Run() {
  while (!IsFinished()) Step();
}

void Simulation::Finish() {
  if (finished_) return;
  finished_ = true;
  if (loop_functions_) loop_functions_->Destroy();
  for (auto& v : visualizations_) v->Destroy();
  for (const auto& robot : space_.Robots())
    if (robot->controllable && robot->controllable->controller) robot->controllable->controller->Destroy();
}

}  // namespace swarmanoid::sim
