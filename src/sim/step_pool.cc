#include "sim/step_pool.h"

#include <algorithm>
#include <system_error>

namespace tauwalk::sim {
namespace {

constexpr std::size_t kChunksPerThread = 16;
constexpr std::size_t kLargestChunk = 256;

}  // namespace

StepPool::StepPool(int threads)
    : threads_(std::max(threads, 1)), start_(threads_), done_(threads_) {
  // The barriers count every thread asked for. When the system refuses a worker, the missing ones
  // drop out of the barriers, the started ones are stopped, and the caller's thread runs alone.
  workers_.reserve(static_cast<std::size_t>(threads_ - 1));
  for (int k = 1; k < threads_; ++k) {
    try {
      workers_.emplace_back([this, k] { Work(k); });
    } catch (const std::system_error&) {
      break;
    }
  }
  if (static_cast<int>(workers_.size()) != threads_ - 1) {
    stop_ = true;
    for (std::size_t i = workers_.size(); i < static_cast<std::size_t>(threads_ - 1); ++i) {
      start_.arrive_and_drop();
      done_.arrive_and_drop();
    }
    start_.arrive_and_wait();
    for (std::thread& w : workers_) w.join();
    workers_.clear();
    threads_ = 1;
    stop_ = false;
  }
}

StepPool::~StepPool() {
  if (workers_.empty()) return;
  stop_ = true;
  start_.arrive_and_wait();
  for (std::thread& w : workers_) w.join();
}

void StepPool::TakeChunks(int thread) {
  for (;;) {
    const std::size_t begin = next_.fetch_add(chunk_, std::memory_order_relaxed);
    if (begin >= n_) return;
    call_(job_, begin, std::min(begin + chunk_, n_), thread);
  }
}

void StepPool::Work(int thread) {
  for (;;) {
    start_.arrive_and_wait();
    if (stop_) return;
    TakeChunks(thread);
    done_.arrive_and_wait();
  }
}

void StepPool::Dispatch(std::size_t n, void* job, Call call) {
  job_ = job;
  call_ = call;
  if (threads_ == 1) {
    if (n > 0) call_(job_, 0, n, 0);
    return;
  }
  n_ = n;
  // Chunks small enough to even out the work (several per thread), large enough that taking one
  // costs little beside it.
  chunk_ = std::clamp<std::size_t>(n / (static_cast<std::size_t>(threads_) * kChunksPerThread), 1,
                                   kLargestChunk);
  next_.store(0, std::memory_order_relaxed);
  start_.arrive_and_wait();
  TakeChunks(0);
  done_.arrive_and_wait();
}

}  // namespace tauwalk::sim
