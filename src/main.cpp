// illum's entry point: parses the command and dispatches; every error becomes
// one line on stderr and an exit status (2: usage, 1: anything else).
#include <cstdio>
#include <exception>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "cli.h"
#include "commands.h"
#include "demo.h"
#include "errors.h"
#include "startup_phases.h"
#include "version.h"

int main(int argc, char** argv) {
    using namespace illum;
    startupPhases().restart();
    std::vector<std::string> args(argv + 1, argv + argc);
    try {
        if (args.empty()) {
            std::fputs(mainHelp().c_str(), stderr);
            return 2;
        }
        if (args[0] == "help") args[0] = "--help";
        return std::visit(
            [](const auto& command) -> int {
                using T = std::decay_t<decltype(command)>;
                if constexpr (std::is_same_v<T, HelpRequest>) return std::fputs(command.text.c_str(), stdout), 0;
                else if constexpr (std::is_same_v<T, VersionRequest>) return std::puts(versionLine().c_str()), 0;
                else if constexpr (std::is_same_v<T, RenderCommand>) return runRender(command);
                else if constexpr (std::is_same_v<T, DemoCommand>) return runDemo(command);
                else if constexpr (std::is_same_v<T, BenchCommand>) return runBench(command);
                else if constexpr (std::is_same_v<T, ExplainCommand>) return runExplain(command);
                else return runDevices(command);
            },
            parseCommandLine(args));
    } catch (const UsageError& e) {
        std::fprintf(stderr, "illum: %s\n", e.what());
        return 2;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "illum: out of host memory\n");
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "illum: %s\n", e.what());
        return 1;
    }
}
