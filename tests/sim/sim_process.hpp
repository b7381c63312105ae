// The real kerf-sim program for the process tests: started with arguments, its `serial`
// line read, its pseudo-terminal opened raw, its pose feed received on a loopback port of
// our choosing, and what it sends collected for a while of wall time.
#pragma once

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace kerf::test {

// A UDP socket on 127.0.0.1 with a port the kernel picked.
class PoseListener {
 public:
  PoseListener() {
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (fd_ < 0 || ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0)
      throw std::runtime_error("cannot bind a UDP socket on loopback");
    port_ = ntohs(a.sin_port);
  }
  ~PoseListener() { ::close(fd_); }
  int fd() const { return fd_; }
  int port() const { return port_; }

 private:
  int fd_ = -1;
  int port_ = 0;
};

struct Pose5 {
  double t, x, y, theta, quality;
};

// kerf-sim running as a child process; killed at the end of the test if still alive.
class SimProcess {
 public:
  // stderr_path: where the program's standard error goes (empty: the test's).
  explicit SimProcess(const std::vector<std::string>& args, const std::string& stderr_path = "") {
    int out[2];
    if (::pipe2(out, O_CLOEXEC) != 0) throw std::runtime_error("pipe");
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(out[1], 1);
      if (!stderr_path.empty()) {
        const int err = ::open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (err >= 0) ::dup2(err, 2);
      }
      std::vector<char*> argv{const_cast<char*>(KERF_SIM_EXE)};
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(KERF_SIM_EXE, argv.data());
      ::_exit(127);
    }
    ::close(out[1]);
    out_ = out[0];
  }
  ~SimProcess() {
    if (pty_ >= 0) ::close(pty_);
    if (out_ >= 0) ::close(out_);
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }

  // The first stdout line, e.g. "serial /dev/pts/3" (empty if the program ended first).
  std::string first_line() {
    std::string line;
    char c;
    while (::read(out_, &c, 1) == 1 && c != '\n') line += c;
    return line;
  }

  // Reads the serial line, opens the pty raw; returns its path.
  std::string open_pty() {
    const std::string line = first_line();
    if (line.rfind("serial ", 0) != 0) throw std::runtime_error("no serial line: '" + line + "'");
    const std::string path = line.substr(7);
    pty_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
    if (pty_ < 0) throw std::runtime_error("cannot open " + path);
    termios tio{};
    ::tcgetattr(pty_, &tio);
    ::cfmakeraw(&tio);
    ::tcsetattr(pty_, TCSANOW, &tio);
    return path;
  }

  void send(const std::vector<std::uint8_t>& bytes) {
    sent_.insert(sent_.end(), bytes.begin(), bytes.end());
    if (::write(pty_, bytes.data(), bytes.size()) != static_cast<ssize_t>(bytes.size()))
      throw std::runtime_error("short write to the pty");
  }
  const std::vector<std::uint8_t>& sent() const { return sent_; }

  // Collects serial bytes and pose datagrams for `seconds` of wall time.
  void collect(double seconds, const PoseListener* poses) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      pollfd fds[2] = {{pty_, POLLIN, 0}, {poses ? poses->fd() : -1, POLLIN, 0}};
      ::poll(fds, 2, 5);
      std::uint8_t buf[4096];
      ssize_t n;
      while (pty_ >= 0 && (n = ::read(pty_, buf, sizeof buf)) > 0) received_.insert(received_.end(), buf, buf + n);
      char d[512];
      while (poses && (n = ::recv(poses->fd(), d, sizeof d, 0)) > 0) {
        datagrams_.emplace_back(d, static_cast<std::size_t>(n));
      }
    }
  }
  // Collects until a datagram stamped at or after t (s) arrives, or `limit` wall seconds.
  void collect_until_stamp(double t, const PoseListener& poses, double limit = 20) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit);
    while (std::chrono::steady_clock::now() < end && (datagrams_.empty() || parsed_last().t < t))
      collect(0.005, &poses);
  }
  Pose5 parsed_last() const { return parse(datagrams_.back()); }
  const std::vector<std::uint8_t>& received() const { return received_; }
  const std::vector<std::string>& datagrams() const { return datagrams_; }

  static Pose5 parse(const std::string& d) {
    Pose5 p{};
    std::istringstream in(d);
    in >> p.t >> p.x >> p.y >> p.theta >> p.quality;
    return p;
  }

  void close_pty() {
    ::close(pty_);
    pty_ = -1;
  }
  void signal(int sig) { ::kill(pid_, sig); }
  // Waits for the program to end; its exit status, -1 if it did not exit normally.
  int wait() {
    int raw = 0;
    ::waitpid(pid_, &raw, 0);
    exited_ = true;
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }

 private:
  pid_t pid_ = -1;
  int out_ = -1, pty_ = -1;
  bool exited_ = false;
  std::vector<std::uint8_t> sent_, received_;
  std::vector<std::string> datagrams_;
};

// One stream frame: packet id -> its data bytes, in the frame's order.
struct Frame {
  std::vector<std::pair<std::uint8_t, std::vector<std::uint8_t>>> packets;
};

// Splits a byte stream into checksummed frames of 1-byte packets; bad_bytes counts bytes
// that belong to no valid frame.
inline std::vector<Frame> split_frames(const std::vector<std::uint8_t>& b, std::size_t& bad_bytes) {
  std::vector<Frame> frames;
  bad_bytes = 0;
  std::size_t i = 0;
  while (i < b.size()) {
    if (b[i] == 19 && i + 1 < b.size() && i + 2 + b[i + 1] < b.size()) {
      const std::size_t n = b[i + 1];
      unsigned sum = 0;
      for (std::size_t k = i; k <= i + 2 + n; ++k) sum += b[k];
      if ((sum & 0xFF) == 0 && n % 2 == 0) {
        Frame f;
        for (std::size_t k = i + 2; k < i + 2 + n; k += 2) f.packets.push_back({b[k], {b[k + 1]}});
        frames.push_back(f);
        i += 3 + n;
        continue;
      }
    }
    ++bad_bytes;
    ++i;
  }
  return frames;
}

// The truth log's rows (after the comments and the header).
struct TruthRow {
  double t, x, y, theta, ul, ur;
  int ul_cmd, ur_cmd;
  std::string mode;
};

struct TruthLog {
  std::vector<std::string> comments;
  std::string header;
  std::vector<TruthRow> rows;
};

inline TruthLog read_truth(const std::string& path) {
  TruthLog log;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# ", 0) == 0) {
      log.comments.push_back(line.substr(2));
      continue;
    }
    if (log.header.empty()) {
      log.header = line;
      continue;
    }
    TruthRow r{};
    char mode[16] = {};
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%d,%d,%15s", &r.t, &r.x, &r.y, &r.theta,
                    &r.ul, &r.ur, &r.ul_cmd, &r.ur_cmd, mode) != 9)
      throw std::runtime_error("bad truth row: " + line);
    r.mode = mode;
    log.rows.push_back(r);
  }
  return log;
}

inline std::vector<std::uint8_t> drive_direct(int right, int left) {
  const auto hi = [](int v) { return static_cast<std::uint8_t>((v >> 8) & 0xFF); };
  const auto lo = [](int v) { return static_cast<std::uint8_t>(v & 0xFF); };
  return {145, hi(right), lo(right), hi(left), lo(left)};
}

// A fresh folder for one test's files.
inline std::string temp_folder(const std::string& name) {
  std::string tmpl = (std::filesystem::temp_directory_path() / ("kerf-sim-" + name + "-XXXXXX")).string();
  if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp");
  return tmpl;
}

}  // namespace kerf::test
