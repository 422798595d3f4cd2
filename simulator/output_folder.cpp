#include "simulator/output_folder.h"

#include <sys/stat.h>
#include <unistd.h>

#include <tinyxml2.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <functional>

namespace swarmanoid::sim {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kBufferSize = 1 << 16;  // bytes of stdio buffer per output file
constexpr const char* kTemporaryPrefix = ".tmp-";
constexpr const char* kPartialSuffix = ".partial";

// The path with symbolic links resolved as far as it exists (the rest as written).
fs::path RealPath(const fs::path& p) {
  std::error_code ec;
  fs::path real = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : real;
}

// Whether `p` lies strictly inside `folder` (both normalised, absolute).
bool Inside(const fs::path& p, const fs::path& folder) {
  auto a = p.begin(), b = folder.begin();
  for (; b != folder.end(); ++a, ++b) {
    if (b->empty()) continue;  // a trailing separator
    if (a == p.end() || *a != *b) return false;
  }
  return a != p.end() && !a->empty();
}

std::string Temporary(const fs::path& final_path) {
  return (final_path.parent_path() / (kTemporaryPrefix + std::to_string(getpid()) + "-" + final_path.filename().string()))
      .string();
}

// Temporaries of processes that are gone (a crash, kill -9) in `folder` for the output `name`.
void RemoveStaleTemporaries(const fs::path& folder, const std::string& name) {
  std::error_code ec;
  const std::string prefix = kTemporaryPrefix;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string n = entry.path().filename().string();
    if (n.rfind(prefix, 0) != 0) continue;
    const std::size_t dash = n.find('-', prefix.size());
    if (dash == std::string::npos || n.substr(dash + 1) != name) continue;
    const std::string digits = n.substr(prefix.size(), dash - prefix.size());
    if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    const long pid = std::stol(digits);
    if (pid == getpid() || (kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)) fs::remove_all(entry.path(), ec);
  }
}

// Moves every entry of `from` into `to` (created if missing), replacing files of the same
// name one by one and merging sub-folders; `from` is removed. Files of `to` that `from` does
// not have are left alone.
void MergeInto(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const auto& entry : fs::directory_iterator(from)) {
    const fs::path target = to / entry.path().filename();
    std::error_code ec;
    if (entry.is_directory() && fs::is_directory(target, ec)) {
      MergeInto(entry.path(), target);
    } else {
      if (fs::is_directory(target, ec)) fs::remove_all(target);
      fs::rename(entry.path(), target);
    }
  }
  fs::remove(from);
}

}  // namespace

CommandLineOutputError::~CommandLineOutputError() = default;

// --- OutputFile --------------------------------------------------------------------------------

void OutputFile::Write(std::string_view bytes) {
  if (bytes.empty()) return;
  if (broken_) return;  // the failure was reported when it happened
  size_ += bytes.size();
  if (!file_) {
    pending_.append(bytes);
    return;
  }
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) ThrowWriteError(errno);
}

void OutputFile::ThrowWriteError(int error) {
  broken_ = true;
  throw InputError("cannot write to " + path_ + ": " + std::strerror(error ? error : EIO));
}

void OutputFile::Open() {
  if (!stream_) return;
  file_ = std::fopen(work_.c_str(), special_ ? "wb" : "wbx");
  if (!file_) throw InputError(std::strerror(errno));
  std::setvbuf(file_, nullptr, _IOFBF, kBufferSize);
  if (!pending_.empty()) {
    const std::string bytes = std::move(pending_);
    pending_.clear();
    size_ -= bytes.size();
    Write(bytes);
  }
}

void OutputFile::Close(bool report) {
  if (!file_) return;
  std::FILE* f = file_;
  file_ = nullptr;
  const bool failed_before = std::ferror(f) != 0;
  errno = 0;
  const bool closed = std::fclose(f) == 0;
  if ((failed_before || !closed) && !broken_) {
    const int error = errno;
    broken_ = true;
    if (report) ThrowWriteError(error);
  }
}

// --- OutputFolder ------------------------------------------------------------------------------

struct OutputFolder::Claim {
  std::string file, element, attribute;  // where the file names it
  int line = 0;
  const tinyxml2::XMLElement* node = nullptr;
  std::string written;  // as the attribute says
  fs::path path;        // absolute, symbolic links resolved
  bool folder = false;
  std::unique_ptr<OutputFile> output;
  std::unique_ptr<OutputDir> dir;
  bool opened = false;
  bool command_line = false;  // the path is one the command line named
};

OutputFolder::OutputFolder() { Configure("", false); }

OutputFolder::~OutputFolder() {
  if (open_ && !settled_) {
    try {
      Settle(RunEnd::kFailed);
    } catch (...) {
    }
  }
}

void OutputFolder::Configure(const std::string& dir, bool anywhere,
                             std::vector<CommandLineOutput> command_line) {
  std::error_code ec;
  const fs::path base = dir.empty() ? fs::current_path(ec) : fs::absolute(dir, ec);
  dir_ = RealPath(base).string();
  anywhere_ = anywhere;
  command_line_ = std::move(command_line);
}

void OutputFolder::FailAt(const Claim& claim, const std::string& message) const {
  throw ConfigError(claim.file, claim.line, claim.element, claim.attribute, message);
}

OutputFolder::Claim& OutputFolder::AddClaim(const ConfigNode& node, std::string_view attribute,
                                           const std::string& written, bool folder) {
  if (open_) throw LogicError("an output was claimed after the outputs were opened");
  auto claim = std::make_unique<Claim>();
  claim->file = node.File();
  claim->line = node.Line();
  claim->element = node.Name();
  claim->attribute = std::string(attribute);
  claim->node = node.Element();
  claim->written = written;
  claim->folder = folder;
  Claim& c = *claim;
  if (written.empty()) FailAt(c, std::string("expected a ") + (folder ? "folder" : "file") + " name, found \"\"");

  const fs::path folder_path(dir_);
  const fs::path given(written);
  const fs::path lexical = (given.is_absolute() ? given : folder_path / given).lexically_normal();
  if (!folder && (lexical.filename().empty() || lexical.filename() == "." || lexical.filename() == ".."))
    FailAt(c, "expected a file name, found \"" + written + "\" (a folder)");
  c.path = RealPath(lexical);
  const bool inside = Inside(c.path, folder_path);
  for (const auto& o : command_line_) {
    std::error_code ignored;
    if (o.for_element && RealPath(fs::absolute(o.path, ignored)) == c.path) c.command_line = true;
  }
  if (!inside && !anywhere_ && !c.command_line) {
    std::string why;
    if (Inside(lexical, folder_path))
      why = "it goes through a symbolic link to " + c.path.string();
    else if (lexical == folder_path)
      why = "it is the output folder itself";
    else if (given.is_absolute())
      why = "it is an absolute path elsewhere";
    else
      why = "it climbs out with \"..\"";
    FailAt(c, "the output \"" + written + "\" leaves the output folder " + dir_ + " (" + why +
                  "); outputs named in an experiment file stay inside it: give a path relative to it, or run with "
                  "--allow-output-anywhere");
  }
  if (c.path == folder_path) FailAt(c, "the output \"" + written + "\" is the output folder itself");

  std::error_code ec;
  const fs::file_status status = fs::status(c.path, ec);
  if (folder) {
    if (fs::exists(status) && !fs::is_directory(status))
      FailAt(c, "cannot write frames into \"" + written + "\": it is a file, not a folder");
  } else if (fs::is_directory(status)) {
    FailAt(c, "cannot write \"" + written + "\": it is a folder");
  }
  // Outside the folder nothing is created: the folder it goes in must be there.
  if (!inside) {
    const fs::path parent = c.path.parent_path();
    if (!fs::is_directory(parent, ec))
      FailAt(c, "cannot write \"" + written + "\": the folder " + parent.string() + " does not exist");
    if (access(parent.c_str(), W_OK) != 0 && !(fs::exists(status) && !fs::is_regular_file(status) && !folder))
      FailAt(c, "cannot write \"" + written + "\": the folder " + parent.string() + " is not writable (" +
                    std::strerror(errno) + ")");
  }
  claims_.push_back(std::move(claim));
  return c;
}

OutputFile& OutputFolder::ClaimFile(const ConfigNode& node, std::string_view attribute, bool stream) {
  return ClaimFile(node, attribute, node.GetText(attribute), stream);
}

OutputFile& OutputFolder::ClaimFile(const ConfigNode& node, std::string_view attribute, const std::string& path,
                                    bool stream) {
  Claim& c = AddClaim(node, attribute, path, false);
  c.output = std::make_unique<OutputFile>();
  c.output->path_ = c.path.string();
  c.output->stream_ = stream;
  std::error_code ec;
  const fs::file_status status = fs::status(c.path, ec);
  c.output->special_ = fs::exists(status) && !fs::is_regular_file(status);
  c.output->work_ = c.output->special_ ? c.path.string() : Temporary(c.path);
  return *c.output;
}

OutputDir& OutputFolder::ClaimFolder(const ConfigNode& node, std::string_view attribute, const std::string& path) {
  Claim& c = AddClaim(node, attribute, path, true);
  c.dir = std::make_unique<OutputDir>();
  c.dir->path_ = c.path.string();
  c.dir->work_ = Temporary(c.path);
  return *c.dir;
}

void OutputFolder::NoteInput(const std::string& path) { inputs_.push_back(path); }

void OutputFolder::Open(const ConfigDocument& document, const std::vector<std::string>& libraries) {
  if (open_) throw LogicError("OutputFolder::Open called twice");
  open_ = true;
  settled_ = claims_.empty();

  // The files the run reads: every file an attribute names (from the working folder, the
  // experiment file's folder or the output folder), besides the file itself and its libraries.
  input_ids_.clear();
  auto add_input = [&](const fs::path& p, const std::string& what) {
    struct stat s {};
    if (::stat(p.c_str(), &s) != 0 || !S_ISREG(s.st_mode)) return false;
    FileId id{static_cast<std::uint64_t>(s.st_dev), static_cast<std::uint64_t>(s.st_ino), what};
    if (std::find(input_ids_.begin(), input_ids_.end(), id) == input_ids_.end()) input_ids_.push_back(id);
    return true;
  };
  const std::string experiment = document.FileName();
  add_input(experiment, "the experiment file " + experiment);
  for (const auto& l : libraries) add_input(l, "the library " + l);
  for (const auto& i : inputs_) add_input(i, i + ", which the run reads");
  const fs::path xml_dir = fs::path(experiment).parent_path();
  std::function<void(const tinyxml2::XMLElement*)> walk = [&](const tinyxml2::XMLElement* e) {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const std::string value = a->Value();
      if (value.empty() || value.size() > 4096) continue;
      const bool claimed = std::any_of(claims_.begin(), claims_.end(), [&](const auto& c) {
        return c->node == e && c->attribute == a->Name();
      });
      if (claimed) continue;
      const std::string what = "named by <" + std::string(e->Name()) + "> attribute '" + a->Name() + "' on line " +
                               std::to_string(e->GetLineNum());
      const fs::path v(value);
      if (!add_input(v, what) && v.is_relative()) {
        if (!add_input(xml_dir / v, what)) add_input(fs::path(dir_) / v, what);
      }
    }
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) walk(c);
  };
  if (const ConfigNode root = document.Root(); root.Valid()) walk(root.Element());
  for (const auto& o : command_line_) CheckCommandLineOutput(o.option, o.path);
  if (claims_.empty()) return;

  for (std::size_t i = 0; i < claims_.size(); ++i) {
    const Claim& c = *claims_[i];
    struct stat s {};
    if (::stat(c.path.c_str(), &s) == 0) {
      const FileId id{static_cast<std::uint64_t>(s.st_dev), static_cast<std::uint64_t>(s.st_ino), ""};
      auto it = std::find(input_ids_.begin(), input_ids_.end(), id);
      if (it != input_ids_.end())
        FailAt(c, "the output \"" + c.written + "\" is " + it->path + ": an output may not replace a file the run reads");
    }
    // Two outputs on one path. (A file may lie in a folder of frames: frames are moved in one
    // by one, next to what is there.)
    for (std::size_t j = 0; j < i; ++j) {
      const Claim& o = *claims_[j];
      const std::string there = "<" + o.element + "> attribute '" + o.attribute + "' on line " + std::to_string(o.line);
      // (Several outputs thrown away into /dev/null are no harm.)
      const bool device = !c.folder && c.output->special_ && fs::is_character_file(c.path);
      if (c.path == o.path && !device)
        FailAt(c, "the output \"" + c.written + "\" is also written by " + there + ": two outputs may not share a path");
    }
    // An input inside a folder of frames would be replaced by a frame of the same name.
    if (c.folder)
      for (const auto& l : libraries)
        if (Inside(RealPath(l), c.path)) FailAt(c, "the folder \"" + c.written + "\" holds the library " + l);
  }

  // Folders, then the temporaries. Any failure leaves nothing behind.
  try {
    for (auto& claim : claims_) {
      Claim& c = *claim;
      const fs::path parent = c.path.parent_path();
      std::error_code ec;
      if (Inside(c.path, fs::path(dir_))) {
        fs::create_directories(parent, ec);
        if (ec) FailAt(c, "cannot create the folder " + parent.string() + ": " + ec.message());
      }
      RemoveStaleTemporaries(parent, c.path.filename().string());
      if (c.folder) {
        fs::create_directories(c.dir->work_, ec);
        if (ec) FailAt(c, "cannot create the folder " + c.dir->work_ + ": " + ec.message());
      } else {
        try {
          c.output->Open();
        } catch (const InputError& e) {
          FailAt(c, "cannot write \"" + c.written + "\": " + e.what());
        }
      }
      c.opened = true;
    }
  } catch (...) {
    for (auto& claim : claims_) {
      Claim& c = *claim;
      if (!c.opened) continue;
      std::error_code ec;
      if (c.folder) {
        fs::remove_all(c.dir->work_, ec);
      } else {
        c.output->Close(false);
        if (!c.output->special_) fs::remove(c.output->work_, ec);
      }
    }
    settled_ = true;
    throw;
  }
}

void OutputFolder::CheckCommandLineOutput(const std::string& option, const std::string& path) const {
  const std::string prefix = option + " " + path + ": ";
  std::error_code ec;
  const fs::path real = RealPath(fs::absolute(path, ec));
  if (fs::is_directory(real, ec)) throw CommandLineOutputError(prefix + "it is a folder");
  const fs::path parent = real.parent_path();
  if (!fs::is_directory(parent, ec)) throw CommandLineOutputError(prefix + "the folder " + parent.string() + " does not exist");
  if (access(parent.c_str(), W_OK) != 0)
    throw CommandLineOutputError(prefix + "the folder " + parent.string() + " is not writable (" + std::strerror(errno) + ")");
  struct stat s {};
  if (::stat(real.c_str(), &s) == 0) {
    const FileId id{static_cast<std::uint64_t>(s.st_dev), static_cast<std::uint64_t>(s.st_ino), ""};
    auto it = std::find(input_ids_.begin(), input_ids_.end(), id);
    if (it != input_ids_.end()) throw CommandLineOutputError(prefix + "it is " + it->path + ": an output may not replace a file the run reads");
  }
  for (const auto& claim : claims_) {
    const Claim& c = *claim;
    const std::string there = c.file + ":" + std::to_string(c.line) + ": <" + c.element + "> attribute '" + c.attribute + "'";
    if (c.command_line) continue;  // the element writes what the command line named
    if (c.path == real) throw CommandLineOutputError(prefix + "it is also written by " + there + ": two outputs may not share a path");
  }
}

void OutputFolder::Settle(RunEnd end) {
  if (settled_) return;
  settled_ = true;
  std::exception_ptr first;
  auto note = [&](std::exception_ptr e) {
    if (!first) first = e;
  };
  // Every file is closed first: one that cannot be (a full disk shows at the last flush) makes
  // the run a failed one, for all its outputs alike.
  for (auto& claim : claims_) {
    if (!claim->opened || claim->folder) continue;
    try {
      claim->output->Close(true);
    } catch (...) {
      note(std::current_exception());
    }
  }
  if (first && end == RunEnd::kFinished) end = RunEnd::kFailed;
  for (auto& claim : claims_) {
    Claim& c = *claim;
    if (!c.opened) continue;
    std::error_code ec;
    if (c.folder) {
      const fs::path work(c.dir->work_);
      if (fs::is_empty(work, ec)) {
        fs::remove(work, ec);
        continue;
      }
      const fs::path target = end == RunEnd::kFinished ? c.path : fs::path(c.path.string() + kPartialSuffix);
      try {
        MergeInto(work, target);
        written_.push_back(target.string() + "/");
      } catch (const std::exception& e) {
        note(std::make_exception_ptr(InputError("cannot move the frames into " + target.string() + ": " + e.what())));
      }
      continue;
    }
    OutputFile& f = *c.output;
    if (f.special_) {
      if (!f.broken_) written_.push_back(f.path_);
      continue;
    }
    if (f.broken_) {
      fs::remove(f.work_, ec);  // incomplete: NAME stays as it was
      continue;
    }
    if (!fs::exists(f.work_, ec)) continue;  // nothing was written (a video without ffmpeg)
    const std::string target = end == RunEnd::kFinished ? f.path_ : f.path_ + kPartialSuffix;
    fs::rename(f.work_, target, ec);
    if (ec) {
      fs::remove(f.work_, ec);
      note(std::make_exception_ptr(InputError("cannot write " + target + ": " + ec.message())));
      continue;
    }
    written_.push_back(target);
  }
  if (first) std::rethrow_exception(first);
}

}  // namespace swarmanoid::sim
