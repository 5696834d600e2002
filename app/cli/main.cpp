// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-cli: the command-line front end of HydroCast.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"

using namespace hydrocast::cli;

static void print_commands() {
  std::cout
      << "usage: hydrocast-cli COMMAND [options]   (hydrocast-cli COMMAND --help for each)\n\ncommands:\n";
  for (const auto& [name, e] : registry()) {
    std::string left = "  " + name;
    left.resize(18, ' ');
    std::cout << left << e.summary << '\n';
  }
}

int main(int argc, char** argv) {
  if (argc < 2) {
    print_commands();
    return 2;
  }
  const std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    print_commands();
    return 0;
  }
  if (cmd == "--version") {
    std::cout << "hydrocast-cli 0.1.0\n";
    return 0;
  }
  auto it = registry().find(cmd);
  if (it == registry().end()) {
    std::cerr << "hydrocast-cli: unknown command '" << cmd << "'\n";
    print_commands();
    return 2;
  }
  std::vector<std::string> args(argv + 2, argv + argc);
  try {
    return it->second.fn(args);
  } catch (const UsageError& e) {
    std::cerr << "hydrocast-cli " << cmd << ": " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "hydrocast-cli " << cmd << ": error: " << e.what() << '\n';
    return 1;
  }
}
