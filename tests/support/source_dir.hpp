// SPDX-License-Identifier: GPL-3.0-or-later
// The source tree's root for tests that read the repository's files
// (resources/, docs/, translations/). It comes from HC_SOURCE_DIR in the
// environment, which ctest sets for every test, and is never compiled in: an
// object file that does not depend on where the tree was cloned is one a
// compiler cache can reuse in another clone.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace hctest {

/// HC_SOURCE_DIR from the environment; a test run outside ctest without it stops with a message.
inline std::string source_dir() {
  const char* d = std::getenv("HC_SOURCE_DIR");
  if (d == nullptr || *d == '\0') {
    std::fputs("HC_SOURCE_DIR is not set: run the test through ctest or set it to the source tree\n", stderr);
    std::abort();
  }
  return d;
}

}  // namespace hctest
