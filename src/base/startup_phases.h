// Where a command's time goes before its first frame: each layer records
// the phases it runs (the device, the scene's file, its textures and
// environment, the upload, the rays' structure, each pipeline), and
// `illum render --verbose` and bench's JSON report them. One log for the
// process, as a logger is: the phases happen in layers that know nothing
// of the command that asked for them, some on worker threads.
#pragma once

#include <chrono>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace illum {

struct StartupPhase {
    std::string name;    // "device", "scene", "pipeline shade.comp", ...
    double seconds = 0;  // wall time, on the thread that ran it, less the phases inside it
    std::string detail;  // what the phase adds, e.g. the driver's own time for a pipeline
    // True for a phase that ran on a worker thread beside others: its seconds
    // overlap theirs, so it is left out of a sum of the wall time.
    bool concurrent = false;
};

class StartupPhases {
public:
    using Clock = std::chrono::steady_clock;

    void record(StartupPhase phase) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!phase.concurrent) serialSeconds_ += phase.seconds;
        phases_.push_back(std::move(phase));
    }
    // The seconds of every phase recorded so far that was not concurrent:
    // a phase subtracts those recorded inside it, so that none counts twice.
    double serialSeconds() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return serialSeconds_;
    }
    std::vector<StartupPhase> phases() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return phases_;
    }
    void clear() {
        std::lock_guard<std::mutex> lock(mutex_);
        phases_.clear();
        serialSeconds_ = 0;
    }
    // When the process's command began (main() sets it; the log's creation otherwise).
    Clock::time_point start() const { return start_; }
    void restart() { start_ = Clock::now(); }
    double secondsSinceStart() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

private:
    mutable std::mutex mutex_;
    std::vector<StartupPhase> phases_;
    double serialSeconds_ = 0;
    Clock::time_point start_ = Clock::now();
};

inline StartupPhases& startupPhases() {
    static StartupPhases log;
    return log;
}

// Records the phase `name` with the time from its construction to its
// destruction, less the phases recorded inside it (an exception on the way
// out records it too: the time was spent). `concurrent`: on a worker thread,
// beside others (StartupPhase::concurrent).
class PhaseTimer {
public:
    explicit PhaseTimer(std::string name, bool concurrent = false)
        : name_(std::move(name)),
          concurrent_(concurrent),
          begin_(StartupPhases::Clock::now()),
          innerBefore_(concurrent ? 0.0 : startupPhases().serialSeconds()) {}
    ~PhaseTimer() {
        const double inner = concurrent_ ? 0.0 : startupPhases().serialSeconds() - innerBefore_;
        startupPhases().record({std::move(name_), elapsed() - inner, std::move(detail_), concurrent_});
    }
    PhaseTimer(const PhaseTimer&) = delete;
    PhaseTimer& operator=(const PhaseTimer&) = delete;
    void setDetail(std::string detail) { detail_ = std::move(detail); }
    double elapsed() const { return std::chrono::duration<double>(StartupPhases::Clock::now() - begin_).count(); }

private:
    std::string name_;
    std::string detail_;
    bool concurrent_;
    StartupPhases::Clock::time_point begin_;
    double innerBefore_;
};

}  // namespace illum
