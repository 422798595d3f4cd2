#pragma once
// LOG and LOGERR: ARGoS3's log streams (LOG to standard output, LOGERR to standard error).
// Each thread collects its own text and writes a whole line at std::endl or Flush, so that
// lines of robots stepped in parallel never mix. RLOG and RLOGERR prefix the robot's id.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace argos {

class CARGoSLog {
 public:
  explicit CARGoSLog(std::ostream& c_stream) : m_pcStream(&c_stream) {}

  void EnableColoredOutput() { m_bColored = true; }
  void DisableColoredOutput() { m_bColored = false; }
  bool IsColoredOutput() const { return m_bColored; }
  // Where the lines go (rdbuf() may be redirected).
  std::ostream& GetStream() { return *m_pcStream; }
  void RedirectToFile(const std::string& str_fname);
  // Writes what this thread has collected so far.
  void Flush();
  // Kept for source compatibility: every thread has its buffer already.
  void AddThreadSafeBuffer() {}

  template <typename T>
  CARGoSLog& operator<<(const T& t_msg) {
    Buffer() << t_msg;
    return *this;
  }
  CARGoSLog& operator<<(std::ostream& (*pf_manipulator)(std::ostream&));
  CARGoSLog& operator<<(std::ios_base& (*pf_manipulator)(std::ios_base&)) {
    Buffer() << pf_manipulator;
    return *this;
  }

 private:
  std::ostringstream& Buffer();
  std::ostream* m_pcStream;
  bool m_bColored = false;
};

extern CARGoSLog LOG;
extern CARGoSLog LOGERR;

}  // namespace argos

#define RLOG LOG << "[" << GetId() << "] "
#define RLOGERR LOGERR << "[" << GetId() << "] "
