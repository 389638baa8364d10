// A private X server for the window tests: Xvfb on a display number of the
// test process's own (SetUp says why), started once per test process and
// killed at its end. The illum processes the tests start inherit DISPLAY.
#pragma once

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace illum::test {

class Xvfb : public testing::Environment {
public:
    void SetUp() override {
        // A display number of this process's own rather than Xvfb's first
        // free one (-displayfd alone), so that two test processes starting
        // their servers at once do not both go for the same one. A clash is
        // rare, and Xvfb refuses a number that is taken: then the next is
        // tried.
        for (int attempt = 0; attempt < 32 && display_.empty(); ++attempt) {
            std::string number = std::to_string(100 + (int(getpid()) * 7 + attempt) % 900);
            if (start(number)) display_ = ":" + number;
        }
        ASSERT_FALSE(display_.empty()) << "Xvfb did not start (Debian: apt-get install xvfb); the window tests need it";
        setenv("DISPLAY", display_.c_str(), 1);
    }
    void TearDown() override {
        if (pid_ > 0) {
            kill(pid_, SIGTERM);
            waitpid(pid_, nullptr, 0);
        }
    }

private:
    // Xvfb on :number, which writes the number to the pipe (-displayfd) once
    // it takes connections; false where it exits first (the display taken).
    bool start(const std::string& number) {
        int fds[2];
        if (pipe(fds) != 0) return false;
        pid_t pid = fork();
        if (pid < 0) return false;
        if (pid == 0) {
            close(fds[0]);
            std::string fd = std::to_string(fds[1]);
            // -noreset: an X server resets when its last client leaves, and
            // refuses connections while it does; each illum run here is a
            // client that leaves, and the next one, on a busy machine, found
            // the server resetting ("Failed to open display").
            execlp("Xvfb", "Xvfb", (":" + number).c_str(), "-displayfd", fd.c_str(), "-noreset", "-screen", "0",
                   "1600x1200x24", "-nolisten", "tcp", static_cast<char*>(nullptr));
            _exit(127);  // no Xvfb: the parent reads nothing
        }
        close(fds[1]);
        std::string written;
        char c;
        while (read(fds[0], &c, 1) == 1 && c != '\n') written += c;
        close(fds[0]);
        if (written != number) {
            kill(pid, SIGTERM);
            waitpid(pid, nullptr, 0);
            return false;
        }
        pid_ = pid;
        return true;
    }

private:
    pid_t pid_ = -1;
    std::string display_;
};

}  // namespace illum::test
