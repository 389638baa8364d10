// What the command line's declarations (cli.cpp) stand on: the parsers of
// the values flags take, each throwing a one-line UsageError that names the
// flag, the help text's line breaks, and CLI11's own errors and leftovers
// turned into illum's.
#pragma once

#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "demo_command.h"
#include "errors.h"
#include "named_values.h"

namespace illum {

template <typename T>
T parseInteger(const std::string& flag, const std::string& text, T minimum, T maximum) {
    T value{};
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    bool negative = !text.empty() && text[0] == '-';
    std::string range = " is out of range [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "]";
    if (ec == std::errc::result_out_of_range || (negative && ec != std::errc() && std::is_unsigned_v<T>))
        throw UsageError(flag + ": " + text + range);
    if (ec != std::errc() || ptr != text.data() + text.size())
        throw UsageError(flag + ": '" + text + "' is not a whole number");
    if (value < minimum || value > maximum) throw UsageError(flag + ": " + text + range);
    return value;
}

double parseNumber(const std::string& flag, const std::string& text, const char* what);
double parsePositive(const std::string& flag, const std::string& text);
void parseSize(const std::string& flag, const std::string& text, uint32_t& width, uint32_t& height);
// `path` when it ends in `suffix` (".png"; any case).
std::string requireSuffix(const std::string& flag, const std::string& path, const char* suffix);
// --at's FRAME:key:NAME, FRAME:resize:WxH, FRAME:screenshot:FILE or FRAME:memory:LABEL.
DemoAction parseDemoAction(const std::string& text);

// One of a name table's names; `what` says what it names ("method").
template <typename Enum, size_t N>
Enum parseChoice(const std::string& flag, const std::string& text, const NameTable<Enum, N>& table, const char* what) {
    if (std::optional<Enum> value = valueNamed(table, text)) return *value;
    throw UsageError(flag + ": unknown " + what + " '" + text + "' (" + namesList(table, ", ") + ")");
}

template <typename Enum, size_t N>
std::string choices(const NameTable<Enum, N>& table) {
    return namesList(table, "|");
}

constexpr size_t kHelpColumn = 32, kHelpWidth = 80;
// Words broken into lines of at most `width` (CLI11 indents each new line
// under the first).
std::string wrap(const std::string& text, size_t width = kHelpWidth - kHelpColumn);

// "; did you mean --shading?" for a flag two edits or fewer from one of `app`'s.
std::string didYouMean(const CLI::App& app, const std::string& flag);
size_t editDistance(const std::string& a, const std::string& b);
// An argument CLI11 left over: an unknown option, or a second SCENE.
void refuseLeftover(const CLI::App& app, const std::vector<std::string>& leftover);
// CLI11's own errors. Their texts differ between releases; illum's do not.
UsageError translate(const CLI::ParseError& error);
// A command's --help, its usage line naming illum (CLI11 2.1 names the command alone).
std::string commandHelp(const CLI::App& sub);

}  // namespace illum
