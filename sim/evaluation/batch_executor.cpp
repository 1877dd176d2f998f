#include "sim/evaluation/batch_executor.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

namespace asr::sim {

void runVariants(const BatchContext& ctx, const BatchSpec& spec,
                 const std::vector<VariantSpec>& todo, int jobs,
                 const std::function<void(const VariantRuns&)>& on_done,
                 const std::function<bool()>& stop_requested) {
  std::vector<std::optional<VariantRuns>> results(todo.size());
  std::atomic<std::size_t> next_to_run{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // guards results, next_to_hand, error and the calls of on_done
  std::size_t next_to_hand = 0;
  std::exception_ptr error;
  std::size_t error_at = todo.size();

  auto worker = [&] {
    for (;;) {
      if (stop || (stop_requested && stop_requested())) return;
      const std::size_t i = next_to_run++;
      if (i >= todo.size()) return;
      try {
        VariantRuns r = runVariant(ctx, spec, todo[i]);
        std::lock_guard lock(mutex);
        results[i] = std::move(r);
        // Hand on every result whose predecessors are all done, in order.
        while (next_to_hand < error_at && next_to_hand < todo.size() && results[next_to_hand]) {
          on_done(*results[next_to_hand]);
          results[next_to_hand].reset();
          ++next_to_hand;
        }
      } catch (...) {
        std::lock_guard lock(mutex);
        if (i < error_at) error = std::current_exception(), error_at = i;
        stop = true;
      }
    }
  };
  const int threads = std::max(1, std::min<int>(jobs, static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace asr::sim
