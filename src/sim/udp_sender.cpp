#include "sim/udp_sender.hpp"

#include <arpa/inet.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "sim/output_file.hpp"

namespace kerf::sim {

UdpSender::UdpSender(int port) {
  constexpr int kMaxPort = 65535;
  if (port < 1 || port > kMaxPort) throw OutputError("pose port " + std::to_string(port) + " is not in 1-65535");
  fd_.reset(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0));
  if (!fd_.valid()) throw OutputError(std::string("pose feed: socket: ") + std::strerror(errno));
  to_.sin_family = AF_INET;
  to_.sin_port = htons(static_cast<std::uint16_t>(port));
  to_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
}

bool UdpSender::send(const std::string& datagram) {
  const ssize_t n = ::sendto(fd_.get(), datagram.data(), datagram.size(), 0,
                             reinterpret_cast<const sockaddr*>(&to_), sizeof to_);
  return n == static_cast<ssize_t>(datagram.size());
}

}  // namespace kerf::sim
