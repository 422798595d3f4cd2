#include "simulator/webview/recording.h"

#include <unistd.h>
#include <zstd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "common/utility/errors.h"

namespace swarmanoid::webview {
namespace {

constexpr char kMagic[8] = {'S', 'W', 'R', 'E', 'C', 0, 0, 0};
constexpr char kEnd[8] = {'S', 'W', 'R', 'E', 'C', 'E', 'N', 'D'};
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 4;
constexpr std::size_t kChunkHeaderBytes = 4 + 8 + 4 + 4 + 4;
constexpr std::size_t kTrailerBytes = 8 + 8;
// zstd's fastest level: the frames of a tick differ little from the last one's, so it packs them
// nearly as well as level 3 (5-6 kB a tick for 1,000 moving foot-bots) for half the time.
constexpr int kZstdLevel = 1;

template <typename T>
void Put(std::string& out, T value) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  out.append(b, sizeof(T));
}
template <typename T>
T Get(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

}  // namespace

RecordingWriter::RecordingWriter(const std::string& path, const std::string& scene_json, std::size_t entities)
    : path_(path) {
  const std::filesystem::path p(path);
  work_ = (p.parent_path() / (".tmp-" + std::to_string(::getpid()) + "-" + p.filename().string())).string();
  file_ = std::fopen(work_.c_str(), "wb");
  if (!file_) throw InputError("--record " + path + ": cannot write " + work_ + ": " + std::strerror(errno));
  std::string header(kMagic, 8);
  Put<std::uint32_t>(header, kRecordingVersion);
  Put<std::uint32_t>(header, static_cast<std::uint32_t>(entities));
  Put<std::uint32_t>(header, static_cast<std::uint32_t>(scene_json.size()));
  header += scene_json;
  Write(header.data(), header.size());
  thread_ = std::thread([this] { Work(); });
}

RecordingWriter::~RecordingWriter() {
  if (!finished_) {
    try {
      Finish(false);
    } catch (...) {
    }
  }
  Stop();
  if (file_) std::fclose(file_);
}

void RecordingWriter::Write(const void* data, std::size_t size) {
  if (std::fwrite(data, 1, size, file_) != size)
    throw InputError("--record " + path_ + ": write failed: " + std::strerror(errno));
  offset_ += size;
}

void RecordingWriter::Add(std::shared_ptr<const Snapshot> snapshot, std::shared_ptr<const LookTable> looks) {
  std::unique_lock lock(mutex_);
  if (!failure_.empty()) throw InputError(failure_);
  if (finished_) throw LogicError("RecordingWriter::Add after Finish");
  changed_.wait(lock, [&] { return queue_.size() < kMaxQueuedSnapshots || !failure_.empty(); });
  if (!failure_.empty()) throw InputError(failure_);
  queue_.emplace_back(std::move(snapshot), std::move(looks));
  lock.unlock();
  changed_.notify_all();
}

void RecordingWriter::Work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !queue_.empty() || stopping_; });
    if (queue_.empty()) return;
    auto [snapshot, looks] = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    changed_.notify_all();
    std::string failure;
    try {
      Encode(*snapshot, *looks);
    } catch (const std::exception& e) {
      failure = e.what();
    }
    snapshot.reset();
    looks.reset();
    lock.lock();
    if (!failure.empty()) {
      failure_ = failure;
      queue_.clear();
      changed_.notify_all();
      return;
    }
  }
}

void RecordingWriter::Stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void RecordingWriter::Encode(const Snapshot& snapshot, const LookTable& looks) {
  if (frames_ == 0) first_tick_ = snapshot.tick;
  frame_.clear();
  EncodeFrame(snapshot, looks, view_, frames_ == 0, frame_);
  Put<std::uint32_t>(raw_, static_cast<std::uint32_t>(frame_.size()));
  raw_ += frame_;
  last_tick_ = snapshot.tick;
  if (++frames_ >= kTicksPerChunk) FlushChunk();
}

void RecordingWriter::FlushChunk() {
  if (frames_ == 0) return;
  packed_.resize(ZSTD_compressBound(raw_.size()));
  const std::size_t size = ZSTD_compress(packed_.data(), packed_.size(), raw_.data(), raw_.size(), kZstdLevel);
  if (ZSTD_isError(size)) throw InputError(std::string("--record: zstd: ") + ZSTD_getErrorName(size));
  index_.push_back({first_tick_, last_tick_, offset_});
  std::string header("CHNK");
  Put<std::uint64_t>(header, first_tick_);
  Put<std::uint32_t>(header, frames_);
  Put<std::uint32_t>(header, static_cast<std::uint32_t>(size));
  Put<std::uint32_t>(header, static_cast<std::uint32_t>(raw_.size()));
  Write(header.data(), header.size());
  Write(packed_.data(), size);
  raw_.clear();
  frames_ = 0;
  // The next chunk starts with a keyframe, bringing every look it uses.
  view_.Clear();
}

std::string RecordingWriter::Finish(bool complete) {
  if (finished_) return path_;
  // What is queued is written first, by the writer's thread, which then ends.
  Stop();
  {
    std::lock_guard lock(mutex_);
    finished_ = true;
  }
  if (!failure_.empty()) {
    std::fclose(file_);
    file_ = nullptr;
    std::error_code ec;
    std::filesystem::remove(work_, ec);
    throw InputError(failure_);
  }
  FlushChunk();
  const std::uint64_t index_offset = offset_;
  std::string index("INDX");
  Put<std::uint32_t>(index, static_cast<std::uint32_t>(index_.size()));
  for (const auto& e : index_) {
    Put(index, e.first);
    Put(index, e.last);
    Put(index, e.offset);
  }
  Put(index, index_offset);
  index.append(kEnd, 8);
  Write(index.data(), index.size());
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!closed) throw InputError("--record " + path_ + ": write failed: " + std::strerror(errno));
  const std::string target = complete ? path_ : path_ + ".partial";
  std::error_code ec;
  std::filesystem::rename(work_, target, ec);
  if (ec) throw InputError("--record " + path_ + ": cannot move the recording into place: " + ec.message());
  return target;
}

RecordingReader::RecordingReader(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) throw InputError(path + ": cannot open the recording: " + std::strerror(errno));
  std::error_code ec;
  size_ = std::filesystem::file_size(path, ec);
  if (ec) Fail("cannot read its size");
  char header[kHeaderBytes];
  if (size_ < kHeaderBytes || std::fread(header, 1, kHeaderBytes, file_) != kHeaderBytes)
    Fail("too short to be a recording (" + std::to_string(size_) + " bytes)");
  if (std::memcmp(header, kMagic, 8) != 0) Fail("not a swarmanoid recording (it does not start with SWREC)");
  const auto version = Get<std::uint32_t>(header + 8);
  if (version != kRecordingVersion)
    Fail("a recording of version " + std::to_string(version) + "; this build reads version " +
         std::to_string(kRecordingVersion) + (version > kRecordingVersion ? " (it was made by a newer build)" : ""));
  const auto entities = Get<std::uint32_t>(header + 12);
  const auto scene_bytes = Get<std::uint32_t>(header + 16);
  if (entities > kMaxRecordedEntities) Fail("it claims " + std::to_string(entities) + " entities (at most " + std::to_string(kMaxRecordedEntities) + ")");
  if (scene_bytes > kMaxSceneBytes || scene_bytes > size_ - kHeaderBytes)
    Fail("its scene claims " + std::to_string(scene_bytes) + " bytes; the file has " + std::to_string(size_));
  entities_ = entities;
  scene_.resize(scene_bytes);
  if (std::fread(scene_.data(), 1, scene_bytes, file_) != scene_bytes) Fail("truncated in its scene");
  // The scene lists every entity: a count that does not match it is refused before any pose is
  // allocated for it.
  std::size_t listed = 0;
  for (auto at = scene_.find("{\"id\":\""); at != std::string::npos; at = scene_.find("{\"id\":\"", at + 1)) ++listed;
  if (listed != entities)
    Fail("it claims " + std::to_string(entities) + " entities; its scene lists " + std::to_string(listed));
  // The trailer, then the index it points to.
  const std::uint64_t body = kHeaderBytes + scene_bytes;
  char trailer[kTrailerBytes];
  if (size_ < body + kTrailerBytes + 8 || std::fseek(file_, static_cast<long>(size_ - kTrailerBytes), SEEK_SET) != 0 ||
      std::fread(trailer, 1, kTrailerBytes, file_) != kTrailerBytes || std::memcmp(trailer + 8, kEnd, 8) != 0)
    Fail("truncated: it ends without its index (was the run that wrote it stopped before it finished?)");
  const auto index_offset = Get<std::uint64_t>(trailer);
  if (index_offset < body || index_offset > size_ - kTrailerBytes - 8) Fail("its index lies outside the file");
  char index_header[8];
  if (std::fseek(file_, static_cast<long>(index_offset), SEEK_SET) != 0 || std::fread(index_header, 1, 8, file_) != 8 ||
      std::memcmp(index_header, "INDX", 4) != 0)
    Fail("its index is damaged");
  const auto chunks = Get<std::uint32_t>(index_header + 4);
  if (chunks == 0) Fail("it holds no frames");
  if (static_cast<std::uint64_t>(chunks) * 24 != size_ - kTrailerBytes - index_offset - 8)
    Fail("its index claims " + std::to_string(chunks) + " chunks, which does not fit its size");
  std::string entries(static_cast<std::size_t>(chunks) * 24, '\0');
  if (std::fread(entries.data(), 1, entries.size(), file_) != entries.size()) Fail("truncated in its index");
  std::uint64_t previous_end = body;
  for (std::uint32_t i = 0; i < chunks; ++i) {
    const char* e = entries.data() + i * 24;
    Chunk c{Get<std::uint64_t>(e), Get<std::uint64_t>(e + 8), Get<std::uint64_t>(e + 16)};
    if (c.offset < previous_end || c.offset + kChunkHeaderBytes > index_offset || c.last < c.first ||
        (!chunks_.empty() && c.first <= chunks_.back().last))
      Fail("its index entry " + std::to_string(i) + " is damaged");
    previous_end = c.offset + kChunkHeaderBytes;
    chunks_.push_back(c);
  }
}

RecordingReader::~RecordingReader() {
  if (file_) std::fclose(file_);
}

void RecordingReader::Fail(const std::string& what) const { throw InputError(path_ + ": " + what); }

std::uint64_t RecordingReader::FirstTick() const { return chunks_.front().first; }
std::uint64_t RecordingReader::LastTick() const { return chunks_.back().last; }

std::vector<std::string> RecordingReader::ReadChunk(const Chunk& chunk) {
  char h[kChunkHeaderBytes];
  if (std::fseek(file_, static_cast<long>(chunk.offset), SEEK_SET) != 0 || std::fread(h, 1, kChunkHeaderBytes, file_) != kChunkHeaderBytes ||
      std::memcmp(h, "CHNK", 4) != 0)
    Fail("the chunk at byte " + std::to_string(chunk.offset) + " is damaged");
  const auto frames = Get<std::uint32_t>(h + 12);
  const auto packed_bytes = Get<std::uint32_t>(h + 16);
  const auto raw_bytes = Get<std::uint32_t>(h + 20);
  if (packed_bytes > size_ - chunk.offset - kChunkHeaderBytes || raw_bytes > kMaxChunkBytes || frames == 0 ||
      frames > raw_bytes / 4)
    Fail("the chunk at byte " + std::to_string(chunk.offset) + " has sizes that do not fit");
  std::string packed(packed_bytes, '\0');
  if (std::fread(packed.data(), 1, packed_bytes, file_) != packed_bytes) Fail("truncated in a chunk");
  const auto content = ZSTD_getFrameContentSize(packed.data(), packed.size());
  if (content != raw_bytes) Fail("the chunk at byte " + std::to_string(chunk.offset) + " is damaged (zstd)");
  std::string raw(raw_bytes, '\0');
  const std::size_t got = ZSTD_decompress(raw.data(), raw.size(), packed.data(), packed.size());
  if (ZSTD_isError(got) || got != raw_bytes)
    Fail("the chunk at byte " + std::to_string(chunk.offset) + " does not decompress" +
         (ZSTD_isError(got) ? std::string(": ") + ZSTD_getErrorName(got) : std::string()));
  std::vector<std::string> out;
  std::size_t at = 0;
  for (std::uint32_t i = 0; i < frames; ++i) {
    if (raw.size() - at < 4) Fail("a chunk ends early");
    const auto n = Get<std::uint32_t>(raw.data() + at);
    at += 4;
    if (n > raw.size() - at) Fail("a chunk ends early");
    out.emplace_back(raw.substr(at, n));
    at += n;
  }
  return out;
}

Snapshot RecordingReader::At(std::uint64_t tick, LookTable& looks) {
  std::size_t c = 0;
  while (c + 1 < chunks_.size() && chunks_[c + 1].first <= tick) ++c;
  if (cached_ != c) {
    cached_frames_ = ReadChunk(chunks_[c]);
    cached_ = c;
  }
  Snapshot s;
  s.poses.assign(entities_, EntityPose{});
  bool first = true;
  for (const auto& bytes : cached_frames_) {
    DecodedFrame f;
    try {
      f = DecodeFrame(bytes, entities_);
    } catch (const InputError& e) {
      Fail(std::string("a frame is damaged: ") + e.what());
    }
    if (first && !f.key) Fail("a chunk does not start with a keyframe");
    if (!first && f.tick > tick) break;
    first = false;
    for (auto& [id, look] : f.looks) looks.Define(id, std::move(look));
    for (const auto& [index, pose] : f.entities) {
      if (!looks.Has(pose.look)) Fail("a frame uses look " + std::to_string(pose.look) + ", which it never defined");
      s.poses[index] = pose;
    }
    s.tick = f.tick;
  }
  return s;
}

}  // namespace swarmanoid::webview
