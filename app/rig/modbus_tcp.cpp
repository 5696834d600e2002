// SPDX-License-Identifier: GPL-3.0-or-later
#include "modbus_tcp.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace hydrocast::rigdev {
namespace {

constexpr std::size_t kMbap = 7;         // transaction (2), protocol (2), length (2), unit (1)
constexpr std::size_t kMaxLength = 254;  // unit + the largest PDU (253 bytes)

void non_blocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK); }

uint16_t be16(const std::string& s, std::size_t at) {
  return static_cast<uint16_t>((static_cast<uint8_t>(s[at]) << 8) | static_cast<uint8_t>(s[at + 1]));
}

}  // namespace

TcpServer::TcpServer(uint16_t port) {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (listen_fd_ < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // the loopback address only
  a.sin_port = htons(port);
  if (::bind(listen_fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0 ||
      ::listen(listen_fd_, 4) != 0) {
    const std::string err = std::strerror(errno);
    ::close(listen_fd_);
    throw std::runtime_error("cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + err);
  }
  socklen_t len = sizeof a;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
  non_blocking(listen_fd_);
}

TcpServer::~TcpServer() {
  drop_clients();
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

void TcpServer::close_client(std::size_t k) {
  ::close(clients_[k].fd);
  clients_.erase(clients_.begin() + static_cast<std::ptrdiff_t>(k));
}

void TcpServer::drop_clients() {
  while (!clients_.empty()) close_client(clients_.size() - 1);
}

void TcpServer::io(int wait_us, const Handler& serve) {
  std::vector<pollfd> fds;
  fds.push_back({listen_fd_, POLLIN, 0});
  for (const Client& c : clients_)
    fds.push_back({c.fd, static_cast<short>(POLLIN | (c.tx.empty() ? 0 : POLLOUT)), 0});
  // poll() counts in milliseconds: a shorter wait is a busy check
  const int r = ::poll(fds.data(), fds.size(), wait_us >= 1000 ? wait_us / 1000 : 0);
  if (r < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
  if (r <= 0 && wait_us > 0 && wait_us < 1000) ::usleep(static_cast<useconds_t>(wait_us));
  if (fds[0].revents & POLLIN) {
    for (;;) {
      const int fd = ::accept(listen_fd_, nullptr, nullptr);
      if (fd < 0) break;
      non_blocking(fd);
      const int one = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);  // an answer goes out at once
      clients_.push_back({fd, {}, {}});
    }
  }
  for (std::size_t k = clients_.size(); k-- > 0;) {
    Client& c = clients_[k];
    char buf[4096];
    bool gone = false;
    for (;;) {
      const ssize_t n = ::read(c.fd, buf, sizeof buf);
      if (n > 0) {
        c.rx.append(buf, static_cast<std::size_t>(n));
        continue;
      }
      if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) gone = true;
      break;
    }
    // every complete request: MBAP header, then length - 1 bytes of PDU
    while (c.rx.size() >= kMbap) {
      const uint16_t protocol = be16(c.rx, 2), length = be16(c.rx, 4);
      if (protocol != 0 || length < 2 || length > kMaxLength) {
        gone = true;  // not Modbus TCP: the connection is dropped, as a device does
        break;
      }
      if (c.rx.size() < 6u + length) break;
      const std::string pdu = c.rx.substr(kMbap, length - 1u);
      const auto unit = static_cast<uint8_t>(c.rx[6]);
      const std::string tid = c.rx.substr(0, 2);
      c.rx.erase(0, 6u + length);
      const std::string answer = serve(unit, pdu);
      if (answer.empty()) continue;
      const auto l = static_cast<uint16_t>(answer.size() + 1);
      c.tx += tid;
      c.tx += std::string("\0\0", 2);
      c.tx += static_cast<char>(l >> 8);
      c.tx += static_cast<char>(l & 0xFF);
      c.tx += static_cast<char>(unit);
      c.tx += answer;
    }
    while (!c.tx.empty() && !gone) {
      const ssize_t w = ::send(c.fd, c.tx.data(), c.tx.size(), MSG_NOSIGNAL);
      if (w > 0) {
        c.tx.erase(0, static_cast<std::size_t>(w));
        continue;
      }
      if (w < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) gone = true;
      break;
    }
    if (gone) close_client(k);
  }
}

}  // namespace hydrocast::rigdev
