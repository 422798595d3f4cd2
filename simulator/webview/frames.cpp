#include "simulator/webview/frames.h"

#include <atomic>
#include <cmath>
#include <cstring>

#include "common/utility/csv.h"
#include "common/utility/errors.h"
#include "simulator/drawing.h"
#include "simulator/entity.h"
#include "simulator/simulation.h"

namespace swarmanoid::webview {
namespace {

template <typename T>
void Put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

// Reads little-endian values from a message, throwing on a short one.
struct Reader {
  std::string_view bytes;
  std::size_t at = 0;
  template <typename T>
  T Get() {
    if (bytes.size() - at < sizeof(T)) throw InputError("a frame ends early (at byte " + std::to_string(at) + ")");
    T value;
    std::memcpy(&value, bytes.data() + at, sizeof(T));
    at += sizeof(T);
    return value;
  }
  std::string_view Take(std::size_t n) {
    if (bytes.size() - at < n) throw InputError("a frame ends early (at byte " + std::to_string(at) + ")");
    auto v = bytes.substr(at, n);
    at += n;
    return v;
  }
};

// Base 64 (RFC 4648, with padding): how JSON carries bytes.
std::string Base64(const std::vector<std::uint8_t>& bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    for (int shift : {18, 12, 6, 0}) out += kDigits[(v >> shift) & 63];
  }
  if (const std::size_t left = bytes.size() - i; left > 0) {
    const std::uint32_t v = (bytes[i] << 16) | (left == 2 ? bytes[i + 1] << 8 : 0);
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += left == 2 ? kDigits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// Rounded to 0.1 mm (or 1e-4 of a unit quaternion): the same look gives the same bytes (and
// -0, what a body tilted by a hair gives, is 0).
float Round(double v) {
  const double r = std::round(v * 1e4) / 1e4;
  return r == 0.0 ? 0.0f : static_cast<float>(r);
}

}  // namespace

// A Canvas that writes the solids it is given into a look, in the body frame of the entity
// being drawn.
class LookCanvas final : public sim::Canvas {
 public:
  explicit LookCanvas(const sim::Simulation& s) : floor_(s.GetSpace().FloorZ()), ceiling_(s.GetSpace().CeilingZ()) {}
  void Begin(const sim::Entity& e) {
    origin_ = e.body.position;
    inverse_ = e.body.orientation.toRotationMatrix().transpose();
    has_last_ = false;
    bytes_.clear();
    count_ = 0;
    Put<std::uint16_t>(bytes_, 0);
  }
  const std::string& End() {
    std::memcpy(bytes_.data(), &count_, sizeof(count_));
    return bytes_;
  }

  Detail CurrentDetail() const override { return Detail::kFull; }
  double FloorZ() const override { return floor_; }
  double CeilingZ() const override { return ceiling_; }
  void Box(const Frame& f, const math::Vector3& c, const math::Vector3& size, sim::Rgba color,
           sim::Shading shading) override {
    Solid(0, shading, color, f, c, size);
  }
  void Cylinder(const Frame& f, const math::Vector3& base, double radius, double height, sim::Rgba color,
                sim::Shading shading) override {
    Solid(1, shading, color, f, base, {radius, radius, height});
  }
  void Disc(const Frame& f, const math::Vector3& c, double radius, sim::Rgba color, sim::Shading shading) override {
    Solid(2, shading, color, f, c, {radius, radius, 0});
  }
  void Sphere(const Frame& f, const math::Vector3& c, double radius, sim::Rgba color, sim::Shading shading) override {
    Solid(3, shading, color, f, c, {radius, radius, radius});
  }
  void WorldLine(const math::Vector3& a, const math::Vector3& b, sim::Rgba color, float) override {
    const math::Vector3 la = inverse_ * (a - origin_), lb = inverse_ * (b - origin_);
    Header(4, sim::Shading::kGlow, color);
    for (double v : {la.x(), la.y(), la.z(), 0.0, 0.0, 0.0, 1.0, lb.x(), lb.y(), lb.z()}) Put(bytes_, Round(v));
  }

 private:
  void Header(std::uint8_t kind, sim::Shading shading, sim::Rgba color) {
    ++count_;
    Put(bytes_, kind);
    Put(bytes_, static_cast<std::uint8_t>(shading));
    for (std::uint8_t c : {color.r, color.g, color.b, color.a}) Put(bytes_, c);
  }
  void Solid(std::uint8_t kind, sim::Shading shading, sim::Rgba color, const Frame& f, const math::Vector3& c,
             const math::Vector3& size) {
    Header(kind, shading, color);
    const math::Vector3 p = inverse_ * (f.origin + f.rotation * c - origin_);
    // Most solids share their frame with the ones before (the LEDs, the body's parts): the
    // rotation in the body frame is worked out once per frame.
    if (!has_last_ || f.rotation != last_rotation_) {
      last_rotation_ = f.rotation;
      has_last_ = true;
      last_q_ = Eigen::Quaterniond(Eigen::Matrix3d(inverse_ * f.rotation));
      last_q_.normalize();
      if (last_q_.w() < 0) last_q_.coeffs() = -last_q_.coeffs();
    }
    const Eigen::Quaterniond& q = last_q_;
    for (double v : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w(), size.x(), size.y(), size.z()})
      Put(bytes_, Round(v));
  }

  double floor_, ceiling_;
  math::Vector3 origin_;
  Eigen::Matrix3d inverse_;
  bool has_last_ = false;
  Eigen::Matrix3d last_rotation_;
  Eigen::Quaterniond last_q_;
  std::string bytes_;
  std::uint16_t count_ = 0;
};

std::uint32_t LookTable::Intern(const std::string& bytes) {
  std::lock_guard lock(mutex_);
  auto it = ids_.find(bytes);
  if (it != ids_.end()) return it->second;
  const auto id = static_cast<std::uint32_t>(looks_.size());
  looks_.push_back(bytes);
  defined_.push_back(true);
  ids_.emplace(bytes, id);
  return id;
}

void LookTable::Define(std::uint32_t id, std::string bytes) {
  std::lock_guard lock(mutex_);
  if (id >= looks_.size()) {
    looks_.resize(id + 1);
    defined_.resize(id + 1, false);
  }
  looks_[id] = std::move(bytes);
  defined_[id] = true;
}

std::string LookTable::Get(std::uint32_t id) const {
  std::lock_guard lock(mutex_);
  return id < looks_.size() ? looks_[id] : std::string();
}

bool LookTable::Has(std::uint32_t id) const {
  std::lock_guard lock(mutex_);
  return id < defined_.size() && defined_[id];
}

std::size_t LookTable::Size() const {
  std::lock_guard lock(mutex_);
  return looks_.size();
}

SnapshotMaker::SnapshotMaker(const sim::Simulation& simulation, LookTable& looks)
    : simulation_(simulation), looks_(looks), canvas_(std::make_unique<LookCanvas>(simulation)) {
  std::unordered_map<std::string, const sim::EntityDrawing*> by_type;
  auto& registry = const_cast<sim::Simulation&>(simulation).Registry();
  for (const auto& e : simulation.GetSpace().Entities()) {
    auto it = by_type.find(e->Type());
    if (it == by_type.end()) {
      const sim::EntityDrawing* drawing = nullptr;
      if (registry.Find("drawing", e->Type())) {
        drawings_.push_back(registry.Create<sim::EntityDrawing>("drawing", e->Type()));
        drawing = drawings_.back().get();
      }
      it = by_type.emplace(e->Type(), drawing).first;
    }
    Kept k;
    k.drawing = it->second;
    if (k.drawing) {
      k.inputs = k.drawing->LookInputsOf(*e);
      k.known = static_cast<bool>(k.inputs);
    } else {
      k.known = true;  // the body shape and the LEDs (DrawBodyShape)
    }
    kept_.push_back(std::move(k));
  }
}

SnapshotMaker::~SnapshotMaker() = default;

EntityPose QuantizePose(double x, double y, double z, double qx, double qy, double qz, double qw, std::uint32_t look) {
  EntityPose p;
  // Rounded half away from zero, as std::lround, without its call (every entity, every tick).
  auto round = [](double v) { return v + (v >= 0 ? 0.5 : -0.5); };
  auto mm = [&](double v) { return static_cast<std::int32_t>(round(std::clamp(v, -2.0e6, 2.0e6) * 1000.0)); };
  auto unit = [&](double v) { return static_cast<std::int16_t>(round(std::clamp(v, -1.0, 1.0) * 32767.0)); };
  p.x_mm = mm(x);
  p.y_mm = mm(y);
  p.z_mm = mm(z);
  if (qw < 0) qx = -qx, qy = -qy, qz = -qz, qw = -qw;
  p.q[0] = unit(qx);
  p.q[1] = unit(qy);
  p.q[2] = unit(qz);
  p.q[3] = unit(qw);
  p.look = look;
  return p;
}

Snapshot SnapshotMaker::Make(std::uint64_t scene) {
  Snapshot s;
  Fill(s, scene);
  return s;
}

std::shared_ptr<const Snapshot> SnapshotMaker::MakeShared(std::uint64_t scene) {
  std::shared_ptr<Snapshot> s;
  for (auto& spare : spare_)
    if (spare.use_count() == 1) {
      // The last other holder let it go on another thread: its reads happened before.
      std::atomic_thread_fence(std::memory_order_acquire);
      s = spare;
      break;
    }
  if (!s) {
    s = std::make_shared<Snapshot>();
    // A few are kept: the recorder's queue and the server hold the others for a while.
    if (spare_.size() < 8) spare_.push_back(s);
  }
  Fill(*s, scene);
  return s;
}

void SnapshotMaker::Fill(Snapshot& s, std::uint64_t scene) {
  s.tick = simulation_.Tick();
  s.scene = scene;
  const auto& entities = simulation_.GetSpace().Entities();
  s.poses.resize(entities.size());
  for (std::size_t i = 0; i < entities.size(); ++i) {
    const sim::Entity& e = *entities[i];
    // The loop waits on memory (each entity, its LEDs and parts are apart on the heap): what the
    // entities a few ahead are made of is fetched meanwhile.
    if (i + 8 < entities.size()) __builtin_prefetch(entities[i + 8].get());
    if (i + 4 < entities.size() && entities[i + 4]->leds) {
      const auto& ahead = entities[i + 4]->leds->leds;
      const char* p = reinterpret_cast<const char*>(ahead.data());
      for (std::size_t b = 0; b < ahead.size() * sizeof(ahead[0]); b += 64) __builtin_prefetch(p + b);
    }
    // An entity added after the maker was made (none today) is drawn every tick.
    if (i >= kept_.size()) kept_.emplace_back();
    Kept& k = kept_[i];
    // What the look is drawn from: the LED colours and the drawing's other inputs.
    bool redraw = !k.known;
    if (k.known) {
      // The LEDs' colours, copied in place (the hot part: every entity, every tick).
      const std::size_t leds = e.leds ? e.leds->leds.size() : 0;
      digest_.resize(leds * sizeof(Color));
      for (std::size_t l = 0; l < leds; ++l)
        std::memcpy(digest_.data() + l * sizeof(Color), &e.leds->leds[l].color, sizeof(Color));
      if (k.inputs) k.inputs(digest_);
      if (!k.drawn || digest_ != k.digest) {
        k.digest = digest_;
        // Drawn before, by another entity of the same type and shape or by this one?
        const sim::Shape& shape = e.body.shape;
        key_.assign(reinterpret_cast<const char*>(&k.drawing), sizeof k.drawing);
        for (double v : {shape.radius, shape.height, shape.size.x(), shape.size.y(), shape.size.z()})
          key_.append(reinterpret_cast<const char*>(&v), sizeof v);
        key_ += static_cast<char>(shape.kind == sim::Shape::Kind::kBox);
        key_ += static_cast<char>(e.body.movable);
        key_ += digest_;
        if (auto it = drawn_looks_.find(key_); it != drawn_looks_.end()) {
          k.look = it->second;
          k.drawn = true;
        } else {
          redraw = true;
        }
      }
    }
    if (redraw) {
      canvas_->Begin(e);
      if (k.drawing)
        k.drawing->Draw(*canvas_, e);
      else
        sim::DrawBodyShape(*canvas_, e);
      k.look = looks_.Intern(canvas_->End());
      k.drawn = true;
      ++drawn_;
      // Only looks drawn from a digest are kept by it (a bounded number: a swarm whose looks never
      // repeat would otherwise fill the memory).
      if (k.known && drawn_looks_.size() < 100'000) drawn_looks_.emplace(key_, k.look);
    }
    const auto& q = e.body.orientation;
    s.poses[i] = QuantizePose(e.body.position.x(), e.body.position.y(), e.body.position.z(), q.x(), q.y(), q.z(),
                              q.w(), k.look);
  }
}

std::size_t EncodeFrame(const Snapshot& snapshot, const LookTable& looks, ClientView& view, bool key,
                        std::string& out) {
  const std::size_t n = snapshot.poses.size();
  if (!view.has_poses || view.poses.size() != n) {
    key = true;
    view.poses.assign(n, EntityPose{});
  }
  if (key) view.known_looks.assign(view.known_looks.size(), false);
  // Which entities go, and which looks they need that the client does not have.
  std::vector<std::uint32_t> changed, new_looks;
  for (std::size_t i = 0; i < n; ++i) {
    const EntityPose& p = snapshot.poses[i];
    if (!key && p == view.poses[i]) continue;
    changed.push_back(static_cast<std::uint32_t>(i));
    if (p.look >= view.known_looks.size()) view.known_looks.resize(p.look + 1, false);
    if (!view.known_looks[p.look]) {
      view.known_looks[p.look] = true;
      new_looks.push_back(p.look);
    }
  }
  Put<std::uint8_t>(out, kFrameMessage);
  Put<std::uint8_t>(out, key ? 1 : 0);
  Put<std::uint64_t>(out, snapshot.tick);
  Put<std::uint32_t>(out, static_cast<std::uint32_t>(new_looks.size()));
  for (std::uint32_t id : new_looks) {
    const std::string bytes = looks.Get(id);
    Put<std::uint32_t>(out, id);
    Put<std::uint32_t>(out, static_cast<std::uint32_t>(bytes.size()));
    out += bytes;
  }
  Put<std::uint32_t>(out, static_cast<std::uint32_t>(changed.size()));
  out.reserve(out.size() + changed.size() * kEntityBytes);
  for (std::uint32_t i : changed) {
    const EntityPose& p = snapshot.poses[i];
    Put(out, i);
    Put(out, p.x_mm);
    Put(out, p.y_mm);
    Put(out, p.z_mm);
    for (auto q : p.q) Put(out, q);
    Put(out, p.look);
    view.poses[i] = p;
  }
  view.has_poses = true;
  return changed.size();
}

DecodedFrame DecodeFrame(std::string_view bytes, std::size_t max_entities) {
  Reader r{bytes};
  DecodedFrame f;
  if (r.Get<std::uint8_t>() != kFrameMessage) throw InputError("not a frame (its first byte is not 1)");
  f.key = (r.Get<std::uint8_t>() & 1) != 0;
  f.tick = r.Get<std::uint64_t>();
  const auto looks = r.Get<std::uint32_t>();
  // Every look takes at least 10 bytes: a count larger than the rest of the message allows is
  // refused before anything is allocated for it.
  if (looks > (bytes.size() - r.at) / 10) throw InputError("a frame claims " + std::to_string(looks) + " looks, more than its size allows");
  for (std::uint32_t i = 0; i < looks; ++i) {
    const auto id = r.Get<std::uint32_t>();
    const auto size = r.Get<std::uint32_t>();
    const std::string_view look = r.Take(size);
    if (look.size() < 2) throw InputError("look " + std::to_string(id) + " is shorter than its header");
    std::uint16_t solids;
    std::memcpy(&solids, look.data(), 2);
    if (look.size() != 2 + solids * kSolidBytes)
      throw InputError("look " + std::to_string(id) + " has " + std::to_string(look.size()) + " bytes for " +
                       std::to_string(solids) + " solids");
    f.looks.emplace_back(id, std::string(look));
  }
  const auto entities = r.Get<std::uint32_t>();
  if (entities > max_entities)
    throw InputError("a frame has " + std::to_string(entities) + " entities; the scene has " + std::to_string(max_entities));
  if (entities > (bytes.size() - r.at) / kEntityBytes) throw InputError("a frame ends early (its entities)");
  f.entities.reserve(entities);
  for (std::uint32_t i = 0; i < entities; ++i) {
    EntityPose p;
    const auto index = r.Get<std::uint32_t>();
    if (index >= max_entities) throw InputError("a frame names entity " + std::to_string(index) + "; the scene has " + std::to_string(max_entities));
    p.x_mm = r.Get<std::int32_t>();
    p.y_mm = r.Get<std::int32_t>();
    p.z_mm = r.Get<std::int32_t>();
    for (auto& q : p.q) q = r.Get<std::int16_t>();
    p.look = r.Get<std::uint32_t>();
    f.entities.emplace_back(index, p);
  }
  if (r.at != bytes.size()) throw InputError("a frame has " + std::to_string(bytes.size() - r.at) + " bytes after its end");
  return f;
}

std::string FloorJson(const sim::Space& space) {
  sim::FloorImage image;
  if (!sim::SampleFloor(space, image)) return "null";
  return "{\"columns\":" + std::to_string(image.columns) + ",\"rows\":" + std::to_string(image.rows) +
         ",\"rgb\":\"" + Base64(image.rgb) + "\"}";
}

std::string SceneJson(const sim::Simulation& s, const std::string& mode, std::uint64_t scene) {
  const auto& space = s.GetSpace();
  auto num = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return std::string(b);
  };
  std::string j = "{\"type\":\"scene\",\"mode\":\"" + mode + "\",\"scene\":" + std::to_string(scene) +
                  ",\"experiment\":\"" + JsonEscape(s.ExperimentFile()) + "\",\"ticks_per_second\":" +
                  num(s.TicksPerSecond()) + ",\"max_ticks\":" + std::to_string(s.MaxTicks()) + ",\"arena\":{\"size\":[" +
                  num(space.ArenaSize().x()) + "," + num(space.ArenaSize().y()) + "," + num(space.ArenaSize().z()) +
                  "],\"center\":[" + num(space.ArenaCenter().x()) + "," + num(space.ArenaCenter().y()) + "," +
                  num(space.ArenaCenter().z()) + "]},\"floor\":" + FloorJson(space) +
                  ",\"robots\":" + std::to_string(space.Robots().size()) + ",\"entities\":[";
  bool first = true;
  for (const auto& e : space.Entities()) {
    if (!first) j += ',';
    first = false;
    j += "{\"id\":\"" + JsonEscape(e->Id()) + "\",\"type\":\"" + JsonEscape(e->Type()) + "\",\"robot\":" +
         (e->IsRobot() ? "true" : "false") + ",\"movable\":" + (e->body.movable ? "true" : "false") + "}";
  }
  return j + "]}";
}

}  // namespace swarmanoid::webview
