// Grounding tables (hand-written instructions), typo tolerance, ambiguous and unknown
// mentions, and robustness on hostile input.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "cottl/nlp/domain.hpp"
#include "cottl/nlp/ground.hpp"

namespace {

using cottl::nlp::grounder;
using cottl::nlp::grounding;

const grounder& builtin(const std::string& name) {
  static std::map<std::string, grounder> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    auto d = cottl::nlp::load_domain(name);
    if (!d) throw std::runtime_error(d.error().what());
    it = cache.emplace(name, grounder(*d)).first;
  }
  return it->second;
}

std::string joined(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : " ") + s;
  return out;
}

struct ground_case {
  const char* domain;
  const char* instruction;
  const char* propositions;  // sorted, space-separated
};

class ground_table : public ::testing::TestWithParam<ground_case> {};

TEST_P(ground_table, propositions) {
  const auto& c = GetParam();
  const grounding g = builtin(c.domain).ground(c.instruction);
  EXPECT_EQ(joined(g.propositions()), c.propositions) << c.domain << ": " << c.instruction;
}

INSTANTIATE_TEST_SUITE_P(
    drone, ground_table,
    ::testing::Values(
        ground_case{"drone_plan", "Fly to the red room and then land on landmark two",
                    "landmark_2 red_room"},
        ground_case{"drone_plan", "head for landmark 3 but keep clear of the purple room",
                    "landmark_3 purple_room"},
        ground_case{"drone_plan", "stay on floor two until you reach the blue room",
                    "blue_room second_floor"},
        ground_case{"drone_plan", "go up to the third floor, passing the first landmark",
                    "landmark_1 third_floor"},
        ground_case{"drone_plan", "go through blue to reach green", "blue_room green_room"},
        ground_case{"drone_plan", "visit the purpel room then the yelow room",
                    "purple_room yellow_room"},
        ground_case{"drone_plan", "end up on the onest floor", "first_floor"},
        ground_case{"drone_plan", "go to the one st floor after the 3 rd floor",
                    "first_floor third_floor"},
        ground_case{"drone_plan", "never touch the first or third floor",
                    "first_floor third_floor"},
        ground_case{"drone_plan", "reach landmark one or two", "landmark_1 landmark_2"},
        ground_case{"drone_plan", "Don't enter the ORANGE room; go to landmark-one.",
                    "landmark_1 orange_room"},
        ground_case{"drone_plan", "first go to the green room", "green_room"},
        ground_case{"drone_plan", "take the stairs to level 2 and find landmark three",
                    "landmark_3 second_floor"},
        ground_case{"drone_plan", "go there and wait", ""},
        ground_case{"drone_plan", "circle the black room", ""}));

INSTANTIATE_TEST_SUITE_P(
    clean_up, ground_table,
    ::testing::Values(
        ground_case{"clean_up", "walk into the yellow square", "Y"},
        ground_case{"clean_up", "pass through the pink room on the way to the blue one", "B R"},
        ground_case{"clean_up", "enter the green rectanglular area", "C"},
        ground_case{"clean_up", "head to green but stay out of red", "C R"},
        ground_case{"clean_up", "visit the red room and drag the chair over to the blue room",
                    "R X"},
        ground_case{"clean_up", "take the chair out of the red room and leave it in the green room",
                    "C R"},  // the chair is more than ten words before "green room": a limit
        ground_case{"clean_up", "fetch the chair from the red room and bring it to the green room",
                    "R Z"},
        ground_case{"clean_up", "make it to the blue room", "B"},  // "it" alone is no object
        ground_case{"clean_up", "carry the yellow item into the green room", "R Z"},
        ground_case{"clean_up", "robot c go to the blue room", "B"},
        ground_case{"clean_up", "go to the cologreen room", "C"}));

INSTANTIATE_TEST_SUITE_P(
    pick_and_place, ground_table,
    ::testing::Values(
        ground_case{"pick_and_place", "put every cube in the crate", "A S"},
        ground_case{"pick_and_place", "move all blocks except the red ones into the basket", "R S"},
        ground_case{"pick_and_place", "leave the blue cubes alone and bin the rest", "B S"},
        ground_case{"pick_and_place", "pick up any block that isn't green", "C S"},
        ground_case{"pick_and_place", "grab all non-yellow objects", "S Y"},
        ground_case{"pick_and_place", "pick up blocks other than the orange ones", "R S"},
        ground_case{"pick_and_place", "pick up the red block and the blue block", "A S"},
        ground_case{"pick_and_place", "gather the green, blue and yellow blocks into the box",
                    "R S"}));

INSTANTIATE_TEST_SUITE_P(
    city_blocks, ground_table,
    ::testing::Values(
        ground_case{"city_blocks", "Visit the Fox Theatre, then Joe's Diner.",
                    "Fox Theatre Joe's Diner"},
        ground_case{"city_blocks", "walk down elm street to the fox theater", "Elm St Fox Theatre"},
        ground_case{"city_blocks", "stop at joes diner, never at the gas station",
                    "Gas Station Joe's Diner"},
        ground_case{"city_blocks", "meet me at xavier hall", "Xavier Hall"}));

TEST(ground, mentions_carry_positions_text_and_score) {
  const grounding g = builtin("drone_plan").ground("Go to the Blue Room, then the purpel room.");
  ASSERT_EQ(g.mentions.size(), 2U);
  EXPECT_EQ(g.mentions[0].proposition, "blue_room");
  EXPECT_EQ(g.mentions[0].text, "Blue Room");
  EXPECT_EQ(g.mentions[0].score, 1.0);
  EXPECT_EQ(g.tokens[g.mentions[0].first].text, "Blue");
  EXPECT_EQ(g.mentions[0].last - g.mentions[0].first, 2U);
  EXPECT_EQ(g.mentions[1].proposition, "purple_room");
  EXPECT_EQ(g.mentions[1].text, "purpel room");
  EXPECT_LT(g.mentions[1].score, 1.0);
  EXPECT_GT(g.mentions[1].score, 0.5);
  EXPECT_TRUE(g.ambiguous.empty());
  EXPECT_TRUE(g.unknown.empty());
}

TEST(ground, lone_colour_grounds_only_when_unambiguous) {
  const grounding g = builtin("drone_plan").ground("go through blue to reach green");
  ASSERT_EQ(g.mentions.size(), 2U);
  EXPECT_EQ(g.mentions[0].phrase, "blue");

  // Two propositions share "north": alone it is ambiguous, not a guess.
  auto d = cottl::nlp::parse_domain(R"(name = "two"
syntax = "infix"
[[proposition]]
name = "north_gate"
[[proposition]]
name = "north_tower"
[[proposition]]
name = "south_gate"
)",
                                    "two.toml");
  ASSERT_TRUE(d) << d.error().what();
  const grounder two(*d);
  const grounding h = two.ground("go north, then to the tower and the south gate");
  EXPECT_EQ(joined(h.propositions()), "north_tower south_gate");
  ASSERT_EQ(h.mentions.size(), 2U);
  EXPECT_EQ(h.mentions[0].text, "tower");  // a lone distinctive word of "north tower"
  EXPECT_LT(h.mentions[0].score, 1.0);     // weaker than the full phrase
  EXPECT_EQ(h.mentions[1].score, 1.0);
  ASSERT_EQ(h.ambiguous.size(), 1U);
  EXPECT_EQ(h.ambiguous[0].text, "north");
  EXPECT_EQ(joined(h.ambiguous[0].candidates), "north_gate north_tower");
}

TEST(ground, names_written_as_one_word_are_split) {
  auto d = cottl::nlp::parse_domain(R"(name = "camel"
syntax = "infix"
[[proposition]]
name = "KitchenArea"
[[proposition]]
name = "dock2"
)",
                                    "camel.toml");
  ASSERT_TRUE(d) << d.error().what();
  const grounder g(*d);
  EXPECT_EQ(joined(g.ground("leave the kitchen area for dock two").propositions()),
            "KitchenArea dock2");
  EXPECT_EQ(joined(g.ground("KitchenArea then dock2").propositions()), "KitchenArea dock2");
}

TEST(ground, unknown_and_ambiguous_places_are_reported) {
  const grounding g = builtin("drone_plan").ground("go to the black room, then to the room");
  EXPECT_TRUE(g.mentions.empty());
  ASSERT_EQ(g.unknown.size(), 1U);
  EXPECT_EQ(g.unknown[0].text, "black room");
  EXPECT_TRUE(g.unknown[0].candidates.empty());
  ASSERT_EQ(g.ambiguous.size(), 1U);
  EXPECT_EQ(g.ambiguous[0].text, "room");
  EXPECT_EQ(g.ambiguous[0].candidates.size(), 6U);

  // Generic adjectives and verbs (even misspelt) describe no place: ambiguous, not unknown.
  const grounding s = builtin("clean_up").ground("go into the small rectanglular room");
  EXPECT_TRUE(s.unknown.empty());
  ASSERT_EQ(s.ambiguous.size(), 1U);
  EXPECT_EQ(s.ambiguous[0].text, "room");
  EXPECT_TRUE(builtin("drone_plan").ground("go there without changing floors").unknown.empty());

  const grounding h = builtin("drone_plan").ground("go to landmark 7 or another floor");
  ASSERT_EQ(h.unknown.size(), 1U);
  EXPECT_EQ(h.unknown[0].text, "landmark 7");
  ASSERT_EQ(h.ambiguous.size(), 1U);
  EXPECT_EQ(h.ambiguous[0].text, "floor");
  EXPECT_EQ(joined(h.ambiguous[0].candidates), "first_floor second_floor third_floor");
}

TEST(ground, typo_tolerance_spares_short_and_common_words) {
  const grounder& g = builtin("drone_plan");
  // "bed", "rid", "blew" are one edit from a colour but too short to correct.
  EXPECT_TRUE(g.ground("go to bed and rid the blew").mentions.empty());
  // "there" is one transposition from "three" and "greet" one edit from "green".
  EXPECT_EQ(joined(g.ground("greet everyone at landmark there").propositions()), "");
  EXPECT_EQ(joined(g.ground("go to the grene room").propositions()), "green_room");
  EXPECT_EQ(joined(g.ground("go to the oragne room").propositions()), "orange_room");
  EXPECT_EQ(joined(g.ground("land on landmrak two").propositions()), "landmark_2");
}

TEST(ground, implied_propositions_are_separate_from_mentions) {
  const grounding g = builtin("pick_and_place").ground("pick up all blocks except green");
  EXPECT_EQ(joined(g.mentioned()), "C");
  EXPECT_EQ(joined(g.implied), "S");
  const grounding h = builtin("clean_up").ground("push the chair into the purple room");
  EXPECT_EQ(joined(h.mentioned()), "X");
  EXPECT_EQ(joined(h.implied), "R");
}

TEST(ground, robustness) {
  const grounder& g = builtin("drone_plan");
  EXPECT_TRUE(g.ground("").mentions.empty());
  EXPECT_TRUE(g.ground("").tokens.empty());
  EXPECT_TRUE(g.ground("   ,,, ;;; !!").mentions.empty());
  EXPECT_TRUE(g.ground("xqzt vrrk plmbf").mentions.empty());

  // Non-ASCII text: no crash, and the places still found.
  const grounding u = g.ground("ve a la habitación roja — then the red room ☃ 🚁 landmark uno");
  EXPECT_EQ(joined(u.propositions()), "red_room");

  // Invalid UTF-8 and NUL bytes.
  const std::string binary = std::string("\xff\xfe red \x00 room \xc3", 15);
  (void)g.ground(binary);

  // A 1 MB instruction: linear work, sensible result.
  std::string big;
  while (big.size() < (1U << 20)) big += "go to the blue room then avoid landmark two and ";
  const grounding b = g.ground(big);
  EXPECT_EQ(joined(b.propositions()), "blue_room landmark_2");
  EXPECT_GT(b.mentions.size(), 40000U);

  // One 1 MB word.
  const std::string word(1U << 20, 'a');
  EXPECT_TRUE(g.ground(word).mentions.empty());
}

TEST(ground, concurrent_use_gives_the_same_answers) {
  const grounder& g = builtin("clean_up");
  const std::vector<std::string> inputs = {
      "go to the blue room", "move the chair from the red room to the green room",
      "enter yellow via red", "avoid the green area and go to the blue square"};
  std::vector<std::string> expected;
  for (const auto& s : inputs) expected.push_back(joined(g.ground(s).propositions()));
  std::vector<std::thread> threads;
  std::vector<int> wrong(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int k = 0; k < 300; ++k) {
        const std::size_t i = static_cast<std::size_t>(k + t) % inputs.size();
        if (joined(g.ground(inputs[i]).propositions()) != expected[i]) ++wrong[t];
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(wrong, std::vector<int>(4, 0));
}

}  // namespace

// A domain that lists no phrases: names alone, as a user in a hurry writes it (a quarry site,
// made up for this test).
const grounder& names_only() {
  static const grounder g = [] {
    auto d = cottl::nlp::parse_domain(R"(name = "quarry"
syntax = "infix"
[[proposition]]
name = "waterfall"
[[proposition]]
name = "campsite"
[[proposition]]
name = "printer_area"
[[proposition]]
name = "weighbridge"
[[proposition]]
name = "container_terminal"
[[proposition]]
name = "quality_control"
[[proposition]]
name = "paint_shop"
[[proposition]]
name = "room_310"
[[proposition]]
name = "room_204"
[[proposition]]
name = "service_elevator"
)",
                                      "quarry.toml");
    if (!d) throw std::runtime_error(d.error().what());
    return grounder(*d);
  }();
  return g;
}

bool wordnet_installed() {
  const char* dir = std::getenv("COTTL_WORDNET_DIR");
  return std::filesystem::exists(
      std::string(dir != nullptr && *dir != '\0' ? dir : "/usr/share/wordnet") + "/index.noun");
}

// The propositions the names-only domain finds in an instruction, sorted.
std::string found(const char* instruction) {
  return joined(names_only().ground(instruction).propositions());
}

TEST(ground, a_plural_after_a_preposition_and_an_article_names_the_place) {
  EXPECT_EQ(found("stay near the printers"), "printer_area");
  EXPECT_EQ(found("go to the weighbridge and the printers"),
            "printer_area weighbridge");
  // the things themselves, not the place
  EXPECT_EQ(found("pick up the containers"), "");
  EXPECT_EQ(found("moving containers"), "");
}

TEST(ground, wordnet_synonyms_and_compound_heads_name_places) {
  if (!wordnet_installed()) {
    GTEST_SKIP() << "WordNet (Debian's wordnet-base) is not installed; `make` installs it";
  }
  // WordNet: waterfall = falls; campsite = campground
  EXPECT_EQ(found("fly over the falls"), "waterfall");
  EXPECT_EQ(found("land at the campground"), "campsite");
  // the first noun of a compound, after an article
  EXPECT_EQ(found("go back to the camp"), "campsite");
  EXPECT_EQ(found("circle the water tower"), "");
  EXPECT_EQ(found("camp somewhere else"), "");
  // the sense of a thing or place only: "fall" is no synonym, and "falls" alone as a verb
  // after no article stays a verb
  EXPECT_EQ(found("if it falls over, stop"), "");
}

TEST(ground, initials_fused_words_and_spoken_room_numbers_name_places) {
  EXPECT_EQ(found("go to QC"), "quality_control");
  EXPECT_EQ(found("stay out of the paintshop"), "paint_shop");
  EXPECT_EQ(found("bring it to 310"), "room_310");
  EXPECT_EQ(found("the guest in three ten"), "room_310");
  EXPECT_EQ(found("room two oh four please"), "room_204");
  EXPECT_EQ(found("two hundred and four, then three hundred ten"),
            "room_204 room_310");
  // a number that is no room stays a number
  EXPECT_EQ(found("wait for two minutes"), "");
}

TEST(ground, the_head_of_a_name_has_its_wordnet_synonyms) {
  if (!wordnet_installed()) {
    GTEST_SKIP() << "WordNet (Debian's wordnet-base) is not installed; `make` installs it";
  }
  // elevator = lift; "lift" is a verb too, so only after an article or a preposition
  EXPECT_EQ(found("go up in the lift"), "service_elevator");
  EXPECT_EQ(found("go there via lift"), "service_elevator");
  EXPECT_EQ(found("lift the box"), "");
}
