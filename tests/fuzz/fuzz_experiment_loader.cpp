// libFuzzer target: the experiment loader, end to end. The input is the text of an experiment
// file; it is parsed, loaded with the real plugin libraries and run for 10 ticks on one thread.
//
// Any InputError (the user's fault: a bad file, a controller that throws) is a correct answer.
// A LogicError escaping (our invariant broken), any other exception, a crash, a hang or a
// sanitizer report is a bug.
//
// What the harness refuses before loading, so that a run stays a few milliseconds and touches
// nothing outside its scratch folder (documented limits, not bugs):
//   - an attribute value with '/' (no paths outside the scratch folder, no /dev/stdin);
//   - a hil attribute (it would listen on a socket and wait for a robot);
//   - quantity or max_trials above 1000, or several <distribute> blocks whose quantities add
//     up to more than 1000 (the loader's own limits are 10^7 and 10^6).
// Outputs go nowhere: every <text> writes to /dev/null, other visualizations are left out.
#include <dlfcn.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "common/configuration/config_node.h"
#include "common/logging/log.h"
#include "common/utility/errors.h"
#include "simulator/simulation.h"
#include "tests/fuzz/fuzz_options.h"

#ifndef SWARMANOID_FUZZ_PLUGIN_PATH
#define SWARMANOID_FUZZ_PLUGIN_PATH ""
#endif

namespace {

using namespace swarmanoid;
using tinyxml2::XMLElement;

constexpr std::uint64_t kMaxQuantity = 1000;
constexpr std::uint64_t kTicks = 10;

// Numbers the harness caps; text that is not a number is left for the loader to refuse.
bool TooLarge(const char* text, std::uint64_t limit, std::uint64_t* value) {
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text, &end, 10);
  if (end == text) return false;
  *value = v;
  return v > limit || (text[0] == '-' && v != 0);
}

// False when the document is outside what the harness runs (see the top of the file).
bool Sanitize(XMLElement* e, std::uint64_t& total_quantity, int depth) {
  if (depth > 100) return false;
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    if (std::strchr(a->Value(), '/')) return false;
    if (std::strcmp(a->Name(), "hil") == 0) return false;
    std::uint64_t v = 0;
    if (std::strcmp(a->Name(), "quantity") == 0) {
      if (TooLarge(a->Value(), kMaxQuantity, &v)) return false;
      total_quantity += v;
      if (total_quantity > kMaxQuantity) return false;
    }
    if (std::strcmp(a->Name(), "max_trials") == 0 && TooLarge(a->Value(), kMaxQuantity, &v)) return false;
  }
  if (std::strcmp(e->Name(), "visualization") == 0) {
    std::vector<XMLElement*> others;
    for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (std::strcmp(c->Name(), "text") == 0) {
        c->SetAttribute("file", "/dev/null");
        if (c->Attribute("states_file")) c->SetAttribute("states_file", "/dev/null");
      } else if (std::strcmp(c->Name(), "none") != 0) {
        others.push_back(c);
      }
    }
    for (XMLElement* c : others) e->DeleteChild(c);
    return true;
  }
  for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
    if (!Sanitize(c, total_quantity, depth + 1)) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // The plugins: SWARMANOID_PLUGIN_PATH if set, else the build's plugin and test-plugin folders.
  if (!std::getenv("SWARMANOID_PLUGIN_PATH") && *SWARMANOID_FUZZ_PLUGIN_PATH)
    setenv("SWARMANOID_PLUGIN_PATH", SWARMANOID_FUZZ_PLUGIN_PATH, 1);
  // Every library stays open for the whole session, so that each input's dlopen and dlclose is
  // a reference count, not a reload (and leak reports can name the libraries' frames).
  std::string path = std::getenv("SWARMANOID_PLUGIN_PATH") ? std::getenv("SWARMANOID_PLUGIN_PATH") : "";
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t colon = std::min(path.find(':', start), path.size());
    const std::string dir = path.substr(start, colon - start);
    start = colon + 1;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
      if (entry.path().extension() == ".so") dlopen(entry.path().c_str(), RTLD_NOW | RTLD_LOCAL);
  }
  // A scratch folder as the working directory: relative names in inputs land there.
  const std::filesystem::path scratch = std::filesystem::temp_directory_path() /
                                        ("swarmanoid_fuzz_loader_" + std::to_string(getpid()));
  std::filesystem::create_directories(scratch);
  std::filesystem::current_path(scratch);
  Log::SetLevel(LogLevel::kSilent);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ConfigDocument doc;
  try {
    doc = ConfigDocument::Parse(text, "fuzz.xml");
  } catch (const InputError&) {
    return 0;
  }
  // The document owns its elements; ConfigNode hands out const views (as in cli/main.cpp).
  auto* root = const_cast<XMLElement*>(doc.Root().Element());
  if (!root) return 0;
  std::uint64_t total_quantity = 0;
  if (!Sanitize(root, total_quantity, 0)) return 0;

  sim::RunOptions options;
  options.threads = 1;
  options.ticks = kTicks;
  options.output_anywhere = true;  // text outputs go to /dev/null (Sanitize)
  try {
    sim::Simulation simulation;
    simulation.Load(doc, options);
    while (!simulation.IsFinished()) simulation.Step();
    simulation.Finish();
  } catch (const LogicError&) {
    throw;  // ours: let libFuzzer report it
  } catch (const InputError&) {
  }
  return 0;
}
