#include "explorer/CorePool.h"

#include <algorithm>

#include "spaces/ThreadScratch.h"

namespace mex {

CorePool::CorePool(unsigned most) {
    const unsigned cores = std::clamp(std::thread::hardware_concurrency(), 1u, std::max(most, 1u));
    for (unsigned t = 1; t < cores; ++t)
        workers_.emplace_back([this] { work(); });
}

CorePool::~CorePool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_)
        t.join();
}

void CorePool::work() {
    unsigned seen = 0;
    {
        std::unique_lock<std::mutex> lock(mutex_);
        for (;;) {
            wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
            if (stopping_)
                break;
            seen = generation_;
            lock.unlock();
            drain();
            lock.lock();
        }
    }
    // The scratch states hold their spaces: drop them before the thread ends.
    releaseThreadScratch();
}

void CorePool::drain() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (next_ < n_) {
        const size_t k = next_++;
        const std::function<void(size_t)>* f = job_;
        lock.unlock();
        std::exception_ptr thrown;
        try {
            (*f)(k);
        } catch (...) {
            thrown = std::current_exception();
        }
        lock.lock();
        if (thrown && !error_)
            error_ = thrown;
        if (++finished_ == n_)
            done_.notify_all();
    }
}

void CorePool::forEach(size_t n, const std::function<void(size_t)>& f) {
    if (n == 0)
        return;
    if (workers_.empty() || n == 1) {
        for (size_t k = 0; k < n; ++k)
            f(k);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        job_ = &f;
        n_ = n;
        next_ = 0;
        finished_ = 0;
        error_ = nullptr;
        ++generation_;
    }
    wake_.notify_all();
    drain();
    std::exception_ptr thrown;
    {
        std::unique_lock<std::mutex> lock(mutex_);
        done_.wait(lock, [&] { return finished_ == n_; });
        job_ = nullptr;
        n_ = next_ = finished_ = 0;
        std::swap(thrown, error_);
    }
    if (thrown)
        std::rethrow_exception(thrown);
}

}  // namespace mex
