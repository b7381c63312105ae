#include "sim/pty.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace kerf::sim {

namespace {

[[noreturn]] void fail(const std::string& what) {
  throw OutputError("pseudo-terminal: " + what + ": " + std::strerror(errno));
}

void make_raw(int fd) {
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) fail("tcgetattr");
  ::cfmakeraw(&tio);
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) fail("tcsetattr");
}

}  // namespace

Pty::Pty() {
  master_.reset(::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC));
  if (!master_.valid()) fail("posix_openpt");
  const int master = master_.get();
  if (::grantpt(master) != 0) fail("grantpt");
  if (::unlockpt(master) != 0) fail("unlockpt");
  char name[128];
  if (::ptsname_r(master, name, sizeof name) != 0) fail("ptsname");
  slave_name_ = name;
  hold_.reset(::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC));
  if (!hold_.valid()) fail("open " + slave_name_);
  make_raw(hold_.get());  // the line discipline is the slave's: no echo, no line editing, 8 bits
  const int flags = ::fcntl(master, F_GETFL);
  if (flags < 0 || ::fcntl(master, F_SETFL, flags | O_NONBLOCK) != 0) fail("fcntl");
}

ReadStatus Pty::read(std::span<std::uint8_t> buf, std::size_t& got) {
  got = 0;
  const ssize_t n = ::read(master_.get(), buf.data(), buf.size());
  if (n > 0) {
    got = static_cast<std::size_t>(n);
    return ReadStatus::Data;
  }
  if (n < 0 && (errno == EAGAIN || errno == EINTR)) return ReadStatus::Nothing;
  // 0 or EIO: no slave is open any more.
  return holding() ? ReadStatus::Nothing : ReadStatus::PeerClosed;
}

bool Pty::write(std::span<const std::uint8_t> bytes) {
  const ssize_t n = ::write(master_.get(), bytes.data(), bytes.size());
  // A pty takes a short frame whole or not at all when it has room; a partial write of a
  // frame would desynchronise the reader, so it counts as a failure to report.
  return n == static_cast<ssize_t>(bytes.size());
}

LinkGuard::LinkGuard(std::string link, std::string target)
    : link_(std::move(link)), target_(std::move(target)) {
  struct stat st{};
  if (::lstat(link_.c_str(), &st) == 0) {
    if (!S_ISLNK(st.st_mode))
      throw OutputError(link_ + ": exists and is not a symbolic link; not replacing it");
    if (::unlink(link_.c_str()) != 0)
      throw OutputError(link_ + ": cannot remove the old link: " + std::strerror(errno));
  }
  if (::symlink(target_.c_str(), link_.c_str()) != 0)
    throw OutputError(link_ + ": cannot create the link: " + std::strerror(errno));
}

LinkGuard::~LinkGuard() {
  std::vector<char> buf(target_.size() + 2);
  const ssize_t n = ::readlink(link_.c_str(), buf.data(), buf.size());
  if (n == static_cast<ssize_t>(target_.size()) && std::string(buf.data(), static_cast<std::size_t>(n)) == target_)
    ::unlink(link_.c_str());
}

}  // namespace kerf::sim
