// The threads a crowd steps its actors on: the caller's own and threads - 1 workers kept for the
// crowd's life, woken once per phase. Running a job allocates nothing. Private to the sim module.
#pragma once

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

  // Calls job(begin, end) for `threads` contiguous parts of [0, n), in parallel, and returns when
  // every part is done. `job` must be safe to run on the parts at once.
  template <typename Job>
  void Run(std::size_t n, Job& job) {
    Dispatch(n, &job, [](void* j, std::size_t b, std::size_t e) { (*static_cast<Job*>(j))(b, e); });
  }

 private:
  using Call = void (*)(void*, std::size_t, std::size_t);
  void Dispatch(std::size_t n, void* job, Call call);
  void Part(int k) const;
  void Work(int k);

  int threads_ = 1;
  std::vector<std::thread> workers_;
  std::barrier<> start_;
  std::barrier<> done_;
  bool stop_ = false;
  std::size_t n_ = 0;
  void* job_ = nullptr;
  Call call_ = nullptr;
};

}  // namespace tauwalk::sim
