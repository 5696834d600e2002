// SPDX-License-Identifier: GPL-3.0-or-later
#include "link.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace hydrocast::rigdev {
namespace {

std::runtime_error sys_error(const std::string& what) {
  return std::runtime_error(what + ": " + std::strerror(errno));
}

void make_raw(int fd) {
  termios t{};
  if (tcgetattr(fd, &t) != 0) return;  // not a terminal (a FIFO in tests): nothing to set
  cfmakeraw(&t);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  tcsetattr(fd, TCSANOW, &t);
}

}  // namespace

Link Link::create_pty(const std::string& path) {
  Link l;
  l.kind_ = Kind::pty;
  l.fd_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (l.fd_ < 0) throw sys_error("posix_openpt");
  if (grantpt(l.fd_) != 0 || unlockpt(l.fd_) != 0) throw sys_error("grantpt/unlockpt");
  const char* slave = ptsname(l.fd_);
  if (slave == nullptr) throw sys_error("ptsname");
  l.name_ = slave;
  // The line discipline sits on the slave side: set it raw (no echo, no CR/LF
  // mapping) before the host opens it, so that early bytes pass untouched.
  const int s = ::open(slave, O_RDWR | O_NOCTTY);
  if (s < 0) throw sys_error(std::string("open ") + slave);
  make_raw(s);
  ::close(s);
  make_raw(l.fd_);
  std::error_code ec;
  std::filesystem::remove(path, ec);
  std::filesystem::create_symlink(slave, path, ec);
  if (ec) throw std::runtime_error("cannot create the link " + path + " -> " + slave + ": " + ec.message());
  l.link_path_ = path;
  return l;
}

Link Link::open_device(const std::string& path) {
  Link l;
  l.kind_ = Kind::device;
  l.fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (l.fd_ < 0) throw sys_error("open " + path);
  make_raw(l.fd_);
  l.name_ = path;
  return l;
}

Link::Link(Link&& o) noexcept { *this = std::move(o); }

Link& Link::operator=(Link&& o) noexcept {
  if (this != &o) {
    close();
    kind_ = o.kind_;
    fd_ = o.fd_;
    name_ = std::move(o.name_);
    link_path_ = std::move(o.link_path_);
    o.fd_ = -1;
    o.link_path_.clear();
  }
  return *this;
}

Link::~Link() { close(); }

bool Link::peer_present() const {
  if (fd_ < 0) return false;
  if (kind_ == Kind::device) return true;
  pollfd p{fd_, POLLOUT, 0};
  if (::poll(&p, 1, 0) < 0) return false;
  return (p.revents & POLLHUP) == 0;
}

std::size_t Link::read(char* buf, std::size_t cap, int timeout_us) {
  if (fd_ < 0) {
    ::usleep(static_cast<useconds_t>(timeout_us));
    return 0;
  }
  pollfd p{fd_, POLLIN, 0};
  timespec ts{0, static_cast<long>(timeout_us) * 1000L};
  const int r = ::ppoll(&p, 1, &ts, nullptr);
  if (r <= 0) return 0;
  if ((p.revents & POLLIN) == 0) {
    // POLLHUP alone: no host on the pty; do not spin
    if (p.revents & POLLHUP) {
      timespec rest = ts;
      ::nanosleep(&rest, nullptr);
    }
    return 0;
  }
  const ssize_t n = ::read(fd_, buf, cap);
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

std::size_t Link::write(const char* data, std::size_t size) {
  if (fd_ < 0 || size == 0) return 0;
  const ssize_t n = ::write(fd_, data, size);
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

void Link::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!link_path_.empty()) {
    std::error_code ec;
    std::filesystem::remove(link_path_, ec);
    link_path_.clear();
  }
}

}  // namespace hydrocast::rigdev
