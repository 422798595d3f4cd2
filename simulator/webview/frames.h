#pragma once
// The browser viewer's frames: what an entity looks like and where it is, per tick, compact.
//
// A *look* is what an entity's registered drawing (simulator/drawing.h) draws, in the entity's
// body frame: a list of solids with their colours. Looks are interned: the foot-bots of a
// swarm with the same LED colours and turret share one look, defined once per stream. A tick's
// *snapshot* is, per entity, its quantized pose and its look id. A *frame* sends a client the
// entities whose pose or look changed since what it last got, and the looks it does not know.
//
// Frame message (binary, little-endian):
//   u8  kind = 1           u8 flags (bit 0: keyframe: every entity is in it)
//   u64 tick
//   u32 looks              then per look:  u32 id, u32 bytes, the look (below)
//   u32 entities           then per entity: u32 index, i32 x, y, z (mm), i16 qx, qy, qz, qw
//                                           (quaternion x 32767), u32 look id
// Look: u16 solids, then per solid (46 bytes):
//   u8 kind (0 box, 1 cylinder, 2 disc, 3 sphere, 4 line), u8 shading (0 lit, 1 glow, 2 halo),
//   u8 r, g, b, a, f32 centre x, y, z (m; a cylinder's base centre; a line's first end),
//   f32 rotation qx, qy, qz, qw, f32 size x, y, z (m: box extents; cylinder radius, radius,
//   height; disc radius, radius, 0; sphere radius x 3; a line's second end)
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace swarmanoid::sim {
class Simulation;
class Space;
class EntityDrawing;
}  // namespace swarmanoid::sim

namespace swarmanoid::webview {

inline constexpr std::uint8_t kFrameMessage = 1;
inline constexpr std::size_t kSolidBytes = 46;
inline constexpr std::size_t kEntityBytes = 4 + 12 + 8 + 4;

struct EntityPose {
  std::int32_t x_mm = 0, y_mm = 0, z_mm = 0;
  std::int16_t q[4] = {0, 0, 0, 32767};
  std::uint32_t look = 0;
  bool operator==(const EntityPose& o) const {
    return x_mm == o.x_mm && y_mm == o.y_mm && z_mm == o.z_mm && q[0] == o.q[0] && q[1] == o.q[1] &&
           q[2] == o.q[2] && q[3] == o.q[3] && look == o.look;
  }
};

// Looks by id, appended by the simulation thread, read by the server's: thread-safe.
class LookTable {
 public:
  // The id of these look bytes, new ones appended.
  std::uint32_t Intern(const std::string& bytes);
  // A look with a given id (a replay's table, filled from the recording).
  void Define(std::uint32_t id, std::string bytes);
  std::string Get(std::uint32_t id) const;
  bool Has(std::uint32_t id) const;
  std::size_t Size() const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> looks_;
  std::vector<bool> defined_;
  std::unordered_map<std::string, std::uint32_t> ids_;
};

struct Snapshot {
  std::uint64_t tick = 0;
  std::uint64_t scene = 0;  // which scene these poses belong to (a reset starts a new one)
  std::vector<EntityPose> poses;  // by entity index
};

// Turns a simulation's entities into snapshots, tick after tick. An entity is drawn into a
// look only when what its look depends on changed (its LED colours and what its drawing's
// LookInputsOf reports; every tick for a drawing that reports nothing): most ticks cost a
// comparison of a few bytes per entity, not a drawing.
class LookCanvas;
class SnapshotMaker {
 public:
  SnapshotMaker(const sim::Simulation& simulation, LookTable& looks);
  ~SnapshotMaker();
  Snapshot Make(std::uint64_t scene);
  // The same in a shared snapshot, reusing one nobody holds any more (no allocation per tick).
  std::shared_ptr<const Snapshot> MakeShared(std::uint64_t scene);
  // Entities drawn so far (tests: an unchanged look is not drawn again).
  std::uint64_t Drawn() const { return drawn_; }

 private:
  const sim::Simulation& simulation_;
  LookTable& looks_;
  struct Kept {
    const sim::EntityDrawing* drawing = nullptr;  // nullptr: drawn from its body shape
    std::function<void(std::string&)> inputs;     // empty: drawn every tick
    bool known = false;                           // whether `inputs` covers the look
    std::string digest;                           // what the look was drawn from
    std::uint32_t look = 0;
    bool drawn = false;
  };
  void Fill(Snapshot& s, std::uint64_t scene);
  std::vector<Kept> kept_;  // by entity index
  // Looks already drawn, by what they were drawn from (the drawing, the body's shape, the
  // digest): an entity whose LEDs go back and forth between two colours is drawn twice.
  std::unordered_map<std::string, std::uint32_t> drawn_looks_;
  std::string key_;
  std::vector<std::shared_ptr<Snapshot>> spare_;
  std::vector<std::unique_ptr<sim::EntityDrawing>> drawings_;
  std::unique_ptr<LookCanvas> canvas_;
  std::string digest_;
  std::uint64_t drawn_ = 0;
};

// What a client already has: the poses it was last sent and the looks it knows.
struct ClientView {
  std::vector<EntityPose> poses;
  std::vector<bool> known_looks;
  bool has_poses = false;
  void Clear() {
    poses.clear();
    known_looks.clear();
    has_poses = false;
  }
};

// The frame that brings `view` to `snapshot` (a keyframe when `view` has nothing, or `key`),
// appended to `out`; `view` is updated. Returns the number of entities in it.
std::size_t EncodeFrame(const Snapshot& snapshot, const LookTable& looks, ClientView& view, bool key, std::string& out);

// A frame read back (replays, tests). InputError when the bytes are not a whole frame.
struct DecodedFrame {
  std::uint64_t tick = 0;
  bool key = false;
  std::vector<std::pair<std::uint32_t, std::string>> looks;
  std::vector<std::pair<std::uint32_t, EntityPose>> entities;
};
DecodedFrame DecodeFrame(std::string_view bytes, std::size_t max_entities);

// The scene a client needs before frames: the arena, its floor (FloorJson), and each entity's
// id, type, whether it is a robot, as JSON ({"type":"scene", ...}). `mode` is "live" or "replay".
std::string SceneJson(const sim::Simulation& simulation, const std::string& mode, std::uint64_t scene);
// The <floor> entity's colours as the page draws them (sim::SampleFloor): {"columns": C,
// "rows": R, "rgb": base 64 of R rows of C cells of 3 bytes, row 0 at the arena's lowest y};
// null when the arena has no <floor>, whose plain floor the page draws itself.
std::string FloorJson(const sim::Space& space);

// Quantization (what EncodeFrame and the page agree on).
EntityPose QuantizePose(double x, double y, double z, double qx, double qy, double qz, double qw, std::uint32_t look);

}  // namespace swarmanoid::webview
