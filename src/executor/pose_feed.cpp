#include "executor/pose_feed.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <stdexcept>

namespace kerf::executor {

namespace {

// Poses kept: a few seconds at any plausible feed rate (mocap runs at 100 to 300 Hz).
constexpr size_t kKeepSamples = 1024;
// How long one receive waits (wall ms) before checking whether to stop.
constexpr int kReceiveWaitMs = 10;

bool parse_number(std::string_view s, double& out) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(out);
}

}  // namespace

std::optional<PoseDatagram> parse_pose_datagram(std::string_view text) {
  if (!text.empty() && text.back() == '\n') text.remove_suffix(1);
  std::array<double, 5> v{};
  size_t count = 0;
  while (true) {
    const size_t space = text.find(' ');
    const std::string_view field = text.substr(0, space);
    if (count == v.size() || !parse_number(field, v[count])) return std::nullopt;
    ++count;
    if (space == std::string_view::npos) break;
    text.remove_prefix(space + 1);
  }
  if (count < 4) return std::nullopt;
  PoseDatagram d{v[0], v[1], v[2], v[3], count == 5 ? v[4] : 1.0};
  if (d.quality < 0 || d.quality > 1) return std::nullopt;
  return d;
}

PoseFeed::PoseFeed(int port, const PoseSettings& settings, Clock& clock) : settings_(settings), clock_(clock) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("pose feed: socket: ") + std::strerror(errno));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    const std::string msg = "pose feed: cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error(msg);
  }
  socklen_t len = sizeof addr;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
}

PoseFeed::~PoseFeed() {
  stop();
  ::close(fd_);
}

void PoseFeed::start() {
  running_ = true;
  thread_ = std::thread([this] { receive_loop(); });
}

void PoseFeed::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

void PoseFeed::receive_loop() {
  std::array<char, 512> buf{};
  while (running_) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, kReceiveWaitMs) <= 0) {
      std::lock_guard lock(mutex_);
      counts_.last_look = clock_.now();
      continue;
    }
    const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
    if (n <= 0) continue;
    accept(std::string_view(buf.data(), static_cast<size_t>(n)));
  }
}

void PoseFeed::accept(std::string_view text) {
  const double arrival = clock_.now();
  const std::optional<PoseDatagram> d = parse_pose_datagram(text);
  std::lock_guard lock(mutex_);
  counts_.last_look = arrival;
  if (!d) {
    ++counts_.bad;
    return;
  }
  if (d->quality < settings_.min_quality) {
    ++counts_.low_quality;
    return;
  }
  ++counts_.good;
  PoseSample s{arrival, d->x, d->y, d->theta};
  if (!samples_.empty()) {
    const PoseSample& prev = samples_.back();
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    s.theta = d->theta + kTwoPi * std::round((prev.theta - d->theta) / kTwoPi);
    const double dist = std::hypot(s.x - prev.x, s.y - prev.y);
    const double turn = std::abs(s.theta - prev.theta);
    if (!counts_.jumped && (dist > settings_.jump_mm || turn > settings_.jump_rad)) {
      counts_.jumped = true;
      char msg[160];
      std::snprintf(msg, sizeof msg, "the pose jumped by %.1f mm and %.3f rad between two poses (limits %.1f mm, %.3f rad)",
                    dist, turn, settings_.jump_mm, settings_.jump_rad);
      counts_.jump_message = msg;
    }
  }
  samples_.push_back(s);
  if (samples_.size() > kKeepSamples) samples_.pop_front();
}

PoseSnapshot PoseFeed::snapshot(double window) const {
  const double since = clock_.now() - window;
  std::lock_guard lock(mutex_);
  PoseSnapshot snap = counts_;
  if (!samples_.empty()) snap.latest = samples_.back();
  for (auto it = samples_.rbegin(); it != samples_.rend() && it->arrival >= since; ++it) snap.recent.push_back(*it);
  std::reverse(snap.recent.begin(), snap.recent.end());
  return snap;
}

}  // namespace kerf::executor
