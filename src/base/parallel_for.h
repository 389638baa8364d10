// Runs job(0) ... job(count - 1) on worker threads, as many at once as the
// machine has cores and at most `maxWorkers` (the calling thread one of
// them), each index once, and returns when all have ended. The first exception a job threw is thrown
// then; the jobs not yet started when it was thrown are skipped.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace illum {

inline void parallelFor(size_t count, const std::function<void(size_t)>& job, size_t maxWorkers = SIZE_MAX) {
    if (count == 0) return;
    const size_t workers =
        std::max<size_t>(1, std::min({count, maxWorkers, size_t(std::max(1u, std::thread::hardware_concurrency()))}));
    std::atomic<size_t> next{0};
    std::vector<std::exception_ptr> failures(workers);
    auto work = [&](size_t worker) {
        try {
            for (size_t i; (i = next++) < count;) job(i);
        } catch (...) {
            failures[worker] = std::current_exception();
            next = count;  // the others stop before their next
        }
    };
    std::vector<std::thread> threads;
    try {
        for (size_t w = 1; w < workers; ++w) threads.emplace_back(work, w);
    } catch (...) {  // no more threads to be had: these do the rest
    }
    work(0);
    for (std::thread& thread : threads) thread.join();
    for (const std::exception_ptr& failure : failures)
        if (failure) std::rethrow_exception(failure);
}

}  // namespace illum
