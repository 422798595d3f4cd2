#pragma once
// Recordings of a run (`swarmanoid run --record FILE`), replayed by `swarmanoid view FILE`.
//
// The file holds the frames the viewer streams (simulator/webview/frames.h), in chunks that
// each start with a keyframe, compressed with zstd, and an index of the chunks at the end, so
// that a replay seeks by decompressing one chunk. All numbers little-endian:
//
//   header   "SWREC\0\0\0", u32 version (kRecordingVersion), u32 entities, u32 scene bytes,
//            the scene (JSON, as the viewer's scene message)
//   chunks   "CHNK", u64 first tick, u32 frames, u32 compressed bytes, u32 raw bytes, then the
//            zstd frame of: per frame, u32 bytes and the frame message
//   index    "INDX", u32 chunks, per chunk u64 first tick, u64 last tick, u64 offset
//   trailer  u64 offset of the index, "SWRECEND"
//
// A recording is untrusted input (it may come from anyone): every size is checked against the
// file's and against fixed limits before anything is allocated, and a fault is an InputError
// naming the file and what is wrong.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "simulator/webview/frames.h"

namespace swarmanoid::webview {

inline constexpr std::uint32_t kRecordingVersion = 1;
inline constexpr std::uint32_t kTicksPerChunk = 50;
inline constexpr std::uint32_t kMaxRecordedEntities = 10'000'000;
inline constexpr std::uint32_t kMaxSceneBytes = 256u << 20;
inline constexpr std::uint32_t kMaxChunkBytes = 1u << 30;

// Writes a recording to `path` (the caller chose and checked it): frames go to a temporary
// beside it, which Finish moves to `path` (or to PATH.partial when the run did not finish).
// Encoding, compressing and writing happen on a thread of the writer's own: Add only queues
// the snapshot (it waits only when kMaxQueuedSnapshots are already waiting: a recording holds
// every tick, so a disk slower than the run slows the run rather than filling the memory).
// A write that failed is an InputError from the next Add or from Finish.
inline constexpr std::size_t kMaxQueuedSnapshots = 256;

class RecordingWriter {
 public:
  RecordingWriter(const std::string& path, const std::string& scene_json, std::size_t entities);
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;
  // `looks` holds every look the snapshot uses; the writer keeps it until the frame is written.
  void Add(std::shared_ptr<const Snapshot> snapshot, std::shared_ptr<const LookTable> looks);
  // The same with a table that outlives the writer.
  void Add(Snapshot snapshot, const LookTable& looks) {
    Add(std::make_shared<Snapshot>(std::move(snapshot)), std::shared_ptr<const LookTable>(std::shared_ptr<const LookTable>(), &looks));
  }
  // Writes what is queued, the index, and moves the file into place. Returns the path written.
  std::string Finish(bool complete);
  // Bytes written so far (after Finish: the file's size).
  std::uint64_t Bytes() const { return offset_; }

 private:
  void Work();
  void Encode(const Snapshot& snapshot, const LookTable& looks);
  void FlushChunk();
  void Write(const void* data, std::size_t size);
  void Stop();

  std::string path_, work_;
  std::FILE* file_ = nullptr;
  std::atomic<std::uint64_t> offset_{0};
  // The writer thread's.
  ClientView view_;
  std::string raw_, packed_, frame_;
  std::uint32_t frames_ = 0;
  std::uint64_t first_tick_ = 0, last_tick_ = 0;
  struct Entry {
    std::uint64_t first, last, offset;
  };
  std::vector<Entry> index_;
  // Between the two threads.
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<std::shared_ptr<const Snapshot>, std::shared_ptr<const LookTable>>> queue_;
  bool stopping_ = false;
  std::string failure_;
  std::thread thread_;
  bool finished_ = false;
};

// Reads a recording: its scene, its index, and the state at any recorded tick.
class RecordingReader {
 public:
  // InputError naming the file: not a recording, another version, truncated, sizes that do
  // not fit the file.
  explicit RecordingReader(const std::string& path);
  ~RecordingReader();
  const std::string& SceneJson() const { return scene_; }
  std::size_t Entities() const { return entities_; }
  std::uint64_t FirstTick() const;
  std::uint64_t LastTick() const;
  // The poses of every entity at `tick` (the last recorded tick at or before it), and every
  // look they use defined in `looks`. InputError on a damaged chunk.
  Snapshot At(std::uint64_t tick, LookTable& looks);

 private:
  struct Chunk {
    std::uint64_t first, last, offset;
  };
  std::vector<std::string> ReadChunk(const Chunk& chunk);
  [[noreturn]] void Fail(const std::string& what) const;

  std::string path_;
  std::FILE* file_ = nullptr;
  std::uint64_t size_ = 0;
  std::string scene_;
  std::size_t entities_ = 0;
  std::vector<Chunk> chunks_;
  // The chunk decoded last, kept for stepping through it.
  std::size_t cached_ = SIZE_MAX;
  std::vector<std::string> cached_frames_;
};

}  // namespace swarmanoid::webview
