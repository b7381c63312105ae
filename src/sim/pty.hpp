// The simulator's end of the serial link: a fresh pseudo-terminal in raw mode. The master
// stays with the simulator; the peer (kerf-run) opens the slave by name.
// Does NOT parse or frame anything.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "sim/output_file.hpp"
#include "sim/unique_fd.hpp"

namespace kerf::sim {

enum class ReadStatus { Data, Nothing, PeerClosed };

// Usage: Pty pty; publish pty.slave_name(); read() and write() the master (non-blocking);
// once the peer has surely opened the slave (a Start came through), release_hold() so that
// the peer closing shows as ReadStatus::PeerClosed. Until then the Pty keeps a slave
// descriptor of its own: with no slave open Linux reports a hang-up at once and forever.
class Pty {
 public:
  Pty();  // throws OutputError

  const std::string& slave_name() const { return slave_name_; }
  int master_fd() const { return master_.get(); }
  void release_hold() { hold_.reset(); }
  bool holding() const { return hold_.valid(); }

  // Reads what is there into buf (at most its size); `got` is set to the count.
  ReadStatus read(std::span<std::uint8_t> buf, std::size_t& got);
  // Writes all or nothing of bytes; false if the link's buffer is full (the peer is not
  // reading), as a UART drops what nobody takes.
  bool write(std::span<const std::uint8_t> bytes);

 private:
  UniqueFd master_;
  UniqueFd hold_;  // our own slave descriptor, until release_hold()
  std::string slave_name_;
};

// Makes `link` a symbolic link to `target` for the Pty's life: a symlink already there
// (stale from an earlier run) is replaced, anything else is refused (OutputError). The
// destructor removes the link if it still points to target.
class LinkGuard {
 public:
  LinkGuard(std::string link, std::string target);
  ~LinkGuard();
  LinkGuard(const LinkGuard&) = delete;
  LinkGuard& operator=(const LinkGuard&) = delete;

 private:
  std::string link_, target_;
};

}  // namespace kerf::sim
