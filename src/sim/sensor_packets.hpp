// The Create's sensor packets as the simulator answers them: packet 7 (bumps and wheel
// drops) and 14 (overcurrents) carry the robot's state; every other packet of the Create 1
// Open Interface (ids 0-42, groups 0-6 included) is answered with zero bytes of its length.
// Also the stream frame `19 n id data ... checksum`. Does NOT decide what to send or when.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace kerf::sim {

namespace packet {
inline constexpr std::uint8_t kBumpsDrops = 7;
inline constexpr std::uint8_t kOvercurrents = 14;
inline constexpr std::uint8_t kStreamHeader = 19;
// Packet 7 bits.
inline constexpr std::uint8_t kBumpRight = 0x01;
inline constexpr std::uint8_t kBumpLeft = 0x02;
inline constexpr std::uint8_t kDropRight = 0x04;
inline constexpr std::uint8_t kDropLeft = 0x08;
inline constexpr std::uint8_t kDropCaster = 0x10;
// Packet 14 bits (Create Open Interface: bit 4 left wheel, bit 3 right wheel).
inline constexpr std::uint8_t kOvercurrentLeft = 0x10;
inline constexpr std::uint8_t kOvercurrentRight = 0x08;
}  // namespace packet

struct SensorState {
  std::uint8_t bumps_drops = 0;   // packet 7
  std::uint8_t overcurrents = 0;  // packet 14
};

// Data bytes of packet `id`; nullopt for an id the Create 1 does not have.
std::optional<int> packet_length(std::uint8_t id);

// True for the packets whose bytes come from the robot's state (7, 14 and the groups that
// hold them); the others are all zero.
bool packet_modelled(std::uint8_t id);

// Appends packet id's data bytes (a group: its packets' bytes in order). id must be known.
void append_packet(std::vector<std::uint8_t>& out, std::uint8_t id, const SensorState& s);

// The frame for one stream period: 19, n, then id and data for each id, then the checksum
// that makes the low byte of the sum of all the frame's bytes zero. ids must all be known
// and their bytes (with the ids) must fit in n <= 255.
std::vector<std::uint8_t> stream_frame(const std::vector<std::uint8_t>& ids, const SensorState& s);

// Bytes between n and the checksum for these ids (ids plus their data).
int stream_payload(const std::vector<std::uint8_t>& ids);

}  // namespace kerf::sim
