#pragma once
// One request budget shared by every worker: a token bucket (GCRA form).

#include <chrono>
#include <functional>
#include <mutex>

namespace cottl::eval {

/// At most `per_second` acquisitions a second on average, bursts of up to `burst`.
/// `acquire` is thread-safe; waiting happens outside the lock.
class rate_limiter {
 public:
  using clock = std::chrono::steady_clock;
  using now_fn = std::function<clock::time_point()>;
  using sleep_fn = std::function<void(clock::duration)>;

  /// `per_second` <= 0: no limit. The clock and sleep can be replaced (tests use a fake clock).
  explicit rate_limiter(double per_second, double burst = 1.0, now_fn now = {},
                        sleep_fn sleep = {});

  /// Blocks until the caller may make one request.
  void acquire();

  [[nodiscard]] double per_second() const noexcept { return per_second_; }

 private:
  double per_second_;
  double burst_;
  now_fn now_;
  sleep_fn sleep_;
  std::mutex mutex_;
  clock::time_point tat_{};  // theoretical arrival time of the next request
  bool started_ = false;
};

}  // namespace cottl::eval
