#include "sim/simulator.hpp"

#include <cmath>
#include <string>

#include "sim/sensor_packets.hpp"

namespace kerf::sim {

namespace {
constexpr int kMaxStreamPayload = 255;  // a frame's n is one byte
}  // namespace

Simulator::Simulator(const SimSetup& setup, SimOutputs& out, RateLog& log)
    : out_(out),
      log_(log),
      faults_(setup.faults),
      robot_(setup.profile, setup.start),
      feed_(setup.profile, kStep, setup.seed),
      link_steps_(std::llround(setup.profile.link_latency / kStep)) {}

void Simulator::advance_to(double t) {
  // A small margin so that t = n * kStep computed in floating point still runs step n.
  constexpr double kStepSlack = 1e-9;
  while (static_cast<double>(next_) * kStep <= t + kStepSlack) step();
}

void Simulator::receive(std::span<const std::uint8_t> bytes) {
  for (std::uint8_t b : bytes) pending_.push_back({next_ + link_steps_, b});
}

bool Simulator::has_output(std::int64_t n) const {
  if (n % kTruthSteps == 0 || n % feed_.period_steps() == 0) return true;
  if (streaming() && n % kStreamSteps == 0) return true;
  return !pending_.empty() && pending_.front().due <= n;
}

double Simulator::next_event() const {
  std::int64_t n = next_;
  while (!has_output(n)) ++n;  // ends within 10 steps: truth rows come every 10
  return static_cast<double>(n) * kStep;
}

void Simulator::step() {
  const std::int64_t n = next_;
  const double t = static_cast<double>(n) * kStep;
  while (!pending_.empty() && pending_.front().due <= n) {
    const std::uint8_t b = pending_.front().byte;
    pending_.pop_front();
    if (auto c = parser_.feed(b)) apply(*c, t);
  }
  if (n % kTruthSteps == 0) out_.truth(t, robot_);
  if (auto line = feed_.at_step(n, robot_.pose(), faults_); line && !muted_) out_.pose(*line);
  if (streaming() && n % kStreamSteps == 0 && !muted_ && !faults_.serial_frozen(t))
    out_.serial(stream_frame(stream_ids_, robot_.sensors()));
  robot_.step(kStep, faults_.hazards(t));
  ++next_;
}

void Simulator::apply(const Command& c, double t) {
  if (c.kind == CommandKind::Unknown) {
    log_.say(LogTopic::UnknownOpcode, t, "unknown opcode " + std::to_string(c.value) + " skipped");
    return;
  }
  if (c.kind == CommandKind::Start) {
    robot_.start();
    start_seen_ = true;
    return;
  }
  if (robot_.mode() == OiMode::Off) {
    log_.say(LogTopic::IgnoredDrive, t, "command before Start ignored (the Open Interface is off)");
    return;
  }
  switch (c.kind) {
    case CommandKind::Safe: robot_.safe(); break;
    case CommandKind::Full: robot_.full(); break;
    case CommandKind::DriveDirect:
      if (c.right != c.raw_right || c.left != c.raw_left)
        log_.say(LogTopic::Clamped, t, "Drive Direct " + std::to_string(c.raw_right) + " " +
                                           std::to_string(c.raw_left) + " clamped to +-500 mm/s");
      if (!robot_.drive_direct(c.right, c.left))
        log_.say(LogTopic::IgnoredDrive, t, "Drive Direct ignored in passive mode");
      break;
    case CommandKind::Drive:
      log_.say(LogTopic::Unsupported, t, "Drive (137) is not supported; use Drive Direct (145)");
      break;
    case CommandKind::Stream: set_stream(c.ids, t); break;
    case CommandKind::PauseResume:
      if (c.value > 1) log_.say(LogTopic::Unsupported, t, "Pause/Resume with data byte " +
                                                          std::to_string(c.value) + " ignored");
      else streaming_ = c.value == 1;
      break;
    case CommandKind::Sensors: answer_sensors(c.ids.front(), t); break;
    default: break;
  }
}

void Simulator::set_stream(const std::vector<std::uint8_t>& ids, double t) {
  stream_ids_.clear();
  for (std::uint8_t id : ids) {
    const auto len = packet_length(id);
    if (!len) {
      log_.say(LogTopic::Packets, t, "packet " + std::to_string(id) + " unknown: dropped from the stream");
      continue;
    }
    std::vector<std::uint8_t> with = stream_ids_;
    with.push_back(id);
    if (stream_payload(with) > kMaxStreamPayload) {
      log_.say(LogTopic::Packets, t, "packet " + std::to_string(id) + " does not fit the frame: dropped");
      continue;
    }
    if (!packet_modelled(id))
      log_.say(LogTopic::Packets, t, "packet " + std::to_string(id) + " is not simulated: streamed as zeros");
    stream_ids_ = std::move(with);
  }
  streaming_ = true;
}

void Simulator::answer_sensors(std::uint8_t id, double t) {
  if (!packet_length(id)) {
    log_.say(LogTopic::Packets, t, "Sensors: packet " + std::to_string(id) + " unknown, no answer");
    return;
  }
  if (muted_) return;
  std::vector<std::uint8_t> data;
  append_packet(data, id, robot_.sensors());
  out_.serial(data);
}

}  // namespace kerf::sim
