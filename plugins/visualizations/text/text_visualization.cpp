// text — writes the state of the arena to a file every `period` ticks (and at tick 0):
//   csv:   header "tick,id,type,x,y,z,yaw,leds", one row per entity and recorded tick
//   jsonl: one JSON object per entity and recorded tick
// Positions in metres, yaw in radians in (-pi, pi], leds as r:g:b separated by '|'.
// Numbers are written in their shortest round-trip form, so equal runs give equal bytes. Paths are
// relative to the run's output folder; the files are written as simulator/output_folder.h says.
// With states_file set, every FSM state change of every robot is written there as
//   tick,id,machine,from,to,label
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <string>

#include "common/control_interface/ci_controller.h"
#include "common/utility/csv.h"
#include "simulator/entity.h"
#include "simulator/output_folder.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins {
namespace {

void AppendNumber(std::string& out, double v) {
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, end);
}

// Strings a user controls (ids, types, FSM names and labels) are escaped as CSV (RFC 4180)
// or JSON wants, so that none can end a row early or add one.
class TextVisualization final : public sim::Visualization {
 public:
  void Init(const ConfigNode& xml, sim::Simulation& simulation) override {
    simulation_ = &simulation;
    period_ = xml.Get<std::uint64_t>("period", 1);
    format_ = xml.Get<std::string>("format", "csv");
    robots_only_ = xml.Get<bool>("robots_only", false);
    if (format_ != "csv" && format_ != "jsonl")
      xml.Fail("expected csv or jsonl, found \"" + format_ + "\"", "format");
    // Claimed now, opened by the simulation once the whole file has loaded.
    file_ = &simulation.Outputs().ClaimFile(xml, "file");
    if (xml.Has("states_file")) {
      states_ = &simulation.Outputs().ClaimFile(xml, "states_file");
      states_->Write("tick,id,machine,from,to,label\n");
    }
    if (format_ == "csv") file_->Write("tick,id,type,x,y,z,yaw,leds\n");
  }

  void Render(std::uint64_t tick) override {
    if (states_) WriteStates();
    if (period_ == 0 || tick % period_ != 0) return;
    line_.clear();
    for (const auto& e : simulation_->GetSpace().Entities()) {
      if (robots_only_ && !e->IsRobot()) continue;
      const auto& p = e->body.position;
      if (format_ == "csv") {
        line_ += std::to_string(tick);
        line_ += ',';
        AppendCsvField(line_, e->Id());
        line_ += ',';
        AppendCsvField(line_, e->Type());
        for (double v : {p.x(), p.y(), p.z(), e->body.yaw.Value()}) {
          line_ += ',';
          AppendNumber(line_, v);
        }
        line_ += ',';
        AppendLEDs(*e, '|');
        line_ += '\n';
      } else {
        line_ += "{\"tick\":" + std::to_string(tick) + ",\"id\":\"";
        AppendJsonEscaped(line_, e->Id());
        line_ += "\",\"type\":\"";
        AppendJsonEscaped(line_, e->Type());
        line_ += '"';
        const char* names[] = {"x", "y", "z", "yaw"};
        const double values[] = {p.x(), p.y(), p.z(), e->body.yaw.Value()};
        for (int i = 0; i < 4; ++i) {
          line_ += ",\"";
          line_ += names[i];
          line_ += "\":";
          AppendNumber(line_, values[i]);
        }
        line_ += ",\"leds\":\"";
        AppendLEDs(*e, '|');
        line_ += "\"}\n";
      }
      if (line_.size() > (1 << 16)) {
        file_->Write(line_);
        line_.clear();
      }
    }
    file_->Write(line_);
  }

  std::string Describe() const override {
    std::string d = "poses in " + file_->Path();
    if (states_) d += ", FSM states in " + states_->Path();
    return d;
  }

 private:
  void AppendLEDs(const sim::Entity& e, char separator) {
    if (!e.leds) return;
    bool first = true;
    for (const auto& led : e.leds->leds) {
      if (!first) line_ += separator;
      first = false;
      line_ += std::to_string(led.color.r) + ":" + std::to_string(led.color.g) + ":" + std::to_string(led.color.b);
    }
  }

  void WriteStates() {
    const auto& robots = simulation_->GetSpace().Robots();
    row_.clear();
    for (const auto& c : simulation_->StateChanges()) {
      row_ += std::to_string(c.change.tick);
      for (const std::string* field : {&robots[c.robot]->Id(), &c.change.machine, &c.change.from, &c.change.to,
                                       &c.change.label}) {
        row_ += ',';
        AppendCsvField(row_, *field);
      }
      row_ += '\n';
    }
    states_->Write(row_);
  }

  sim::Simulation* simulation_ = nullptr;
  std::string format_;
  std::uint64_t period_ = 1;
  bool robots_only_ = false;
  sim::OutputFile* file_ = nullptr;
  sim::OutputFile* states_ = nullptr;
  std::string line_, row_;
};

}  // namespace
}  // namespace swarmanoid::plugins

SWARMANOID_REGISTER_VISUALIZATION(swarmanoid::plugins::TextVisualization,
                                  {.name = "text",
                                   .short_description = "Poses, LED colours and FSM states to CSV or JSON lines",
                                   .author = "swarmanoid",
                                   .parameters = {{"file", "string", "", "", "output file (relative to the output folder)"},
                                                  {"period", "int", "1", "ticks", "write every N ticks (0: never)"},
                                                  {"format", "string", "csv", "", "csv or jsonl"},
                                                  {"robots_only", "bool", "false", "", "skip static entities"},
                                                  {"states_file", "string", "", "", "also write FSM state changes here (relative to the output folder)"}}})
