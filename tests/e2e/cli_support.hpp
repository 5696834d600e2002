// SPDX-License-Identifier: GPL-3.0-or-later
// What the end-to-end tests of hydrocast-cli share: the environment's folders,
// reading a file whole, and running a command with its output captured.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace hctest::e2e {

inline std::string env(const char* k, const char* def) {
  const char* v = std::getenv(k);
  return v ? v : def;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct CmdResult {
  int code = -1;
  std::string out, err;
};

/// Runs `cmd` through the shell with stdout and stderr into files of `dir`.
inline CmdResult run(const std::string& cmd, const std::filesystem::path& dir) {
  const std::filesystem::path o = dir / "cmd.out", e = dir / "cmd.err";
  const int rc = std::system((cmd + " > " + o.string() + " 2> " + e.string()).c_str());
  CmdResult r;
  r.code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = slurp(o);
  r.err = slurp(e);
  return r;
}

}  // namespace hctest::e2e
