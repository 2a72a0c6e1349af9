// Hand-labelled instructions (written for this test, not taken from the datasets) with the
// propositions and roles the labeller must find. The pick-and-place domain grounds a colour only
// as the task's exception (data/domains/pick_and_place.toml), so its themes carry no proposition.

#include "cottl/nlp/srl.hpp"

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>

namespace cottl::nlp {
namespace {

struct labelled {
  const char* domain;
  const char* instruction;
  const char* expected;  ///< "proposition:role ..." in token order
};

// clang-format off
const labelled cases[] = {
  // drone_plan
  {"drone_plan", "fly to the blue room", "blue_room:destination"},
  {"drone_plan", "please head over to landmark two", "landmark_2:destination"},
  {"drone_plan", "enter the orange room via the red room", "orange_room:destination red_room:path"},
  {"drone_plan", "pass through landmark one and then land on the third floor", "landmark_1:path third_floor:destination"},
  {"drone_plan", "travel across the green room to reach the yellow room", "green_room:path yellow_room:destination"},
  {"drone_plan", "start from the second floor and fly up to landmark three", "second_floor:source landmark_3:destination"},
  {"drone_plan", "keep away from the purple room", "purple_room:avoid"},
  {"drone_plan", "never fly into the red room", "red_room:avoid"},
  {"drone_plan", "reach landmark one without touching the blue room", "landmark_1:destination blue_room:avoid"},
  {"drone_plan", "do not enter the yellow room", "yellow_room:avoid"},
  {"drone_plan", "skip the orange room and visit landmark two", "orange_room:avoid landmark_2:destination"},
  {"drone_plan", "remain on the first floor while you fly to the green room", "first_floor:stay green_room:destination"},
  {"drone_plan", "never leave the second floor and find landmark one", "second_floor:stay landmark_1:destination"},
  {"drone_plan", "stay inside the blue room", "blue_room:stay"},
  {"drone_plan", "steer clear of landmark three until you have visited the red room", "landmark_3:avoid red_room:destination"},
  {"drone_plan", "head to the purple room after visiting the green room", "purple_room:destination green_room:destination"},
  {"drone_plan", "visit the red room before heading to landmark one", "red_room:destination landmark_1:destination"},
  {"drone_plan", "fly to the yellow room or the orange room", "yellow_room:destination orange_room:destination"},
  {"drone_plan", "go to the third floor but stay away from landmark two", "third_floor:destination landmark_2:avoid"},
  {"drone_plan", "make your way to landmark three by passing the purple room", "landmark_3:destination purple_room:path"},
  {"drone_plan", "circle around landmark one and avoid the green room", "landmark_1:destination green_room:avoid"},
  {"drone_plan", "move out of the red room and go to the blue room", "red_room:source blue_room:destination"},
  {"drone_plan", "always remain in the orange room", "orange_room:stay"},
  {"drone_plan", "go to the green room , but first visit landmark two", "green_room:destination landmark_2:destination"},
  {"drone_plan", "on your way to the blue room do not cross the yellow room", "blue_room:destination yellow_room:avoid"},
  // clean_up
  {"clean_up", "walk into the green room", "C:destination"},
  {"clean_up", "head for the yellow room", "Y:destination"},
  {"clean_up", "cross the red room to get into the blue room", "R:path B:destination"},
  {"clean_up", "enter the blue room after the yellow room", "B:destination Y:destination"},
  {"clean_up", "go through the green room or the red room and end in the yellow room", "C:path R:path Y:destination"},
  {"clean_up", "go to the yellow room , never entering the green room", "Y:destination C:avoid"},
  {"clean_up", "reach the red room but skip the blue room", "R:destination B:avoid"},
  {"clean_up", "walk to the green room without passing the red room", "C:destination R:avoid"},
  {"clean_up", "go from the blue room to the yellow room", "B:source Y:destination"},
  {"clean_up", "first the red room then the green room", "R:destination C:destination"},
  {"clean_up", "proceed to the blue room by way of the yellow room", "B:destination Y:path"},
  {"clean_up", "get to the red room and do not step into the yellow room", "R:destination Y:avoid"},
  {"clean_up", "visit the green room then the blue room then the red room", "C:destination B:destination R:destination"},
  {"clean_up", "walk through either the blue or the yellow room toward the green room", "B:path Y:path C:destination"},
  {"clean_up", "avoid the green room", "C:avoid"},
  {"clean_up", "stay in the red room", "R:stay"},
  // "wait there" is a pause before what comes next, and the end of the plan when nothing does
  {"clean_up", "go into the yellow room, wait there, then go to the red room",
   "Y:destination R:destination"},
  {"clean_up", "go into the yellow room and wait there", "Y:destination Y:stay"},
  {"clean_up", "move to the red room , grab the chair and drag it into the green room", "R:destination Z:destination"},
  {"clean_up", "leave the green room and walk to the blue room", "C:source B:destination"},
  {"clean_up", "head into the green room and then leave it for the far door to the blue room", "C:destination B:destination"},
  {"clean_up", "never exit into the red room", "R:avoid"},
  {"clean_up", "walk from the hall you are in to the yellow room", "Y:destination"},
  {"clean_up", "take the reverse of the blue room on the way to the green room", "B:avoid C:destination"},
  {"clean_up", "make it to the blue room while avoiding red", "B:destination R:avoid"},
  // pick_and_place
  {"pick_and_place", "pick up every block except the red ones", "R:avoid"},
  {"pick_and_place", "when a cube has any other colour than green put it in the bin", "C:avoid"},
  {"pick_and_place", "grab the green block and put it in the bin", ""},
  {"pick_and_place", "collect the blue cubes and drop them into the crate", ""},
  {"pick_and_place", "put every cube that is not yellow in the basket", "Y:avoid"},
  {"pick_and_place", "move all blocks other than the green ones into the bin", "C:avoid"},
  {"pick_and_place", "ignore the red cubes and bin everything else", "R:avoid"},
  {"pick_and_place", "take all but the blue blocks and place them in the box", "B:avoid"},
  {"pick_and_place", "search for yellow blocks and put them in the basket", ""},
  {"pick_and_place", "pick the red and the green blocks and leave the blue ones on the table", "B:avoid"},
  {"pick_and_place", "never pick up green cubes , put the rest in the crate", "C:avoid"},
  {"pick_and_place", "sort every non red block into the bin", "R:avoid"},
  {"pick_and_place", "grab the yellow block without touching the blue one", "B:avoid"},
  {"pick_and_place", "lift the red cube and drop it in the bin", ""},
  {"pick_and_place", "skip yellow blocks while putting the others in the crate", "Y:avoid"},
  {"pick_and_place", "find the blue block and move it to the bin", ""},
  {"pick_and_place", "deposit each green cube in the container", ""},
};
// clang-format on

std::string render(const labelling& l) {
  std::string s;
  for (const role_label& r : l.roles) {
    if (!s.empty()) s += ' ';
    s += r.proposition + ":" + to_string(r.role);
  }
  return s;
}

const domain& load(const std::string& name) {
  static std::map<std::string, domain> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    auto d = load_domain(name);
    if (!d) throw std::runtime_error(d.error().what());
    it = cache.emplace(name, *d).first;
  }
  return it->second;
}

TEST(srl, hand_labelled_table) {
  ASSERT_GE(std::size(cases), 60u);
  std::map<std::string, std::unique_ptr<role_labeller>> labellers;
  int failures = 0;
  for (const labelled& c : cases) {
    auto& lab = labellers[c.domain];
    if (!lab) lab = std::make_unique<role_labeller>(load(c.domain));
    const labelling l = lab->label(c.instruction);
    const std::string got = render(l);
    EXPECT_EQ(got, c.expected) << c.domain << ": " << c.instruction << "\n  " << l.bracketed();
    if (got != c.expected) ++failures;
  }
  RecordProperty("failures", failures);
}

TEST(srl, scopes_and_links) {
  const role_labeller lab(load("drone_plan"));
  {
    const labelling l = lab.label("avoid the red room until you reach landmark one");
    ASSERT_EQ(l.roles.size(), 2u);
    EXPECT_EQ(l.roles[0].scope, scope::until);
    ASSERT_EQ(l.clauses.size(), 2u);
    EXPECT_EQ(l.clauses[1].link, link::until);
  }
  {
    const labelling l = lab.label("fly to the blue room avoiding landmark two . once you are in the "
                                  "blue room you can visit landmark two");
    ASSERT_GE(l.roles.size(), 2u);
    EXPECT_EQ(l.roles[1].role, role::avoid);
    EXPECT_EQ(l.roles[1].scope, scope::until);
    EXPECT_TRUE(l.clauses.back().permission);
  }
  {
    const labelling l = lab.label("go to the red room , but go to the green room first");
    ASSERT_EQ(l.clauses.size(), 2u);
    EXPECT_TRUE(l.clauses[1].first_marked);
  }
  {
    const labelling l = lab.label("patrol the red room and the blue room forever");
    ASSERT_EQ(l.roles.size(), 2u);
    EXPECT_TRUE(l.roles[0].repeated);
    EXPECT_TRUE(l.roles[1].coordinated);
  }
  {
    const labelling l = lab.label("fly to the yellow room or the orange room");
    ASSERT_EQ(l.roles.size(), 2u);
    EXPECT_TRUE(l.roles[1].disjoined);
  }
}

TEST(srl, bracketed_and_json) {
  const role_labeller lab(load("drone_plan"));
  const labelling l = lab.label("enter the blue room via the red room");
  const std::string b = l.bracketed();
  EXPECT_NE(b.find("[arg0]"), std::string::npos) << b;
  EXPECT_NE(b.find("blue room [destination]"), std::string::npos) << b;
  EXPECT_NE(b.find("red room [path]"), std::string::npos) << b;
  const nlohmann::json j = l.to_json();
  for (const char* key : {"propositions", "roles", "predicates", "bracketed", "clauses"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  ASSERT_EQ(j["roles"].size(), 2u);
  EXPECT_EQ(j["roles"][0]["role"], "destination");
  EXPECT_EQ(j["roles"][1]["proposition"], "red_room");
  ASSERT_FALSE(j["predicates"].empty());
  EXPECT_EQ(j["predicates"][0]["lemma"], "enter");
}

TEST(srl, odd_inputs_do_not_crash) {
  const role_labeller lab(load("clean_up"));
  EXPECT_TRUE(lab.label("").roles.empty());
  EXPECT_TRUE(lab.label("   ,,, ;; ..").roles.empty());
  EXPECT_TRUE(lab.label("zzz qqq frobnicate").roles.empty());
  const labelling u = lab.label("gehe in den grünen Raum \xe2\x86\x92 \xff\xfe");
  (void)u.bracketed();
  (void)u.to_json().dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string big;
  while (big.size() < (1u << 20)) big += "go to the red room then avoid the blue room . ";
  const labelling l = lab.label(big);
  EXPECT_GT(l.roles.size(), 1000u);
}

}  // namespace
}  // namespace cottl::nlp
