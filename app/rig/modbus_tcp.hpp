// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-rig --wire modbus-tcp: the twin's register map (docs/modbus.md)
// served as Modbus TCP on the loopback address only (127.0.0.1), never on
// another interface: a test peer, not a device on the plant network. Each
// request is an MBAP header (transaction id, protocol 0, length, unit id)
// and a PDU; the PDU is answered by the same register bank as the RTU slave
// (the unit id 0 or 255, as TCP gateways send, counts as the slave's own).
// Several clients at once; POSIX sockets, non-blocking.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace hydrocast::rigdev {

class TcpServer {
 public:
  /// Listens on 127.0.0.1:port (0: a free port, see port()). Throws std::runtime_error.
  explicit TcpServer(uint16_t port);
  ~TcpServer();
  TcpServer(const TcpServer&) = delete;
  TcpServer& operator=(const TcpServer&) = delete;

  uint16_t port() const { return port_; }
  /// Whether a client is connected.
  bool connected() const { return !clients_.empty(); }
  std::size_t clients() const { return clients_.size(); }

  /// One request's PDU for a unit: the answer's PDU (empty: no answer).
  using Handler = std::function<std::string(uint8_t unit, std::string_view pdu)>;
  /// Waits up to wait_us for connections and requests, answers every complete request, writes out.
  void io(int wait_us, const Handler& serve);
  /// Closes every client connection (the listening socket stays).
  void drop_clients();

 private:
  struct Client {
    int fd = -1;
    std::string rx, tx;
  };
  void close_client(std::size_t k);
  int listen_fd_ = -1;
  uint16_t port_ = 0;
  std::vector<Client> clients_;
};

}  // namespace hydrocast::rigdev
