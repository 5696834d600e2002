// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-cli: command registry and a small option parser shared by every
// command, so that the same option name means the same thing everywhere.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace hydrocast::cli {

/// A user error on the command line: printed as "hydrocast-cli CMD: message", exit 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Declared options of one command; parse() fills values and rejects unknown ones.
class Options {
 public:
  Options(std::string command, std::string summary)
      : command_(std::move(command)), summary_(std::move(summary)) {}
  /// An option that takes a value (--name VALUE or --name=VALUE).
  Options& value(const std::string& name, const std::string& meta, const std::string& help,
                 std::optional<std::string> def = std::nullopt, bool required = false);
  /// A flag without value.
  Options& flag(const std::string& name, const std::string& help);
  /// Returns false when --help was given (usage printed to stdout).
  bool parse(const std::vector<std::string>& args);

  bool has(const std::string& name) const;
  /// Whether the option was on the command line (has() is true for a default too).
  bool given(const std::string& name) const { return given_.count(name) > 0; }
  std::string str(const std::string& name) const;
  double num(const std::string& name) const;
  long long integer(const std::string& name) const;
  bool on(const std::string& name) const { return has(name); }
  std::string usage() const;
  const std::string& command() const { return command_; }

 private:
  struct Spec {
    std::string meta, help;
    std::optional<std::string> def;
    bool required = false;
    bool is_flag = false;
  };
  std::string command_, summary_;
  std::vector<std::string> order_;
  std::map<std::string, Spec> specs_;
  std::map<std::string, std::string> values_;
  std::set<std::string> given_;
};

using CommandFn = std::function<int(const std::vector<std::string>& args)>;

/// Registers a command at static-initialisation time; see commands' .cpp files.
struct Register {
  Register(const std::string& name, const std::string& summary, CommandFn fn);
};

struct CommandEntry {
  std::string summary;
  CommandFn fn;
};
std::map<std::string, CommandEntry>& registry();

/// A one-line progress bar on stderr when it is a terminal; silent otherwise.
class Progress {
 public:
  explicit Progress(std::string label);
  void update(double fraction, const std::string& detail = {});
  void done();

 private:
  std::string label_;
  bool tty_;
  double start_;
  int last_pct_ = -1;
};

}  // namespace hydrocast::cli
