// One name table per enum: the command line parses and lists these names,
// its errors quote them, and the demo panel, the bench and the reports print
// them. A new value is one line in its table.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace illum {

template <typename Enum>
struct NamedValue {
    Enum value;
    const char* name;
};

template <typename Enum, size_t N>
using NameTable = std::array<NamedValue<Enum>, N>;

template <typename Enum, size_t N>
const char* nameOf(const NameTable<Enum, N>& table, Enum value, const char* unknown = "?") {
    for (const NamedValue<Enum>& entry : table)
        if (entry.value == value) return entry.name;
    return unknown;
}

template <typename Enum, size_t N>
std::optional<Enum> valueNamed(const NameTable<Enum, N>& table, std::string_view name) {
    for (const NamedValue<Enum>& entry : table)
        if (name == entry.name) return entry.value;
    return std::nullopt;
}

// "flat, gouraud, phong" or "flat|gouraud|phong", for help texts and errors.
template <typename Enum, size_t N>
std::string namesList(const NameTable<Enum, N>& table, const char* separator) {
    std::string list;
    for (size_t i = 0; i < N; ++i) list += (i == 0 ? "" : separator) + std::string(table[i].name);
    return list;
}

}  // namespace illum
