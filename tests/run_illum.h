// Runs the illum executable as a user would, for the command-line and demo
// tests: its exit status and what it printed on stdout and stderr.
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace illum::test {

struct Outcome {
    int status = -1;
    std::string out, err;
};

inline std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// How many lines `text` holds: every error illum prints must be one.
inline size_t lineCount(const std::string& text) { return size_t(std::count(text.begin(), text.end(), '\n')); }

inline std::string shellQuote(const std::string& arg) {
    std::string q = "'";
    for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// A fresh, empty folder for the running test: <TempDir>/<prefix><test name>.
inline std::string freshTestDirectory(const std::string& prefix) {
    std::string dir = testing::TempDir() + "/" + prefix + testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

// `env` holds NAME=VALUE settings for this run only (e.g. the fault injection switches).
inline Outcome runIllum(const std::vector<std::string>& args, const std::string& cwd = testing::TempDir(),
                        const std::vector<std::string>& env = {}) {
    // ctest runs each test as its own process, several at a time: the pid keeps captures apart.
    static int counter = 0;
    std::string base = testing::TempDir() + "/illum_run_" + std::to_string(::getpid()) + "_" + std::to_string(++counter);
    std::string command = "cd " + shellQuote(cwd) + " && env";
    for (const std::string& setting : env) command += " " + shellQuote(setting);
    command += " " + shellQuote(ILLUM_EXECUTABLE);
    for (const std::string& a : args) command += " " + shellQuote(a);
    command += " >" + shellQuote(base + ".out") + " 2>" + shellQuote(base + ".err") + " </dev/null";
    int raw = std::system(command.c_str());
    Outcome run;
    run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    run.out = slurp(base + ".out");
    run.err = slurp(base + ".err");
    std::filesystem::remove(base + ".out");  // a test run made thousands of them in /tmp
    std::filesystem::remove(base + ".err");
    return run;
}

}  // namespace illum::test
