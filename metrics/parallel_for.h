#pragma once
// A minimal fork-join loop used inside the metrics library (no dependency on core/).
//
// Determinism contract: callers give every index its own output slot and reduce the slots
// afterwards in index order, so results are bit-identical for any thread count.
#include <cstdint>
#include <functional>

namespace ft::metrics {

// Number of worker threads `requested` resolves to: requested if > 0, otherwise the number
// of hardware threads (at least 1).
int ResolveThreads(int requested);

// Calls body(i) for every i in [0, n), on up to ResolveThreads(threads) threads (never more
// than n). Indices are handed out dynamically. If any call throws, the remaining indices are
// skipped and the exception of the lowest failing index seen is rethrown on the caller's thread.
void ParallelFor(std::int64_t n, int threads, const std::function<void(std::int64_t)>& body);

}  // namespace ft::metrics
