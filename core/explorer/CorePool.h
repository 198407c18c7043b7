#pragma once
/// \file CorePool.h
/// Threads kept for the explorer's parallel checks: one per core beside the
/// calling thread, started once. Starting a thread for each batch of
/// samples cost a clone and cold per-thread scratch (states, poses) every
/// 64 samples, on levels where a batch's checks take well under a
/// millisecond.

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace mex {

/// A fixed set of worker threads that run one loop at a time together with
/// the caller (forEach). Which thread runs an index changes from call to
/// call; callers whose f(k) depends on k only get the same results on any
/// machine and with any thread count.
class CorePool {
  public:
    /// A pool for the machine's cores (at most \p most threads in all, the
    /// caller's included).
    explicit CorePool(unsigned most = 8);
    /// Stops and joins the workers.
    ~CorePool();
    CorePool(const CorePool&) = delete;
    CorePool& operator=(const CorePool&) = delete;

    /// Calls \p f(k) for k = 0 .. n-1, spread over the workers and the
    /// calling thread, and returns when all are done. An exception thrown
    /// by f is rethrown here (the first one; the other indices still run).
    /// Not reentrant: f must not call forEach.
    void forEach(size_t n, const std::function<void(size_t)>& f);
    /// Threads that run a loop, the caller's included.
    unsigned threads() const { return static_cast<unsigned>(workers_.size()) + 1; }

  private:
    void work();
    /// Runs indices of the current loop until none is left.
    void drain();

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(size_t)>* job_ = nullptr;
    size_t n_ = 0;
    size_t next_ = 0;          ///< Next index to hand out (under mutex_).
    size_t finished_ = 0;      ///< Indices done (under mutex_).
    unsigned generation_ = 0;  ///< Bumped per loop: wakes the workers.
    bool stopping_ = false;
    std::exception_ptr error_;
};

}  // namespace mex
