#include "cottl/planner/plan.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "cottl/ltl/lasso.hpp"
#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/print.hpp"
#include "cottl/ltl/random.hpp"

namespace cottl::planner {
namespace {

ltl::formula parse(std::string_view text) {
  auto f = ltl::parse_formula(text);
  EXPECT_TRUE(f) << text << ": " << f.error().what();
  return f ? *f : ltl::formula::ff();
}

std::vector<std::string> ids(const map& m, const std::vector<plan_step>& steps) {
  std::vector<std::string> out;
  for (const plan_step& s : steps) out.push_back(m.regions[s.region].id);
  return out;
}

bool serves(const plan_step& s, std::string_view what) {
  for (const std::string& x : s.serves) {
    if (x == what) return true;
  }
  return false;
}

map drone() {
  auto m = load_map("drone_plan");
  EXPECT_TRUE(m) << m.error().what();
  return *m;
}

TEST(plan, drone_ordered_visits_with_annotations) {
  const map m = drone();
  auto p = plan(m, parse("F (red_room & F blue_room)"));
  ASSERT_TRUE(p) << p.error().what();
  ASSERT_TRUE(p->exists);
  // hall_1 - red - hall_1 - stairs_1 =3= stairs_2 - hall_2 - blue: 1+1+1+3+1+1.
  EXPECT_EQ(ids(m, p->steps), (std::vector<std::string>{"hall_1", "red_room", "hall_1", "stairs_1",
                                                         "stairs_2", "hall_2"}));
  EXPECT_EQ(ids(m, p->loop), (std::vector<std::string>{"blue_room"}));
  EXPECT_DOUBLE_EQ(p->cost, 8.0);
  EXPECT_TRUE(serves(p->steps[1], "fulfils F (red_room & F blue_room)"));
  EXPECT_TRUE(serves(p->loop[0], "fulfils F blue_room"));
  EXPECT_TRUE(p->steps[2].serves.empty());
}

TEST(plan, drone_avoid_until_and_global_avoidance) {
  const map m = drone();
  // Landmark 3 without the purple room: the corridor hall_3 - landmark_3 (2).
  auto p = plan(m, parse("!purple_room U landmark_3"));
  ASSERT_TRUE(p && p->exists);
  EXPECT_EQ(ids(m, p->steps), (std::vector<std::string>{"hall_1", "stairs_1", "stairs_2",
                                                         "stairs_3", "hall_3"}));
  EXPECT_DOUBLE_EQ(p->cost, 1 + 3 + 3 + 1 + 2);
  EXPECT_TRUE(serves(p->loop[0], "fulfils !purple_room U landmark_3"));
  auto g = plan(m, parse("G !red_room & F landmark_1"));
  ASSERT_TRUE(g && g->exists);
  // Around by the long corridor: hall_1 =4= yellow - landmark_1.
  EXPECT_DOUBLE_EQ(g->cost, 5.0);
  EXPECT_EQ(g->invariants, (std::vector<std::string>{"G !red_room"}));
}

TEST(plan, patrol_two_rooms_forever) {
  const map m = drone();
  auto p = plan(m, parse("G F red_room & G F yellow_room"));
  ASSERT_TRUE(p && p->exists);
  // red - landmark_1 - yellow - landmark_1 - red: 4, plus hall_1 - red: 1.
  EXPECT_DOUBLE_EQ(p->cost, 5.0);
  bool red = false, yellow = false;
  for (const plan_step& s : p->loop) {
    red = red || serves(s, "fulfils F red_room");
    yellow = yellow || serves(s, "fulfils F yellow_room");
  }
  EXPECT_TRUE(red && yellow);
}

TEST(plan, impossible_formulas_say_why) {
  const map m = drone();
  auto blocked = plan(m, parse("G !blue_room & F green_room"));
  ASSERT_TRUE(blocked);
  EXPECT_FALSE(blocked->exists);
  EXPECT_NE(blocked->reason.find("passes through blue_room"), std::string::npos) << blocked->reason;
  EXPECT_NE(blocked->reason.find("G !blue_room"), std::string::npos) << blocked->reason;

  auto until = plan(m, parse("!landmark_3 U orange_room"));
  ASSERT_TRUE(until && !until->exists);
  EXPECT_NE(until->reason.find("passes through landmark_3"), std::string::npos) << until->reason;

  auto missing = plan(m, parse("F basement"));
  ASSERT_TRUE(missing && !missing->exists);
  EXPECT_EQ(missing->reason, "the formula requires basement and no region of the map has it");

  auto unsat = plan(m, parse("F red_room & G !red_room"));
  ASSERT_TRUE(unsat && !unsat->exists);
  EXPECT_NE(unsat->reason.find("unsatisfiable"), std::string::npos) << unsat->reason;

  auto floor = plan(m, parse("F landmark_3 & G second_floor"));
  ASSERT_TRUE(floor && !floor->exists);
  EXPECT_NE(floor->reason.find("start region 'hall_1' violates G second_floor"), std::string::npos)
      << floor->reason;
}

// Every lasso of the map with at most `size` positions, cheapest satisfying cost (brute force).
double brute_force_cost(const map& m, ltl::formula f, std::size_t size) {
  double best = -1;
  std::vector<std::uint32_t> path{m.start};
  std::function<void(double)> grow = [&](double cost) {
    // Try every split of `path` into prefix + loop, the loop closing back to its first region.
    for (std::size_t split = 0; split < path.size(); ++split) {
      const double back = move_cost(m, path.back(), path[split]);
      if (back < 0) continue;
      region_lasso run;
      run.found = true;
      run.prefix.assign(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(split));
      run.loop.assign(path.begin() + static_cast<std::ptrdiff_t>(split), path.end());
      if (ltl::holds(f, word_of(m, run)) && (best < 0 || cost + back < best)) best = cost + back;
    }
    if (path.size() == size) return;
    for (std::uint32_t next = 0; next < m.regions.size(); ++next) {
      const double c = move_cost(m, path.back(), next);
      if (c < 0) continue;
      path.push_back(next);
      grow(cost + c);
      path.pop_back();
    }
  };
  grow(0.0);
  return best;
}

TEST(plan, random_plans_are_checked_and_no_dearer_than_brute_force) {
  std::mt19937_64 rng(20261213);
  ltl::random_options ro;
  ro.propositions = {"a", "b", "c"};
  ro.size = 8;
  int found = 0, none = 0;
  for (int round = 0; round < 60; ++round) {
    // A random map of 4 regions, each with random propositions, random moves and costs.
    map m;
    for (int r = 0; r < 4; ++r) {
      region reg{.id = "r" + std::to_string(r)};
      for (const std::string& p : ro.propositions) {
        if (rng() % 3 == 0) reg.propositions.insert(p);
      }
      m.regions.push_back(reg);
    }
    for (std::uint32_t x = 0; x < 4; ++x) {
      for (std::uint32_t y = x + 1; y < 4; ++y) {
        if (rng() % 2 == 0) m.moves.push_back({x, y, double(1 + rng() % 3), rng() % 4 == 0});
      }
    }
    ASSERT_TRUE(m.finish());
    const ltl::formula f = ltl::random_formula(rng, ro);
    auto p = plan(m, f);  // the plan's word is checked by holds inside plan()
    ASSERT_TRUE(p) << ltl::print(f) << ": " << p.error().what();
    const double brute = brute_force_cost(m, f, 5);
    if (p->exists) {
      ++found;
      if (brute >= 0) EXPECT_LE(p->cost, brute) << ltl::print(f);
    } else {
      ++none;
      EXPECT_LT(brute, 0) << ltl::print(f) << " has a lasso but no plan was found";
      EXPECT_FALSE(p->reason.empty());
    }
  }
  EXPECT_GT(found, 10);
  EXPECT_GT(none, 3);
}

}  // namespace
}  // namespace cottl::planner
