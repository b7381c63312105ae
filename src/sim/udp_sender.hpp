// Sends the pose feed's datagrams to 127.0.0.1:port. Fire and forget: a datagram nobody
// listens for is lost, as a motion-capture system's would be.
#pragma once

#include <netinet/in.h>

#include <string>

#include "sim/unique_fd.hpp"

namespace kerf::sim {

// Usage: UdpSender udp(port) (throws OutputError); udp.send(line) per datagram.
class UdpSender {
 public:
  explicit UdpSender(int port);

  bool send(const std::string& datagram);  // false if the kernel refused it

 private:
  UniqueFd fd_;
  sockaddr_in to_{};
};

}  // namespace kerf::sim
