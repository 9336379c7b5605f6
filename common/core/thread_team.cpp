#include "common/core/thread_team.hpp"

#include "common/core/error.hpp"

namespace lamas {
namespace {

// About 50 us of spinning on this machine kind before a waiter blocks: longer
// than a step's serial part on a large grid, far shorter than a scheduler tick.
constexpr int kSpins = 2000;

void CpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Returns once `value` differs from `old`: spins, then blocks until notified.
template <class T>
void WaitWhileEqual(const std::atomic<T>& value, T old) {
  for (int i = 0; i < kSpins; ++i) {
    if (value.load(std::memory_order_acquire) != old) return;
    CpuRelax();
  }
  while (value.load(std::memory_order_acquire) == old) value.wait(old, std::memory_order_acquire);
}

}  // namespace

ThreadTeam::ThreadTeam(int size) : failures_(static_cast<std::size_t>(size > 0 ? size : 0)) {
  LAMAS_CHECK(size >= 1, "a thread team needs at least one member");
  workers_.reserve(static_cast<std::size_t>(size - 1));
  for (int member = 1; member < size; ++member) workers_.emplace_back([this, member] { work(member); });
}

ThreadTeam::~ThreadTeam() {
  stop_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void ThreadTeam::work(int member) {
  std::uint32_t seen = 0;  // the generation the team was built with
  for (;;) {
    WaitWhileEqual(generation_, seen);
    // run() waits for every worker before it starts the next task, so no
    // generation is ever skipped.
    ++seen;
    if (stop_.load(std::memory_order_relaxed)) return;
    try {
      (*task_)(member);
    } catch (...) {
      failures_[member] = std::current_exception();
    }
    if (running_.fetch_sub(1, std::memory_order_acq_rel) == 1) running_.notify_all();
  }
}

void ThreadTeam::run(const std::function<void(int member)>& task) {
  if (workers_.empty()) {
    task(0);
    return;
  }
  task_ = &task;
  running_.store(size() - 1, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  try {
    task(0);
  } catch (...) {
    failures_[0] = std::current_exception();
  }
  for (int left = running_.load(std::memory_order_acquire); left != 0;
       left = running_.load(std::memory_order_acquire)) {
    WaitWhileEqual(running_, left);
  }
  task_ = nullptr;
  for (std::exception_ptr& failure : failures_) {
    if (failure) {
      const std::exception_ptr first = failure;
      for (std::exception_ptr& f : failures_) f = nullptr;
      std::rethrow_exception(first);
    }
  }
}

}  // namespace lamas
