#include "liftoff/flight/segment_pool.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace liftoff::flight {

void run_jobs(int count, int threads, const std::function<void(int)>& job) {
  const int n = std::min(threads, count);
  if (n <= 1) {
    for (int i = 0; i < count; ++i) job(i);
    return;
  }
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    for (int i = next.fetch_add(1); i < count; i = next.fetch_add(1)) {
      try {
        job(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  {
    std::vector<std::jthread> helpers;
    helpers.reserve(std::size_t(n - 1));
    for (int t = 1; t < n; ++t) helpers.emplace_back(work);
    work();
  }  // joined here
  if (error) std::rethrow_exception(error);
}

}  // namespace liftoff::flight
