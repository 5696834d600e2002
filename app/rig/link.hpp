// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-rig's end of the serial link: a pseudo-terminal whose slave side
// is published as a symlink (--link), or an existing character device such
// as one end of a socat pair (--device). POSIX only: this belongs to the
// simulated device, never to core/.
#pragma once

#include <cstddef>
#include <string>

namespace hydrocast::rigdev {

class Link {
 public:
  enum class Kind { pty, device };

  /// A new pseudo-terminal in raw mode with a symlink to its slave at `path`
  /// (an existing symlink there is replaced). Throws std::runtime_error.
  static Link create_pty(const std::string& path);
  /// Opens an existing device (raw mode). Throws std::runtime_error.
  static Link open_device(const std::string& path);

  Link() = default;
  Link(Link&& o) noexcept;
  Link& operator=(Link&& o) noexcept;
  Link(const Link&) = delete;
  Link& operator=(const Link&) = delete;
  ~Link();

  bool is_open() const { return fd_ >= 0; }
  /// The slave's name (pty) or the device path.
  const std::string& name() const { return name_; }
  /// False while nobody has the pty's slave open (the host is not connected).
  /// Always true for a device.
  bool peer_present() const;
  /// Waits up to timeout_us for input; returns the bytes read (0: none).
  std::size_t read(char* buf, std::size_t cap, int timeout_us);
  /// Non-blocking write; returns the bytes accepted (0 when the link is full).
  std::size_t write(const char* data, std::size_t size);
  /// Closes the link; for a pty also removes the symlink.
  void close();

 private:
  Kind kind_ = Kind::pty;
  int fd_ = -1;
  std::string name_, link_path_;
};

}  // namespace hydrocast::rigdev
