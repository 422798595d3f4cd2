#include "simulator/cli/batch.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/plugin/plugin.h"
#include "common/utility/csv.h"
#include "common/utility/errors.h"
#include "simulator/plugin_loader.h"
#include "simulator/plugin_path.h"

namespace fs = std::filesystem;

namespace swarmanoid::cli {

const char* const kBatchHelp = R"(  batch FILE --runs N --out DIR [options]
                         N independent runs with seeds S, S+1, ... (one process each); one
                         result file per run in DIR/runs/, written atomically, each run's
                         outputs in DIR/runs/run_NNNNN/, and DIR/summary.csv; a rerun skips
                         the runs already done (resume). DIR/manifest.json records the
                         experiment file's hash, the options and the build: a rerun with
                         others is refused. One batch at a time per DIR (DIR/batch.lock).
                         Exit status 1 while any run has failed.
      --jobs J           runs at a time (default: the number of cores)
      --seed-base S      the first seed (default 1)
      --ticks N, --threads N, --set PATH=VALUE, --allow-output-anywhere   passed to every run
      --timeout S        seconds a run may take before it is stopped and marked failed
      --retry-failed     run again the runs that failed before
      --slurm            write DIR/slurm/job.sh (a job array, one task per run) and submit it
                         with sbatch; results land in the same layout
      --wait             with --slurm: wait for the array (sbatch --wait), then summarise
      --summarize        only (re)write DIR/summary.csv from the result files
)";

namespace {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string Number(double v) {
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, end);
}

template <typename T>
T ParseUnsigned(const std::string& flag, const std::string& text) {
  T value{};
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size())
    throw UsageError(flag + " expects a non-negative integer, found '" + text + "'");
  return value;
}

std::string SelfExecutable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw LogicError("cannot find the swarmanoid executable (/proc/self/exe)");
  return p.string();
}

// A minimal reader for the flat JSON objects WriteRunResult writes.
class FlatJson {
 public:
  explicit FlatJson(const std::string& text) : s_(text) {}
  // numbers: the raw text of each number (integers stay exact), true/false as 1/0.
  bool Parse(std::map<std::string, std::string>& strings, std::map<std::string, std::string>& numbers,
             std::map<std::string, double>& metrics) {
    Skip();
    if (!Eat('{')) return false;
    Skip();
    if (Eat('}')) return true;
    while (true) {
      std::string key;
      if (!String(key)) return false;
      Skip();
      if (!Eat(':')) return false;
      Skip();
      if (key == "metrics") {
        if (!Eat('{')) return false;
        Skip();
        if (!Eat('}')) {
          while (true) {
            std::string mk;
            double mv;
            if (!String(mk)) return false;
            Skip();
            if (!Eat(':')) return false;
            Skip();
            if (!NumberValue(mv)) return false;
            metrics[mk] = mv;
            Skip();
            if (Eat('}')) break;
            if (!Eat(',')) return false;
            Skip();
          }
        }
      } else if (Peek() == '"') {
        std::string v;
        if (!String(v)) return false;
        strings[key] = v;
      } else if (s_.compare(i_, 4, "true") == 0) {
        i_ += 4;
        numbers[key] = "1";
      } else if (s_.compare(i_, 5, "false") == 0) {
        i_ += 5;
        numbers[key] = "0";
      } else {
        const std::size_t begin = i_;
        double v;
        if (!NumberValue(v)) return false;
        numbers[key] = s_.substr(begin, i_ - begin);
      }
      Skip();
      if (Eat('}')) return true;
      if (!Eat(',')) return false;
      Skip();
    }
  }

 private:
  char Peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  bool Eat(char c) {
    if (Peek() != c) return false;
    ++i_;
    return true;
  }
  void Skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool String(std::string& out) {
    if (!Eat('"')) return false;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\' && i_ + 1 < s_.size()) {
        ++i_;
        switch (s_[i_]) {
          case 'n': out += '\n'; break;
          case 'r': out += '\r'; break;
          case 't': out += '\t'; break;
          case 'u': {
            // \uXXXX as UTF-8 (WriteRunResult escapes control characters only).
            unsigned code = 0;
            if (i_ + 4 >= s_.size()) return false;
            auto [end, ec] = std::from_chars(s_.data() + i_ + 1, s_.data() + i_ + 5, code, 16);
            if (ec != std::errc() || end != s_.data() + i_ + 5) return false;
            if (code < 0x80) {
              out += static_cast<char>(code);
            } else if (code < 0x800) {
              out += static_cast<char>(0xC0 | (code >> 6));
              out += static_cast<char>(0x80 | (code & 0x3F));
            } else {
              out += static_cast<char>(0xE0 | (code >> 12));
              out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
              out += static_cast<char>(0x80 | (code & 0x3F));
            }
            i_ += 4;
            break;
          }
          default: out += s_[i_];
        }
        ++i_;
      } else {
        out += s_[i_++];
      }
    }
    return Eat('"');
  }
  bool NumberValue(double& v) {
    const char* begin = s_.data() + i_;
    auto [end, ec] = std::from_chars(begin, s_.data() + s_.size(), v);
    if (ec != std::errc()) return false;
    i_ += static_cast<std::size_t>(end - begin);
    return true;
  }
  const std::string& s_;
  std::size_t i_ = 0;
};

std::string FormatDuration(double s) {
  const long total = static_cast<long>(s + 0.5);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", total / 3600, (total / 60) % 60, total % 60);
  return buffer;
}

volatile std::sig_atomic_t g_interrupted = 0;
void OnInterrupt(int) { g_interrupted = 1; }

struct Options {
  std::string file, out;
  std::uint64_t runs = 0, seed_base = 1;
  unsigned jobs = 0;
  double timeout_s = 0;
  bool retry_failed = false, slurm = false, wait = false, summarize_only = false;
  std::vector<std::string> passthrough;  // --ticks/--threads/--set/--allow-output-anywhere for every run
};

std::string RunName(std::uint64_t k) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "run_%05llu", static_cast<unsigned long long>(k));
  return buffer;
}

// Progress and messages go to stderr; a reader that went away (| head) is not an error.
template <typename... Args>
void Say(const char* format, Args... args) {
  std::fprintf(stderr, format, args...);
  std::fflush(stderr);
}

// 64-bit FNV-1a, over files and text: what the manifest remembers.
class Digest {
 public:
  void Add(std::string_view bytes) {
    for (unsigned char c : bytes) {
      h_ ^= c;
      h_ *= 1099511628211ull;
    }
  }
  // false when the file cannot be read.
  bool AddFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) Add(std::string_view(buffer, static_cast<std::size_t>(in.gcount())));
    return true;
  }
  std::string Hex() const {
    char buffer[20];
    std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h_));
    return buffer;
  }

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};

// The build, as the manifest remembers it: this executable, the swarmanoid libraries it runs
// with, and every library in the plugin folders (core plugins and installed controllers).
std::string BuildDigest(const std::string& exe) {
  std::set<std::string> files = {exe};
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);) {
    const auto slash = line.find('/');
    if (slash == std::string::npos) continue;
    const std::string path = line.substr(slash);
    if (fs::path(path).filename().string().rfind("libswarmanoid", 0) == 0) files.insert(path);
  }
  PluginRegistry registry;
  sim::PluginLoader loader(registry);
  for (const auto& dir : loader.SearchDirs("")) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (entry.path().extension() == ".so") files.insert(fs::weakly_canonical(entry.path(), ec).string());
  }
  Digest d;
  for (const auto& f : files) {
    d.Add(fs::path(f).filename().string());
    d.AddFile(f);
  }
  return d.Hex();
}

// What a batch folder was started with; a resume must match it (the number of runs and of
// jobs, the timeout and --retry-failed may change).
std::map<std::string, std::string> Manifest(const Options& o, const std::string& exe) {
  Digest experiment;
  if (!experiment.AddFile(o.file)) throw InputError(o.file + ": cannot read the experiment file");
  std::map<std::string, std::string> m;
  m["experiment file"] = fs::absolute(o.file).lexically_normal().string();
  m["experiment hash"] = experiment.Hex();
  m["--seed-base"] = std::to_string(o.seed_base);
  std::string ticks, threads, sets, anywhere = "no";
  for (std::size_t i = 0; i < o.passthrough.size(); ++i) {
    const std::string& a = o.passthrough[i];
    if (a == "--allow-output-anywhere") {
      anywhere = "yes";
      continue;
    }
    const std::string& v = o.passthrough[++i];
    if (a == "--ticks") ticks = v;
    else if (a == "--threads") threads = v;
    else sets += (sets.empty() ? "" : " ") + ("--set " + v);
  }
  m["--ticks"] = ticks.empty() ? "(the file's length)" : ticks;
  m["--threads"] = threads.empty() ? "(the file's)" : threads;
  m["--set"] = sets.empty() ? "(none)" : sets;
  m["--allow-output-anywhere"] = anywhere;
  m["build"] = BuildDigest(exe);
  return m;
}

std::string ManifestText(const std::map<std::string, std::string>& m) {
  std::string out = "{";
  bool first = true;
  for (const auto& [k, v] : m) {
    out += std::string(first ? "" : ",") + "\n  \"" + JsonEscape(k) + "\": \"" + JsonEscape(v) + "\"";
    first = false;
  }
  return out + "\n}\n";
}

void WriteAtomically(const fs::path& path, const std::string& text) {
  const std::string tmp = path.string() + ".tmp." + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError("cannot write " + path.string() + " (is the disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError("cannot write " + path.string() + ": " + ec.message());
  }
}

// Checks the folder's manifest against this batch's, or writes it for a new folder.
void CheckManifest(const Options& o, const std::string& exe) {
  const fs::path path = fs::path(o.out) / "manifest.json";
  const auto now = Manifest(o, exe);
  std::ifstream in(path);
  if (!in) {
    std::error_code ec;
    bool results = false;
    for (const auto& e : fs::directory_iterator(fs::path(o.out) / "runs", ec))
      if (e.path().extension() == ".json") results = true;
    if (results)
      throw InputError("batch: " + o.out + " holds results but no manifest.json (an older swarmanoid made it, or it was "
                       "deleted): which experiment and options they came from cannot be checked; use a new --out folder");
    WriteAtomically(path, ManifestText(now));
    return;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::map<std::string, std::string> then, numbers;
  std::map<std::string, double> unused;
  FlatJson parser(text);
  if (!parser.Parse(then, numbers, unused))
    throw InputError("batch: " + path.string() + " is not a manifest this swarmanoid can read; use a new --out folder");
  std::string differences;
  for (const auto& [key, value] : now) {
    if (key == "experiment file") continue;  // moved or renamed: its content is what counts
    const auto it = then.find(key);
    const std::string before = it == then.end() ? "(not recorded)" : it->second;
    if (before == value) continue;
    std::string why = key == "experiment hash" ? " (the experiment file " + now.at("experiment file") + " changed since " +
                                                     then["experiment file"] + " started this folder)"
                      : key == "build"         ? " (swarmanoid or a plugin was rebuilt)"
                                               : "";
    differences += "\n  " + key + ": " + before + " then, " + value + " now" + why;
  }
  if (!differences.empty())
    throw InputError("batch: " + o.out + " was started with another experiment, other options or another build; its "
                     "results would mix with these:" + differences +
                     "\nrerun with the same ones, use a new --out folder, or delete " + o.out + " to start over");
}

// One batch per folder: a lock held for the batch's life (released by the kernel when the
// process dies, even by kill -9). Returns the descriptor, kept open.
int LockFolder(const Options& o) {
  const std::string path = (fs::path(o.out) / "batch.lock").string();
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError("batch: cannot open " + path + ": " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {0};
    const ssize_t n = ::pread(fd, pid, sizeof pid - 1, 0);
    ::close(fd);
    std::string who = n > 0 ? std::string(pid, static_cast<std::size_t>(n)) : "";
    while (!who.empty() && (who.back() == '\n' || who.back() == ' ')) who.pop_back();
    throw InputError("batch: another batch" + (who.empty() ? std::string() : " (process " + who + ")") +
                     " is working in " + o.out + "; two would run every seed twice: wait for it, or stop it first");
  }
  const std::string me = std::to_string(getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, me.data(), me.size(), 0) < 0) {
    // The lock holds without the note.
  }
  return fd;
}

using Results = std::map<std::uint64_t, RunResult>;

// Every result present: the files, and failures that could not be written (a full disk).
Results ReadResults(const Options& o, const Results& unwritten) {
  Results results;
  for (std::uint64_t k = 0; k < o.runs; ++k) {
    RunResult r;
    if (ReadRunResult((fs::path(o.out) / "runs" / (RunName(k) + ".json")).string(), r)) results[k] = r;
  }
  for (const auto& [k, r] : unwritten) results[k] = r;
  return results;
}

// DIR/summary.csv from every result present, atomically. Strings are CSV fields (RFC 4180),
// integers exact.
std::size_t WriteSummary(const Options& o, const Results& unwritten = {}) {
  const Results results = ReadResults(o, unwritten);
  std::set<std::string> metric_names;
  for (const auto& [k, r] : results)
    for (const auto& [name, v] : r.metrics) metric_names.insert(name);
  std::string out = "run,seed,status,ticks,robots,wall_s,finished_by";
  for (const auto& m : metric_names) out += "," + CsvField(m);
  out += ",error\n";
  for (const auto& [k, r] : results) {
    out += std::to_string(k) + "," + std::to_string(r.seed) + "," + CsvField(r.status) + "," + std::to_string(r.ticks) +
           "," + std::to_string(r.robots) + "," + Number(r.wall_s) + "," +
           (r.finished_by_loop_functions ? "loop_functions" : "length");
    for (const auto& m : metric_names) {
      out += ",";
      if (auto it = r.metrics.find(m); it != r.metrics.end()) out += Number(it->second);
    }
    // Always quoted, as before, so that a reader sees an empty error as "".
    out += ",\"";
    for (char c : r.error) out += c == '"' ? std::string("\"\"") : std::string(1, c == '\0' ? ' ' : c);
    out += "\"\n";
  }
  WriteAtomically(fs::path(o.out) / "summary.csv", out);
  return results.size();
}

std::vector<std::string> RunArguments(const Options& o, const std::string& exe, std::uint64_t seed,
                                      const std::string& result, const std::string& out) {
  std::vector<std::string> args = {exe,      "run",    fs::absolute(o.file).string(), "--quiet", "--seed",
                                   std::to_string(seed), "--result", result, "--out", out};
  args.insert(args.end(), o.passthrough.begin(), o.passthrough.end());
  return args;
}

std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The runs that failed, "run_00001, run_00004" (the first few).
std::string FailedList(const Results& results, std::size_t* count) {
  std::string list;
  std::size_t n = 0;
  for (const auto& [k, r] : results) {
    if (r.status != "failed") continue;
    if (n < 5) list += (list.empty() ? "" : ", ") + RunName(k);
    ++n;
  }
  if (n > 5) list += ", ...";
  *count = n;
  return list;
}

// The closing words: failed runs are named with the way to rerun them; exit 1 while any is.
int Conclude(const Options& o, const Results& results, std::size_t written) {
  std::size_t failed = 0;
  const std::string list = FailedList(results, &failed);
  Say("batch: %zu results; summary in %s\n", written, (fs::path(o.out) / "summary.csv").c_str());
  if (failed == 0) return 0;
  Say("batch: %zu of them failed (%s; each run's log is %s/runs/run_NNNNN/run.log); once fixed, rerun them with the "
      "same command and --retry-failed\n",
      failed, list.c_str(), o.out.c_str());
  return 1;
}

int SubmitSlurm(const Options& o, const std::string& exe) {
  const fs::path dir = fs::absolute(o.out);
  fs::create_directories(dir / "slurm");
  fs::create_directories(dir / "runs");
  const fs::path script = dir / "slurm" / "job.sh";
  {
    std::ofstream out(script);
    out << "#!/bin/bash\n"
        << "# One array task per run: task k runs seed " << o.seed_base << " + k.\n"
        << "#SBATCH --job-name=swarmanoid\n"
        << "#SBATCH --array=0-" << (o.runs - 1) << (o.jobs ? "%" + std::to_string(o.jobs) : "") << "\n"
        << "#SBATCH --output=" << (dir / "slurm" / "task_%a.log").string() << "\n"
        << "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n"
        << (o.timeout_s > 0 ? "#SBATCH --time=" + std::to_string(static_cast<long>(o.timeout_s / 60) + 1) + "\n" : "")
        << "set -u\n"
        << "k=$SLURM_ARRAY_TASK_ID\n"
        << "name=$(printf 'run_%05d' \"$k\")\n"
        << "result=" << ShellQuote((dir / "runs").string()) << "/$name.json\n"
        << "grep -q '\"status\":\"ok\"' \"$result\" 2>/dev/null && exit 0   # resume: done before\n"
        << "mkdir -p " << ShellQuote((dir / "runs").string()) << "/$name && cd " << ShellQuote((dir / "runs").string()) << "/$name\n";
    std::vector<std::string> args = RunArguments(o, exe, 0, "RESULT", "OUT");
    out << "exec";
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (args[i] == "--seed") {
        out << " --seed $((" << o.seed_base << " + k))";
        ++i;
      } else if (args[i] == "RESULT") {
        out << " \"$result\"";
      } else if (args[i] == "OUT") {
        out << " \"$PWD\"";
      } else {
        out << " " << ShellQuote(args[i]);
      }
    }
    out << "\n";
  }
  fs::permissions(script, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
  std::string command = "sbatch --parsable";
  if (o.wait) command += " --wait";
  command += " " + ShellQuote(script.string());
  Say("batch: submitting %s\n", command.c_str());
  const int status = std::system(command.c_str());
  if (status != 0) {
    Say("batch: sbatch failed (status %d); the job script is %s\n", status, script.c_str());
    return 1;
  }
  if (o.wait) {
    const std::size_t n = WriteSummary(o);
    return Conclude(o, ReadResults(o, {}), n);
  }
  Say("batch: submitted; when the array is done: swarmanoid batch %s --runs %llu --out %s --summarize\n", o.file.c_str(),
      static_cast<unsigned long long>(o.runs), o.out.c_str());
  return 0;
}

// ": <the last error line of the log>", or "" when it has none.
std::string LastError(const std::string& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.rfind("swarmanoid: error: ", 0) == 0) last = line.substr(19);
  if (last.size() > 300) last = last.substr(0, 300) + "...";
  return last.empty() ? "" : ": " + last;
}

// Temporaries a run left behind (killed by a time-out, a full disk): its folder's and its
// result's.
void RemoveTemporaries(const fs::path& runs_dir, std::uint64_t k) {
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(runs_dir / RunName(k), ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(".tmp-", 0) == 0) fs::remove_all(e.path(), ec);
  }
  const std::string result = RunName(k) + ".json.tmp.";
  for (const auto& e : fs::directory_iterator(runs_dir, ec))
    if (e.path().filename().string().rfind(result, 0) == 0) fs::remove(e.path(), ec);
}

int RunLocal(const Options& o, const std::string& exe) {
  const fs::path runs_dir = fs::path(o.out) / "runs";
  fs::create_directories(runs_dir);
  // Which runs are left: a result file means done (failed ones again with --retry-failed; an
  // interrupted run is not done).
  std::vector<std::uint64_t> todo;
  std::uint64_t done_before = 0, failed_before = 0;
  for (std::uint64_t k = 0; k < o.runs; ++k) {
    RunResult r;
    const bool has = ReadRunResult((runs_dir / (RunName(k) + ".json")).string(), r);
    if (has && (r.status == "ok" || (r.status == "failed" && !o.retry_failed))) {
      ++done_before;
      if (r.status == "failed") ++failed_before;
      continue;
    }
    todo.push_back(k);
  }
  if (done_before)
    Say("batch: %llu runs done before (%llu of them failed), %zu to go\n", static_cast<unsigned long long>(done_before),
        static_cast<unsigned long long>(failed_before), todo.size());
  struct Child {
    pid_t pid;
    std::uint64_t run;
    std::chrono::steady_clock::time_point start;
  };
  std::vector<Child> children;
  const unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::size_t next = 0, finished = 0, failed = 0;
  const auto start = std::chrono::steady_clock::now();
  auto previous_int = std::signal(SIGINT, OnInterrupt);
  auto previous_term = std::signal(SIGTERM, OnInterrupt);
  const pid_t parent = getpid();

  Results unwritten;  // failures whose result file could not be written
  auto record_failure = [&](std::uint64_t k, const std::string& why) {
    RunResult r;
    r.status = "failed";
    r.seed = o.seed_base + k;
    r.error = why;
    try {
      WriteRunResult((runs_dir / (RunName(k) + ".json")).string(), r);
    } catch (const InputError& e) {
      Say("\nbatch: %s; %s counts as failed\n", e.what(), RunName(k).c_str());
      unwritten[k] = r;
    }
  };
  const bool tty = isatty(STDERR_FILENO);
  std::size_t shown = SIZE_MAX;
  auto progress = [&] {
    if (finished == shown) return;  // only when something changed
    shown = finished;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double eta = finished ? elapsed / static_cast<double>(finished) * static_cast<double>(todo.size() - finished) : 0;
    Say("%sbatch: %zu/%zu runs done, %zu failed, ETA %s%s", tty ? "\r" : "", finished, todo.size(), failed,
        finished ? FormatDuration(eta).c_str() : "?", tty ? "   " : "\n");
  };

  while ((next < todo.size() || !children.empty()) && !g_interrupted) {
    while (next < todo.size() && children.size() < jobs && !g_interrupted) {
      const std::uint64_t k = todo[next++];
      const fs::path work = runs_dir / RunName(k);
      fs::create_directories(work);
      RemoveTemporaries(runs_dir, k);
      const auto args = RunArguments(o, exe, o.seed_base + k, fs::absolute(runs_dir / (RunName(k) + ".json")).string(),
                                     fs::absolute(work).string());
      const pid_t pid = fork();
      if (pid < 0) throw InputError(std::string("batch: fork failed: ") + std::strerror(errno));
      if (pid == 0) {
        // The child dies with the batch (kill -9 included), so that a resume never runs a seed
        // twice at once; the signals the batch ignores or catches are the default again.
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent) _exit(125);
        std::signal(SIGPIPE, SIG_DFL);
        std::signal(SIGINT, SIG_DFL);
        std::signal(SIGTERM, SIG_DFL);
        // Its own working folder (outputs of runs never collide), its log there.
        if (chdir(work.c_str()) != 0) _exit(126);
        const int log = ::open("run.log", O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (log >= 0) {
          dup2(log, STDOUT_FILENO);
          dup2(log, STDERR_FILENO);
        }
        std::vector<char*> argv;
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(argv[0], argv.data());
        _exit(127);
      }
      children.push_back({pid, k, std::chrono::steady_clock::now()});
    }
    progress();
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      // Time-outs.
      if (o.timeout_s > 0)
        for (const auto& c : children)
          if (std::chrono::duration<double>(std::chrono::steady_clock::now() - c.start).count() > o.timeout_s)
            kill(c.pid, SIGKILL);
      usleep(20000);
      continue;
    }
    auto it = std::find_if(children.begin(), children.end(), [&](const Child& c) { return c.pid == pid; });
    if (it == children.end()) continue;
    const std::uint64_t k = it->run;
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->start).count();
    children.erase(it);
    ++finished;
    RemoveTemporaries(runs_dir, k);
    RunResult r;
    const std::string result = (runs_dir / (RunName(k) + ".json")).string();
    const bool has_result = ReadRunResult(result, r);
    if (WIFSIGNALED(status)) {
      const bool timed_out = o.timeout_s > 0 && took >= o.timeout_s;
      record_failure(k, timed_out ? "timed out after " + Number(o.timeout_s) + " s"
                                  : std::string("killed by signal ") + std::to_string(WTERMSIG(status)));
      ++failed;
    } else if (!has_result) {
      // The run could not write its result (a full disk, the watchdog): its log may say why.
      const std::string log = (runs_dir / RunName(k) / "run.log").string();
      record_failure(k, "exited with status " + std::to_string(WEXITSTATUS(status)) + " without a result" +
                            LastError(log) + " (see " + log + ")");
      ++failed;
    } else if (r.status != "ok") {
      ++failed;
    }
  }
  if (g_interrupted) {
    for (const auto& c : children) kill(c.pid, SIGTERM);
    for (const auto& c : children) {
      waitpid(c.pid, nullptr, 0);
      RemoveTemporaries(runs_dir, c.run);
    }
    Say("\nbatch: interrupted; %zu runs finished; rerun the same command to resume\n", finished);
  }
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
  progress();
  if (tty) Say("\n");
  std::size_t n = 0;
  try {
    n = WriteSummary(o, unwritten);
  } catch (const InputError& e) {
    Say("batch: %s\n", e.what());
    return g_interrupted ? 130 : 1;
  }
  const int verdict = Conclude(o, ReadResults(o, unwritten), n);
  return g_interrupted ? 130 : verdict;
}

}  // namespace

void WriteRunResult(const std::string& path, const RunResult& r) {
  std::ostringstream out;
  out << "{\"status\":\"" << JsonEscape(r.status) << "\",\"seed\":" << r.seed << ",\"ticks\":" << r.ticks
      << ",\"robots\":" << r.robots << ",\"wall_s\":" << Number(r.wall_s)
      << ",\"finished_by_loop_functions\":" << (r.finished_by_loop_functions ? "true" : "false")
      << ",\"error\":\"" << JsonEscape(r.error) << "\",\"metrics\":{";
  bool first = true;
  for (const auto& [name, v] : r.metrics) {
    out << (first ? "" : ",") << "\"" << JsonEscape(name) << "\":" << Number(v);
    first = false;
  }
  out << "}}\n";
  const std::string tmp = path + ".tmp." + std::to_string(getpid());
  {
    std::ofstream file(tmp);
    file << out.str();
    file.flush();
    if (!file) {
      file.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError("cannot write the result file " + path + " (is the disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw InputError("cannot write the result file " + path + ": " + ec.message());
  }
}

bool ReadRunResult(const std::string& path, RunResult& r) {
  std::ifstream in(path);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::map<std::string, std::string> strings, numbers;
  FlatJson parser(text);
  if (!parser.Parse(strings, numbers, r.metrics)) return false;
  // Integers are read as integers: a seed above 2^53 stays exact.
  auto integer = [&](const char* key) {
    std::uint64_t v = 0;
    const std::string& t = numbers[key];
    std::from_chars(t.data(), t.data() + t.size(), v);
    return v;
  };
  r.status = strings["status"];
  r.error = strings["error"];
  r.seed = integer("seed");
  r.ticks = integer("ticks");
  r.robots = static_cast<std::size_t>(integer("robots"));
  const std::string& wall = numbers["wall_s"];
  std::from_chars(wall.data(), wall.data() + wall.size(), r.wall_s);
  r.finished_by_loop_functions = numbers["finished_by_loop_functions"] == "1";
  return !r.status.empty();
}

int Batch(const std::vector<std::string>& args) {
  // The runs start in their own folders: a relative plugin folder must mean the same there.
  sim::MakePluginPathAbsolute();
  Options o;
  try {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
        return args[++i];
      };
      if (a == "--runs") o.runs = ParseUnsigned<std::uint64_t>(a, value());
      else if (a == "--jobs") o.jobs = ParseUnsigned<unsigned>(a, value());
      else if (a == "--seed-base") o.seed_base = ParseUnsigned<std::uint64_t>(a, value());
      else if (a == "--out") o.out = value();
      else if (a == "--timeout") o.timeout_s = static_cast<double>(ParseUnsigned<unsigned>(a, value()));
      else if (a == "--retry-failed") o.retry_failed = true;
      else if (a == "--slurm") o.slurm = true;
      else if (a == "--wait") o.wait = true;
      else if (a == "--summarize") o.summarize_only = true;
      else if (a == "--allow-output-anywhere") o.passthrough.push_back(a);
      else if (a == "--ticks" || a == "--threads" || a == "--set") {
        o.passthrough.push_back(a);
        o.passthrough.push_back(value());
      } else if (!a.empty() && a[0] == '-') throw UsageError("batch: unknown option " + a + " (see swarmanoid --help)");
      else if (o.file.empty()) o.file = a;
      else throw UsageError("batch: more than one experiment file given");
    }
    if (o.file.empty()) throw UsageError("batch needs an experiment file");
    if (o.runs == 0) throw UsageError("batch needs --runs N with N >= 1");
    if (o.runs > 1000000) throw UsageError("batch: --runs is limited to 1000000");
    if (o.out.empty()) throw UsageError("batch needs --out DIR");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "swarmanoid: %s\n", e.what());
    return 2;
  }
  if (!fs::exists(o.file)) throw InputError(o.file + ": cannot read the experiment file");
  fs::create_directories(o.out);
  const int lock = LockFolder(o);
  (void)lock;  // held until the process ends
  if (o.summarize_only) {
    // Only reads what is there: the options of the command need not be repeated.
    const std::size_t n = WriteSummary(o);
    return Conclude(o, ReadResults(o, {}), n);
  }
  const std::string exe = SelfExecutable();
  CheckManifest(o, exe);
  return o.slurm ? SubmitSlurm(o, exe) : RunLocal(o, exe);
}

}  // namespace swarmanoid::cli
