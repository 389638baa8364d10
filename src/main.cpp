// illum's entry point: parses the command and dispatches; every error becomes
// one line on stderr and an exit status (2: usage, 1: anything else).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli.h"
#include "commands.h"
#include "errors.h"

int main(int argc, char** argv) {
    using namespace illum;
    std::vector<std::string> args(argv + 1, argv + argc);
    try {
        if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
            std::fputs(kMainHelp, args.empty() ? stderr : stdout);
            return args.empty() ? 2 : 0;
        }
        std::string command = args[0];
        args.erase(args.begin());
        bool help = false;
        if (command == "render") {
            RenderCommand render = parseRender(args, help);
            if (help) return std::fputs(kRenderHelp, stdout), 0;
            return runRender(render);
        }
        if (command == "demo") {
            DemoCommand demo = parseDemo(args, help);
            if (help) return std::fputs(kDemoHelp, stdout), 0;
            return runDemo(demo);
        }
        if (command == "bench") {
            BenchCommand bench = parseBench(args, help);
            if (help) return std::fputs(kBenchHelp, stdout), 0;
            return runBench(bench);
        }
        if (command == "devices") {
            DevicesCommand devices = parseDevices(args, help);
            if (help) return std::fputs(kDevicesHelp, stdout), 0;
            return runDevices(devices);
        }
        throw UsageError("unknown command '" + command + "' (see 'illum --help')");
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
