#include "cottl/planner/map.hpp"

#include <gtest/gtest.h>

namespace cottl::planner {
namespace {

constexpr const char* good = R"(
name = "tiny"
start = "hall"
[[region]]
id = "hall"
propositions = ["first_floor"]
[[region]]
id = "red"
name = "Red room"
propositions = ["red_room", "first_floor"]
floor = "first"
x = 1
y = 2.5
[[move]]
from = "hall"
to = "red"
[[move]]
from = "red"
to = "hall"
cost = 3
directed = true
)";

TEST(map, parses_regions_moves_and_defaults) {
  auto m = parse_map(good, "tiny.toml");
  ASSERT_TRUE(m) << m.error().what();
  EXPECT_EQ(m->name, "tiny");
  ASSERT_EQ(m->regions.size(), 2u);
  EXPECT_EQ(m->regions[m->start].id, "hall");
  EXPECT_EQ(m->regions[1].label(), "Red room");
  EXPECT_EQ(m->regions[0].label(), "hall");
  EXPECT_EQ(m->regions[1].propositions, (ltl::letter{"first_floor", "red_room"}));
  EXPECT_EQ(m->regions[1].floor, "first");
  EXPECT_DOUBLE_EQ(*m->regions[1].y, 2.5);
  ASSERT_EQ(m->moves.size(), 2u);
  EXPECT_DOUBLE_EQ(m->moves[0].cost, 1.0);
  EXPECT_FALSE(m->moves[0].directed);
  // hall -> red (undirected, cost 1) ; red -> hall twice (cost 1 back, and the directed cost 3)
  ASSERT_EQ(m->out[0].size(), 1u);
  EXPECT_EQ(m->out[0][0].to, 1u);
  EXPECT_EQ(m->out[1].size(), 2u);
  EXPECT_EQ(m->find("red"), 1u);
  EXPECT_FALSE(m->find("blue"));
  EXPECT_EQ(m->propositions(), (std::vector<std::string>{"first_floor", "red_room"}));
}

struct bad_case {
  const char* text;
  const char* where;    // expected "file:line"
  const char* message;  // a fragment of the message
};

TEST(map, bad_files_name_file_and_line) {
  const bad_case cases[] = {
      {"start = \"a\"\n[[region]]\nid = \"a\"\n[[move]]\nfrom = \"a\"\nto = \"zz\"\n", "m.toml:4",
       "unknown region 'zz'"},
      {"start = \"a\"\n[[region]]\nid = \"a\"\n[[region]]\nid = \"a\"\n", "m.toml:4",
       "duplicate region id 'a'"},
      {"[[region]]\nid = \"a\"\n", "m.toml", "no 'start'"},
      {"start = \"b\"\n[[region]]\nid = \"a\"\n", "m.toml:1", "unknown region 'b'"},
      {"start = \"a\"\n[[region]]\nid = \"a\"\n[[move]]\nfrom = \"a\"\nto = \"a\"\ncost = -2\n",
       "m.toml:7", "negative cost"},
      {"start = \"a\"\n[[region]]\nid = \"a\"\nproposition = [\"x\"]\n", "m.toml:4",
       "unknown key 'proposition'"},
      {"start = \"a\"\n[[region]]\nid = \"a\"\npropositions = \"x\"\n", "m.toml:4",
       "must be an array"},
      {"start = \"a\"\n[[region]]\nid = \"a\"\nx = 3\n", "m.toml:2", "only one of 'x' and 'y'"},
      {"start = \"a\"\n[[region]]\nid = \"a\"\n\n[[move]\n", "m.toml:5", ""},
      {"start = \"a\"\n", "m.toml", "no [[region]]"},
      {"start = \"a\"\n[[region]]\nname = \"A\"\n", "m.toml:2", "no 'id'"},
      {"start = \"a\"\n[[region]]\nid = \"a\"\n[[move]]\nfrom = \"a\"\nto = \"a\"\ndirected = 1\n",
       "m.toml:7", "true or false"},
  };
  for (const bad_case& c : cases) {
    auto m = parse_map(c.text, "m.toml");
    ASSERT_FALSE(m) << c.text;
    EXPECT_EQ(m.error().where, c.where) << c.text << "\n" << m.error().what();
    EXPECT_NE(m.error().message.find(c.message), std::string::npos) << m.error().what();
  }
}

TEST(map, builtin_maps_load) {
  const auto names = builtin_maps();
  ASSERT_GE(names.size(), 3u);
  for (const std::string& name : names) {
    auto m = load_map(name);
    ASSERT_TRUE(m) << name << ": " << m.error().what();
    EXPECT_GE(m->regions.size(), 4u) << name;
  }
  auto drone = load_map("drone_plan");
  ASSERT_TRUE(drone) << drone.error().what();
  for (const char* p : {"first_floor", "second_floor", "third_floor", "red_room", "yellow_room",
                        "green_room", "blue_room", "purple_room", "orange_room", "landmark_1",
                        "landmark_2", "landmark_3"}) {
    const auto props = drone->propositions();
    EXPECT_NE(std::find(props.begin(), props.end(), p), props.end()) << p;
  }
}

TEST(map, unknown_builtin_is_not_found) {
  auto m = load_map("no_such_map");
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().code, errc::not_found);
  auto f = load_map("/nonexistent/dir/x.toml");
  ASSERT_FALSE(f);
  EXPECT_EQ(f.error().code, errc::io);
}

TEST(map, grid_is_four_connected) {
  map g = grid_map(3, 2);
  ASSERT_EQ(g.regions.size(), 6u);
  EXPECT_EQ(g.regions[4].id, "c1_1");
  EXPECT_EQ(g.out[4].size(), 3u);  // c1_1: left, right, up
  EXPECT_EQ(g.out[0].size(), 2u);
  label(g, 2, 1, "goal");
  EXPECT_TRUE(g.regions[5].propositions.contains("goal"));
}

}  // namespace
}  // namespace cottl::planner
