// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace hydrocast::cli {

Options& Options::value(const std::string& name, const std::string& meta, const std::string& help,
                        std::optional<std::string> def, bool required) {
  order_.push_back(name);
  specs_[name] = Spec{meta, help, std::move(def), required, false};
  return *this;
}

Options& Options::flag(const std::string& name, const std::string& help) {
  order_.push_back(name);
  specs_[name] = Spec{"", help, std::nullopt, false, true};
  return *this;
}

bool Options::parse(const std::vector<std::string>& args) {
  for (size_t i = 0; i < args.size(); ++i) {
    std::string a = args[i];
    if (a == "--help" || a == "-h") {
      std::cout << usage();
      return false;
    }
    if (a.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + a + "' (see --help)");
    std::string name = a.substr(2);
    std::optional<std::string> inline_value;
    if (auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    auto it = specs_.find(name);
    if (it == specs_.end()) {
      std::string msg = "unknown option --";
      msg.append(name).append(" (see --help)");
      throw UsageError(msg);
    }
    given_.insert(name);
    if (it->second.is_flag) {
      if (inline_value) throw UsageError("option --" + name + " takes no value");
      values_[name] = "1";
      continue;
    }
    if (inline_value) {
      values_[name] = *inline_value;
    } else {
      if (i + 1 >= args.size()) throw UsageError("option --" + name + " needs a value " + it->second.meta);
      values_[name] = args[++i];
    }
  }
  for (const auto& [name, spec] : specs_) {
    if (spec.required && !values_.count(name))
      throw UsageError("missing required option --" + name + " " + spec.meta);
    if (!values_.count(name) && spec.def) values_[name] = *spec.def;
  }
  return true;
}

bool Options::has(const std::string& name) const { return values_.count(name) > 0; }

std::string Options::str(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw UsageError("missing option --" + name);
  return it->second;
}

double Options::num(const std::string& name) const {
  const std::string s = str(name);
  try {
    size_t pos = 0;
    double v = std::stod(s, &pos);
    if (pos != s.size()) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    throw UsageError("option --" + name + " needs a number, got '" + s + "'");
  }
}

long long Options::integer(const std::string& name) const {
  const std::string s = str(name);
  try {
    size_t pos = 0;
    long long v = std::stoll(s, &pos);
    if (pos != s.size()) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    throw UsageError("option --" + name + " needs an integer, got '" + s + "'");
  }
}

std::string Options::usage() const {
  std::ostringstream o;
  o << "usage: hydrocast-cli " << command_;
  for (const auto& n : order_) {
    const auto& s = specs_.at(n);
    std::string item = "--" + n + (s.is_flag ? "" : " " + s.meta);
    o << ' ' << (s.required ? item : "[" + item + "]");
  }
  o << "\n\n" << summary_ << "\n\noptions:\n";
  for (const auto& n : order_) {
    const auto& s = specs_.at(n);
    std::string left = "  --" + n + (s.is_flag ? "" : " " + s.meta);
    o << left;
    for (size_t k = left.size(); k < 28; ++k) o << ' ';
    o << ' ' << s.help;
    if (s.def) o << " (default " << *s.def << ")";
    o << '\n';
  }
  o << "  --help                      this text\n";
  return o.str();
}

std::map<std::string, CommandEntry>& registry() {
  static std::map<std::string, CommandEntry> r;
  return r;
}

Register::Register(const std::string& name, const std::string& summary, CommandFn fn) {
  registry()[name] = CommandEntry{summary, std::move(fn)};
}

static double now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

Progress::Progress(std::string label)
    : label_(std::move(label)), tty_(isatty(STDERR_FILENO)), start_(now_s()) {}

void Progress::update(double fraction, const std::string& detail) {
  if (!tty_) return;
  int pct = static_cast<int>(fraction * 100.0);
  if (pct == last_pct_ && detail.empty()) return;
  last_pct_ = pct;
  double el = now_s() - start_;
  double eta = fraction > 1e-3 ? el * (1.0 - fraction) / fraction : 0.0;
  int width = 30, filled = static_cast<int>(fraction * width);
  std::string bar(static_cast<size_t>(std::max(0, filled)), '#');
  bar.resize(static_cast<size_t>(width), '.');
  std::fprintf(stderr, "\r%s [%s] %3d%%  %.0f s, ETA %.0f s %s   ", label_.c_str(), bar.c_str(), pct, el, eta,
               detail.c_str());
  std::fflush(stderr);
}

void Progress::done() {
  if (tty_) std::fprintf(stderr, "\n");
}

}  // namespace hydrocast::cli
