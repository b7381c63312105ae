#include "sim/sensor_packets.hpp"

#include <array>
#include <stdexcept>

namespace kerf::sim {

namespace {

// Create 1 Open Interface, packets 0-42: data bytes of each (groups 0-6 first).
constexpr std::array<int, 43> kLengths = {
    26, 10, 6, 10, 14, 12, 52,                // groups 0-6
    1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,       // 7-18
    2, 2, 1, 2, 2, 1, 2, 2,                   // 19-26
    2, 2, 2, 2, 2, 1, 2, 1,                   // 27-34
    1, 1, 1, 1, 2, 2, 2, 2};                  // 35-42

struct Group {
  std::uint8_t first, last;
};
// The packets each group holds, in order.
constexpr std::array<Group, 7> kGroups = {
    Group{7, 26}, Group{7, 16}, Group{17, 20}, Group{21, 26}, Group{27, 34}, Group{35, 42},
    Group{7, 42}};

constexpr std::uint8_t kLastGroup = 6;

}  // namespace

std::optional<int> packet_length(std::uint8_t id) {
  if (id >= kLengths.size()) return std::nullopt;
  return kLengths[id];
}

bool packet_modelled(std::uint8_t id) {
  if (id == packet::kBumpsDrops || id == packet::kOvercurrents) return true;
  if (id > kLastGroup) return false;
  return kGroups[id].first <= packet::kOvercurrents && kGroups[id].last >= packet::kBumpsDrops;
}

void append_packet(std::vector<std::uint8_t>& out, std::uint8_t id, const SensorState& s) {
  const auto len = packet_length(id);
  if (!len) throw std::invalid_argument("append_packet: unknown packet " + std::to_string(id));
  if (id <= kLastGroup) {
    for (int p = kGroups[id].first; p <= kGroups[id].last; ++p)
      append_packet(out, static_cast<std::uint8_t>(p), s);
    return;
  }
  if (id == packet::kBumpsDrops) out.push_back(s.bumps_drops);
  else if (id == packet::kOvercurrents) out.push_back(s.overcurrents);
  else out.insert(out.end(), static_cast<std::size_t>(*len), 0);
}

int stream_payload(const std::vector<std::uint8_t>& ids) {
  int n = 0;
  for (std::uint8_t id : ids) n += 1 + packet_length(id).value_or(0);
  return n;
}

std::vector<std::uint8_t> stream_frame(const std::vector<std::uint8_t>& ids, const SensorState& s) {
  constexpr int kMaxPayload = 255;  // n is one byte
  const int n = stream_payload(ids);
  if (n > kMaxPayload) throw std::invalid_argument("stream_frame: packets do not fit one frame");
  std::vector<std::uint8_t> f{packet::kStreamHeader, static_cast<std::uint8_t>(n)};
  for (std::uint8_t id : ids) {
    f.push_back(id);
    append_packet(f, id, s);
  }
  unsigned sum = 0;
  for (std::uint8_t b : f) sum += b;
  f.push_back(static_cast<std::uint8_t>((256 - (sum & 0xFF)) & 0xFF));
  return f;
}

}  // namespace kerf::sim
