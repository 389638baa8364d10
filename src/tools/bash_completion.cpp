// Writes bash's completion for illum to stdout: made at build time from the
// command line's own declarations (describeCommandLine, cli.h), so that it
// offers exactly the commands, flags and values that --help lists, each
// enum flag's values from the name table its --help is made of. Installed
// with illum (third_party_cmake/IllumPackage.cmake).
#include <cstdio>
#include <string>

#include "cli.h"

namespace {

using illum::CommandDescription;
using illum::FlagDescription;

std::string joined(const std::vector<std::string>& words) {
    std::string out;
    for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
    return out;
}

// The case arms of one command: after a flag with choices, its choices;
// after a flag with another value, files; and the flags themselves.
void printCommand(const CommandDescription& c) {
    std::vector<std::string> flags;
    for (const FlagDescription& f : c.flags) flags.insert(flags.end(), f.names.begin(), f.names.end());
    std::printf("    %s)\n        flags=\"%s\"\n        case \"$prev\" in\n", c.name.c_str(), joined(flags).c_str());
    for (const FlagDescription& f : c.flags) {
        if (f.value.empty()) continue;
        std::vector<std::string> choices = illum::valueChoices(f.value);
        std::string pattern;
        for (const std::string& name : f.names) pattern += (pattern.empty() ? "" : "|") + name;
        if (!choices.empty())
            std::printf("            %s) choices=\"%s\" ;;\n", pattern.c_str(), joined(choices).c_str());
        else
            std::printf("            %s) takesValue=1 ;;\n", pattern.c_str());
    }
    std::printf("        esac\n        ;;\n");
}

}  // namespace

int main() {
    std::vector<CommandDescription> commands = illum::describeCommandLine();
    std::vector<std::string> names;
    for (size_t i = 1; i < commands.size(); ++i) names.push_back(commands[i].name);
    std::vector<std::string> topFlags;
    for (const FlagDescription& f : commands.front().flags) topFlags.insert(topFlags.end(), f.names.begin(), f.names.end());
    std::printf("# bash completion for illum: generated from its command line's declarations at build time\n"
                "# (src/tools/bash_completion.cpp); edit src/app/cli.cpp, not this.\n"
                "_illum() {\n"
                "    local cur=\"${COMP_WORDS[COMP_CWORD]}\" prev=\"${COMP_WORDS[COMP_CWORD-1]}\"\n"
                "    local command=\"\" word flags=\"\" choices=\"\" takesValue=0\n"
                "    for word in \"${COMP_WORDS[@]:1:COMP_CWORD-1}\"; do\n"
                "        case \"$word\" in %s) command=\"$word\"; break ;; esac\n"
                "    done\n"
                "    if [[ -z \"$command\" ]]; then\n"
                "        COMPREPLY=($(compgen -W \"%s %s\" -- \"$cur\"))\n"
                "        return\n"
                "    fi\n"
                "    case \"$command\" in\n",
                [&] {
                    std::string pattern;
                    for (const std::string& n : names) pattern += (pattern.empty() ? "" : "|") + n;
                    return pattern;
                }().c_str(),
                joined(names).c_str(), joined(topFlags).c_str());
    for (size_t i = 1; i < commands.size(); ++i) printCommand(commands[i]);
    std::printf("    esac\n"
                "    if [[ -n \"$choices\" ]]; then\n"
                "        # A list (--shading flat,phong): the word after the last comma.\n"
                "        local done=\"\"\n"
                "        [[ \"$cur\" == *,* ]] && done=\"${cur%%,*},\"\n"
                "        COMPREPLY=($(compgen -P \"$done\" -W \"$choices\" -- \"${cur##*,}\"))\n"
                "    elif ((takesValue)); then\n"
                "        COMPREPLY=($(compgen -f -- \"$cur\"))\n"
                "    elif [[ \"$cur\" == -* ]]; then\n"
                "        COMPREPLY=($(compgen -W \"$flags\" -- \"$cur\"))\n"
                "    else\n"
                "        COMPREPLY=($(compgen -f -- \"$cur\"))\n"
                "    fi\n"
                "}\n"
                "complete -o filenames -F _illum illum\n");
    return 0;
}
