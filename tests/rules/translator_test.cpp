// Instructions written for this test (not taken from the datasets), with the formula each must
// be equivalent to, covering every composition rule; and a domain this translator has never
// seen, given only as a file.

#include "cottl/rules/translator.hpp"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <span>
#include <string>

#include "cottl/automata/check.hpp"
#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/print.hpp"

namespace cottl::rules {
namespace {

struct expectation {
  const char* domain;
  const char* instruction;
  const char* formula;  ///< in the domain's syntax
};

// clang-format off
const expectation cases[] = {
  // reach
  {"drone_plan", "fly to the blue room", "F ( blue_room )"},
  {"drone_plan", "make your way up to landmark three", "F ( landmark_3 )"},
  {"drone_plan", "head for the third floor please", "F ( third_floor )"},
  {"clean_up", "walk into the yellow room", "F Y"},
  {"clean_up", "head over to the red area", "F R"},
  {"clean_up", "get yourself to the green room", "F C"},
  {"clean_up", "pass through the yellow and green rooms on the way to the blue room", "F & | Y C F B"},
  {"clean_up", "walk into the red room and exit into the yellow room", "F & R F Y"},
  {"clean_up", "go through the opposite of the blue room to the yellow room", "& F Y G ! B"},
  {"clean_up", "walk from wherever you are to the green room", "F C"},
  {"clean_up", "shove the stool over into the green room", "F & R F Z"},
  {"clean_up", "push the box to the blue room", "F & R F X"},
  {"clean_up", "pick up the blue colored chair and bring it to the green room", "F & R F Z"},
  // ordered visits
  {"drone_plan", "visit the red room and then land on the second floor", "F ( red_room & F ( second_floor ) )"},
  {"drone_plan", "fly to landmark one , next to the orange room , and finally to the green room", "F ( landmark_1 & F ( orange_room & F ( green_room ) ) )"},
  {"drone_plan", "go to the yellow room then landmark two then the purple room then the first floor", "F ( yellow_room & F ( landmark_2 & F ( purple_room & F ( first_floor ) ) ) )"},
  {"drone_plan", "head to the purple room after you have visited landmark three", "F ( landmark_3 & F ( purple_room ) )"},
  {"drone_plan", "before flying to the blue room , stop by landmark one", "F ( landmark_1 & F ( blue_room ) )"},
  {"drone_plan", "go to the green room , but visit the red room first", "F ( red_room & F ( green_room ) )"},
  {"drone_plan", "reach the orange room , but first go up to the third floor", "F ( third_floor & F ( orange_room ) )"},
  {"drone_plan", "visit the blue room before heading to landmark two", "F ( blue_room & F ( landmark_2 ) )"},
  {"clean_up", "go to the blue room and afterwards to the green room", "F & B F C"},
  {"clean_up", "enter the red room , then walk to the yellow room , then to the blue room", "F & R F & Y F B"},
  {"clean_up", "walk into the green room once you have been to the red room", "F & R F C"},
  {"clean_up", "head to the yellow room after the blue room", "F & B F Y"},
  // via / through
  {"drone_plan", "enter the orange room via the red room", "F ( red_room & F ( orange_room ) )"},
  {"drone_plan", "pass through landmark two on the way to the yellow room", "F ( landmark_2 & F ( yellow_room ) )"},
  {"drone_plan", "reach the first floor by flying through the green room", "F ( green_room & F ( first_floor ) )"},
  {"drone_plan", "fly to landmark one , crossing the blue room", "F ( blue_room & F ( landmark_1 ) )"},
  {"drone_plan", "get to the purple room by first visiting the second floor", "F ( second_floor & F ( purple_room ) )"},
  {"drone_plan", "travel across the yellow room to reach landmark three", "F ( yellow_room & F ( landmark_3 ) )"},
  {"clean_up", "cross the red room to get into the blue room", "F & R F B"},
  {"clean_up", "go into the yellow room by way of the green room", "F & C F Y"},
  {"clean_up", "reach the blue room through the yellow room", "F & Y F B"},
  {"clean_up", "walk to the green room and be sure to pass the red room on the way", "F & R F C"},
  // from ... to
  {"drone_plan", "fly from the first floor to landmark two", "F ( first_floor & F ( landmark_2 ) )"},
  {"clean_up", "go from the green room to the blue room", "F B"},
  // either / or
  {"drone_plan", "fly to the yellow room or the orange room", "F ( yellow_room | orange_room )"},
  {"drone_plan", "pass through either landmark one or landmark two and then go to the red room", "F ( ( landmark_1 | landmark_2 ) & F ( red_room ) )"},
  {"clean_up", "walk through the red room or the yellow room into the green room", "F & | R Y F C"},
  {"clean_up", "go to the blue room by way of either the green or the yellow room", "F & | C Y F B"},
  {"clean_up", "enter the yellow room or the blue room", "F | Y B"},
  // both / and (no order stated)
  {"drone_plan", "visit both landmark one and landmark three", "F ( landmark_1 ) & F ( landmark_3 )"},
  {"clean_up", "visit the red room and the green room in any order", "& F R F C"},
  // avoid until
  {"drone_plan", "keep away from landmark two until you reach the purple room", "! ( landmark_2 ) U ( purple_room )"},
  {"drone_plan", "stay out of the red room until you have been to the third floor", "! ( red_room ) U ( third_floor )"},
  {"drone_plan", "do not enter the green room before reaching landmark one", "! ( green_room ) U ( landmark_1 )"},
  {"drone_plan", "go to the blue room but do not pass landmark three first", "! ( landmark_3 ) U ( blue_room )"},
  {"drone_plan", "on your way to the first floor do not fly through the orange room", "! ( orange_room ) U ( first_floor )"},
  {"drone_plan", "reach landmark two without flying through the yellow room", "! ( yellow_room ) U ( landmark_2 )"},
  {"drone_plan", "fly to the orange room avoiding landmark one . once you are in the orange room you may visit landmark one", "! ( landmark_1 ) U ( orange_room )"},
  {"drone_plan", "reach the second floor while avoiding the blue room ; after that you are free to go to the blue room", "! ( blue_room ) U ( second_floor )"},
  {"drone_plan", "go to landmark three . if you have reached landmark three you can head to the red room or stay there", "! ( red_room ) U ( landmark_3 )"},
  {"drone_plan", "avoid the purple room until after you visit the yellow room", "! ( purple_room ) U ( yellow_room )"},
  {"clean_up", "stay out of the yellow room until you get to the red room", "U ! Y R"},
  {"clean_up", "do not go into the blue room until you have entered the green room", "U ! B C"},
  // avoid (the drone domain writes it at the goal, CleanUp throughout)
  {"drone_plan", "fly to the green room but never go near landmark two", "F ( green_room & ! landmark_2 )"},
  {"drone_plan", "go to landmark one and avoid the orange room", "F ( landmark_1 & ! orange_room )"},
  {"drone_plan", "always avoid the red room while flying to the third floor", "F ( third_floor & ! red_room )"},
  {"drone_plan", "steer clear of the yellow room and head to landmark three", "F ( landmark_3 & ! yellow_room )"},
  {"drone_plan", "never enter the blue room", "G ( ! blue_room )"},
  {"clean_up", "go to the green room but stay away from the yellow room", "& F C G ! Y"},
  {"clean_up", "walk to the red room without ever entering the blue room", "& F R G ! B"},
  {"clean_up", "avoid the green room and go into the yellow room", "& F Y G ! C"},
  {"clean_up", "go to the blue room and do not walk through the red room", "& F B G ! R"},
  {"clean_up", "never enter the yellow room", "G ! Y"},
  {"clean_up", "reach the green room and skip both the red and the blue room", "& F C & G ! R G ! B"},
  // stay / maintain
  {"drone_plan", "remain on the second floor while you fly to landmark one", "F ( landmark_1 ) & G ( second_floor )"},
  {"drone_plan", "never leave the first floor and find the red room", "F ( red_room ) & G ( first_floor )"},
  {"drone_plan", "go to landmark three , staying inside the purple room the whole time", "F ( landmark_3 ) & G ( purple_room )"},
  {"drone_plan", "without stepping off the third floor , fly to the green room", "F ( green_room ) & G ( third_floor )"},
  {"drone_plan", "do not move away from the second floor and visit the yellow room", "F ( yellow_room ) & G ( second_floor )"},
  {"drone_plan", "fly to landmark two only through the first floor", "F ( landmark_2 ) & G ( first_floor )"},
  {"drone_plan", "reach landmark one while keeping clear of the first floor and the third floor", "F ( landmark_1 ) & G ( second_floor )"},
  {"drone_plan", "always remain in the orange room", "G ( orange_room )"},
  {"clean_up", "stay in the blue room", "G B"},
  // repeatedly
  {"drone_plan", "keep visiting the red room forever", "G ( F ( red_room ) )"},
  {"drone_plan", "patrol landmark one and landmark two repeatedly", "G ( F ( landmark_1 ) ) & G ( F ( landmark_2 ) )"},
  // carrying an object (CleanUp's X and Z)
  {"clean_up", "go to the red room and push the chair into the blue room", "F & R F X"},
  {"clean_up", "walk to the red room , grab the chair and drag it to the green room", "F & R F Z"},
  {"clean_up", "enter the red room , take the object and bring it to the purple room", "F & R F X"},
  // the pick-and-place template
  {"pick_and_place", "pick up every block and drop it in the bin", "G & U S ! A F A"},
  {"pick_and_place", "put all the cubes into the crate", "G & U S ! A F A"},
  {"pick_and_place", "scan the table and when a block is blue do not take it", "G & U S ! B F B"},
  {"pick_and_place", "sweep the table and if a cube is yellow ignore it", "G & U S ! Y F Y"},
  {"pick_and_place", "collect every block except the yellow ones", "G & U S ! Y F Y"},
  {"pick_and_place", "put every cube that is not red into the basket", "G & U S ! R F R"},
  {"pick_and_place", "move all blocks other than the green ones into the bin", "G & U S ! C F C"},
  {"pick_and_place", "ignore the blue cubes and put everything else in the box", "G & U S ! B F B"},
  {"pick_and_place", "take all but the green blocks and place them in the crate", "G & U S ! C F C"},
  {"pick_and_place", "sort every non yellow block into the bin", "G & U S ! Y F Y"},
  {"pick_and_place", "grab the yellow , the blue and the green blocks and put them in the bin", "G & U S ! R F R"},
  {"pick_and_place", "scan the table and bin each block you find", "G & U S ! A F A"},
  // a user's own world (city_blocks): responses (whenever / every time / after each)
  {"city_blocks", "whenever you drive past the gas station, head to the diner afterwards", "G(\"Gas Station\" -> F \"Joe's Diner\")"},
  {"city_blocks", "each time you reach elm street go to the theatre later", "G(\"Elm St\" -> F \"Fox Theatre\")"},
  {"city_blocks", "after every stop at the diner, return to xavier hall eventually", "G(\"Joe's Diner\" -> F \"Xavier Hall\")"},
  {"city_blocks", "every single time you pass the pump, visit the hall at some point after", "G(\"Gas Station\" -> F \"Xavier Hall\")"},
  {"city_blocks", "if you are ever at the theater you must go to elm street afterwards", "G(\"Fox Theatre\" -> F \"Elm St\")"},
  {"city_blocks", "keep returning to the diner, and whenever you pass elm street go to the pump afterwards", "G F \"Joe's Diner\" & G(\"Elm St\" -> F \"Gas Station\")"},
  // a user's own world (city_blocks): reach and stay (F G)
  {"city_blocks", "go to the diner and stay there", "F G \"Joe's Diner\""},
  {"city_blocks", "go to the diner via elm street and stay there", "F(\"Elm St\" & F G \"Joe's Diner\")"},
  {"city_blocks", "drive to the diner and wait there", "F G \"Joe's Diner\""},
  {"city_blocks", "drive to the diner, wait there, then go to the theatre", "F(\"Joe's Diner\" & F \"Fox Theatre\")"},
  {"city_blocks", "when you reach elm street go to the diner after, always", "G(\"Elm St\" -> F \"Joe's Diner\")"},
  {"city_blocks", "every hour check the diner", "G F \"Joe's Diner\""},
  {"city_blocks", "elm street is a no-go zone, head to the theatre", "F \"Fox Theatre\" & G ! \"Elm St\""},
  {"city_blocks", "drive to xavier hall and never leave it", "F G \"Xavier Hall\""},
  {"city_blocks", "head to the theatre, then to the diner, and remain there for good", "F(\"Fox Theatre\" & F G \"Joe's Diner\")"},
  {"city_blocks", "eventually settle at the gas station", "F G \"Gas Station\""},
  {"city_blocks", "get to elm street and hover there forever", "F G \"Elm St\""},
  {"city_blocks", "always be at the diner", "G \"Joe's Diner\""},
  // a user's own world (city_blocks): patrols
  {"city_blocks", "go back and forth between the diner and the theatre", "G F \"Joe's Diner\" & G F \"Fox Theatre\""},
  {"city_blocks", "never stop coming back to xavier hall", "G F \"Xavier Hall\""},
  {"city_blocks", "loop the pump, the diner and elm street, repeat forever", "G F \"Gas Station\" & G F \"Joe's Diner\" & G F \"Elm St\""},
  {"city_blocks", "cycle between the hall and the theatre without ever stopping", "G F \"Xavier Hall\" & G F \"Fox Theatre\""},
  // a user's own world (city_blocks): choices
  {"city_blocks", "either drive to the diner or drive to the theatre", "F(\"Joe's Diner\" | \"Fox Theatre\")"},
  {"city_blocks", "get to the diner or to the hall", "F(\"Joe's Diner\" | \"Xavier Hall\")"},
  {"city_blocks", "visit the pump, the diner or the hall, any one of them", "F(\"Gas Station\" | \"Joe's Diner\" | \"Xavier Hall\")"},
  {"city_blocks", "go to the diner or, if you prefer, to the theatre", "F(\"Joe's Diner\" | \"Fox Theatre\")"},
  {"city_blocks", "at least one of the diner and the hall must be visited", "F(\"Joe's Diner\" | \"Xavier Hall\")"},
  // a user's own world (city_blocks): no order, or an order stated
  {"city_blocks", "visit the diner, the theatre and elm street in any order", "F \"Joe's Diner\" & F \"Fox Theatre\" & F \"Elm St\""},
  {"city_blocks", "go to the hall and the pump, the order does not matter", "F \"Xavier Hall\" & F \"Gas Station\""},
  {"city_blocks", "at some point drive to the diner, and at some point drive to the hall", "F \"Joe's Diner\" & F \"Xavier Hall\""},
  {"city_blocks", "go to the diner, the theatre and the hall in that order", "F(\"Joe's Diner\" & F(\"Fox Theatre\" & F \"Xavier Hall\"))"},
  {"city_blocks", "go to the theatre, and make sure you also visit the pump", "F \"Fox Theatre\" & F \"Gas Station\""},
  // a user's own world (city_blocks): constraints said of a place, and bounds
  {"city_blocks", "the theatre is off limits today, just get to the diner", "F \"Joe's Diner\" & G !\"Fox Theatre\""},
  {"city_blocks", "the pump must not be entered until you have been to elm street", "!\"Gas Station\" U \"Elm St\""},
  {"city_blocks", "xavier hall is where you must remain", "G \"Xavier Hall\""},
  {"city_blocks", "until you have seen the diner, keep away from the hall", "!\"Xavier Hall\" U \"Joe's Diner\""},
  {"city_blocks", "drive to the diner, but until you reach the diner stay away from the pump", "F \"Joe's Diner\" & (!\"Gas Station\" U \"Joe's Diner\")"},
  {"city_blocks", "first go to the theatre, then the diner, and do not enter the hall until you have reached the theatre", "F(\"Fox Theatre\" & F \"Joe's Diner\") & (!\"Xavier Hall\" U \"Fox Theatre\")"},
  {"city_blocks", "stay out of the hall until you've been to both the diner and the pump", "(!\"Xavier Hall\" U \"Joe's Diner\") & (!\"Xavier Hall\" U \"Gas Station\")"},
  {"city_blocks", "go to the diner, but don't go there before you've been to the theatre", "F \"Joe's Diner\" & (!\"Joe's Diner\" U \"Fox Theatre\")"},
  {"city_blocks", "only once you have been to the diner are you allowed into the hall", "!\"Xavier Hall\" U \"Joe's Diner\""},
  // a user's own world (city_blocks): requests, fillers, slips
  {"city_blocks", "could you please drive over to the theatre", "F \"Fox Theatre\""},
  {"city_blocks", "i wonder if you could possibly stop by the diner for me", "F \"Joe's Diner\""},
  {"city_blocks", "um ok so go to the theatre real quick ok", "F \"Fox Theatre\""},
  {"city_blocks", "can u go to the hall and the pump", "F \"Xavier Hall\" & F \"Gas Station\""},
  {"city_blocks", "befor going to the diner stop by elm street", "F(\"Elm St\" & F \"Joe's Diner\")"},
  // a user's own world (city_blocks): waypoints and order words
  {"city_blocks", "go to the theatre, but on the way stop at the pump", "F(\"Gas Station\" & F \"Fox Theatre\")"},
  {"city_blocks", "drive to the hall through elm street and then the pump", "F(\"Elm St\" & F(\"Gas Station\" & F \"Xavier Hall\"))"},
  {"city_blocks", "go to the diner, but only after you have been to the pump, and before all that, go to the theatre", "F(\"Fox Theatre\" & F(\"Gas Station\" & F \"Joe's Diner\")) & (!\"Joe's Diner\" U \"Gas Station\")"},
  {"city_blocks", "under no circumstances, drive into the theatre. go to the hall", "F \"Xavier Hall\" & G !\"Fox Theatre\""},
  {"city_blocks", "drive to the diner and don't go near the pump at any point", "F \"Joe's Diner\" & G !\"Gas Station\""},
  {"city_blocks", "go to the diner, the theatre and the hall, and the pump last", "F(\"Joe's Diner\" & F \"Gas Station\") & F(\"Fox Theatre\" & F \"Gas Station\") & F(\"Xavier Hall\" & F \"Gas Station\")"},
};
// clang-format on

const nlp::domain& load(const std::string& name) {
  static std::map<std::string, nlp::domain> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    auto d = nlp::load_domain(name);
    if (!d) throw std::runtime_error(d.error().what());
    it = cache.emplace(name, *d).first;
  }
  return it->second;
}

const rules_translator& translator_for(const std::string& name) {
  static std::map<std::string, std::unique_ptr<rules_translator>> cache;
  auto& t = cache[name];
  if (!t) {
    auto made = rules_translator::make(load(name));
    if (!made) throw std::runtime_error(made.error().what());
    t = std::move(*made);
  }
  return *t;
}

bool equivalent(ltl::formula a, ltl::formula b) {
  if (a == b) return true;
  auto eq = automata::equivalent(a, b);
  return eq && eq->equivalent;
}

TEST(rules_translator, table) {
  ASSERT_GE(std::size(cases), 80u);
  for (const expectation& c : cases) {
    const nlp::domain& d = load(c.domain);
    auto want = ltl::parse_formula(c.formula, d.parse_options());
    ASSERT_TRUE(want) << c.formula << ": " << want.error().what();
    const nlp::translation tr = translator_for(c.domain).translate(c.instruction);
    ASSERT_TRUE(tr.value.valid()) << c.domain << ": " << c.instruction << ": "
                                  << (tr.failure ? tr.failure->what() : "") << "\n"
                                  << tr.reasoning;
    EXPECT_TRUE(equivalent(tr.value, *want))
        << c.domain << ": " << c.instruction << "\n  want " << c.formula << "\n  got  " << tr.text
        << "\n" << tr.reasoning;
  }
}

TEST(rules_translator, output_is_in_the_domain_syntax_with_reasoning) {
  const nlp::translation tr =
      translator_for("drone_plan").translate("avoid landmark one until you reach the yellow room");
  ASSERT_TRUE(tr.value.valid());
  EXPECT_EQ(tr.text, "! ( landmark_1 ) U ( yellow_room )");
  EXPECT_GT(tr.confidence, 0.5);
  EXPECT_LE(tr.confidence, 1.0);
  EXPECT_FALSE(tr.failure.has_value());
  ASSERT_GE(tr.steps.size(), 4u);
  EXPECT_EQ(tr.steps.front().kind, "roles");
  EXPECT_EQ(tr.steps.back().kind, "check");
  EXPECT_NE(tr.reasoning.find("destination"), std::string::npos) << tr.reasoning;
  EXPECT_NE(tr.reasoning.find("avoid"), std::string::npos) << tr.reasoning;
  const nlp::translation p =
      translator_for("clean_up").translate("walk through the red room to the green room");
  EXPECT_EQ(p.text, "F & R F C");
}

TEST(rules_translator, no_answer_is_an_error_not_a_guess) {
  const rules_translator& t = translator_for("drone_plan");
  for (const char* s : {"", "   ", "hello there", "sing a song about the weather",
                        "\xff\xfe broken bytes"}) {
    const nlp::translation tr = t.translate(s);
    EXPECT_FALSE(tr.value.valid()) << s << " -> " << tr.text;
    ASSERT_TRUE(tr.failure.has_value()) << s;
    EXPECT_EQ(tr.confidence, 0.0);
    EXPECT_TRUE(tr.text.empty());
  }
  // Contradictory demands are caught by the checker.
  const nlp::translation bad = t.translate("stay in the red room and never enter the red room");
  EXPECT_FALSE(bad.value.valid()) << bad.text;
  EXPECT_TRUE(bad.failure.has_value());
}

TEST(rules_translator, huge_input_does_not_crash) {
  std::string big;
  while (big.size() < 200'000) big += "go to the red room then ";
  big += "go to the blue room";
  const nlp::translation tr = translator_for("clean_up").translate(big);
  EXPECT_TRUE(tr.value.valid() || tr.failure.has_value());
}

// A world the translator has never seen, given only as a domain file.
constexpr const char* harbour_toml = R"toml(
name = "harbour"
syntax = "infix"
style = "spot"
[[proposition]]
name = "north_pier"
phrases = ["north pier"]
[[proposition]]
name = "fuel_dock"
phrases = ["fuel dock", "gas dock"]
[[proposition]]
name = "lighthouse"
[[proposition]]
name = "boat_shed"
phrases = ["boat shed", "shed"]
[[proposition]]
name = "customs"
phrases = ["customs office", "customs"]
)toml";

const expectation harbour_cases[] = {
    {"", "sail to the lighthouse", "F lighthouse"},
    {"", "go to the fuel dock and then the north pier", "F (fuel_dock & F north_pier)"},
    {"", "visit the customs office after the boat shed", "F (boat_shed & F customs)"},
    {"", "reach the north pier via the lighthouse", "F (lighthouse & F north_pier)"},
    {"", "head to the boat shed but never pass the fuel dock", "F boat_shed & G !fuel_dock"},
    {"", "avoid the customs office until you reach the lighthouse", "!customs U lighthouse"},
    {"", "go to the fuel dock or the boat shed", "F (fuel_dock | boat_shed)"},
    {"", "visit both the lighthouse and the customs office", "F lighthouse & F customs"},
    {"", "stay near the north pier", "G north_pier"},
    {"", "keep visiting the lighthouse forever", "G F lighthouse"},
    {"", "go to the shed without passing the lighthouse", "!lighthouse U boat_shed"},
    {"", "go to the customs office , then the gas dock , then the north pier",
     "F (customs & F (fuel_dock & F north_pier))"},
};

// Every case of a world given as a domain file translates to a formula equivalent to its own.
void expect_world(const char* toml, const char* file, std::span<const expectation> cases) {
  auto d = nlp::parse_domain(toml, file);
  ASSERT_TRUE(d) << d.error().what();
  auto t = rules_translator::make(*d);
  ASSERT_TRUE(t) << t.error().what();
  for (const expectation& c : cases) {
    auto want = ltl::parse_formula(c.formula, d->parse_options());
    ASSERT_TRUE(want) << c.formula;
    const nlp::translation tr = (*t)->translate(c.instruction);
    EXPECT_TRUE(tr.value.valid() && equivalent(tr.value, *want))
        << file << ": " << c.instruction << "\n  want " << c.formula << "\n  got  " << tr.text;
  }
}

TEST(rules_translator, new_domain_from_a_file) {
  expect_world(harbour_toml, "harbour.toml", harbour_cases);
}

// A second world given only as names: numbered berths, and words that are also verbs.
constexpr const char* station_toml = R"toml(
name = "station"
syntax = "infix"
[[proposition]]
name = "berth_1"
[[proposition]]
name = "berth_2"
[[proposition]]
name = "berth_3"
phrases = ["dock 3"]
[[proposition]]
name = "cargo_hold"
[[proposition]]
name = "crew_quarters"
[[proposition]]
name = "galley"
[[proposition]]
name = "sick_bay"
[[proposition]]
name = "observation_deck"
[[proposition]]
name = "radio_room"
[[proposition]]
name = "control_station"
[[proposition]]
name = "charging_station"
[[proposition]]
name = "locker_2c"
[[proposition]]
name = "patrol_hut"
[[proposition]]
name = "cabins_deck_7"
[[proposition]]
name = "gym"
[[proposition]]
name = "pontoon_a"
phrases = ["A pontoon"]
[[proposition]]
name = "pontoon_b"
[[proposition]]
name = "level_crossing"
[[proposition]]
name = "xray_room"
[[proposition]]
name = "consult_room_1"
[[proposition]]
name = "consult_room_2"
[[proposition]]
name = "boatyard"
[[proposition]]
name = "slipway"
[[proposition]]
name = "mooring"
[[proposition]]
name = "tank_1"
phrases = ["fermenter 1"]
description = "Fermentation tank 1, the first fermentation vessel."
[[proposition]]
name = "tank_2"
description = "Fermentation tank 2, the second fermentation vessel."
)toml";

const expectation station_cases[] = {
    // a numbered name said with an ordinal
    {"", "dock at the second berth", "F berth_2"},
    {"", "go to the third berth, then the first berth", "F (berth_3 & F berth_1)"},
    // a free choice "is fine" is no permission: the goal stays
    {"", "visit the galley and the sick bay, any order is fine", "F galley & F sick_bay"},
    {"", "either the galley or the sick bay is fine", "F (galley | sick_bay)"},
    // "prior to", "w/o"
    {"", "prior to the galley, stop at the sick bay", "F (sick_bay & F galley)"},
    {"", "go to the galley w/o passing the sick bay", "!sick_bay U galley"},
    // "hold" is a verb of staying, and "the hold" a place
    {"", "hold position in the galley", "G galley"},
    {"", "go to berth 3 and hold there", "F G berth_3"},
    {"", "go to the hold", "F cargo_hold"},
    // passives after ", and": a clause of its own
    {"", "go to the galley via berth 1, and the sick bay must be avoided at all times",
     "F (berth_1 & F galley) & G !sick_bay"},
    {"", "the galley must not be left", "G galley"},
    // a plural in a list of places
    {"", "galley, sick bay, quarters, berth 2. in that order.",
     "F (galley & F (sick_bay & F (crew_quarters & F berth_2)))"},
    // everyday words for the same room, and a long word clipped
    {"", "go to the infirmary", "F sick_bay"},
    {"", "fly up to the obs deck and then the med bay", "F (observation_deck & F sick_bay)"},
    // a modifier of one name before the head of another: one place
    {"", "head to the radio station", "F radio_room"},
    // "stay off A and out of B", "stay out there"
    {"", "stay off the galley and out of the sick bay", "G !galley & G !sick_bay"},
    {"", "go out to the galley and stay out there", "F G galley"},
    // a heading, "report to", "don't stop at"
    {"", "Watch order: the galley is not to be entered until berth 2 has been visited.",
     "!galley U berth_2"},
    {"", "whenever you visit the galley report to the sick bay afterwards",
     "G (galley -> F sick_bay)"},
    {"", "go to berth 1. don't stop at the galley at all.", "F berth_1 & G !galley"},
    // a code of digits and letters alone; the everyday word by the name as written
    {"", "bring it to 2c", "F locker_2c"},
    {"", "battery low, go to the charger", "F charging_station"},
    // a correction takes back what it follows
    {"", "go to the cargo hold. no wait, belay that, go to the galley.", "F galley"},
    {"", "go to the galley, no wait, the sick bay", "F sick_bay"},
    {"", "cancel the galley run. stay in the sick bay and don't leave it.", "G sick_bay"},
    // staying words and slips
    {"", "standby at the galley and dont leave it", "G galley"},
    {"", "go to the galley and stay ther", "F G galley"},
    {"", "go to the galley and stop there. keep off berth 2.", "F G galley & G !berth_2"},
    // bounds: "until then", inverted permissions, a negated permission
    {"", "visit berth 1 first. dont go in the galley until then", "!galley U berth_1"},
    {"", "Only after the galley has been visited may the robot enter the sick bay.",
     "!sick_bay U galley"},
    {"", "Not until the galley has been visited may the sick bay be entered.",
     "!sick_bay U galley"},
    {"", "the sick bay may be entered no sooner than the galley has been checked",
     "!sick_bay U galley"},
    {"", "do not enter the sick bay, not until you have been to the galley", "!sick_bay U galley"},
    {"", "at no point may you go near the galley until you have been to berth 1",
     "!galley U berth_1"},
    // a bare list of places is a route in order
    {"", "Galley, sick bay, berth 3.", "F (galley & F (sick_bay & F berth_3))"},
    // a place only spoken of, then avoided by a pronoun, is no goal
    {"", "there's a crowd at the galley, so never go near it. go to berth 2.",
     "F berth_2 & G !galley"},
    {"", "head to berth 1 the galley is closed so never go near it", "F berth_1 & G !galley"},
    {"", "the galley is busy this morning, so stay well clear of it. visit the sick bay.",
     "F sick_bay & G !galley"},
    // an ordinal alone, a letter and number, a name before another's head noun
    {"", "head over to the 3rd", "F berth_3"},
    {"", "robot to b2, over", "F berth_2"},
    {"", "go to the galley station", "F galley"},
    // "hold your position", a question by modal, a verb of passing with "to"
    {"", "hold your position at the galley", "G galley"},
    {"", "Could the robot visit either the galley or the sick bay?", "F (galley | sick_bay)"},
    {"", "traverse to the galley via berth 1", "F (berth_1 & F galley)"},
    // a generic adjective inside a list or a choice, a name with "place", "evry"/"everytime"
    {"", "go to berth 1 or the big galley", "F (berth_1 | galley)"},
    {"", "go to the galley place or the sick bay", "F (galley | sick_bay)"},
    {"", "everytime u visit the galley go to the sick bay after", "G (galley -> F sick_bay)"},
    {"", "evry time you pass berth 2 go to the galley afterwards", "G (berth_2 -> F galley)"},
    // where the robot already is, kept: staying, not going
    {"", "You're at the galley now. Remain there.", "G galley"},
    {"", "I need you at the sick bay. Please don't leave it.", "G sick_bay"},
    // a word of a name is no repetition; a place named in a heading is no goal
    {"", "patrol to robot: go to the control station, over", "F control_station"},
    {"", "take the kit to the patrol hut", "F patrol_hut"},
    {"", "Radio room rule: the robot must never enter the galley.", "G !galley"},
    // a numbered family says its members alike
    {"", "go to dock 3", "F berth_3"},
    // "for the keynote" is no "for good"; "shall"; "stay their"; a subject kept
    {"", "head for the galley and stay there for the briefing", "F G galley"},
    {"", "the galley shall not be entered until berth 1 has been inspected", "!galley U berth_1"},
    {"", "go to the sick bay and stay their", "F G sick_bay"},
    {"", "The galley needs watching all day, so remain inside it.", "G galley"},
    // "On your way to X, <stop at> Y": Y first
    {"", "On your way to the galley, swing by the sick bay.", "F (sick_bay & F galley)"},
    // "&" in a list, "dont" opening a new command after a place
    {"", "until youve been to berth 1 dont go into the galley", "!galley U berth_1"},
    // "before" opening a sentence bounds the command after it; passives joined by "and"
    {"", "Before you've been to berth 1, do not go into the galley.", "!galley U berth_1"},
    {"", "don't go into the galley before you've been to berth 1. never enter the sick bay.",
     "(!galley U berth_1) & G !sick_bay"},
    {"", "the galley must be visited and the sick bay must be avoided at all times",
     "F galley & G !sick_bay"},
    // rounds: a passive patrol, "every so often" opening a sentence, a repeated "via"
    {"", "The galley and berth 2 are to be patrolled continuously.", "G F galley & G F berth_2"},
    {"", "Every so often, swing by the sick bay.", "G F sick_bay"},
    {"", "go to the galley via berth 1 or via berth 2", "F ((berth_1 | berth_2) & F galley)"},
    // "so the visitors can watch" says what for, not what is allowed; "bak"
    {"", "fly to the galley and stay there so the visitors can watch", "F G galley"},
    {"", "go bak and forth between the galley and the sick bay", "G F galley & G F sick_bay"},
    // a place spoken of and then avoided by name is no goal; "and then X" still is
    {"", "The galley floor is being waxed, so keep out of the galley. Go to berth 2.",
     "F berth_2 & G !galley"},
    {"", "Visit berth 1 and then the galley. Don't go in the galley before you've visited berth 1.",
     "F (berth_1 & F galley) & (!galley U berth_1)"},
    // both places of a choice avoided on the way
    {"", "go to the galley without going through berth 1 or berth 2 on the way",
     "(!berth_1 & !berth_2) U galley"},
    // ... and so is one where something is, said with no verb
    {"", "Oil spill at berth 2. Stay away from it and go to the galley.", "F galley & G !berth_2"},
    // "don't enter it", "do not go in there": the place just named
    {"", "Oil on berth 2. Do not enter it under any circumstances.", "G !berth_2"},
    {"", "Berth 1 is booked all evening. Do not go in there at any point.", "G !berth_1"},
    // a name's word whose lemma is a verb, after an article; "over the X" is where one goes
    {"", "go to berth 1 and never fly over the crossing", "F berth_1 & G !level_crossing"},
    // "back and fourth" is back and forth
    {"", "berth 1 berth 2 back and fourth all shift", "G F berth_1 & G F berth_2"},
    // "keep on visiting" repeats; "till I say otherwise" sets no bound
    {"", "keep on visiting berth 1 and the galley", "G F berth_1 & G F galley"},
    {"", "get to the galley and stay there till i say otherwise", "F G galley"},
    // a stay at the end of the work begins there
    {"", "end the shift parked at the galley", "F G galley"},
    {"", "The drone is to be parked at the galley at the end of the round.", "F G galley"},
    // a word that is a letter and a noun, said apart ("x-ray"); a modifier with the number
    {"", "go to x-ray, then consult 2", "F (xray_room & F consult_room_2)"},
    // "going by X" passes it; "swing by X" visits it
    {"", "Return to the galley, going by berth 1.", "F (berth_1 & F galley)"},
    {"", "Swing by the galley and berth 2.", "F galley & F berth_2"},
    // a stay at the last goal, whatever bounds an avoidance after it
    {"",
     "Go to the galley and stay there, but don't enter the galley until you've been to berth 1.",
     "F G galley & (!galley U berth_1)"},
    // a permission alone is the request; a noun no name uses ends a list item with its name
    {"", "you can go to the galley or the sick bay", "F (galley | sick_bay)"},
    {"", "go to the galley kitchen or the sick bay", "F (galley | sick_bay)"},
    // what a carrying verb takes is a thing; "Never the X." is an avoidance
    {"", "take the cargo to berth 2", "F berth_2"},
    {"", "Berth 1 then the galley. Never the sick bay.", "F (berth_1 & F galley) & G !sick_bay"},
    // an avoided route belongs to the goal of its own clause
    {"", "get to the galley without crossing berth 1 on the way, then go to the sick bay",
     "(!berth_1 U galley) & F (galley & F sick_bay)"},
    // a quantifier over the places whose names share a noun is their list
    {"", "check all three berths", "F berth_1 & F berth_2 & F berth_3"},
    {"", "either station, then the galley", "F ((control_station | charging_station) & F galley)"},
    {"", "patrol both stations", "G F control_station & G F charging_station"},
    {"", "keep away from the two stations", "G !control_station & G !charging_station"},
    {"", "one of the berths, then the sick bay", "F ((berth_1 | berth_2 | berth_3) & F sick_bay)"},
    {"", "visit each of the stations", "F control_station & F charging_station"},
    // a name that ends in where it is says it before or after
    {"", "go to the deck 7 cabins, then the galley", "F (cabins_deck_7 & F galley)"},
    {"", "report to the cabins on deck seven", "F cabins_deck_7"},
    // where a call comes from is no goal; a call of a place alone is the order
    {"", "Robot, galley. Go to berth 2, over.", "F berth_2"},
    {"", "Galley to robot: berth 1 then the sick bay.", "F (berth_1 & F sick_bay)"},
    {"", "Robot, the galley here. Head to berth 3.", "F berth_3"},
    {"", "Robot, this is Ana at the galley. Come to berth 1.", "F berth_1"},
    {"", "Robot, the galley.", "F galley"},
    {"", "Robot, Marek in the galley. Come to berth 1, over.", "F berth_1"},
    {"", "Robot, galley manager here. Hold your position at berth 2, over.", "G berth_2"},
    // ... unless it asks the robot over
    {"", "Robot, Tom in the galley. I need a hand in here. Over.", "F galley"},
    // where the robot is said to be, then kept; "till closing" bounds nothing
    {"", "The robot is stationed at the galley tonight. Do not leave it.", "G galley"},
    {"", "drive to the galley and stay there till closing", "F G galley"},
    // a slip in a word that carries structure
    {"", "remian in the galley", "G galley"},
    {"", "keep visitng berth 1 and berth 2", "G F berth_1 & G F berth_2"},
    {"", "nevr go near the galley", "G !galley"},
    {"", "hold positon at berth 2", "G berth_2"},
    {"", "The galley is where you must remain.", "G galley"},
    {"", "first the gmy then berth 1", "F (gym & F berth_1)"},
    {"", "the galley is off limts today", "G !galley"},
    {"", "pls go to rm 2 then the galley", "F (consult_room_2 & F galley)"},
    // (a real word is no slip: "dredging" is not "dragging")
    {"", "There are contractors dredging the galley today. Keep away from it.", "G !galley"},
    // a word of a name after a describing word is the thing ("broken cargo"), not the place
    {"", "there is broken cargo all over, go to berth 1 instead", "F berth_1"},
    // ... and before a noun of an act or a rule it modifies that
    {"", "Cargo inspection today. Go to berth 1.", "F berth_1"},
    {"", "hold ur position at berth 2", "G berth_2"},
    // a numbered place as its description says it with its number; a family by those words
    {"", "go to fv2, then FV1", "F (tank_2 & F tank_1)"},
    {"", "check fermentation vessel 2", "F tank_2"},
    // a lettered family said alike: "A pontoon" listed, "B pontoon" follows
    {"", "go to B pontoon, then berth 1", "F (pontoon_b & F berth_1)"},
    // a compound's last noun after an article; its first noun beats another's WordNet synonym
    // ("slip" for a berth)
    {"", "stay out of the yard until you've been to the slip", "!boatyard U slipway"},
    {"", "patrol both fermenters", "G F tank_1 & G F tank_2"},
    // ... but not a name that goes on, nor a heading of names that follow
    {"", "either berth 3 or the galley", "F (berth_3 | galley)"},
    {"", "visit both stations, the control station and the charging station",
     "F control_station & F charging_station"},
};

TEST(rules_translator, new_domain_from_names_alone) {
  expect_world(station_toml, "station.toml", station_cases);
}

// A world whose places are described, not given phrases: what a description says of the
// place it names is how people say it.
constexpr const char* glasshouses_toml = R"toml(
name = "gardens"
syntax = "infix"
description = "A watering robot in a botanical garden."
[[proposition]]
name = "garden_office"
[[proposition]]
name = "head_gardener_office"
[[proposition]]
name = "bed_3"
description = "Bed 3, the Year 3 bed."
[[proposition]]
name = "returns_room"
[[proposition]]
name = "sorting_office"
[[proposition]]
name = "rare_books_room"
[[proposition]]
name = "landing_pad"
[[proposition]]
name = "a_block"
[[proposition]]
name = "b_block"
[[proposition]]
name = "visits_hall"
description = "The visits hall (visits)."
[[proposition]]
name = "damaged_goods_cage"
[[proposition]]
name = "sortation_belt"
description = "The sortation belt, the conveyor sorter where the berth planners work."
[[proposition]]
name = "glasshouse_1"
description = "Glasshouse 1, the tropical glasshouse with the palms."
[[proposition]]
name = "glasshouse_2"
description = "Glasshouse 2, the arid glasshouse with the cacti."
[[proposition]]
name = "refill_point"
description = "The refill point, a standpipe with a tap."
[[proposition]]
name = "tool_shed"
description = "The tool shed where the gardeners keep the hoses."
[[proposition]]
name = "first_aid_room"
description = "The first aid room where the medical staff work."
[[proposition]]
name = "control_room"
description = "The control room with the CCTV screens."
[[proposition]]
name = "changing_rooms"
[[proposition]]
name = "post_room"
[[proposition]]
name = "switchyard"
[[proposition]]
name = "generator_3"
description = "Generating unit 3, the third generator."
[[proposition]]
name = "settling_tank_1"
[[proposition]]
name = "settling_tank_2"
[[proposition]]
name = "stage_left"
[[proposition]]
name = "stage_right"
[[proposition]]
name = "cleanroom_1"
[[proposition]]
name = "cleanroom_2"
[[proposition]]
name = "bay_a"
[[proposition]]
name = "bay_b"
[[proposition]]
name = "second_stage"
[[proposition]]
name = "water_point_1"
[[proposition]]
name = "water_point_2"
[[proposition]]
name = "loading_bay"
description = "The loading bay (the delivery dock, goods yard) behind the shop."
[[proposition]]
name = "gift_shop"
[[proposition]]
name = "cafe"
phrases = ["coffee shop"]
description = "The cafe by the lake."
[[proposition]]
name = "nursery_bed_1"
[[proposition]]
name = "nursery_bed_2"
[[proposition]]
name = "hq_building"
description = "The headquarters (HQ) building."
[[proposition]]
name = "hangar_1"
[[proposition]]
name = "hangar_2"
[[proposition]]
name = "main_auditorium"
description = "The main auditorium, the big lecture hall."
[[proposition]]
name = "dining_hall"
[[proposition]]
name = "segregation_unit"
description = "The segregation unit (the seg, the block, the CSU or the old care unit)."
[[proposition]]
name = "garage_1"
description = "Garage 1, the first of the two team garages (pit boxes)."
[[proposition]]
name = "garage_2"
description = "Garage 2, the second of the two team garages (pit boxes)."
[[proposition]]
name = "media_centre"
description = "The media centre, the press room."
[[proposition]]
name = "tyre_bay"
)toml";

const expectation glasshouse_cases[] = {
    // a word of the description before the name's head noun, or its compound's last noun
    {"", "water the palm house, then the cactus house", "F (glasshouse_1 & F glasshouse_2)"},
    {"", "stay away from the tropical house", "G !glasshouse_1"},
    {"", "go to the arid glasshouse", "F glasshouse_2"},
    {"", "go to the medical room", "F first_aid_room"},
    {"", "avoid the cctv room and go to the tool shed", "F tool_shed & G !control_room"},
    // a noun of the description where one goes, not as a thing carried
    {"", "fill up at the tap", "F refill_point"},
    {"", "take a hose to the tool shed", "F tool_shed"},
    // everyday words for a room
    {"", "check the dressing rooms", "F changing_rooms"},
    {"", "take the post to the mailroom", "F post_room"},
    // a family of the names, said with the words they share
    {"", "patrol both glasshouses", "G F glasshouse_1 & G F glasshouse_2"},
    {"", "keep away from the glasshouses and go to the tool shed",
     "F tool_shed & G !glasshouse_1 & G !glasshouse_2"},
    {"", "either settling tank will do, 1 or 2", "F (settling_tank_1 | settling_tank_2)"},
    {"", "check either settling tank, then the tool shed",
     "F ((settling_tank_1 | settling_tank_2) & F tool_shed)"},
    // a numbered name by its head noun or its initials; two letters where one goes
    {"", "go to tank 2 then ST1", "F (settling_tank_2 & F settling_tank_1)"},
    {"", "shuttle between sl and sr", "G F stage_left & G F stage_right"},
    {"", "SR first, then the tool shed", "F (stage_right & F tool_shed)"},
    {"", "the tool shed, sl is busy", "F tool_shed"},
    // a numbered compound by its parts; a letter first; an ordinal as a number
    {"", "go to CR2, then clean room 1", "F (cleanroom_2 & F cleanroom_1)"},
    {"", "B bay first, then A bay", "F (bay_b & F bay_a)"},
    {"", "reach stage 2 and stay there", "F G second_stage"},
    // a compound's last noun where WordNet lacks the compound; a description's head noun
    // that is a function word elsewhere, with its number
    {"", "go to the yard, then unit 3", "F (switchyard & F generator_3)"},
    // a family with an article: one of it; its head noun a function word elsewhere
    {"", "go to a water point, either one", "F (water_point_1 | water_point_2)"},
    {"", "patrol both water points", "G F water_point_1 & G F water_point_2"},
    // the other names a description gives in parentheses
    {"", "meet the van at the delivery dock", "F loading_bay"},
    {"", "the goods yard or the tool shed", "F (loading_bay | tool_shed)"},
    // a name's head noun that another place has only in a phrase it lists
    {"", "go to the shop, then the coffee shop", "F (gift_shop & F cafe)"},
    // a three-word numbered name by its ordinal and head noun, after an article
    {"", "water the second bed, then the first bed", "F (nursery_bed_2 & F nursery_bed_1)"},
    {"", "go to the tool shed and hold your position there", "F G tool_shed"},
    // a name's word of two letters, where one goes or in capitals; the number before the
    // head noun
    {"", "keep out of hq and go to the tool shed", "F tool_shed & G !hq_building"},
    {"", "HQ first, then the tool shed", "F (hq_building & F tool_shed)"},
    {"", "take the kit to 2 Hangar, then number 1 hangar", "F (hangar_2 & F hangar_1)"},
    // what a description says the place is, with a head noun another name has
    {"", "go to the lecture hall, then the dining hall", "F (main_auditorium & F dining_hall)"},
    {"", "stay in the main hall", "G main_auditorium"},
    // a longer list in parentheses; without its describing word
    {"", "the seg is off limits, go to the tool shed", "F tool_shed & G !segregation_unit"},
    {"", "go to the care unit", "F segregation_unit"},
    {"", "never enter the CSU", "G !segregation_unit"},
    // accents and British spellings; a misspelt word by its key
    {"", "go to the café, then the tire bay", "F (cafe & F tyre_bay)"},
    {"", "check the tyer bay", "F tyre_bay"},
    // the family's other name in parentheses with a member's number; a description's word as
    // written ("media", not "medium")
    {"", "drop the radio at box 2, then the press room", "F (garage_2 & F media_centre)"},
    // the name whose other words are the setting's, by its head noun; an office by its
    // holder's possessive; a word and number a description says the place with
    {"", "go to the office, then the head gardener's office",
     "F (garden_office & F head_gardener_office)"},
    {"", "take it to the head's office", "F head_gardener_office"},
    {"", "water Year 3, then the office", "F (bed_3 & F garden_office)"},
    // a name's word whose lemma is a verb, as written ("returns", "sorting"), not the verb
    {"", "go to returns, then sorting", "F (returns_room & F sorting_office)"},
    {"", "return to the tool shed and stay there for good", "F G tool_shed"},
    {"", "go to the cafe, a helicopter is landing", "F cafe"},
    // a lettered name that opens with "a" is that name, in lower case too; a capital letter
    // in a list of letters before the plural
    {"", "go to a block then b block", "F (a_block & F b_block)"},
    {"", "patrol A and B blocks", "G F a_block & G F b_block"},
    // a description's word whose lemma is a function word only as written
    {"", "After every visit to the tool shed, go to visits.", "G (tool_shed -> F visits_hall)"},
    // a clause after a response that only forbids is a rule of its own
    {"",
     "Whenever the cafe is visited, the gift shop must be visited afterwards, and the tool "
     "shed is off limits.",
     "G (cafe -> F gift_shop) & G !tool_shed"},
    // flying over a place on the way is passing it; "teh" is "the"
    {"", "get to the cafe without flying over the tool shed", "!tool_shed U cafe"},
    {"", "go to the cafe or teh gift shop but dont go through the tool shed on the way",
     "!tool_shed U (cafe | gift_shop)"},
    // a name's head noun carried, or one of a kind, is a thing
    {"", "drop a cage at the tool shed", "F tool_shed"},
    {"", "take this cage to the cafe, then go to the cage", "F (cafe & F damaged_goods_cage)"},
    // a description's own head noun after "the"; not the people there
    {"", "Do not leave the sorter.", "G sortation_belt"},
    {"", "go to the cafe, the planners need a hand", "F cafe"},
    // "No. 2" is number 2; two letters swapped in a short structure word
    {"", "go to No. 2 hangar, then no 1 hangar", "F (hangar_2 & F hangar_1)"},
    {"", "go to the cafe adn the gift shop", "F cafe & F gift_shop"},
    // a caller named by the place, or by what they do and where
    {"", "Robot, this is the tool shed. Go to the cafe. Over.", "F cafe"},
    {"", "Robot, this is the warden in the tool shed. Check the cafe for me.", "F cafe"},
    {"", "Robot, this is the tool shed. Bring the hose up here, over.", "F tool_shed"},
    // a bare plural right after a carrying verb is a thing
    {"", "drop books at the tool shed", "F tool_shed"},
    // "there" after a goal reached without passing a place is the goal
    {"", "go to the cafe without passing over the tool shed on the way, then stay there",
     "(!tool_shed U cafe) & F G cafe"},
    {"", "go to the cafe but dont pass the tool shed on the way and then stay there",
     "(!tool_shed U cafe) & F G cafe"},
    // "it" in a condition is the place named before
    {"", "Take the hoses to the tool shed. Whenever you visit it, go to the cafe afterwards.",
     "F tool_shed & G (tool_shed -> F cafe)"},
    {"", "The cafe must be visited. Each time it is visited, go to the gift shop afterwards.",
     "F cafe & G (cafe -> F gift_shop)"},
    // the end of an avoidance named after the goals is no step of their sequence
    {"",
     "Go to the cafe and then the gift shop. Don't enter the tool shed until you've been to "
     "the dining hall.",
     "F (cafe & F gift_shop) & (!tool_shed U dining_hall)"},
    // a call that asks the robot over names its goal where it asks
    {"",
     "Robot, this is Sam in the tool shed. Fetch a hose from the gift shop, then come back to us.",
     "F (gift_shop & F tool_shed)"},
    {"", "Robot, tool shed here. Bring us the trowels from the gift shop, then go on to the cafe.",
     "F (gift_shop & F (tool_shed & F cafe))"},
    // a staying word right after a noun tells where a thing is
    {"", "there are crates waiting at the loading bay. go and collect them", "F loading_bay"},
    {"", "the seedlings sitting at the tool shed need water, go there", "F tool_shed"},
    // a name's word in -ing said as a verb is the verb
    {"", "stay in the tool shed, we will load you there", "G tool_shed"},
    // shuttling a thing between two places
    {"", "shuttle the hoses between the tool shed and the gift shop",
     "G F tool_shed & G F gift_shop"},
};

TEST(rules_translator, new_domain_from_descriptions) {
  expect_world(glasshouses_toml, "gardens.toml", glasshouse_cases);
}

// A world described the way a yard, an abbey and a hotel's back of house name their places:
// by position ("the back block"), by whose it is ("the porter's lodge"), by a second name
// after a comma, by a number inside ("the floor 3 service pantry").
constexpr const char* stables_toml = R"toml(
name = "stables"
syntax = "infix"
description = "A yard robot at a riding school beside an old abbey."
[[proposition]]
name = "stable_block_a"
description = "Stable block A, the front block of loose boxes."
[[proposition]]
name = "stable_block_b"
description = "Stable block B, the back block by the lane."
[[proposition]]
name = "paddock_1"
description = "Paddock 1, the top paddock up by the road."
[[proposition]]
name = "paddock_2"
description = "Paddock 2, the bottom paddock by the stream."
[[proposition]]
name = "gatehouse"
description = "The gatehouse, with the porter's lodge where parcels arrive."
[[proposition]]
name = "refectory"
description = "The refectory, the monks' dining hall."
[[proposition]]
name = "brewery"
description = "The brewery, the brewhouse where the beer is made."
[[proposition]]
name = "library"
description = "The library, the abbey's book collection and reading room."
[[proposition]]
name = "tack_room"
[[proposition]]
name = "vet_building"
description = "The vet building with the clean room where the operations are done."
[[proposition]]
name = "charging_bay"
[[proposition]]
name = "housekeeping_office"
[[proposition]]
name = "pantry_3"
description = "The floor 3 service pantry on the third floor."
[[proposition]]
name = "pantry_7"
description = "The floor 7 service pantry on the seventh floor."
[[proposition]]
name = "pit_1"
description = "Maintenance pit 1, where the trams' underframes are inspected."
[[proposition]]
name = "pit_2"
[[proposition]]
name = "docking_port"
)toml";

const expectation stables_cases[] = {
    // a word of position opens a description's name
    {"", "go to the back block", "F stable_block_b"},
    {"", "remain in the top paddock", "G paddock_1"},
    {"", "head for the bottom paddock and stay there", "F G paddock_2"},
    // a lettered name of three words by its head noun and letter, either way round
    {"", "go to block A, then B block", "F (stable_block_a & F stable_block_b)"},
    // whose place it is: the possessor's noun, and the name without it
    {"", "come to the lodge", "F gatehouse"},
    {"", "the porters lodge then the dining hall", "F (gatehouse & F refectory)"},
    {"", "take the post to the reading room", "F library"},
    // one noun that renames the place after a comma is its name anywhere
    {"", "the brewhouse is off limits", "G !brewery"},
    // "clean" before a noun is no verb
    {"", "never enter the clean room", "G !vet_building"},
    // the device named for what is done there
    {"", "park at the charger", "F G charging_bay"},
    // a name's word in -ing after "in", "between", or ending a bound
    {"", "never be in housekeeping or the tack room", "G !housekeeping_office & G !tack_room"},
    {"", "do not enter the tack room before housekeeping", "!tack_room U housekeeping_office"},
    // a number inside the name, and as an ordinal
    {"", "go to the 7th floor pantry", "F pantry_7"},
    {"", "the third-floor pantry then the floor 7 pantry", "F (pantry_3 & F pantry_7)"},
    {"", "go to the front block and the seventh floor pantry in any order",
     "F stable_block_a & F pantry_7"},
    // what belongs to someone, in the plural, is a thing there
    {"", "inspect the underframe on pit 2", "F pit_2"},
    // a noun after "the" beside a name's -ing word
    {"", "head for the dock and stay there", "F G docking_port"},
};

TEST(rules_translator, new_domain_described_by_position_owner_and_number) {
  expect_world(stables_toml, "stables.toml", stables_cases);
}

// A market hall whose places are said by the words of their descriptions: a second name
// after a comma with its describing word, a name in the opening parentheses, whose a place
// is, and a word every description uses, which names the hall itself.
constexpr const char* market_toml = R"toml(
name = "markethall"
syntax = "infix"
description = "A robot carries laundry and crates around a covered town market hall."
[[proposition]]
name = "fish_market"
description = "The fish market at the back of the hall."
[[proposition]]
name = "market_office"
description = "The market office at the back of the hall."
[[proposition]]
name = "fruit_and_veg"
description = "The fruit and veg stalls (the greengrocers) in the middle of the hall."
[[proposition]]
name = "entrance_1"
description = "Entrance 1, the main doors of the hall onto the high street."
[[proposition]]
name = "entrance_2"
description = "Entrance 2, the side doors of the hall onto Church Lane."
[[proposition]]
name = "charging_bay"
description = "The charging bay, the robot's own charger and dock by the office."
[[proposition]]
name = "hall_kitchen"
description = "The hall kitchen where the stallholders make tea."
[[proposition]]
name = "laundrette"
description = "The laundrette, the laundry room with the washing machines."
[[proposition]]
name = "helipad"
description = "The helipad, the landing pad below the roof of the hall."
[[proposition]]
name = "main_stage"
description = "The main stage where the bands play."
[[proposition]]
name = "stage_door"
description = "The stage door where the bands come in."
[[proposition]]
name = "block_a"
description = "Block A, the first of the two lettered storage blocks."
[[proposition]]
name = "block_b"
description = "Block B, the second of the two lettered storage blocks."
[[proposition]]
name = "waste_compound"
description = "The waste compound (the bin compound) with the skips."
[[proposition]]
name = "packing_room"
[[proposition]]
name = "mould_shop"
[[proposition]]
name = "pavilion"
[[proposition]]
name = "nets"
[[proposition]]
name = "pithead"
[[proposition]]
name = "stall_1"
[[proposition]]
name = "stall_2"
[[proposition]]
name = "stall_3"
[[proposition]]
name = "saleroom"
[[proposition]]
name = "collection_desk"
[[proposition]]
name = "moorings"
[[proposition]]
name = "fuel_pontoon"
phrases = ["fuel berth"]
[[proposition]]
name = "cold_vault_1"
description = "Cold vault 1, which holds the base collection."
[[proposition]]
name = "cold_vault_2"
description = "Cold vault 2, which holds the active collection."
)toml";

const expectation market_cases[] = {
    // a call that asks the robot over to the caller
    {"", "Robot, fish market here. Come straight over please. Over.", "F fish_market"},
    // an opening "before" clause after a call that names nothing
    {"", "Robot, before the fish market, go to the market office.",
     "F (market_office & F fish_market)"},
    // a department in the plural after a preposition
    {"", "take the crate to collections", "F collection_desk"},
    // one of a kind is no place
    {"", "the saleroom is off limits. there's a sale on", "G !saleroom"},
    // the renamed phrase's head after "the"; the -ing noun before a noun
    {"", "land on the pad and stay there", "F G helipad"},
    // the renamed phrase with its describing word, and that word with the name's head
    {"", "nevr use the side entrance", "G !entrance_2"},
    {"", "remain at the main entrance", "G entrance_1"},
    {"", "don't ever go out through the main doors", "G !entrance_1"},
    // the other name in the opening parentheses
    {"", "take these crates to the greengrocers", "F fruit_and_veg"},
    // whose it is: "your dock", "your charger"
    {"", "go back to your dock and stay there", "F G charging_bay"},
    // a word of the domain's name is the whole place
    {"", "The market is closed. Stay on your charger.", "G charging_bay"},
    // a describing word three other descriptions use names where they all are
    {"", "go to the kitchen, it is at the back of the hall", "F hall_kitchen"},
    // a head noun others have only before their own head; domain words in the renamed phrase
    {"", "patrol the stage and the laundry room", "G F main_stage & G F laundrette"},
    // a lettered place by the ordinal its description gives
    {"", "go to the second block", "F block_b"},
    // another place's one-word name is no synonym ("mooring" of a berth)
    {"", "keep patrolling the moorings", "G F moorings"},
    // a phrase of the description before the name's head noun
    {"", "the active collection vault needs a count, go there", "F cold_vault_2"},
    // two bounds in a row, the first one's goal avoided in the second
    {"",
     "Don't enter vault 1 until you've been to the saleroom, and don't enter the saleroom until "
     "you've been to the market office.",
     "(!cold_vault_1 U saleroom) & (!saleroom U market_office)"},
    // keeping the robot out of a place; parking up
    {"", "keep the robot out of the fish market", "G !fish_market"},
    {"", "head to the moorings and park up", "F G moorings"},
    // numbers listed without commas; a numbered list's items
    {"", "patrol stalls 1 2 and 3", "G F stall_1 & G F stall_2 & G F stall_3"},
    // a trailing "until" bounds no next sentence
    {"", "Do not enter stall 1 until you have been to stall 2. Never go to stall 3.",
     "(!stall_1 U stall_2) & G !stall_3"},
    // a parenthesised name's describing word, and a plural whose singular is a verb
    {"", "head to the bins then the saleroom", "F (waste_compound & F saleroom)"},
    {"", "shuttle between the skips and the saleroom", "G F waste_compound & G F saleroom"},
    // a name's -ing word after "by way of" and "either"
    {"", "get to the saleroom by way of packing", "F (packing_room & F saleroom)"},
    {"", "don't go into the saleroom until you've been to either packing or the market office",
     "!saleroom U (packing_room | market_office)"},
    // "bring it here" asks the robot to the caller
    {"", "Robot, this is Tom in the saleroom. Collect the pallet at packing, then bring it here.",
     "F (packing_room & F saleroom)"},
    // a stay until something ends that is no place
    {"", "go to the saleroom and stay there till the session ends", "F G saleroom"},
    {"", "go to the saleroom and wait there till we call", "F G saleroom"},
    // "could" is no slip for "mould"
    {"", "Could you go to the pavilion?", "F pavilion"},
    // a long one-word name clipped, and a compound said apart
    {"", "the nets then the pav", "F (nets & F pavilion)"},
    {"", "go to the pit head", "F pithead"},

    {"", "1. the fish market 2. collections 3. the saleroom",
     "F (fish_market & F (collection_desk & F saleroom))"},
};

TEST(rules_translator, new_domain_said_by_its_descriptions) {
  expect_world(market_toml, "markethall.toml", market_cases);
}

// Far more than a planning task: an error that says so, not an answer, whatever the shape.
TEST(rules_translator, too_many_subgoals_is_an_error) {
  auto d = nlp::parse_domain(station_toml, "station.toml");
  ASSERT_TRUE(d) << d.error().what();
  auto t = rules_translator::make(*d);
  ASSERT_TRUE(t) << t.error().what();
  std::string sequence = "go to berth 1", responses;
  for (int k = 0; k < 50; ++k) sequence += k % 2 ? ", then berth 1" : ", then the galley";
  for (int k = 0; k < 300; ++k)
    responses += "whenever you pass the galley go to berth 2 afterwards. ";
  for (const std::string& text : {sequence, responses}) {
    const nlp::translation tr = (*t)->translate(text);
    EXPECT_FALSE(tr.value.valid());
    ASSERT_TRUE(tr.failure.has_value());
    EXPECT_EQ(tr.failure->code, errc::limit_exceeded) << tr.failure->message;
  }
}

TEST(rules_translator, conventions_are_learned_from_examples) {
  // The same world twice: without examples the natural reading; with examples that write
  // "go to Y, avoiding X" at the goal, the translator adopts that reading.
  std::string text = harbour_toml;
  auto plain = nlp::parse_domain(text, "plain.toml");
  ASSERT_TRUE(plain);
  text += R"toml(
[[example]]
instruction = "go to the lighthouse but avoid the shed"
formula = "F (lighthouse & !boat_shed)"
[[example]]
instruction = "sail to the customs office , avoiding the fuel dock"
formula = "F (customs & !fuel_dock)"
)toml";
  auto taught = nlp::parse_domain(text, "taught.toml");
  ASSERT_TRUE(taught) << taught.error().what();
  auto a = rules_translator::make(*plain);
  auto b = rules_translator::make(*taught);
  ASSERT_TRUE(a && b);
  EXPECT_EQ((*a)->domain_conventions().avoid, avoid_reading::always);
  EXPECT_EQ((*b)->domain_conventions().avoid, avoid_reading::at_goal);
  EXPECT_EQ((*b)->domain_conventions().avoid_origin, "examples");
  const nlp::translation tr = (*b)->translate("go to the north pier and avoid the lighthouse");
  EXPECT_EQ(tr.text, ltl::to_string(*ltl::parse_formula("F (north_pier & !lighthouse)",
                                                        taught->parse_options())));
}

}  // namespace
}  // namespace cottl::rules
