// Sends the pose feed's datagrams to 127.0.0.1:port. Fire and forget: a datagram nobody
// listens for is lost, as a motion-capture system's would be.
#pragma once

#include <netinet/in.h>

#include <string>

namespace kerf::sim {

// Usage: UdpSender udp(port) (throws OutputError); udp.send(line) per datagram.
class UdpSender {
 public:
  explicit UdpSender(int port);
  ~UdpSender();
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;

  bool send(const std::string& datagram);  // false if the kernel refused it

 private:
  int fd_ = -1;
  sockaddr_in to_{};
};

}  // namespace kerf::sim
