// Independent tasks 0..n-1 on a few threads, the first exception rethrown.
#pragma once

#include <cstddef>
#include <functional>

namespace mot3d {

/// Runs task(i) for every i in 0..n-1 on min(jobs, n) threads (jobs <= 0: the hardware
/// threads), the calling thread among them. Tasks are taken in order; after a task throws, no
/// new one starts and the first exception is rethrown once every thread has stopped.
void parallel_for(std::size_t n, int jobs, const std::function<void(std::size_t)>& task);

}  // namespace mot3d
