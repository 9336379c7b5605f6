// File: thread_team.hpp
// A fixed team of threads that runs one task at a time on every member: the
// calling thread is member 0, and size() - 1 workers are started once, when the
// team is built, and joined when it is destroyed. Between tasks the workers
// wait on an atomic counter, spinning briefly and then blocked in the kernel
// (std::atomic::wait), so a run that hands its team a task or two per step
// creates no thread per step and keeps no core busy while it is idle.
//
// run(task) returns when every member's task(member) has returned, and what
// each member wrote happens-before that return; the next run's tasks see what
// the caller wrote before it. A team of size 1 starts no thread: run() calls
// task(0) and nothing else.
//
// Example:
//   ThreadTeam team(/*size=*/3);
//   std::vector<double> sums(team.size());
//   team.run([&](int member) { sums[member] = SumOfShare(member, team.size()); });
//   // all three shares are summed here
#pragma once

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <thread>
#include <vector>

namespace lamas {

class ThreadTeam {
 public:
  // size >= 1; size - 1 worker threads.
  explicit ThreadTeam(int size);
  ~ThreadTeam();
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  // Runs task(member) for member = 0 .. size() - 1, member 0 on the calling
  // thread, and returns when all have returned. If tasks throw, rethrows the
  // exception of the lowest member that threw, after every member returned.
  // One caller at a time; a task must not call run().
  void run(const std::function<void(int member)>& task);

 private:
  void work(int member);

  const std::function<void(int)>* task_ = nullptr;
  std::atomic<std::uint32_t> generation_{0};  // one more per task (and at shutdown)
  std::atomic<int> running_{0};               // workers not yet done with the current task
  std::atomic<bool> stop_{false};
  std::vector<std::exception_ptr> failures_;  // per member, of the current task
  std::vector<std::thread> workers_;          // members 1 .. size() - 1
};

}  // namespace lamas
