// LOG and LOGERR: a buffer per thread and per stream; whole lines go out under a lock.
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include <argos3/core/utility/configuration/argos_exception.h>
#include <argos3/core/utility/logging/argos_log.h>

namespace argos {
namespace {

std::mutex g_log_mutex;

}  // namespace

CARGoSLog LOG(std::cout);
CARGoSLog LOGERR(std::cerr);

std::ostringstream& CARGoSLog::Buffer() {
  thread_local std::map<const CARGoSLog*, std::ostringstream> buffers;
  return buffers[this];
}

void CARGoSLog::Flush() {
  std::ostringstream& buffer = Buffer();
  const std::string text = buffer.str();
  if (text.empty()) return;
  buffer.str("");
  std::lock_guard lock(g_log_mutex);
  *m_pcStream << text << std::flush;
}

CARGoSLog& CARGoSLog::operator<<(std::ostream& (*pf_manipulator)(std::ostream&)) {
  std::ostringstream& buffer = Buffer();
  buffer << pf_manipulator;
  // std::endl (a newline, then a flush) ends the line: it goes out whole.
  const std::string text = buffer.str();
  if (!text.empty() && text.back() == '\n') Flush();
  return *this;
}

void CARGoSLog::RedirectToFile(const std::string& str_fname) {
  static std::vector<std::unique_ptr<std::ofstream>> files;
  auto file = std::make_unique<std::ofstream>(str_fname, std::ios::out | std::ios::trunc);
  if (!*file) THROW_ARGOSEXCEPTION("cannot write the log file " << str_fname);
  std::lock_guard lock(g_log_mutex);
  m_pcStream = file.get();
  files.push_back(std::move(file));
}

}  // namespace argos
