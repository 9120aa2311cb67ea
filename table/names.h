// One word per enumerator, both ways: how the table (and the script) spells a term. Each
// term's header keeps one list of {value, word} pairs; these look it up.
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <utility>

namespace ctl::table {

template <typename E, size_t N>
using NameList = std::array<std::pair<E, std::string_view>, N>;

template <typename E, size_t N>
constexpr std::string_view nameIn(const NameList<E, N>& names, E value) {
  for (const auto& [v, word] : names)
    if (v == value) return word;
  return names[0].second;  // unreachable for a listed value
}

template <typename E, size_t N>
constexpr std::optional<E> valueIn(const NameList<E, N>& names, std::string_view word) {
  for (const auto& [v, w] : names)
    if (w == word) return v;
  return std::nullopt;
}

}  // namespace ctl::table
