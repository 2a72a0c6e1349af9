#include "cottl/planner/svg.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "cottl/ltl/parse.hpp"

namespace cottl::planner {
namespace {

std::size_t count(const std::string& text, std::string_view what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(svg, draws_regions_floors_moves_and_the_plan) {
  auto m = load_map("drone_plan");
  ASSERT_TRUE(m) << m.error().what();
  auto p = plan(*m, *ltl::parse_formula("F (red_room & F blue_room)"));
  ASSERT_TRUE(p && p->exists);
  const std::string svg = render_svg(*m, &*p, {.title = "F red then blue"});
  EXPECT_EQ(svg.rfind("<svg ", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(count(svg, "<g><rect"), m->regions.size());  // one box per region
  for (const char* floor : {">first floor<", ">second floor<", ">third floor<"}) {
    EXPECT_NE(svg.find(floor), std::string::npos) << floor;
  }
  EXPECT_NE(svg.find(">Red room<"), std::string::npos);
  EXPECT_NE(svg.find(">START<"), std::string::npos);
  // Numbered badges: one per step, one per loop instant.
  EXPECT_EQ(count(svg, "font-weight=\"bold\" text-anchor=\"middle\" fill=\"white\""),
            p->steps.size() + p->loop.size());
  EXPECT_NE(svg.find(">L1<"), std::string::npos);
  EXPECT_NE(svg.find(">6<"), std::string::npos);
  EXPECT_NE(svg.find("F red then blue"), std::string::npos);
}

TEST(svg, escapes_text_and_lays_out_maps_without_positions) {
  map m;
  m.name = "a < b & \"c\"";
  m.regions = {region{.id = "s"}, region{.id = "t", .propositions = {"Joe's Diner"}}};
  m.moves = {{0, 1, 2.0, true}};
  ASSERT_TRUE(m.finish());
  const std::string svg = render_svg(m, nullptr);
  EXPECT_NE(svg.find("a &lt; b &amp; &quot;c&quot;"), std::string::npos);
  EXPECT_NE(svg.find("Joe's Diner"), std::string::npos);
  EXPECT_NE(svg.find("marker-end=\"url(#arrow-move)\""), std::string::npos);  // one-way
  EXPECT_NE(svg.find(">2<"), std::string::npos);                              // its cost
}

TEST(svg, no_plan_shows_the_reason) {
  auto m = load_map("drone_plan");
  ASSERT_TRUE(m);
  auto p = plan(*m, *ltl::parse_formula("G !blue_room & F green_room"));
  ASSERT_TRUE(p && !p->exists);
  const std::string svg = render_svg(*m, &*p);
  EXPECT_NE(svg.find("no plan: every path"), std::string::npos);
}

TEST(svg, writes_atomically) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("cottl_svg_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "plan.svg";
  ASSERT_TRUE(write_file_atomic(file, "first"));
  ASSERT_TRUE(write_file_atomic(file, "<svg/>"));
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "<svg/>");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);  // no temp left
  auto bad = write_file_atomic(dir / "missing" / "x.svg", "x");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().code, errc::io);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cottl::planner
