#include "background_compiler.h"

#include <utility>

namespace illum {

BackgroundCompiler::BackgroundCompiler(Renderer& renderer, Where where) : renderer_(renderer), where_(where) {
    if (where_ == Where::OwnThread) thread_ = std::thread([this] { work(); });
}

BackgroundCompiler::~BackgroundCompiler() { stopThread(); }

void BackgroundCompiler::stopThread() {
    if (!thread_.joinable()) return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void BackgroundCompiler::request(Renderer::PipelineSet set, bool next) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (next) queue_.push_front(std::move(set));
        else queue_.push_back(std::move(set));
    }
    wake_.notify_all();
}

void BackgroundCompiler::frameStarts() {
    if (where_ != Where::FramesThread) return;
    std::unique_lock<std::mutex> lock(mutex_);
    makeNext(lock);
}

size_t BackgroundCompiler::pending() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return queue_.size() + underWay_;
}

void BackgroundCompiler::waitUntilIdle() {
    std::unique_lock<std::mutex> lock(mutex_);
    if (where_ == Where::FramesThread)
        while (makeNext(lock)) {
        }
    idle_.wait(lock, [&] { return failure_ || (queue_.empty() && underWay_ == 0); });
}

void BackgroundCompiler::rethrowFailure() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
}

void BackgroundCompiler::finish() {
    stopThread();
    rethrowFailure();
}

void BackgroundCompiler::work() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return stop_ || (!queue_.empty() && !failure_); });
        if (stop_) return;
        makeNext(lock);
    }
}

bool BackgroundCompiler::makeNext(std::unique_lock<std::mutex>& lock) {
    if (queue_.empty() || failure_) return false;
    Renderer::PipelineSet set = std::move(queue_.front());
    queue_.pop_front();
    ++underWay_;
    lock.unlock();
    std::exception_ptr failed;
    try {
        // One pipeline at a time: the frames keep the other cores.
        renderer_.preparePipelines(set, &stop_, nullptr, 1);
    } catch (...) {
        failed = std::current_exception();
    }
    lock.lock();
    --underWay_;
    if (failed && !failure_) failure_ = failed;
    idle_.notify_all();
    return !failed;
}

}  // namespace illum
