// The threads a crowd steps its actors on: the caller's own and threads - 1 workers kept for the
// crowd's life, woken once per phase. Running a job allocates nothing. Private to the sim module.
#pragma once

#include <atomic>
#include <barrier>
#include <cstddef>
#include <thread>
#include <vector>

namespace tauwalk::sim {

class StepPool {
 public:
  // `threads` >= 1; fewer when the system refuses more.
  explicit StepPool(int threads);
  ~StepPool();
  StepPool(const StepPool&) = delete;
  StepPool& operator=(const StepPool&) = delete;

  int threads() const { return threads_; }

  // Calls job(begin, end, thread) over [0, n) in contiguous chunks, in parallel, and returns when
  // every chunk is done; `thread` in [0, threads()) names the thread running the chunk (0: the
  // caller's), for room kept per thread. The threads take the chunks in turn as they finish the last, so that one left
  // with the dearer actors does not hold the others up. `job` must be safe to run on the chunks at
  // once, in any order and on any thread.
  template <typename Job>
  void Run(std::size_t n, Job& job) {
    Dispatch(n, &job, [](void* j, std::size_t b, std::size_t e, int thread) {
      (*static_cast<Job*>(j))(b, e, thread);
    });
  }

 private:
  using Call = void (*)(void*, std::size_t, std::size_t, int);
  void Dispatch(std::size_t n, void* job, Call call);
  void TakeChunks(int thread);
  void Work(int thread);

  int threads_ = 1;
  std::vector<std::thread> workers_;
  std::barrier<> start_;
  std::barrier<> done_;
  bool stop_ = false;
  std::size_t n_ = 0;
  std::size_t chunk_ = 1;
  std::atomic<std::size_t> next_{0};  // The first index no thread has taken yet.
  void* job_ = nullptr;
  Call call_ = nullptr;
};

}  // namespace tauwalk::sim
