// Row bands on every core: the native step splits the grid's rows over a small pool of
// persistent threads (each row of equation (2) depends only on h[t] and h[t-1], so the bands
// are independent and the result is bit-identical to one thread). The WASM build runs one
// thread (a page from file:// cannot be cross-origin isolated, so it has no shared memory).
#pragma once

#include <functional>

namespace sumyeon {

// Threads the step uses when the caller does not say: the machine's cores natively (at most
// 8), 1 in WASM. setStepThreads(n) changes it for the process (water-bench --threads).
int stepThreads();
void setStepThreads(int threads);

// Calls band(first, last) for [0, rows) cut into `threads` contiguous bands, one a thread,
// and returns when all are done. threads <= 1 (or a WASM build) calls band(0, rows) here.
void forRowBands(int rows, int threads, const std::function<void(int, int)>& band);

}  // namespace sumyeon
