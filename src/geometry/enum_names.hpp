// SPDX-License-Identifier: MIT
// The names of an enumeration in one table, read both ways: value -> name (reports, CSVs,
// JSON) and name -> value (the command line, CSVs read back).  A table is a std::array of
// rows, each a struct with a `value` and a `name` (EnumName, or a wider row that also carries
// other per-value texts, e.g. exudation/criterion.cpp's quality and score names).  In the
// lowest floor because every floor names enums of its own (geometry's dihedral conventions,
// pointsets' generators, quality's shape classes, exudation's criteria, orders and checks).
#pragma once
#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>

namespace sliverkit::geometry {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

/// The row of `value`, nullptr when the table has none.
template <class Row, std::size_t N>
constexpr const Row* row_of(const std::array<Row, N>& table, decltype(Row::value) value) {
  for (const Row& r : table)
    if (r.value == value) return &r;
  return nullptr;
}

/// The name of `value`; "?" when the table has none.
template <class Row, std::size_t N>
constexpr const char* name_of(const std::array<Row, N>& table, decltype(Row::value) value) {
  const Row* r = row_of(table, value);
  return r ? r->name : "?";
}

/// The value called `name` (exactly, case-sensitive), if any.
template <class Row, std::size_t N>
std::optional<decltype(Row::value)> value_named(const std::array<Row, N>& table, const std::string& name) {
  for (const Row& r : table)
    if (name == r.name) return r.value;
  return std::nullopt;
}

/// The value called `name`; otherwise throws std::invalid_argument
/// "unknown <what> '<name>' (<first>, <second>, ...)", the names in the table's order.
template <class Row, std::size_t N>
decltype(Row::value) parse_name(const std::array<Row, N>& table, const std::string& name, const std::string& what) {
  if (const auto v = value_named(table, name)) return *v;
  std::string known;
  for (const Row& r : table) known += (known.empty() ? "" : ", ") + std::string(r.name);
  throw std::invalid_argument("unknown " + what + " '" + name + "' (" + known + ")");
}

}  // namespace sliverkit::geometry
