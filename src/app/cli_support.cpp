#include "cli_support.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace illum {
namespace {

std::string lowerSuffix(const std::string& path) {
    size_t dot = path.rfind('.');
    std::string ext = dot == std::string::npos ? "" : path.substr(dot);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

}  // namespace

double parseNumber(const std::string& flag, const std::string& text, const char* what) {
    char* end = nullptr;
    double value = std::strtod(text.c_str(), &end);
    if (text.empty() || *end || !std::isfinite(value) || std::abs(value) > 1e9)
        throw UsageError(flag + ": '" + text + "' is not " + what);
    return value;
}

double parsePositive(const std::string& flag, const std::string& text) {
    double value = parseNumber(flag, text, "a positive number");
    if (!(value > 0.0)) throw UsageError(flag + ": '" + text + "' is not a positive number");
    return value;
}

void parseSize(const std::string& flag, const std::string& v, uint32_t& width, uint32_t& height) {
    size_t x = v.find('x');
    if (x == std::string::npos) throw UsageError(flag + ": '" + v + "' is not WxH (e.g. 1280x720)");
    width = parseInteger<uint32_t>(flag, v.substr(0, x), 1, 65536);
    height = parseInteger<uint32_t>(flag, v.substr(x + 1), 1, 65536);
}

std::string requireSuffix(const std::string& flag, const std::string& path, const char* suffix) {
    if (lowerSuffix(path) != suffix) throw UsageError(flag + ": '" + path + "' must end in " + suffix);
    return path;
}

DemoAction parseDemoAction(const std::string& text) {
    size_t first = text.find(':'), second = first == std::string::npos ? first : text.find(':', first + 1);
    if (second == std::string::npos) throw UsageError("--at: '" + text + "' is not FRAME:ACTION:VALUE");
    DemoAction action;
    action.frame = parseInteger<uint32_t>("--at", text.substr(0, first), 0, 1u << 30);
    std::string kind = text.substr(first + 1, second - first - 1), value = text.substr(second + 1);
    if (kind == "key") {
        action.kind = DemoAction::Kind::Key;
        bool known = false;
        for (const char* const* k = kDemoKeys; *k; ++k) known |= value == *k;
        if (!known) throw UsageError("--at: unknown key '" + value + "'");
        action.key = value;
    } else if (kind == "resize") {
        action.kind = DemoAction::Kind::Resize;
        parseSize("--at", value, action.width, action.height);
    } else if (kind == "screenshot") {
        action.kind = DemoAction::Kind::Screenshot;
        action.file = requireSuffix("--at", value, ".png");
    } else if (kind == "memory") {
        action.kind = DemoAction::Kind::Memory;
        action.label = value;
    } else if (kind == "explain") {
        action.kind = DemoAction::Kind::Explain;
        size_t comma = value.find(',');
        if (comma == std::string::npos) throw UsageError("--at: explain needs X,Y, not '" + value + "'");
        action.width = parseInteger<uint32_t>("--at", value.substr(0, comma), 0, 65535);
        action.height = parseInteger<uint32_t>("--at", value.substr(comma + 1), 0, 65535);
    } else {
        throw UsageError("--at: unknown action '" + kind + "' (key, resize, screenshot, memory, explain)");
    }
    return action;
}

std::string wrap(const std::string& text, size_t width) {
    std::string out, line;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find(' ', start);
        std::string word = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
        start = end == std::string::npos ? text.size() : end + 1;
        if (!line.empty() && line.size() + 1 + word.size() > width) {
            out += line + "\n";
            line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
    }
    return out + line;
}

size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string didYouMean(const CLI::App& app, const std::string& flag) {
    std::string best;
    size_t bestDistance = 3;
    for (const CLI::Option* option : app.get_options())
        for (const std::string& name : option->get_lnames()) {
            size_t d = editDistance(flag, "--" + name);
            if (d < bestDistance) bestDistance = d, best = "--" + name;
        }
    return best.empty() ? "" : "; did you mean " + best + "?";
}

void refuseLeftover(const CLI::App& app, const std::vector<std::string>& leftover) {
    if (leftover.empty()) return;
    const std::string& first = leftover.front();
    std::string command = app.get_name();
    if (first.size() > 1 && first[0] == '-') {
        std::string flag = first.substr(0, first.find('='));
        throw UsageError("unknown option '" + flag + "'" + didYouMean(app, flag) + " (see 'illum " + command +
                         " --help')");
    }
    throw UsageError("unexpected argument '" + first + "' (" +
                     (command == "devices" ? "see 'illum devices --help'" : "one SCENE only") + ")");
}

UsageError translate(const CLI::ParseError& error) {
    std::string what = error.what();
    std::string flag = what.rfind("-", 0) == 0 ? what.substr(0, what.find(':')) : "";
    if (dynamic_cast<const CLI::ArgumentMismatch*>(&error) && !flag.empty()) return UsageError(flag + ": missing value");
    return UsageError(what);
}

std::string commandHelp(const CLI::App& sub) {
    std::string text = sub.help(), alone = "Usage: " + sub.get_name() + " ";
    if (size_t at = text.find(alone); at != std::string::npos) text.replace(at, alone.size(), "Usage: illum " + sub.get_name() + " ");
    return text;
}

}  // namespace illum
