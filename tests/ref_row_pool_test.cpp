// run_rows (row_pool.hpp): every row exactly once on any thread count, exceptions passed back,
// and calls from several threads at once (one finds the workers busy and works alone).
#include "ref/row_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

using gt::ref::run_rows;

namespace {
// How often each row ran, for `rows` rows on `threads` threads.
std::vector<int> row_counts(int rows, int threads) {
    std::vector<std::atomic<int>> counts(static_cast<size_t>(rows));
    run_rows(rows, threads, [&](int row) { ++counts[static_cast<size_t>(row)]; });
    std::vector<int> out;
    for (auto &c : counts)
        out.push_back(c.load());
    return out;
}
} // namespace

TEST(RowPool, EveryRowExactlyOnceOnAnyThreadCount) {
    for (int threads : {0, 1, 2, 3, 8})
        for (int rows : {0, 1, 2, 3, 4, 5, 7, 64, 513}) {
            const std::vector<int> counts = row_counts(rows, threads);
            for (int row = 0; row < rows; ++row)
                ASSERT_EQ(counts[static_cast<size_t>(row)], 1)
                    << "row " << row << " of " << rows << " on " << threads << " threads";
        }
}

TEST(RowPool, ARowsExceptionReachesTheCallerAndThePoolStaysUsable) {
    EXPECT_THROW(run_rows(100, 2,
                          [](int row) {
                              if (row == 37) throw std::runtime_error("row 37");
                          }),
                 std::runtime_error);
    const std::vector<int> counts = row_counts(100, 2);
    for (int c : counts)
        EXPECT_EQ(c, 1);
}

TEST(RowPool, CallsFromSeveralThreadsAtOnceEachDoTheirRows) {
    // Rows that call run_rows themselves (the pool is then busy: the inner call works alone),
    // and callers on four threads at once.
    std::atomic<long> total{0};
    std::vector<std::thread> callers;
    for (int c = 0; c < 4; ++c)
        callers.emplace_back([&] {
            for (int k = 0; k < 20; ++k)
                run_rows(16, 2, [&](int) { run_rows(8, 2, [&](int) { ++total; }); });
        });
    for (auto &t : callers)
        t.join();
    EXPECT_EQ(total.load(), 4L * 20 * 16 * 8);
}
