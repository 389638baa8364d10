// Writes illum(1), the man page, to stdout: made at build time from the
// command line's own declarations (describeCommandLine, cli.h), so that it
// lists exactly the commands and flags that --help does. Installed with
// illum (third_party_cmake/IllumPackage.cmake).
#include <cstdio>
#include <string>

#include "cli.h"
#include "version.h"

namespace {

using illum::CommandDescription;
using illum::FlagDescription;

// Text as roff shows it: --help's wrapped lines joined (roff fills its own),
// backslashes and hyphens escaped, and no line starting as a request.
std::string roff(const std::string& text) {
    std::string out;
    bool space = false;
    for (char c : text) {
        if (c == '\n' || c == ' ' || c == '\t') {
            space = !out.empty();
            continue;
        }
        if (space) out += ' ';
        space = false;
        if (c == '\\') out += "\\e";
        else if (c == '-') out += "\\-";
        else out += c;
    }
    if (!out.empty() && (out[0] == '.' || out[0] == '\'')) out = "\\&" + out;
    return out;
}

std::string flagLine(const FlagDescription& flag) {
    std::string line;
    for (const std::string& name : flag.names) line += (line.empty() ? "" : ", ") + ("\\fB" + roff(name) + "\\fR");
    if (!flag.value.empty()) line += " \\fI" + roff(flag.value) + "\\fR";
    return line;
}

void printFlags(const std::vector<FlagDescription>& flags) {
    for (const FlagDescription& flag : flags)
        std::printf(".TP\n%s\n%s\n", flagLine(flag).c_str(), roff(flag.help).c_str());
}

}  // namespace

int main() {
    std::vector<CommandDescription> commands = illum::describeCommandLine();
    const CommandDescription& top = commands.front();
    std::printf(".TH ILLUM 1 \"\" \"illum %s\" \"User Commands\"\n", illum::versionNumber().c_str());
    std::printf(".SH NAME\nillum \\- %s\n", roff("the classic local illumination models over many lights, on Vulkan").c_str());
    std::printf(".SH SYNOPSIS\n.B illum\n\\fICOMMAND\\fR [\\fIOPTIONS\\fR] [\\fISCENE\\fR]\n.br\n.B illum\n\\fB\\-\\-version\\fR\n");
    std::printf(".SH DESCRIPTION\n%s\n.PP\n%s\n", roff(top.description).c_str(), roff(top.footer).c_str());
    std::printf(".SH OPTIONS\n");
    printFlags(top.flags);
    std::printf(".SH COMMANDS\n");
    for (size_t i = 1; i < commands.size(); ++i) {
        const CommandDescription& c = commands[i];
        std::string usage = "illum " + c.name + " [OPTIONS]";
        for (const FlagDescription& p : c.positionals) usage += " [" + p.names.front() + "]";
        std::printf(".SS \"%s\"\n%s.\n", roff(usage).c_str(), roff(c.description).c_str());
        if (!c.footer.empty()) std::printf(".PP\n%s\n", roff(c.footer).c_str());
        for (const FlagDescription& p : c.positionals)
            std::printf(".TP\n\\fI%s\\fR\n%s\n", roff(p.names.front()).c_str(), roff(p.help).c_str());
        printFlags(c.flags);
    }
    std::printf(".SH EXIT STATUS\n0 on success, 2 for a usage error (a bad flag or value), 1 for anything else "
                "(a bad scene, a device error), each with one line on standard error.\n");
    std::printf(".SH ENVIRONMENT\n.TP\n.B ILLUM_SHADER_DIR\n%s\n.TP\n.B LP_NUM_THREADS\n%s\n",
                roff("The folder of illum's SPIR-V shaders, in the place of PREFIX/share/illum/shaders.").c_str(),
                roff("How many threads Mesa's lavapipe renders with (Mesa's own setting).").c_str());
    std::printf(".SH FILES\n.TP\n.I PREFIX/share/illum/shaders\n%s\n.TP\n.I PREFIX/share/doc/illum\n%s\n",
                roff("The SPIR-V the build compiled, which illum finds from its own executable.").c_str(),
                roff("The README, the design and format documents (docs/), and example scenes (examples/).").c_str());
    return 0;
}
