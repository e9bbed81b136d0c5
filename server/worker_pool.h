// A fixed pool of worker threads with a bounded task queue. Each task gets
// the index of the worker that runs it (0..size()-1), so per-worker state
// (one detector per thread) needs no locking.
//
//   WorkerPool pool(/*threads=*/2, /*max_queue=*/32);
//   if (!pool.TrySubmit([](int worker) { ... })) { /* queue full */ }
//   pool.Stop();   // runs what is queued, then joins
#ifndef FLOORWATCH_SERVER_WORKER_POOL_H_
#define FLOORWATCH_SERVER_WORKER_POOL_H_

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace floorwatch::server {

class WorkerPool {
 public:
  using Task = std::function<void(int worker)>;
  WorkerPool(int threads, int max_queue);
  ~WorkerPool();  // Stop()
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Queues the task; false (task dropped) when max_queue tasks are waiting
  // or the pool is stopping.
  bool TrySubmit(Task task);
  // Finishes queued tasks, then joins the threads. Idempotent.
  void Stop();
  int size() const { return static_cast<int>(threads_.size()); }
  // Tasks waiting plus running.
  int pending() const;

 private:
  void Run(int worker);

  const int max_queue_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Task> queue_;
  int running_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace floorwatch::server

#endif  // FLOORWATCH_SERVER_WORKER_POOL_H_
