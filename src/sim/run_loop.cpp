#include "sim/run_loop.hpp"

#include <poll.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>

#include "sim/output_file.hpp"
#include "sim/pty.hpp"
#include "sim/scaled_clock.hpp"
#include "sim/signal_watch.hpp"
#include "sim/truth_log.hpp"
#include "sim/udp_sender.hpp"

namespace kerf::sim {

namespace {

// Wall seconds between flushes of the truth log: a killed run loses at most this much.
constexpr double kFlushWall = 0.1;
// Simulated seconds the truth log goes on after the peer closes (computed at once, nothing
// published): long enough to show the wheels settle under their last command (5 tau).
constexpr double kCoastAfterClose = 0.5;
constexpr std::size_t kReadChunk = 4096;  // bytes per read of the link

std::vector<std::string> header_comments(const RunOptions& o) {
  std::vector<std::string> c{"kerf-sim-truth 1"};
  c.push_back("profile " + (o.profile_path.empty() ? std::string("(built-in defaults)") : o.profile_path));
  std::string lines = describe(o.setup.profile);
  for (std::size_t at = 0; at < lines.size();) {
    const std::size_t nl = lines.find('\n', at);
    c.push_back("sim." + lines.substr(at, nl - at));
    at = nl == std::string::npos ? lines.size() : nl + 1;
  }
  char start[96];
  std::snprintf(start, sizeof start, "start %.4f,%.4f,%.6f", o.setup.start.x, o.setup.start.y,
                o.setup.start.theta);
  c.emplace_back(start);
  c.push_back("seed " + std::to_string(o.setup.seed));
  c.push_back("time_scale " + std::to_string(o.time_scale));
  for (const Fault& f : o.setup.faults) c.push_back("fault " + f.spec);
  return c;
}

// Routes the simulator's output to the pty, the socket and the truth log.
class LoopOutputs : public SimOutputs {
 public:
  LoopOutputs(Pty& pty, UdpSender& udp, TruthLog* truth, RateLog& log)
      : pty_(pty), udp_(udp), truth_(truth), log_(log) {}
  void set_time(double t) { t_ = t; }
  void serial(std::span<const std::uint8_t> bytes) override {
    if (!pty_.write(bytes)) log_.say(LogTopic::SerialWrite, t_, "link full (nobody reading): bytes dropped");
  }
  void pose(const std::string& line) override { udp_.send(line); }
  void truth(double t, const Robot& robot) override {
    if (truth_) truth_->row(t, robot);
  }

 private:
  Pty& pty_;
  UdpSender& udp_;
  TruthLog* truth_;
  RateLog& log_;
  double t_ = 0;
};

struct Link {
  Pty& pty;
  OutputFile* capture;
};

// Reads what the link holds into the simulator; false when the peer has closed it.
bool read_link(Link link, Simulator& sim, const ScaledClock& clock) {
  std::array<std::uint8_t, kReadChunk> buf{};
  for (;;) {
    std::size_t got = 0;
    const ReadStatus s = link.pty.read(buf, got);
    if (s == ReadStatus::PeerClosed) return false;
    if (s == ReadStatus::Nothing) return true;
    sim.advance_to(clock.now());  // the steps before the bytes arrived run on the old command
    const std::span<const std::uint8_t> bytes(buf.data(), got);
    if (link.capture) {
      link.capture->append(std::string_view(reinterpret_cast<const char*>(bytes.data()), got));
      link.capture->flush();
    }
    sim.receive(bytes);
  }
}

int poll_timeout_ms(const Simulator& sim, const ScaledClock& clock, double flush_due_wall) {
  const double wall_to_event = (sim.next_event() - clock.now()) / clock.scale();
  const double wall_to_flush = flush_due_wall - clock.wall_since_start();
  const double wait = std::max(0.0, std::min(wall_to_event, wall_to_flush));
  return static_cast<int>(std::ceil(wait * 1000.0));
}

}  // namespace

RunEnd run_simulator(const RunOptions& o, std::ostream& out, std::ostream& err) {
  SignalWatch signals;
  Pty pty;
  std::optional<LinkGuard> link;
  if (!o.link.empty()) link.emplace(o.link, pty.slave_name());
  UdpSender udp(o.pose_port);
  std::unique_ptr<TruthLog> truth;
  if (!o.truth_path.empty()) truth = std::make_unique<TruthLog>(o.truth_path, header_comments(o));
  std::unique_ptr<OutputFile> capture;
  if (!o.capture_path.empty()) capture = std::make_unique<OutputFile>(o.capture_path);
  RateLog log(err);
  LoopOutputs outputs(pty, udp, truth.get(), log);
  out << "serial " << pty.slave_name() << '\n';
  out.flush();

  Simulator sim(o.setup, outputs, log);
  const ScaledClock clock(o.time_scale);
  double flush_due = kFlushWall;
  RunEnd end = RunEnd::Signal;
  for (;;) {
    outputs.set_time(clock.now());
    sim.advance_to(clock.now());
    if (sim.start_seen() && pty.holding()) pty.release_hold();
    if (clock.wall_since_start() >= flush_due) {
      if (truth) truth->flush();
      flush_due = clock.wall_since_start() + kFlushWall;
    }
    const bool frozen = sim.serial_frozen();
    std::array<pollfd, 2> fds{pollfd{signals.fd(), POLLIN, 0},
                              pollfd{frozen ? -1 : pty.master_fd(), POLLIN, 0}};
    const int r = ::poll(fds.data(), fds.size(), poll_timeout_ms(sim, clock, flush_due));
    if (r < 0 && errno != EINTR) throw OutputError(std::string("poll: ") + std::strerror(errno));
    if (r <= 0) continue;
    if (fds[0].revents & POLLIN) {
      const int sig = signals.take();
      err << "kerf-sim: " << (sig == SIGINT ? "SIGINT" : "SIGTERM") << ": stopping\n";
      break;
    }
    if (fds[1].revents != 0 && !read_link(Link{pty, capture.get()}, sim, clock)) {
      err << "kerf-sim: the other end closed the serial link: stopping\n";
      end = RunEnd::PeerClosed;
      sim.mute(true);
      sim.advance_to(clock.now() + o.setup.profile.link_latency + kCoastAfterClose);
      break;
    }
  }
  if (truth) truth->flush();
  return end;
}

}  // namespace kerf::sim
