// Test helpers for kerf-run as a real process: start it in the background (for signals),
// wait for it, and read its run log back.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace kerf::test {

// A child process started with its output sent to a file.
class Child {
 public:
  Child(const std::vector<std::string>& argv, const std::string& output) {
    pid_ = ::fork();
    if (pid_ == 0) {
      std::vector<char*> args;
      std::vector<std::string> copy = argv;
      for (std::string& a : copy) args.push_back(a.data());
      args.push_back(nullptr);
      const int fd = ::creat(output.c_str(), 0644);
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
  }
  void signal(int signo) { ::kill(pid_, signo); }
  // The exit status, or -1 if it did not exit normally.
  int wait() {
    int raw = 0;
    ::waitpid(pid_, &raw, 0);
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }

 private:
  pid_t pid_ = -1;
};

struct LogRow {
  std::vector<std::string> fields;
  const std::string& status() const { return fields.at(13); }
  double t() const { return std::stod(fields.at(0)); }
  double ul() const { return std::stod(fields.at(9)); }
  double ur() const { return std::stod(fields.at(10)); }
};

struct RunLogText {
  std::vector<std::string> comments;
  std::string header;
  std::vector<LogRow> rows;
  bool has_comment(const std::string& prefix) const {
    for (const std::string& c : comments)
      if (c.rfind(prefix, 0) == 0) return true;
    return false;
  }
};

inline RunLogText read_log_text(const std::string& path) {
  RunLogText log;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0) {
      log.comments.push_back(line);
    } else if (log.header.empty()) {
      log.header = line;
    } else {
      LogRow r;
      std::stringstream ss(line);
      std::string f;
      while (std::getline(ss, f, ',')) r.fields.push_back(f);
      log.rows.push_back(r);
    }
  }
  return log;
}

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Rows in a log so far (for waiting until a run is under way).
inline size_t rows_so_far(const std::string& path) { return read_log_text(path).rows.size(); }

inline void sleep_s(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

}  // namespace kerf::test
