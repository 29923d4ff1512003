#pragma once
// A tiny fork-join for independent jobs: the segments of a multiple-shooting phase
// (docs/architecture.md, "Segments on threads").
#include <functional>

namespace liftoff::flight {

// Runs job(0) .. job(count - 1) on up to `threads` threads (the caller's among them) and returns
// when all are done, rethrowing the first exception a job threw. The jobs must share nothing
// they write: which thread runs which job then changes no result.
void run_jobs(int count, int threads, const std::function<void(int)>& job);

}  // namespace liftoff::flight
