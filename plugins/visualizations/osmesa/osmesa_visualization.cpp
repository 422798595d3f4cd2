// osmesa — renders the arena off-screen with OpenGL (Mesa's OSMesa: no X server, no GPU) and
// writes PNG frames, and a video at the end when ffmpeg is on the PATH.
//
//   <osmesa width="1280" height="720" period="5" directory="frames" prefix="frame_"
//           video="run.mp4" fps="20">
//     <camera id="top" position="0,-4,5" look_at="0,0,0" up="0,0,1" fov="60"/>
//     <camera id="all"/>                                        (no pose: the overview)
//     <camera follow="fb3" position="0,-0.8,0.6" look_at="0,0,0"/>   (offsets from fb3)
//     <overlays ids="true" trails="20" rays="false" rab="false" fsm="true"/>
//   </osmesa>
//
// Frames: DIRECTORY/CAMERA/PREFIX<tick, 8 digits>.png, one sub-folder per camera, however many
// there are: CAMERA is the camera's id (or camera0, camera1... by position), "overview" when the
// element has no <camera> (an overview of the whole arena).
// With snapshot="file.png", the frame of tick snapshot_tick (first camera) goes to that file
// (what `swarmanoid render` uses). Paths are relative to the run's output folder; frames go to a
// temporary folder moved into DIRECTORY when the run ends (simulator/output_folder.h). ffmpeg
// names a program on the PATH (a bare name: an experiment file does not run programs by path).
//
// Cost: nothing happens with period 0 (and no snapshot): no OpenGL context, no library
// loaded. The OpenGL back end (libswarmanoid_osmesa_gl.so, which maps Mesa and LLVM) is opened
// at the first frame due.
#include <dlfcn.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/logging/log.h"
#include "plugins/visualizations/osmesa/camera.h"
#include "plugins/visualizations/osmesa/png_writer.h"
#include "plugins/visualizations/osmesa/scene.h"
#include "plugins/visualizations/osmesa/scene_builder.h"
#include "plugins/visualizations/osmesa/video.h"
#include "simulator/entity.h"
#include "simulator/output_folder.h"
#include "simulator/plugin_kinds.h"
#include "simulator/simulation.h"

namespace swarmanoid::plugins::osmesa {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Defaults, shared by the code and the parameter records below.
constexpr unsigned kDefaultWidth = 640, kDefaultHeight = 480;  // px
constexpr std::uint64_t kDefaultPeriod = 1;                     // ticks
constexpr int kDefaultCompression = 6;                          // zlib level
constexpr unsigned kMaxSize = 8192;                             // px, per side
constexpr int kTickDigits = 8;

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

bool ValidName(const std::string& s) {
  if (s.empty() || s == "." || s == "..") return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

// The back end library, beside this plugin: opened once per process and never closed (Mesa
// and LLVM do not like being unloaded).
CreateRasterizerFn LoadBackend() {
  static CreateRasterizerFn create = nullptr;
  if (create) return create;
  Dl_info self{};
  if (!dladdr(reinterpret_cast<void*>(&LoadBackend), &self) || !self.dli_fname)
    throw InputError("osmesa: cannot tell where the plugin library is (dladdr failed)");
  const std::string path = (fs::path(self.dli_fname).parent_path() / kBackendLibrary).string();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (!handle) {
    const char* why = dlerror();
    throw InputError("osmesa: cannot load the OpenGL back end " + path + ": " + (why ? why : "unknown error"));
  }
  create = reinterpret_cast<CreateRasterizerFn>(dlsym(handle, kCreateRasterizerSymbol));
  if (!create) throw InputError("osmesa: " + path + " lacks " + kCreateRasterizerSymbol);
  return create;
}

std::string FramesName(const std::string& prefix, std::uint64_t tick) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%0*llu", kTickDigits, static_cast<unsigned long long>(tick));
  return prefix + digits + ".png";
}

class OSMesaVisualization final : public sim::Visualization {
 public:
  // `swarmanoid render`: one snapshot, applied over the element in Init (ApplyFrame).
  void RequestFrame(const sim::FrameRequest& request) override { frame_ = request; }

  void Init(const ConfigNode& xml, sim::Simulation& simulation) override {
    simulation_ = &simulation;
    xml.CheckChildren({"camera", "overlays"});
    width_ = static_cast<int>(xml.GetInRange<unsigned>("width", kDefaultWidth, 16u, kMaxSize));
    height_ = static_cast<int>(xml.GetInRange<unsigned>("height", kDefaultHeight, 16u, kMaxSize));
    period_ = xml.Get<std::uint64_t>("period", kDefaultPeriod);
    directory_ = xml.Get<std::string>("directory", "frames");
    prefix_ = xml.Get<std::string>("prefix", "frame_");
    if (prefix_.find('/') != std::string::npos)
      xml.Fail("expected a file-name prefix without '/', found \"" + prefix_ + "\" (use directory for folders)", "prefix");
    video_ = xml.Get<std::string>("video", "");
    fps_ = xml.Has("fps") ? xml.GetPositive("fps", std::nullopt)
                          : simulation.TicksPerSecond() / static_cast<double>(std::max<std::uint64_t>(period_, 1));
    ffmpeg_ = xml.Get<std::string>("ffmpeg", "ffmpeg");
    if (ffmpeg_.empty() || ffmpeg_.find('/') != std::string::npos)
      xml.Fail("expected the name of a program on the PATH (no '/'), found \"" + ffmpeg_ + "\"", "ffmpeg");
    compression_ = xml.GetInRange<int>("compression", kDefaultCompression, 0, 9);
    snapshot_ = xml.Get<std::string>("snapshot", "");
    snapshot_tick_ = xml.Get<std::uint64_t>("snapshot_tick", 0);
    style_.floor = xml.Get<Color>("floor_color", style_.floor);
    style_.background = xml.Get<Color>("background", style_.background);
    if (frame_) ApplyFrame(xml);
    if (!video_.empty() && period_ == 0) xml.Fail("a video needs frames: set period above 0", "video");

    if (auto o = xml.Child("overlays")) {
      o->CheckAttributes({"ids", "trails", "rays", "rab", "fsm"});
      o->CheckChildren({});
      overlays_.ids = o->Get<bool>("ids", false);
      overlays_.trails = o->GetInRange<unsigned>("trails", 0u, 0u, 100000u);
      overlays_.rays = o->Get<bool>("rays", false);
      overlays_.rab = o->Get<bool>("rab", false);
      overlays_.fsm = o->Get<bool>("fsm", false);
    }
    if (frame_) ApplyFrameOverlays();
    ReadCameras(xml);
    if (frame_ && !frame_->camera.empty()) KeepCamera(frame_->camera);
    active_ = period_ > 0 || !snapshot_.empty();

    // Outputs are claimed now (a path that leaves the output folder fails here, naming the
    // attribute) and opened by the simulation once the whole file has loaded.
    sim::OutputFolder& outputs = simulation.Outputs();
    if (period_ > 0) {
      frames_ = &outputs.ClaimFolder(xml, "directory", directory_);
      for (auto& c : cameras_)
        c.directory = (fs::path(frames_->WorkPath()) / c.name).string();
    }
    if (!video_.empty()) {
      const fs::path base(video_);
      for (auto& c : cameras_) {
        const std::string name = cameras_.size() == 1
                                     ? video_
                                     : (base.parent_path() / (base.stem().string() + "_" + c.name + base.extension().string())).string();
        c.video = &outputs.ClaimFile(xml, "video", name, false);
      }
    }
    if (!snapshot_.empty()) snapshot_file_ = &outputs.ClaimFile(xml, "snapshot", snapshot_, false);
  }

  void Render(std::uint64_t tick) override {
    if (!active_) return;
    if (overlays_.trails > 0 || overlays_.fsm) history_.Record(*simulation_, overlays_.trails, overlays_.fsm);
    const bool series = period_ > 0 && tick % period_ == 0;
    const bool snapshot = !snapshot_.empty() && !snapshot_written_ && tick == snapshot_tick_;
    if (series || snapshot) DrawFrame(tick, series, snapshot);
  }

  void Destroy() override {
    // The run ended before the snapshot's tick (loop functions stopped it): draw the last one.
    if (!snapshot_.empty() && !snapshot_written_ && simulation_) {
      LogWarning() << "osmesa: the run ended at tick " << simulation_->Tick() << ", before snapshot_tick "
                   << snapshot_tick_ << "; " << snapshot_ << " shows tick " << simulation_->Tick();
      DrawFrame(simulation_->Tick(), false, true);
    }
    if (!video_.empty() && !destroyed_) AssembleVideos();
    destroyed_ = true;
    rasterizer_.reset();
  }

  std::string Describe() const override {
    if (!active_) return "osmesa: nothing rendered (period 0)";
    std::string d;
    if (period_ > 0) {
      d = std::to_string(frames_drawn_) + " frames of " + std::to_string(width_) + "x" + std::to_string(height_) + " in " +
          frames_->Path();
      d += ", one folder per camera:";
      for (const auto& c : cameras_) d += " " + c.name + "/";
    }
    if (!snapshot_.empty()) {
      if (!d.empty()) d += ", ";
      d += "snapshot " + snapshot_file_->Path();
    }
    if (frames_drawn_ > 0) {
      // Steady-state costs: without the first frame (it opens the back end and compiles
      // shaders), unless it is the only one.
      const bool steady = frames_drawn_ > first_images_;
      const double n = static_cast<double>(steady ? frames_drawn_ - first_images_ : frames_drawn_);
      const double build = build_s_ - (steady ? first_.build : 0.0), draw = draw_s_ - (steady ? first_.draw : 0.0),
                   png = png_s_ - (steady ? first_.png : 0.0);
      char rate[200];
      std::snprintf(rate, sizeof rate,
                    "; %.1f frames/s (scene %.1f ms, draw %.1f ms, PNG %.1f ms per frame; first frame %.0f ms)",
                    n / std::max(1e-9, build + draw + png), 1e3 * build / n, 1e3 * draw / n, 1e3 * png / n,
                    1e3 * first_frame_s_);
      d += rate;
    }
    for (const auto& v : videos_) d += ", video " + v;
    return d;
  }

 private:
  // A front end's frame instead of the element's outputs: the snapshot only, at its size.
  void ApplyFrame(const ConfigNode& xml) {
    period_ = 0;
    video_.clear();
    snapshot_ = frame_->file;
    snapshot_tick_ = frame_->tick;
    // No element: the frame's size or a larger default than the series' (a figure, not a movie).
    if (frame_->width_px || !xml.Valid()) width_ = static_cast<int>(frame_->width_px ? frame_->width_px : 1280u);
    if (frame_->height_px || !xml.Valid()) height_ = static_cast<int>(frame_->height_px ? frame_->height_px : 720u);
    if (width_ < 16 || height_ < 16 || width_ > static_cast<int>(kMaxSize) || height_ > static_cast<int>(kMaxSize))
      throw InputError("osmesa: a frame of " + std::to_string(width_) + "x" + std::to_string(height_) +
                       " px: expected 16 to 8192 px a side");
  }
  void ApplyFrameOverlays() {
    for (const auto& overlay : frame_->overlays) {
      const std::string& name = overlay.first;
      const std::string& value = overlay.second;
      auto flag = [&]() {
        if (value != "true" && value != "false")
          throw InputError("osmesa: overlay " + name + ": expected true or false, found \"" + value + "\"");
        return value == "true";
      };
      if (name == "ids") overlays_.ids = flag();
      else if (name == "rays") overlays_.rays = flag();
      else if (name == "rab") overlays_.rab = flag();
      else if (name == "fsm") overlays_.fsm = flag();
      else if (name == "trails") {
        char* end = nullptr;
        const unsigned long n = std::strtoul(value.c_str(), &end, 10);
        if (value.empty() || *end != '\0' || n > 100000)
          throw InputError("osmesa: overlay trails: expected 0 to 100000 ticks, found \"" + value + "\"");
        overlays_.trails = static_cast<unsigned>(n);
      } else {
        throw InputError("osmesa: unknown overlay '" + name + "' (known: ids, trails, rays, rab, fsm)");
      }
    }
  }
  // Only the camera named `name` stays (the snapshot is the first camera's).
  void KeepCamera(const std::string& name) {
    std::string known;
    for (auto& c : cameras_) {
      if (c.name != name) {
        known += " " + c.name;
        continue;
      }
      Camera kept = std::move(c);
      cameras_.clear();
      cameras_.push_back(std::move(kept));
      return;
    }
    throw InputError("osmesa: no camera named '" + name + "'; it has:" + known);
  }

  struct Camera {
    std::string name;
    CameraPose pose;                      // world pose; offsets from the robot when following
    const sim::Entity* follow = nullptr;  // the robot followed, if any
    std::string directory;                // where its frames go (inside the temporary folder)
    bool created = false;                 // that folder exists
    std::vector<std::string> frames;      // written so far, in order
    sim::OutputFile* video = nullptr;     // its video, if any
  };

  void ReadCameras(const ConfigNode& xml) {
    const auto& space = simulation_->GetSpace();
    // The overview: the whole arena from the south, 60 degrees up, walls included (the
    // tallest static body: static ones are all in place by now), and up to the ceiling when
    // robots fly or climb there.
    const double floor_z = space.ArenaCenter().z() - 0.5 * space.ArenaSize().z();
    double top_z = floor_z;
    std::map<std::string, bool> climbs;  // per entity type: whether it may reach the ceiling
    for (const auto& e : space.Entities()) {
      if (!e->body.movable) top_z = std::max(top_z, e->body.position.z() + e->body.shape.Height());
      auto [it, fresh] = climbs.try_emplace(e->Type(), false);
      if (fresh) it->second = ReachesCeiling(*simulation_, e->Type());
      if (it->second) top_z = std::max(top_z, floor_z + space.ArenaSize().z());
    }
    const CameraPose overview = OverviewPose(space.ArenaMin(), space.ArenaMax(), floor_z, top_z, width_, height_);
    const auto nodes = xml.Children("camera");
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const ConfigNode& n = nodes[i];
      n.CheckAttributes({"id", "position", "look_at", "up", "fov", "follow"});
      n.CheckChildren({});
      Camera c;
      c.name = n.Get<std::string>("id", "camera" + std::to_string(i));
      if (!ValidName(c.name)) n.Fail("expected an id of letters, digits, '_', '-' or '.', found \"" + c.name + "\"", "id");
      for (const auto& other : cameras_)
        if (other.name == c.name) n.Fail("two cameras are named \"" + c.name + "\"", "id");
      // A camera given no pose is the overview.
      if (!n.Has("position") && !n.Has("look_at") && !n.Has("follow")) c.pose = overview;
      c.pose.position = n.Get<math::Vector3>("position", c.pose.position);
      c.pose.look_at = n.Get<math::Vector3>("look_at", c.pose.look_at);
      c.pose.up = n.Get<math::Vector3>("up", c.pose.up);
      c.pose.fov_deg = n.GetInRange<double>("fov", c.pose.fov_deg, 1.0, 179.0);
      if (auto why = CheckPose(c.pose)) n.Fail(*why, n.Has("up") ? "up" : "position");
      if (n.Has("follow")) {
        const std::string id = n.GetText("follow");
        c.follow = space.Find(id);
        if (!c.follow) {
          std::vector<std::string> ids;
          for (const auto& e : space.Entities()) ids.push_back(e->Id());
          const std::string near = NearestName(id, ids);
          n.Fail("no entity has the id \"" + id + "\"" + (near.empty() ? "" : "; did you mean \"" + near + "\"?"), "follow");
        }
      }
      cameras_.push_back(std::move(c));
    }
    if (cameras_.empty()) {
      Camera c;
      c.name = "overview";
      c.pose = overview;
      cameras_.push_back(std::move(c));
    }
  }

  CameraPose PoseAt(const Camera& c) const {
    CameraPose pose = c.pose;
    if (c.follow) {
      pose.position += c.follow->body.position;
      pose.look_at += c.follow->body.position;
    }
    return pose;
  }

  void EnsureRasterizer() {
    if (rasterizer_) return;
    const auto start = Clock::now();
    char error[512] = {0};
    rasterizer_.reset(LoadBackend()(error, sizeof error));
    if (!rasterizer_) throw InputError(std::string("osmesa: cannot create an OpenGL context: ") + error);
    builder_ = std::make_unique<SceneBuilder>(*simulation_, style_, overlays_);
    scene_.width = width_;
    scene_.height = height_;
    LogDebug() << "osmesa: OpenGL context created in " << Seconds(start) << " s";
  }

  void DrawFrame(std::uint64_t tick, bool series, bool snapshot) {
    const auto frame_start = Clock::now();
    const bool first = rasterizer_ == nullptr;
    EnsureRasterizer();
    const std::size_t count = series ? cameras_.size() : 1;
    for (std::size_t i = 0; i < count; ++i) {
      Camera& c = cameras_[i];
      auto t = Clock::now();
      const CameraView view(PoseAt(c), width_, height_, builder_->SceneCenter(), builder_->SceneRadius());
      builder_->BuildWorld(view, history_, scene_);
      builder_->BuildView(view, history_, scene_);
      build_s_ += Seconds(t);
      t = Clock::now();
      const std::uint8_t* pixels;
      try {
        pixels = rasterizer_->Draw(scene_);
      } catch (const std::exception& e) {
        throw InputError(std::string("osmesa: drawing tick ") + std::to_string(tick) + " failed: " + e.what());
      }
      draw_s_ += Seconds(t);
      t = Clock::now();
      if (series) {
        if (!c.created) {
          std::error_code ec;
          fs::create_directories(c.directory, ec);
          if (ec) throw InputError("osmesa: cannot create the folder " + c.directory + ": " + ec.message());
          c.created = true;
        }
        const std::string path = (fs::path(c.directory) / FramesName(prefix_, tick)).string();
        WritePng(path, pixels, width_, height_, compression_);
        c.frames.push_back(path);
      }
      if (snapshot && i == 0) {
        WritePng(snapshot_file_->WorkPath(), pixels, width_, height_, compression_);
        snapshot_written_ = true;
      }
      png_s_ += Seconds(t);
      ++frames_drawn_;
    }
    if (first) {
      first_frame_s_ = Seconds(frame_start);
      first_ = {build_s_, draw_s_, png_s_};
      first_images_ = frames_drawn_;
    }
  }

  void AssembleVideos() {
    bool warned = false;
    for (const auto& c : cameras_) {
      if (c.frames.empty() || !c.video) continue;
      // ffmpeg writes the temporary (same extension, so the same format), renamed at the end.
      const VideoResult r = AssembleVideo(ffmpeg_, c.frames, fps_, c.video->WorkPath());
      const std::string frames_dir = (fs::path(frames_->Path()) / c.name).string();
      if (r.status == VideoResult::Status::kWritten) {
        videos_.push_back(c.video->Path());
      } else if (r.status == VideoResult::Status::kNoFfmpeg) {
        if (!warned) LogWarning() << "ffmpeg not found: frames kept in " << frames_->Path();
        warned = true;
      } else {
        std::error_code ec;
        fs::remove(c.video->WorkPath(), ec);
        LogWarning() << "osmesa: ffmpeg could not write " << c.video->Path() << " (" << r.message
                     << "): frames kept in " << frames_dir;
      }
    }
  }

  sim::Simulation* simulation_ = nullptr;
  int width_ = kDefaultWidth, height_ = kDefaultHeight;
  std::uint64_t period_ = kDefaultPeriod;
  std::string directory_, prefix_, video_, ffmpeg_, snapshot_;
  double fps_ = 10;
  int compression_ = kDefaultCompression;
  std::uint64_t snapshot_tick_ = 0;
  bool snapshot_written_ = false;
  std::optional<sim::FrameRequest> frame_;
  bool active_ = false;
  bool destroyed_ = false;
  Style style_;
  Overlays overlays_;
  std::vector<Camera> cameras_;
  History history_;

  std::unique_ptr<Rasterizer> rasterizer_;
  std::unique_ptr<SceneBuilder> builder_;
  Scene scene_;
  std::vector<std::string> videos_;
  sim::OutputDir* frames_ = nullptr;          // with period > 0
  sim::OutputFile* snapshot_file_ = nullptr;  // with a snapshot

  // Timing, for Describe() and scripts/bench.
  std::uint64_t frames_drawn_ = 0, first_images_ = 0;  // images written (one per camera and frame)
  double build_s_ = 0, draw_s_ = 0, png_s_ = 0;  // s, over the run
  struct {
    double build = 0, draw = 0, png = 0;  // s, the first frame's share of the above
  } first_;
  double first_frame_s_ = 0;  // s, the whole first frame, opening the back end included
};

}  // namespace
}  // namespace swarmanoid::plugins::osmesa

SWARMANOID_REGISTER_VISUALIZATION(
    swarmanoid::plugins::osmesa::OSMesaVisualization,
    {.name = "osmesa",
     .short_description = "Off-screen OpenGL frames (PNG) and video, no display needed",
     .long_description =
         "Renders the arena with Mesa's OSMesa (software OpenGL: no X, no GPU). Children: <camera id "
         "position look_at up fov(vertical, degrees) follow> (several: one sub-folder each; no pose: an "
         "overview of the arena; follow=ROBOT makes position and look_at offsets from that robot), "
         "<overlays ids trails(ticks) rays rab fsm>. No context is created while no frame is due "
         "(period 0).",
     .author = "swarmanoid",
     .parameters = {{"width", "int", "640", "px", "image width"},
                    {"height", "int", "480", "px", "image height"},
                    {"period", "int", "1", "ticks", "a frame every N ticks, and at tick 0 (0: never)"},
                    {"directory", "string", "frames", "", "folder of the frames (relative to the output folder)"},
                    {"prefix", "string", "frame_", "", "frame file names: PREFIX<tick>.png"},
                    {"video", "string", "none", "", "assemble the frames into this video at the end (needs ffmpeg)"},
                    {"fps", "double", "real time", "frames/s", "frame rate of the video"},
                    {"ffmpeg", "string", "ffmpeg", "", "the ffmpeg program, a name looked up on the PATH"},
                    {"compression", "int", "6", "", "PNG compression level, 0 (fastest) to 9 (smallest)"},
                    {"floor_color", "color", "215,215,210", "", "colour of a plain floor"},
                    {"background", "color", "62,66,76", "", "colour around the arena"},
                    {"snapshot", "string", "none", "", "also write the frame of snapshot_tick (first camera) to this file"},
                    {"snapshot_tick", "int", "0", "ticks", "the tick of the snapshot"}}})
