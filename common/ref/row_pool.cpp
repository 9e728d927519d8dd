#include "row_pool.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

#include <unistd.h>

namespace gt::ref {

namespace {
// Rows taken at once: a share of what is left (guided scheduling), so that each thread's rows
// are mostly consecutive and its cache still holds the texels of the row above (the trilinear
// ideal's work factor on two cores went from 0.89 with four rows at a time in turn to 0.94 to
// 1.00); at least kMinRowsPerTake, so that the last ones even out and the shared counter is
// not touched per row.
constexpr int kMinRowsPerTake = 4;

class RowPool {
  public:
    // The workers start on first use; the pool is never destroyed (its threads would otherwise
    // be joined during static destruction, in an order nobody controls).
    static RowPool &instance() {
        static RowPool *pool = new RowPool;
        return *pool;
    }

    void run(int rows, int threads, const std::function<void(int)> &work) {
        std::unique_lock<std::mutex> job(job_, std::try_to_lock);
        const int helpers = job.owns_lock() && getpid() == pid_
                                ? std::min(threads - 1, static_cast<int>(workers_.size()))
                                : 0;
        if (helpers <= 0) {
            for (int row = 0; row < rows; ++row)
                work(row);
            return;
        }
        {
            const std::lock_guard<std::mutex> lock(state_);
            work_ = &work;
            rows_ = rows;
            next_ = 0;
            failure_ = nullptr;
            wanted_ = helpers;
            busy_ = helpers;
            ++generation_;
        }
        wake_.notify_all();
        take_rows();
        std::unique_lock<std::mutex> lock(state_);
        done_.wait(lock, [&] { return busy_ == 0; });
        work_ = nullptr;
        if (failure_) std::rethrow_exception(failure_);
    }

  private:
    RowPool() : pid_(getpid()) {
        const unsigned cpus = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
        for (unsigned k = 1; k < cpus; ++k) {
            try {
                workers_.emplace_back([this, k] { serve(static_cast<int>(k)); });
            } catch (const std::system_error &) {
                break; // fewer workers: the callers do more rows themselves
            }
        }
        for (auto &w : workers_)
            w.detach();
    }

    void take_rows() {
        for (;;) {
            int first = next_.load(std::memory_order_relaxed), take = 0;
            do {
                if (first >= rows_) return;
                take = std::max(kMinRowsPerTake, (rows_ - first) / (2 * (wanted_ + 1)));
            } while (!next_.compare_exchange_weak(first, first + take));
            for (int row = first; row < std::min(rows_, first + take); ++row) {
                try {
                    (*work_)(row);
                } catch (...) {
                    const std::lock_guard<std::mutex> lock(state_);
                    if (!failure_) failure_ = std::current_exception();
                    next_ = rows_; // skip the rest
                    return;
                }
            }
        }
    }

    void serve(int index) {
        std::uint64_t seen = 0;
        for (;;) {
            {
                std::unique_lock<std::mutex> lock(state_);
                wake_.wait(lock, [&] { return generation_ != seen; });
                seen = generation_;
                if (index > wanted_) continue; // this job asked for fewer threads
            }
            take_rows();
            const std::lock_guard<std::mutex> lock(state_);
            if (--busy_ == 0) done_.notify_one();
        }
    }

    const pid_t pid_;
    std::vector<std::thread> workers_;
    std::mutex job_;   // one job at a time
    std::mutex state_; // the fields below
    std::condition_variable wake_, done_;
    const std::function<void(int)> *work_ = nullptr;
    int rows_ = 0, wanted_ = 0, busy_ = 0;
    std::atomic<int> next_{0};
    std::uint64_t generation_ = 0;
    std::exception_ptr failure_;
};
} // namespace

void run_rows(int rows, int threads, const std::function<void(int row)> &work) {
    if (rows <= 0) return;
    if (threads <= 1 || rows == 1) {
        for (int row = 0; row < rows; ++row)
            work(row);
        return;
    }
    RowPool::instance().run(rows, threads, work);
}

} // namespace gt::ref
