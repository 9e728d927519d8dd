// Rows of an image computed on several threads that live as long as the process: starting
// threads for every region (tens of microseconds each) cost about a tenth of a 512x512
// trilinear ideal. Rows are handed out a few at a time as threads come free, so a worker that
// wakes late leaves its rows to the others instead of holding the caller up.
#pragma once

#include <functional>

namespace gt::ref {

// work(row) for every row in [0, rows), on up to `threads` threads (the caller's included),
// each row exactly once; returns when all are done. The first exception a row throws is
// rethrown here (the rows not yet started are then skipped). Safe to call from several threads
// at once: a call that finds the workers busy, or runs in a child of fork(), computes its rows
// on the calling thread alone.
void run_rows(int rows, int threads, const std::function<void(int row)> &work);

} // namespace gt::ref
