// run_rows (row_pool.hpp): every row exactly once on any thread count, exceptions passed back,
// and calls from several threads at once (one finds the workers busy and works alone); an
// Expectation's ideal does not depend on how many threads computed it.
#include "ref/expectation.hpp"
#include "ref/gl_tokens.hpp"
#include "ref/mipmap.hpp"
#include "ref/projective.hpp"
#include "ref/row_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <memory>
#include <random>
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

TEST(RowPool, RowsGoOutInLongRunsNotFourAtATimeInTurn) {
    // A quarter of what is left at each take on two threads (at least 4 rows): 512 rows go out
    // in 17 takes whatever the timing, so each thread's rows are mostly consecutive (its cache
    // holds the texels of the row above). Four rows at a time, in turn, made up to 128 runs.
    // A run: consecutive rows on one thread; there are at most as many as takes.
    // Each row takes about 20 us (10 ms in all), so that both threads get rows to take.
    std::vector<std::thread::id> by(512);
    run_rows(512, 2, [&](int row) {
        const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(20);
        while (std::chrono::steady_clock::now() < until) {
        }
        by[static_cast<size_t>(row)] = std::this_thread::get_id();
    });
    int runs = 1;
    for (size_t row = 1; row < by.size(); ++row)
        runs += by[row] != by[row - 1];
    EXPECT_LE(runs, 24);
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

TEST(RowPool, TheIdealIsTheSameOnAnyThreadCount) {
    // A 256 x 256 trilinear plane (set_model shares regions from 128 x 128 among threads):
    // the same bits on 1, 2 and 8 threads, and on 8 again (the workers reused).
    std::mt19937 rng(5);
    std::vector<std::uint8_t> texels(64 * 64 * 4);
    for (auto &b : texels)
        b = static_cast<std::uint8_t>(rng() & 255);
    const auto tex = std::make_shared<const gt::ref::Texture>(
        gt::ref::glu_build_mipmaps(GL_TEXTURE_2D, GL_RGBA, 64, 64, 1, texels.data()));
    gt::ref::Sampler smp;
    smp.min_filter = GL_LINEAR_MIPMAP_LINEAR;
    gt::ref::ProjectiveMap map;
    map.q = {0, 3.0 / 256, 1};
    map.s = {8.0 / 256, 0, -4};
    map.t = {0, 24.0 / 256, 0};
    std::vector<gt::ref::Color> first;
    for (int threads : {1, 2, 8, 8}) {
        gt::ref::set_ideal_threads(threads);
        gt::ref::Expectation e(256, 256);
        gt::ref::expect_projective(e, tex, smp, map, 0, 0, 256, 256);
        std::vector<gt::ref::Color> ideal;
        for (int y = 0; y < 256; ++y)
            for (int x = 0; x < 256; ++x)
                ideal.push_back(e.ideal(x, y));
        if (first.empty())
            first = ideal;
        else
            EXPECT_EQ(std::memcmp(first.data(), ideal.data(), ideal.size() * sizeof ideal[0]), 0)
                << threads << " threads";
    }
    gt::ref::set_ideal_threads(0);
}
