// The demo's pipelines made on a thread of their own while it shows frames:
// the sets it asks for, one after the other, so that a switch of method,
// term or view never freezes the window (docs/design.md, "What a pipeline
// costs to create"). Each set is made as Renderer::preparePipelines makes
// one, but a pipeline at a time, so that the frames keep the other cores;
// what the renderer already has is skipped.
// Under the fault sweeps (faultPointsCounted) the sets are made on the
// frames' thread instead, one a frame, so that the calls keep one order in
// every run; a failure is kept and rethrown just the same.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include "renderer.h"

namespace illum {

class BackgroundCompiler {
public:
    enum class Where { OwnThread, FramesThread };
    explicit BackgroundCompiler(Renderer& renderer, Where where = Where::OwnThread);
    // Starts no more pipelines, and waits for those under way (a second or so on lavapipe).
    ~BackgroundCompiler();
    BackgroundCompiler(const BackgroundCompiler&) = delete;
    BackgroundCompiler& operator=(const BackgroundCompiler&) = delete;

    // Queues a set (Renderer::pipelinesFor, read on the renderer's thread):
    // last, or with `next` before the others still waiting (what a frame
    // asks for goes ahead of what is made in advance).
    void request(Renderer::PipelineSet set, bool next = false);
    // Once a frame, before it: on the frames' thread, makes the next set waiting; with a thread of its own, nothing.
    void frameStarts();
    // The sets queued or under way.
    size_t pending() const;
    // Returns once none is (or a set failed): for a reading of the frames'
    // own memory, which the pipelines being made would move.
    void waitUntilIdle();
    // Throws, on the caller's thread, the first failure a set met (then none is made after it).
    void rethrowFailure();
    // Starts no more pipelines, waits for those under way, then throws as
    // rethrowFailure does: at the demo's end, so that no failure goes unsaid.
    void finish();

private:
    void work();
    void stopThread();
    // Takes the next set and makes it, keeping its failure; false where none waits (or one failed).
    bool makeNext(std::unique_lock<std::mutex>& lock);

    Renderer& renderer_;
    const Where where_;
    mutable std::mutex mutex_;
    std::condition_variable wake_, idle_;
    std::deque<Renderer::PipelineSet> queue_;
    size_t underWay_ = 0;
    std::exception_ptr failure_;
    std::atomic<bool> stop_{false};
    std::thread thread_;  // last: it starts once the rest is there
};

}  // namespace illum
