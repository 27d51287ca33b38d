#include "sim/step_pool.h"

#include <algorithm>
#include <system_error>

namespace tauwalk::sim {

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

void StepPool::Part(int k) const {
  const std::size_t begin = n_ * static_cast<std::size_t>(k) / static_cast<std::size_t>(threads_);
  const std::size_t end =
      n_ * static_cast<std::size_t>(k + 1) / static_cast<std::size_t>(threads_);
  if (begin < end) call_(job_, begin, end);
}

void StepPool::Work(int k) {
  for (;;) {
    start_.arrive_and_wait();
    if (stop_) return;
    Part(k);
    done_.arrive_and_wait();
  }
}

void StepPool::Dispatch(std::size_t n, void* job, Call call) {
  n_ = n;
  job_ = job;
  call_ = call;
  if (threads_ == 1) {
    Part(0);
    return;
  }
  start_.arrive_and_wait();
  Part(0);
  done_.arrive_and_wait();
}

}  // namespace tauwalk::sim
