#include "cottl/eval/rate_limit.hpp"

#include <algorithm>
#include <thread>

namespace cottl::eval {

rate_limiter::rate_limiter(double per_second, double burst, now_fn now, sleep_fn sleep)
    : per_second_(per_second), burst_(std::max(1.0, burst)), now_(std::move(now)),
      sleep_(std::move(sleep)) {
  if (!now_) now_ = [] { return clock::now(); };
  if (!sleep_) sleep_ = [](clock::duration d) { std::this_thread::sleep_for(d); };
}

void rate_limiter::acquire() {
  if (per_second_ <= 0) return;
  const auto interval = std::chrono::duration_cast<clock::duration>(
      std::chrono::duration<double>(1.0 / per_second_));
  const auto tolerance = std::chrono::duration_cast<clock::duration>(
      std::chrono::duration<double>((burst_ - 1.0) / per_second_));
  clock::duration wait{};
  {
    // Reserve the next slot under the lock, sleep outside it: concurrent callers queue up
    // one interval apart.
    std::lock_guard lock(mutex_);
    const auto now = now_();
    if (!started_ || tat_ < now) tat_ = now;
    started_ = true;
    const auto allowed_at = tat_ - tolerance;
    if (allowed_at > now) wait = allowed_at - now;
    tat_ += interval;
  }
  if (wait > clock::duration::zero()) sleep_(wait);
}

}  // namespace cottl::eval
