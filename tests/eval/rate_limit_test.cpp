#include "cottl/eval/rate_limit.hpp"

#include <gtest/gtest.h>

namespace cottl::eval {
namespace {

using namespace std::chrono_literals;

// A fake clock that only moves when the limiter sleeps: the test counts simulated time.
struct fake_clock {
  rate_limiter::clock::time_point now{};
  rate_limiter::clock::duration slept{};
};

rate_limiter make(double rate, double burst, fake_clock& c) {
  return rate_limiter(
      rate, burst, [&c] { return c.now; },
      [&c](rate_limiter::clock::duration d) {
        c.now += d;
        c.slept += d;
      });
}

TEST(rate_limit, spaces_requests_one_interval_apart) {
  fake_clock c;
  rate_limiter l = make(4.0, 1.0, c);
  for (int i = 0; i < 9; ++i) l.acquire();
  // The first is free, the next eight wait 250 ms each.
  EXPECT_EQ(std::chrono::duration_cast<std::chrono::milliseconds>(c.slept), 2000ms);
}

TEST(rate_limit, a_burst_goes_through_then_the_rate_applies) {
  fake_clock c;
  rate_limiter l = make(2.0, 3.0, c);
  for (int i = 0; i < 3; ++i) l.acquire();
  EXPECT_EQ(c.slept, rate_limiter::clock::duration::zero());
  l.acquire();
  EXPECT_EQ(std::chrono::duration_cast<std::chrono::milliseconds>(c.slept), 500ms);
}

TEST(rate_limit, idle_time_is_not_banked_beyond_the_burst) {
  fake_clock c;
  rate_limiter l = make(1.0, 1.0, c);
  l.acquire();
  c.now += 10s;  // a long pause
  l.acquire();
  l.acquire();
  EXPECT_EQ(std::chrono::duration_cast<std::chrono::milliseconds>(c.slept), 1000ms);
}

TEST(rate_limit, zero_means_unlimited) {
  fake_clock c;
  rate_limiter l = make(0.0, 1.0, c);
  for (int i = 0; i < 100; ++i) l.acquire();
  EXPECT_EQ(c.slept, rate_limiter::clock::duration::zero());
}

}  // namespace
}  // namespace cottl::eval
