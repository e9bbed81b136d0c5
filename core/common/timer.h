// Wall-clock stage timing for the per-stage runtimes of the detector.
#ifndef FLOORWATCH_CORE_COMMON_TIMER_H_
#define FLOORWATCH_CORE_COMMON_TIMER_H_

#include <chrono>

namespace floorwatch {

// Monotonic stopwatch; ElapsedMs() is milliseconds since construction or
// the last Restart().
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  void Restart() { start_ = std::chrono::steady_clock::now(); }
  double ElapsedMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
        .count();
  }
  // Milliseconds since the last call (or construction), then restarts.
  double Lap() {
    const double ms = ElapsedMs();
    Restart();
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_COMMON_TIMER_H_
