// The man page and bash's completion that the build generates from the
// command line's declarations (src/tools/): the man page lists every flag
// that each command's --help does, and the completion offers every command,
// every flag, and every value of each enum flag's name table.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <sstream>
#include <set>
#include <string>
#include <vector>

#include "colour_encoding.h"
#include "render_settings.h"
#include "run_illum.h"
#include "scene.h"
#include "scene_loader.h"

namespace illum::test {
namespace {

// The flags a --help text lists, from its option lines ("  --shading flat|...").
std::set<std::string> helpFlags(const std::string& help) {
    std::set<std::string> flags;
    std::regex flag(R"((^|[ ,])(--?[a-z][a-z0-9-]*))");
    std::istringstream lines(help);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("  -", 0) != 0) continue;  // an option's first line
        std::string names = line.substr(0, line.find("  ", 2));
        for (auto m = std::sregex_iterator(names.begin(), names.end(), flag); m != std::sregex_iterator(); ++m)
            flags.insert((*m)[2]);
    }
    return flags;
}

std::string roffEscaped(const std::string& flag) {
    std::string out;
    for (char c : flag) out += c == '-' ? std::string("\\-") : std::string(1, c);
    return out;
}

const std::vector<std::string> kCommands = {"render", "demo", "bench", "explain", "devices"};

TEST(HelpFiles, TheManPageListsEveryFlagThatHelpDoes) {
    const std::string page = slurp(ILLUM_MAN_PAGE);
    ASSERT_NE(page.find(".TH ILLUM 1"), std::string::npos) << ILLUM_MAN_PAGE;
    size_t checked = 0;
    for (const std::string& command : {std::string(""), kCommands[0], kCommands[1], kCommands[2], kCommands[3], kCommands[4]}) {
        Outcome help = command.empty() ? runIllum({"--help"}) : runIllum({command, "--help"});
        ASSERT_EQ(help.status, 0) << command << ": " << help.err;
        std::set<std::string> flags = helpFlags(help.out);
        EXPECT_GT(flags.size(), 1u) << command;
        // Each command's flags in its own section: from its heading to the next.
        size_t from = command.empty() ? page.find(".SH OPTIONS") : page.find(".SS \"illum " + command + " ");
        ASSERT_NE(from, std::string::npos) << command;
        size_t to = page.find(command.empty() ? ".SH COMMANDS" : ".SS", from + 1);
        std::string section = page.substr(from, to == std::string::npos ? std::string::npos : to - from);
        for (const std::string& flag : flags) {
            EXPECT_NE(section.find("\\fB" + roffEscaped(flag) + "\\fR"), std::string::npos)
                << "illum " << command << ": " << flag << " is not in the man page's section";
            ++checked;
        }
    }
    EXPECT_GT(checked, 60u);
}

// What the completion offers where the command line is `words` and the
// last word is being typed: bash runs the generated script's function.
std::set<std::string> completions(const std::vector<std::string>& words) {
    std::string array;
    for (const std::string& w : words) array += " " + shellQuote(w);
    std::string script = "source " + shellQuote(ILLUM_BASH_COMPLETION) + "; COMP_WORDS=(" + array +
                         "); COMP_CWORD=" + std::to_string(words.size() - 1) +
                         "; _illum; printf '%s\\n' \"${COMPREPLY[@]}\"";
    std::string out = testing::TempDir() + "/completion.out";
    int status = std::system(("bash -c " + shellQuote(script) + " >" + shellQuote(out)).c_str());
    EXPECT_EQ(status, 0) << script;
    std::set<std::string> offered;
    std::istringstream lines(slurp(out));
    for (std::string line; std::getline(lines, line);)
        if (!line.empty()) offered.insert(line);
    return offered;
}

template <typename Table>
std::set<std::string> namesOf(const Table& table) {
    std::set<std::string> names;
    for (const auto& entry : table) names.insert(entry.name);
    return names;
}

TEST(HelpFiles, CompletionOffersEveryCommandFlagAndEnumValue) {
    std::set<std::string> top = completions({"illum", ""});
    for (const std::string& command : kCommands) EXPECT_EQ(top.count(command), 1u) << command;
    EXPECT_EQ(top.count("--version"), 1u);
    // Every flag of a command, as its --help lists them.
    for (const std::string& command : kCommands) {
        std::set<std::string> offered = completions({"illum", command, "-"});
        for (const std::string& flag : helpFlags(runIllum({command, "--help"}).out))
            EXPECT_EQ(offered.count(flag), 1u) << "illum " << command << " " << flag;
    }
    // Each enum flag's values: its name table, whole.
    struct Case {
        std::vector<std::string> words;
        std::set<std::string> values;
    };
    const std::vector<Case> cases = {
        {{"illum", "render", "--shading", ""}, namesOf(kShadingNames)},
        {{"illum", "demo", "--shading", ""}, namesOf(kShadingNames)},
        {{"illum", "bench", "--shading", ""}, namesOf(kShadingNames)},
        {{"illum", "render", "--specular", ""}, namesOf(kSpecularNames)},
        {{"illum", "render", "--view", ""}, namesOf(kViewNames)},
        {{"illum", "bench", "--culling", ""}, namesOf(kCullingNames)},
        {{"illum", "render", "--gbuffer", ""}, namesOf(kGBufferNames)},
        {{"illum", "bench", "--gbuffer", ""}, namesOf(kGBufferNames)},
        {{"illum", "render", "--rays", ""}, namesOf(kRayPathNames)},
        {{"illum", "render", "--shadows", ""}, namesOf(kShadowChoiceNames)},
        {{"illum", "render", "--tonemap", ""}, namesOf(kToneMapNames)},
        {{"illum", "render", "--background", ""}, namesOf(kBackgroundNames)},
        {{"illum", "render", "--encoding", ""}, namesOf(kEncodingNames)},
    };
    for (const Case& c : cases) EXPECT_EQ(completions(c.words), c.values) << c.words[1] << " " << c.words[2];
    // A list goes on after its last comma.
    EXPECT_EQ(completions({"illum", "render", "--shading", "flat,g"}), std::set<std::string>{"flat,gouraud"});
}

}  // namespace
}  // namespace illum::test
