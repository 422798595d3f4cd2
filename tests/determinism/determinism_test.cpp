// Determinism: the same experiment with the same seed gives byte-identical text output for 1, 2
// and 4 threads and across processes, for every experiment in experiments/ (not benchmarks/);
// and a regression file of trajectory hashes (trajectory_hashes.txt, next to this file) catches
// any change of the main experiments' trajectories.
//
// Each experiment runs from a copy whose only output is a <text> of every tick (poses, LED
// colours, and FSM state changes in states_file); the copy is otherwise the file as written.
// Experiments whose plugins are not installed, or that need a HIL robot, are skipped with a
// note.
//
// After an intended change of behaviour, regenerate the hashes on purpose:
//   scripts/update_trajectory_hashes
// (it runs the hash test with SWARMANOID_UPDATE_TRAJECTORY_HASHES=1, which rewrites the file).
#include <tinyxml2.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <map>
#include <vector>

#include "integration/reliability/reliability_support.h"

using namespace swarmanoid::testing;
using namespace swarmanoid::testing::reliability;

namespace {

const fs::path kSource = SWARMANOID_SOURCE_DIR;
const fs::path kHashes = kSource / "tests" / "determinism" / "trajectory_hashes.txt";
constexpr std::uint64_t kMatrixTicks = 100;
constexpr std::uint64_t kHashTicks = 200;
const std::uint64_t kHashSeeds[] = {1, 2};

// The experiments of experiments/ (benchmarks are in a sub-folder and left out), as paths
// relative to the repository.
std::vector<std::string> MainExperiments() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kSource / "experiments"))
    if (entry.is_regular_file() && entry.path().extension() == ".xml")
      names.push_back("experiments/" + entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

bool HasAttribute(const tinyxml2::XMLElement* e, const char* name) {
  if (e->Attribute(name)) return true;
  for (const auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
    if (HasAttribute(c, name)) return true;
  return false;
}

// Attribute values naming a file next to the experiment become absolute, so that the copy
// (in a scratch folder) finds the same floor images and libraries.
void AbsolutePaths(tinyxml2::XMLElement* e, const fs::path& dir) {
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    const std::string value = a->Value();
    std::error_code ec;
    if (!value.empty() && fs::path(value).is_relative() && fs::is_regular_file(dir / value, ec))
      e->SetAttribute(a->Name(), (dir / value).string().c_str());
  }
  for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) AbsolutePaths(c, dir);
}

struct Prepared {
  fs::path xml;         // the copy to run
  std::string skipped;  // why it cannot run here ("" when it can)
};

// The copy of `experiment` with one text output of every tick, checked to load and run a tick.
Prepared Prepare(const std::string& experiment, const fs::path& dir) {
  Prepared p;
  tinyxml2::XMLDocument doc;
  const fs::path original = kSource / experiment;
  REQUIRE(doc.LoadFile(original.c_str()) == tinyxml2::XML_SUCCESS);
  tinyxml2::XMLElement* root = doc.RootElement();
  REQUIRE(root != nullptr);
  if (HasAttribute(root, "hil")) {
    p.skipped = "it drives a robot over HIL";
    return p;
  }
  AbsolutePaths(root, original.parent_path());
  tinyxml2::XMLElement* vis = root->FirstChildElement("visualization");
  if (vis) root->DeleteChild(vis);
  vis = root->InsertNewChildElement("visualization");
  tinyxml2::XMLElement* text = vis->InsertNewChildElement("text");
  text->SetAttribute("file", (dir / "poses.csv").c_str());
  text->SetAttribute("period", 1);
  text->SetAttribute("states_file", (dir / "states.csv").c_str());
  p.xml = dir / fs::path(experiment).filename();
  REQUIRE(doc.SaveFile(p.xml.c_str()) == tinyxml2::XML_SUCCESS);

  const CliResult probe = Swarmanoid("run " + p.xml.string() + " --out " + dir.string() + " --ticks 1 --threads 1 --quiet");
  if (probe.status != 0) {
    // A plugin that is not built here is a note; any other failure of a shipped experiment is a bug.
    const bool missing = probe.err.find("cannot load the library") != std::string::npos ||
                         probe.err.find("is registered") != std::string::npos ||
                         probe.err.find("unknown element") != std::string::npos;
    INFO(experiment << ": " << probe.err);
    REQUIRE(missing);
    p.skipped = "a plugin it needs is not installed: " + probe.err.substr(0, probe.err.find('\n'));
  }
  return p;
}

struct Output {
  std::string poses, states;
  bool operator==(const Output&) const = default;
};

Output RunCopy(const Prepared& p, const fs::path& dir, const std::string& tag, const std::string& options) {
  const fs::path poses = dir / (tag + ".csv"), states = dir / (tag + ".states.csv");
  const CliResult r = Swarmanoid("run " + p.xml.string() + " --out " + dir.string() + " --quiet " + options +
                                 " --set visualization/text/@file=" +
                                 poses.string() + " --set visualization/text/@states_file=" + states.string());
  INFO(p.xml.filename().string() << " " << options << ": " << r.err);
  REQUIRE(r.status == 0);
  CHECK_FALSE(HasSanitizerReport(r.err));
  return {ReadFile(poses.string()), ReadFile(states.string())};
}

// The first line where two outputs differ, for the failure message.
std::string FirstDifference(const std::string& a, const std::string& b) {
  std::istringstream ia(a), ib(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ha = static_cast<bool>(std::getline(ia, la)), hb = static_cast<bool>(std::getline(ib, lb));
    if (!ha && !hb) return "none";
    if (!ha || !hb || la != lb)
      return "line " + std::to_string(line) + ": \"" + (ha ? la : "<end>") + "\" vs \"" + (hb ? lb : "<end>") + "\"";
  }
}

std::string Hex(std::uint64_t v) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016" PRIx64, v);
  return buffer;
}

struct HashEntry {
  std::string experiment;
  std::uint64_t ticks = 0, seed = 0;
  std::string hash;
};

std::vector<HashEntry> ReadHashes() {
  std::vector<HashEntry> entries;
  std::istringstream in(ReadFile(kHashes.string()));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    HashEntry e;
    fields >> e.experiment >> e.ticks >> e.seed >> e.hash;
    INFO("trajectory_hashes.txt: " << line);
    REQUIRE(!fields.fail());
    entries.push_back(e);
  }
  return entries;
}

std::string HashOf(const Prepared& p, const fs::path& dir, std::uint64_t ticks, std::uint64_t seed) {
  const Output o = RunCopy(p, dir, "hash_" + std::to_string(seed),
                           "--threads 2 --ticks " + std::to_string(ticks) + " --seed " + std::to_string(seed));
  return Hex(Fnv1a(o.states, Fnv1a(o.poses)));
}

}  // namespace

TEST_CASE("determinism: every experiment gives byte-identical output for 1, 2 and 4 threads and in two processes",
          "[determinism][threads]") {
  for (const std::string& experiment : MainExperiments()) {
    DYNAMIC_SECTION(experiment) {
      const fs::path dir = ScratchDir("matrix");
      const Prepared p = Prepare(experiment, dir);
      if (!p.skipped.empty()) {
        WARN("skipped " << experiment << ": " << p.skipped);
        continue;
      }
      const std::string ticks = "--ticks " + std::to_string(kMatrixTicks);
      const Output one = RunCopy(p, dir, "t1", "--threads 1 " + ticks);
      // Something happened: rows for every tick, robots that moved.
      CHECK(std::count(one.poses.begin(), one.poses.end(), '\n') > static_cast<long>(kMatrixTicks));
      for (const char* threads : {"2", "4"}) {
        const Output other = RunCopy(p, dir, std::string("t") + threads, std::string("--threads ") + threads + " " + ticks);
        INFO(experiment << ", 1 thread vs " << threads << ": poses differ at " << FirstDifference(one.poses, other.poses)
                        << "; states differ at " << FirstDifference(one.states, other.states));
        CHECK(one == other);
      }
      // Another process, the same thread count: nothing of the first run's process carries over.
      const Output again = RunCopy(p, dir, "t1_again", "--threads 1 " + ticks);
      INFO(experiment << ", two processes: poses differ at " << FirstDifference(one.poses, again.poses));
      CHECK(one == again);
    }
  }
}

TEST_CASE("determinism: the trajectory hashes of the main experiments match trajectory_hashes.txt", "[determinism]") {
  const bool update = std::getenv("SWARMANOID_UPDATE_TRAJECTORY_HASHES") != nullptr;
  const fs::path dir = ScratchDir("hashes");
  if (update) {
    // Rewrites the file: every experiment that runs here, each seed.
    std::string text =
        "# Trajectory hashes: experiment, ticks, seed, 64-bit FNV-1a of the text output (poses of every entity at\n"
        "# every tick, then FSM state changes), 2 threads. tests/determinism/determinism_test.cpp checks them;\n"
        "# scripts/update_trajectory_hashes rewrites this file after an intended change of behaviour.\n";
    for (const std::string& experiment : MainExperiments()) {
      const fs::path sub = dir / fs::path(experiment).stem();
      fs::create_directories(sub);
      const Prepared p = Prepare(experiment, sub);
      if (!p.skipped.empty()) {
        WARN("not hashed: " << experiment << ": " << p.skipped);
        continue;
      }
      for (std::uint64_t seed : kHashSeeds)
        text += experiment + "\t" + std::to_string(kHashTicks) + "\t" + std::to_string(seed) + "\t" +
                HashOf(p, sub, kHashTicks, seed) + "\n";
    }
    WriteText(kHashes, text);
    WARN("rewrote " << kHashes.string());
    return;
  }
  const auto entries = ReadHashes();
  REQUIRE(!entries.empty());
  std::map<std::string, Prepared> prepared;
  for (const HashEntry& e : entries) {
    const fs::path sub = dir / fs::path(e.experiment).stem();
    if (!prepared.count(e.experiment)) {
      fs::create_directories(sub);
      REQUIRE(fs::exists(kSource / e.experiment));
      prepared[e.experiment] = Prepare(e.experiment, sub);
    }
    const Prepared& p = prepared[e.experiment];
    if (!p.skipped.empty()) {
      WARN("skipped " << e.experiment << ": " << p.skipped);
      continue;
    }
    INFO(e.experiment << ", " << e.ticks << " ticks, seed " << e.seed
                      << ": the trajectory changed. If that was intended, run scripts/update_trajectory_hashes");
    CHECK(HashOf(p, sub, e.ticks, e.seed) == e.hash);
  }
}
