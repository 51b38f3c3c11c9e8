#pragma once
// One table of (value, name) rows per enum, read both ways: the name a value prints as and
// the value a name parses to come from the same rows, so a new enumerator is added in one
// place and the printed and parsed names cannot drift apart. Header only, no Qt, so every
// layer (protocol, ident, control, experiment) can use it from the bottom of core.

#include <cstddef>
#include <optional>
#include <string_view>

namespace piezo::math {

template <class E>
struct EnumName {
    E value;
    const char* name;
};

/// The name of `value` in `table`; `unknown` for a value the table lacks.
template <class E, std::size_t N>
constexpr const char* nameOf(const EnumName<E> (&table)[N], E value, const char* unknown = "?") {
    for (const auto& row : table)
        if (row.value == value)
            return row.name;
    return unknown;
}

/// The value named `name` in `table` (exact, case-sensitive); nullopt for any other text.
template <class E, std::size_t N>
constexpr std::optional<E> valueOf(const EnumName<E> (&table)[N], std::string_view name) {
    for (const auto& row : table)
        if (name == row.name)
            return row.value;
    return std::nullopt;
}

}  // namespace piezo::math
