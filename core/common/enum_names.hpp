// SPDX-License-Identifier: GPL-3.0-or-later
// One table of names per enum (header only, no dependency): to_string and
// the parser of every enum HydroCast writes to files, JSON or the command
// line read the same table, and a parse error lists the accepted names.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace hydrocast {

template <class E, std::size_t N>
struct EnumNames {
  std::array<std::pair<E, std::string_view>, N> items;

  /// The name of e; the first entry's name for a value not in the table.
  constexpr std::string_view name(E e) const {
    for (const auto& [v, n] : items)
      if (v == e) return n;
    return items[0].second;
  }
  constexpr std::optional<E> find(std::string_view s) const {
    for (const auto& [v, n] : items)
      if (n == s) return v;
    return std::nullopt;
  }
  /// "a, b, c": the accepted names, for error messages.
  std::string list() const {
    std::string out;
    for (const auto& [v, n] : items) {
      if (!out.empty()) out += ", ";
      out += n;
    }
    return out;
  }
  /// find() or throws Error("unknown <what> '<s>' (<list>)").
  template <class Error>
  E parse(std::string_view s, std::string_view what) const {
    if (const auto v = find(s)) return *v;
    throw Error("unknown " + std::string(what) + " '" + std::string(s) + "' (" + list() + ")");
  }
};

}  // namespace hydrocast
