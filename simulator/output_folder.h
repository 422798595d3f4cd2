#pragma once
// The run's output folder (docs/reliability.md): where the outputs an experiment file names go, and how
// they are written. Plugins claim their outputs while they load (ClaimFile, ClaimFolder); the
// simulation opens them once the whole file has loaded and settles them when the run ends.
//
//   confined   a relative path resolves inside the folder; a path that leaves it (absolute and
//              elsewhere, through "..", or through a symbolic link pointing out) is a ConfigError
//              naming the attribute, unless the command line allows outputs anywhere
//              (RunOptions::output_anywhere, `--allow-output-anywhere`)
//   checked    before anything is opened: no output may be a file the run reads (the experiment
//              file, a plugin library, any file an attribute names: scripts, images), and no two
//              outputs may share a path
//   atomic     a file is written to a temporary beside it (".tmp-PID-NAME") and a folder of
//              frames to a temporary folder; when the run finishes they replace NAME. A run that
//              fails or is interrupted leaves NAME as it was and keeps what it wrote, in whole
//              lines, as NAME.partial; a run that dies (a signal, a crash) leaves NAME as it was.
//              An existing special file (/dev/null, a FIFO) is written in place.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/configuration/config_node.h"

namespace swarmanoid::sim {

// An output the command line names cannot be written (it is an input, another output's path,
// or its folder is missing): nothing may be written there, not even a failed result.
class CommandLineOutputError : public InputError {
 public:
  using InputError::InputError;
  ~CommandLineOutputError() override;
};

// An output the command line names ("--result", path). `for_element`: an element of the file
// writes it (`swarmanoid render --out` hands its image to <osmesa snapshot>), wherever it is;
// otherwise no element may write that path.
struct CommandLineOutput {
  std::string option, path;
  bool for_element = false;
};

// How a run ended, for settling its outputs.
enum class RunEnd { kFinished, kFailed, kInterrupted };

// One output file. Bytes written before the file is open (while loading) wait in memory.
class OutputFile {
 public:
  // Where the file ends up (absolute).
  const std::string& Path() const { return path_; }
  // Where it is being written now: the temporary (valid once the folder is open), or Path()
  // for a special file. For writers that open files themselves (PNG, ffmpeg).
  const std::string& WorkPath() const { return work_; }
  // Appends bytes; an InputError naming Path() when the disk refuses them.
  void Write(std::string_view bytes);
  // Bytes written so far.
  std::uint64_t Size() const { return size_; }
  // The writer gave up on this file (a write failed): it is removed instead of kept.
  void MarkBroken() { broken_ = true; }

 private:
  friend class OutputFolder;
  void Open();
  void Close(bool report);
  [[noreturn]] void ThrowWriteError(int error);

  std::string path_, work_;
  bool special_ = false;      // written in place
  bool stream_ = false;       // Write() is used: the folder opens a FILE*
  bool broken_ = false;
  std::FILE* file_ = nullptr;
  std::string pending_;       // written before Open
  std::uint64_t size_ = 0;
};

// One folder of outputs (frames), written into a temporary folder and swapped in at the end.
class OutputDir {
 public:
  const std::string& Path() const { return path_; }
  // The folder to write into now (valid once the output folder is open).
  const std::string& WorkPath() const { return work_; }

 private:
  friend class OutputFolder;
  std::string path_, work_;
};

class OutputFolder {
 public:
  OutputFolder();
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // `dir`: the folder ("" = the current folder); `anywhere`: outputs may leave it.
  // `command_line`: outputs the command line names, checked like the file's own when the
  // folder opens (see CheckCommandLineOutput).
  void Configure(const std::string& dir, bool anywhere, std::vector<CommandLineOutput> command_line = {});
  const std::string& Dir() const { return dir_; }  // absolute
  bool Anywhere() const { return anywhere_; }

  // Claims the file named by `attribute` of `node` (or `path`, derived from it). A path that
  // leaves the folder is a ConfigError now; the file is opened by Open. `stream`: the caller
  // writes through OutputFile::Write; otherwise it writes WorkPath() itself.
  OutputFile& ClaimFile(const ConfigNode& node, std::string_view attribute, bool stream = true);
  OutputFile& ClaimFile(const ConfigNode& node, std::string_view attribute, const std::string& path,
                        bool stream = true);
  OutputDir& ClaimFolder(const ConfigNode& node, std::string_view attribute, const std::string& path);
  // A file the run reads that no attribute names (outputs may not replace it).
  void NoteInput(const std::string& path);

  // After the whole file has loaded: checks every claim against the inputs (`document`'s file,
  // `libraries`, every file an attribute names) and the others, then creates the folders and
  // opens the temporaries. ConfigError naming the claim's element and attribute.
  void Open(const ConfigDocument& document, const std::vector<std::string>& libraries);
  bool IsOpen() const { return open_; }

  // An output named on the command line (--result): InputError naming `option` when it is an
  // input, another output, or cannot be written (its folder missing or read-only). Open calls
  // it for the ones it is given; it may be called after Open too.
  void CheckCommandLineOutput(const std::string& option, const std::string& path) const;

  // Ends the run's outputs: closes them and moves each where `end` says (see above). The first
  // failure is thrown once everything is settled. Without a call, the destructor settles them
  // as failed.
  void Settle(RunEnd end);
  // What was written, as the summary lists it: final paths (or NAME.partial), in claim order.
  std::vector<std::string> Written() const { return written_; }

 private:
  struct Claim;
  Claim& AddClaim(const ConfigNode& node, std::string_view attribute, const std::string& path, bool folder);
  [[noreturn]] void FailAt(const Claim& claim, const std::string& message) const;

  std::string dir_;
  bool anywhere_ = false;
  std::vector<CommandLineOutput> command_line_;
  bool open_ = false;
  bool settled_ = false;
  std::vector<std::unique_ptr<Claim>> claims_;
  std::vector<std::string> inputs_;  // NoteInput
  struct FileId {
    std::uint64_t device, inode;
    std::string path;
    bool operator==(const FileId& o) const { return device == o.device && inode == o.inode; }
  };
  std::vector<FileId> input_ids_;  // gathered by Open
  std::vector<std::string> written_;
};

}  // namespace swarmanoid::sim
