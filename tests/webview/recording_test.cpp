// Recordings: what is written reads back at every tick; a recording from anyone (truncated,
// of another version, with sizes that lie, or random bytes) is a clear error, never a crash.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "integration/harness.h"
#include "simulator/entity.h"
#include "simulator/webview/frames.h"
#include "simulator/webview/recording.h"

namespace {

using namespace swarmanoid;
using Catch::Matchers::ContainsSubstring;
namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    std::string p = (fs::temp_directory_path() / "swarmanoid_recording_XXXXXX").string();
    REQUIRE(mkdtemp(p.data()));
    path = p;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
void WriteAll(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

// 120 ticks of 3 moving foot-bots, and the snapshot of each tick as it was recorded.
std::vector<webview::Snapshot> Record(const fs::path& file) {
  testing::Experiment e;
  e.framework = R"(<framework><system threads="1"/><experiment length="12" ticks_per_second="10" random_seed="1"/></framework>)";
  e.arena = R"(
    <foot-bot id="fb0"><body position="0,0,0" orientation="0,0,0"/><controller config="wc"/></foot-bot>
    <foot-bot id="fb1"><body position="0,0.5,0" orientation="90,0,0"/><controller config="wc"/></foot-bot>
    <foot-bot id="fb2"><body position="0,-0.5,0" orientation="0,0,0"/><controller config="wc"/></foot-bot>)";
  auto s = testing::Load(e.Text());
  webview::LookTable looks;
  webview::SnapshotMaker maker(*s, looks);
  webview::RecordingWriter writer(file.string(), webview::SceneJson(*s, "replay", 1), 3);
  std::vector<webview::Snapshot> shots;
  shots.push_back(maker.Make(1));
  writer.Add(shots.back(), looks);
  while (!s->IsFinished()) {
    s->Step();
    shots.push_back(maker.Make(1));
    writer.Add(shots.back(), looks);
  }
  CHECK(writer.Finish(true) == file.string());
  return shots;
}

TEST_CASE("a recording reads back at every tick, seeking into any chunk", "[webview]") {
  TempDir dir;
  const fs::path file = dir.path / "run.swrec";
  const auto shots = Record(file);
  REQUIRE(shots.size() == 121);
  webview::RecordingReader reader(file.string());
  CHECK(reader.Entities() == 3);
  CHECK(reader.FirstTick() == 0);
  CHECK(reader.LastTick() == 120);
  CHECK_THAT(reader.SceneJson(), ContainsSubstring("\"id\":\"fb2\""));
  webview::LookTable looks;
  for (std::uint64_t tick : {0, 1, 49, 50, 51, 99, 120, 75, 3}) {
    const auto s = reader.At(tick, looks);
    CHECK(s.tick == tick);
    CHECK(s.poses == shots[tick].poses);
  }
  CHECK(looks.Has(shots[0].poses[0].look));
  // Beyond the end: the last tick.
  CHECK(reader.At(1000, looks).tick == 120);
  // No temporary is left beside it.
  CHECK(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()) == 1);
}

TEST_CASE("a recording of an unfinished run is kept as .partial", "[webview]") {
  TempDir dir;
  const fs::path file = dir.path / "run.swrec";
  {
    webview::LookTable looks;
    webview::RecordingWriter writer(file.string(), "{\"entities\":[]}", 0);
    webview::Snapshot s;
    writer.Add(s, looks);
  }
  CHECK(!fs::exists(file));
  CHECK(fs::exists(dir.path / "run.swrec.partial"));
  CHECK(webview::RecordingReader((dir.path / "run.swrec.partial").string()).LastTick() == 0);
}

TEST_CASE("a bad recording is a clear error naming the file", "[webview]") {
  TempDir dir;
  const fs::path good = dir.path / "good.swrec";
  Record(good);
  const std::string bytes = ReadAll(good);
  const fs::path bad = dir.path / "bad.swrec";
  auto error_of = [&](const std::string& content) -> std::string {
    WriteAll(bad, content);
    try {
      webview::RecordingReader reader(bad.string());
      webview::LookTable looks;
      for (std::uint64_t t = reader.FirstTick(); t <= reader.LastTick(); t += 25) reader.At(t, looks);
      reader.At(reader.LastTick(), looks);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  CHECK_THAT(error_of(""), ContainsSubstring(bad.string() + ": too short to be a recording (0 bytes)"));
  CHECK_THAT(error_of("<?xml version='1.0'?><swarmanoid-configuration/>"), ContainsSubstring("not a swarmanoid recording"));
  std::string v2 = bytes;
  const std::uint32_t version = 2;
  std::memcpy(v2.data() + 8, &version, 4);
  CHECK_THAT(error_of(v2), ContainsSubstring("a recording of version 2; this build reads version 1 (it was made by a newer build)"));
  CHECK_THAT(error_of(bytes.substr(0, bytes.size() / 2)), ContainsSubstring("truncated: it ends without its index"));
  std::string huge_scene = bytes;
  const std::uint32_t scene = 0xfffffff0;
  std::memcpy(huge_scene.data() + 16, &scene, 4);
  CHECK_THAT(error_of(huge_scene), ContainsSubstring("its scene claims 4294967280 bytes"));
  std::string many = bytes;
  std::uint32_t entities = 0xffffffff;
  std::memcpy(many.data() + 12, &entities, 4);
  CHECK_THAT(error_of(many), ContainsSubstring("it claims 4294967295 entities (at most 10000000)"));
  entities = 4;
  std::memcpy(many.data() + 12, &entities, 4);
  CHECK_THAT(error_of(many), ContainsSubstring("it claims 4 entities; its scene lists 3"));
  CHECK_THAT(webview::RecordingReader(good.string()).SceneJson(), ContainsSubstring("scene"));
  CHECK_THROWS_WITH(webview::RecordingReader((dir.path / "none.swrec").string()), ContainsSubstring("cannot open the recording"));
}

TEST_CASE("the recording reader, fuzzed: every cut and random damage is an InputError or reads", "[webview]") {
  TempDir dir;
  const fs::path good = dir.path / "good.swrec";
  Record(good);
  const std::string bytes = ReadAll(good);
  const fs::path bad = dir.path / "bad.swrec";
  auto read = [&](const std::string& content) {
    WriteAll(bad, content);
    try {
      webview::RecordingReader reader(bad.string());
      webview::LookTable looks;
      for (std::uint64_t t = reader.FirstTick(); t <= reader.LastTick() && t < 1000; t += 7) reader.At(t, looks);
    } catch (const InputError&) {
    }
  };
  // 150 lengths from 0 to the whole file.
  for (std::size_t n = 0; n < bytes.size(); n += 1 + bytes.size() / 150) read(bytes.substr(0, n));
  // Random bytes overwritten (fixed seed: the same cases every run).
  std::mt19937 random(20261217);
  for (int round = 0; round < 150; ++round) {
    std::string damaged = bytes;
    const int flips = 1 + static_cast<int>(random() % 8);
    for (int i = 0; i < flips; ++i) damaged[random() % damaged.size()] = static_cast<char>(random());
    read(damaged);
  }
  SUCCEED("no crash, no other exception");
}

}  // namespace
