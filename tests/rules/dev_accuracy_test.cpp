// Runs the rules translator over each dev file, and over the hand-written sets of new domains,
// and fails if the accuracy (LTL equivalence with the gold formula) drops below a floor set from
// the measured figure. A regression guard, not the target. COTTL_RULES_DUMP=1 prints every miss.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "cottl/automata/check.hpp"
#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/print.hpp"
#include "cottl/nlp/domain.hpp"
#include "cottl/rules/translator.hpp"

namespace cottl::rules {
namespace {

struct figure {
  std::size_t total = 0, correct = 0, gold_bad = 0, no_answer = 0;
};

figure measure(const std::string& domain, const std::filesystem::path& file,
               const std::string& name) {
  figure f;
  auto d = nlp::load_domain(domain);
  EXPECT_TRUE(d.has_value()) << (d ? "" : d.error().what());
  if (!d) return f;
  auto t = rules_translator::make(*d);
  EXPECT_TRUE(t.has_value()) << (t ? "" : t.error().what());
  if (!t) return f;
  const bool dump = std::getenv("COTTL_RULES_DUMP") != nullptr;
  std::ifstream in(file);
  std::string line;
  const ltl::parse_options options = d->parse_options();
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t semi = line.rfind(';');
    if (semi == std::string::npos) continue;
    ++f.total;
    auto gold = ltl::parse_formula(line.substr(semi + 1), options);
    if (!gold) {
      ++f.gold_bad;
      continue;
    }
    const nlp::translation tr = (*t)->translate(line.substr(0, semi));
    bool ok = false;
    if (!tr.value.valid()) {
      ++f.no_answer;
    } else if (tr.value == *gold) {
      ok = true;
    } else {
      auto eq = automata::equivalent(tr.value, *gold);
      ok = eq && eq->equivalent;
    }
    if (ok) {
      ++f.correct;
    } else if (dump) {
      std::cout << name << "\t" << line.substr(0, semi) << "\n\tgold " << ltl::to_string(*gold)
                << "\n\tgot  "
                << (tr.value.valid() ? ltl::to_string(tr.value)
                                     : "(none: " + (tr.failure ? tr.failure->message : "") + ")")
                << "\n";
    }
  }
  std::cout << name << ": " << f.correct << "/" << f.total << " correct ("
            << (f.total ? 100.0 * f.correct / f.total : 0.0) << "%), " << f.gold_bad
            << " gold do not parse, " << f.no_answer << " without an answer\n";
  return f;
}

void check_floor(const std::string& name, double floor) {
  const std::filesystem::path file = std::filesystem::path(COTTL_DATASETS_DIR) / (name + ".txt");
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "datasets not found at " << COTTL_DATASETS_DIR;
  const figure f = measure(name, file, name);
  ASSERT_GT(f.total, 0u);
  EXPECT_GE(static_cast<double>(f.correct) / static_cast<double>(f.total), floor) << name;
}

// The hand-written sets of new domains in tests/rules/ (each a domain file the translator is
// given alone, and instructions with their formulas; see the README in each folder).
void check_hand_written(const std::string& set, double floor) {
  const std::filesystem::path dir = std::filesystem::path(COTTL_SOURCE_DIR) / "tests" / "rules";
  const std::filesystem::path domain = dir / (set + ".toml");
  const std::filesystem::path file = dir / (set + ".txt");
  ASSERT_TRUE(std::filesystem::exists(domain)) << domain;
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  const figure f = measure(domain.string(), file, set);
  ASSERT_GT(f.total, 100u);
  EXPECT_EQ(f.gold_bad, 0u) << set;
  EXPECT_GE(static_cast<double>(f.correct) / static_cast<double>(f.total), floor) << set;
}

TEST(dev_accuracy, drone_plan) { check_floor("drone_plan", 0.94); }
TEST(dev_accuracy, clean_up) { check_floor("clean_up", 0.97); }
TEST(dev_accuracy, pick_and_place) { check_floor("pick_and_place", 0.95); }

TEST(new_domains, warehouse) { check_hand_written("unseen/warehouse", 0.95); }
TEST(new_domains, campus) { check_hand_written("unseen/campus", 0.95); }
TEST(new_domains, farm) { check_hand_written("heldout/farm", 0.95); }
TEST(new_domains, hospital) { check_hand_written("heldout2/hospital", 0.95); }
TEST(new_domains, harbour) { check_hand_written("heldout3/harbour", 0.95); }
TEST(new_domains, home) { check_hand_written("heldout4/home", 0.95); }
TEST(new_domains, mine) { check_hand_written("heldout5/mine", 0.95); }
TEST(new_domains, airport) { check_hand_written("heldout6/airport", 0.94); }
// written this session, scored once before any change for them (office 81.3%, park 74.7%,
// hotel 79.3%, factory 64.7%); the floors guard what was built after
TEST(new_domains, office) { check_hand_written("heldout7/office", 0.90); }
TEST(new_domains, park_without_phrases) { check_hand_written("heldout8/park", 0.94); }
TEST(new_domains, hotel) { check_hand_written("heldout9/hotel", 0.94); }
TEST(new_domains, factory) { check_hand_written("heldout10/factory", 0.90); }

// Written in the fourth session, each scored once before any change made for it (the first
// look in the comment); the floors sit two points under the figure measured after.
struct hand_written {
  const char* set;
  double floor;
};
constexpr hand_written fourth_session[] = {
    {"heldout11/citydrone", 0.94},     // first look 94.7%
    {"heldout12/mall", 0.96},          // 78.0%, no phrases
    {"heldout13/station", 0.97},       // 89.3%
    {"heldout14/restaurant", 0.96},    // 92.0%
    {"heldout15/museum", 0.96},        // 96.7%, three examples
    {"heldout16/ship", 0.98},          // 93.3%, no phrases
    {"heldout17/zoo", 0.94},           // 92.7%
    {"heldout18/vfarm", 0.96},         // 94.7%
    {"heldout19/apartments", 0.94},    // 75.3%
    {"heldout20/site", 0.94},          // 88.0%
    {"heldout21/library", 0.94},       // 88.0%
    {"heldout22/trainstation", 0.97},  // 84.7%
    {"heldout23/themepark", 0.94},     // 89.3%, no phrases
    {"heldout24/rover", 0.96},         // 96.0%
    {"heldout25/golf", 0.96},          // 90.7%
    {"heldout26/datacenter", 0.94},    // 92.7%
    {"heldout27/ski", 0.95},           // 83.3%
    {"heldout28/supermarket", 0.93},   // 74.7%, no phrases
    {"heldout29/townnames", 0.97},     // 95.3%
    {"heldout30/plant", 0.95},         // 95.3%
    {"heldout31/school", 0.92},        // 82.7%
    {"heldout32/garden", 0.94},        // 94.7%
    {"heldout33/venue", 0.94},         // 94.7%
    // written after most of the session's changes: first looks 94.0-99.3%
    {"heldout34/studio", 0.98},      // 99.3%
    {"heldout35/lab", 0.95},         // 95.3%
    {"heldout36/reserve", 0.96},     // 95.3%, no phrases
    {"heldout37/district", 0.95},    // 96.7%
    {"heldout38/medcampus", 0.95},   // 96.7%
    {"heldout39/terminal", 0.96},    // 94.0%, no phrases
    {"heldout40/vineyard", 0.97},    // 96.7%
    {"heldout41/tower", 0.95},       // 94.7%
    {"heldout42/apron", 0.93},       // 95.3%
    {"heldout43/castle", 0.95},      // 95.3%, no phrases
    {"heldout44/yard", 0.96},        // 98.7%
    {"heldout45/aquarium", 0.96},    // 98.0%
    {"heldout46/ward", 0.93},        // 94.7%
    {"heldout47/campground", 0.96},  // 98.7%, no phrases
    {"heldout48/bank", 0.96},        // 98.0%
    {"heldout49/solar", 0.96},       // 95.3%
};

TEST(new_domains, fourth_session_worlds) {
  for (const hand_written& h : fourth_session) check_hand_written(h.set, h.floor);
}

// Written in the fifth session by helpers who had not read the code, each scored once on
// arrival (the first look in the comment); the floors sit two points under the figure
// measured at the end of the session (raised so at the end of the sixth, where it gained).
constexpr hand_written fifth_session[] = {
    {"heldout50/platform", 0.91},  // 86.7%
    {"heldout51/stadium", 0.91},   // 68.0%, no phrases
    {"heldout52/cruise", 0.94},    // 82.7%
    {"heldout53/garden", 0.93},    // 64.0%, no phrases
    // written after the families, descriptions, reordered names and call signs
    {"heldout54/brewery", 0.90},     // 80.7%
    {"heldout55/waterworks", 0.97},  // 82.7%, no phrases
    {"heldout56/dealer", 0.93},      // 92.7%
    {"heldout57/backstage", 0.90},   // 78.0%, no phrases
    // written after the first two batches' changes
    {"heldout58/depot", 0.93},         // 89.3%
    {"heldout59/sportscentre", 0.95},  // 91.3%, no phrases
    {"heldout60/cinema", 0.84},        // 81.3%
    {"heldout61/recycling", 0.93},     // 88.7%, no phrases
    // written after the first three batches' changes
    {"heldout62/firestation", 0.93},  // 91.3%
    {"heldout63/kitchen", 0.93},      // 92.0%, no phrases
    {"heldout64/orchard", 0.92},      // 90.0%
    {"heldout65/carpark", 0.86},      // 85.3%, no phrases
    // written after the first four batches' changes
    {"heldout66/marina", 0.94},    // 79.3%
    {"heldout67/police", 0.86},    // 84.0%, no phrases
    {"heldout68/newsroom", 0.94},  // 93.3%
    {"heldout69/dairy", 0.96},     // 97.3%, no phrases
    // written after the first five batches' changes
    {"heldout70/services", 0.92},    // 90.7%
    {"heldout71/cathedral", 0.87},   // 88.7%, no phrases
    {"heldout72/printworks", 0.89},  // 91.3%
    {"heldout73/rescue", 0.85},      // 87.3%, no phrases
    // written after the first six batches' changes
    {"heldout74/observatory", 0.97},  // 97.3%
    {"heldout75/depot", 0.92},        // 76.7%, no phrases
    {"heldout76/pharma", 0.92},       // 75.3%
    {"heldout77/festival", 0.89},     // 82.0%, no phrases
    // written after the first seven batches' changes
    {"heldout78/ferry", 0.96},        // 96.0%
    {"heldout79/engbuilding", 0.94},  // 90.0%, no phrases
    {"heldout80/quarry", 0.94},       // 90.7%
    {"heldout81/carehome", 0.90},     // 87.3%, no phrases
    // written after the first eight batches' changes
    {"heldout82/laundry", 0.92},   // 94.7%
    {"heldout83/cityhall", 0.92},  // 86.7%, no phrases
    {"heldout84/yard", 0.85},      // 73.3%
    {"heldout85/bakery", 0.96},    // 88.7%, no phrases
    // written after the first nine batches' changes
    {"heldout86/arena", 0.92},  // 89.3%
    {"heldout87/dam", 0.87},    // 80.7%, no phrases
    {"heldout88/union", 0.91},  // 91.3%
    {"heldout89/vet", 0.84},    // 70.0%, no phrases
    // written after all of the session's changes: the final translator's first looks
    {"heldout90/museum", 0.94},    // 96.0%
    {"heldout91/hostel", 0.90},    // 92.0%, no phrases
    {"heldout92/port", 0.90},      // 91.3%
    {"heldout93/softplay", 0.94},  // 76.0%, no phrases
};

TEST(new_domains, fifth_session_worlds) {
  for (const hand_written& h : fifth_session) check_hand_written(h.set, h.floor);
}

// Written in the sixth session by helpers who had not read the code, each scored once on
// arrival, on the translator as committed then (the first look in the comment); the floors
// sit two points under the figure measured at the end of the session.
constexpr hand_written sixth_session[] = {
    // scored at the session's start (7ac19de)
    {"heldout94/racecourse", 0.96},  // 92.0%, no phrases
    {"heldout95/fishfarm", 0.94},    // 94.0%
    {"heldout96/conference", 0.94},  // 88.7%, no phrases
    {"heldout97/distillery", 0.91},  // 80.0%
    // scored at d33292b
    {"heldout98/prison", 0.92},     // 76.0%, no phrases
    {"heldout99/shipyard", 0.96},   // 90.7%
    {"heldout100/spa", 0.92},       // 93.3%, no phrases
    {"heldout101/windfarm", 0.94},  // 93.3%
    // scored at 7e82981
    {"heldout102/barracks", 0.90},      // 66.7%, no phrases
    {"heldout103/refinery", 0.89},      // 89.3%
    {"heldout104/gardencentre", 0.95},  // 78.7%
    {"heldout105/circuit", 0.92},       // 83.3%, no phrases
    // scored at 0f687a4
    {"heldout106/studylib", 0.94},   // 90.7%, no phrases
    {"heldout107/cargoport", 0.86},  // 86.0%
    {"heldout108/primary", 0.89},    // 58.7%, no phrases
    {"heldout109/winery", 0.95},     // 96.7%
    // scored at e1825e4
    {"heldout110/leisurepool", 0.85},  // 86.7%, no phrases
    {"heldout111/traindepot", 0.88},   // 85.3%
    {"heldout112/emergency", 0.92},    // 90.7%, no phrases
    {"heldout113/skipatrol", 0.94},    // 94.0%
    // scored at 06bde02
    {"heldout114/parcelhub", 0.91},   // 75.3%, no phrases
    {"heldout115/safaripark", 0.88},  // 88.7%
    {"heldout116/courthouse", 0.94},  // 94.7%, no phrases
    {"heldout117/growfarm", 0.92},    // 94.0%
    // scored on the session's final translator (e042703): first looks and figures alike
    {"heldout118/hotelboh", 0.96},     // 74.0%, no phrases
    {"heldout119/tunnelsite", 0.94},   // 96.7%
    {"heldout120/deptstore", 0.88},    // 89.3%, no phrases
    {"heldout121/polarbase", 0.92},    // 94.7%
    {"heldout122/opera", 0.94},        // 77.3%, no phrases
    {"heldout123/sewageworks", 0.93},  // 94.7%
    {"heldout124/shelter", 0.91},      // 92.0%, no phrases
    {"heldout125/lifeboat", 0.88},     // 90.0%
};

TEST(new_domains, sixth_session_worlds) {
  for (const hand_written& h : sixth_session) check_hand_written(h.set, h.floor);
}

// Written in the seventh session the same way, each scored once on arrival (the first look in
// the comment); the floors sit two points under the figure measured at the end of the session.
constexpr hand_written seventh_session[] = {
    // scored at 693a7f1
    {"heldout126/digsite", 0.96},      // 94.0%
    {"heldout127/monastery", 0.94},    // 84.7%, no phrases
    {"heldout128/launchsite", 0.91},   // 86.7%
    {"heldout129/equestrian", 0.94},   // 71.3%, no phrases
    {"heldout130/textilemill", 0.92},  // 84.7%
    {"heldout131/halls", 0.91},        // 88.0%, no phrases
    // scored at 3960c72
    {"heldout132/ambulance", 0.92},  // 94.7%
    {"heldout133/auction", 0.89},    // 82.7%, no phrases
    {"heldout134/icerink", 0.92},    // 92.7%
    {"heldout135/busgarage", 0.90},  // 92.0%, no phrases
    {"heldout136/teaestate", 0.93},  // 95.3%
    {"heldout137/refuge", 0.97},     // 88.0%, no phrases
    // scored on the translator of 3960c72 (committed as 23a5095)
    {"heldout138/seedbank", 0.88},      // 88.0%
    {"heldout139/firetraining", 0.88},  // 88.7%, no phrases
    {"heldout140/bowling", 0.93},       // 95.3%
    {"heldout141/allotments", 0.89},    // 90.0%, no phrases
    {"heldout142/gliding", 0.90},       // 91.3%
    {"heldout143/markethall", 0.91},    // 80.7%, no phrases
    // scored at 2660be5
    {"heldout144/powerstation", 0.90},   // 91.3%
    {"heldout145/embassy", 0.90},        // 92.0%, no phrases
    {"heldout146/traininground", 0.95},  // 97.3%
    {"heldout147/palace", 0.96},         // 98.0%, no phrases
    {"heldout148/boatyard", 0.94},       // 80.7%
    {"heldout149/retirement", 0.90},     // 92.0%, no phrases
    // scored at f923d97
    {"heldout150/rowingclub", 0.92},  // 93.3%
    {"heldout151/artcollege", 0.94},  // 96.7%, no phrases
    {"heldout152/chocolate", 0.94},   // 93.3%
    {"heldout153/broadcast", 0.94},   // 95.3%, no phrases
    {"heldout154/bikepark", 0.93},    // 95.3%
    {"heldout155/showground", 0.91},  // 82.7%, no phrases
    // scored at 15ca888
    {"heldout156/karttrack", 0.90},      // 92.7%
    {"heldout157/sciencecentre", 0.97},  // 99.3%, no phrases
    {"heldout158/recordscentre", 0.98},  // 100.0%
    {"heldout159/sawmill", 0.88},        // 90.0%, no phrases
    {"heldout160/pottery", 0.95},        // 97.3%
    {"heldout161/hopfarm", 0.93},        // 95.3%, no phrases
    // scored on df7e02f, before the session's last translator change (7205e38)
    {"heldout162/cricketground", 0.89},  // 87.3%
    {"heldout163/watersports", 0.92},    // 94.7%, no phrases
    {"heldout164/lighthouse", 0.85},     // 87.3%
    {"heldout165/spacestation", 0.92},   // 92.0%, no phrases
    {"heldout166/creamery", 0.94},       // 96.7%
    {"heldout167/miningmuseum", 0.92},   // 93.3%, no phrases
    {"heldout168/glassworks", 0.94},     // 92.7%
    {"heldout169/farmshop", 0.92},       // 94.0%, no phrases
    // scored on the session's final translator (7205e38): first looks and figures alike
    {"heldout170/dental", 0.91},         // 93.3%
    {"heldout171/concerthall", 0.96},    // 98.0%, no phrases
    {"heldout172/soapfactory", 0.92},    // 94.0%
    {"heldout173/birdsanctuary", 0.76},  // 78.7%, no phrases
    {"heldout174/cablecar", 0.90},       // 92.7%
    {"heldout175/tennisclub", 0.95},     // 97.3%, no phrases
};

TEST(new_domains, seventh_session_worlds) {
  for (const hand_written& h : seventh_session) check_hand_written(h.set, h.floor);
}

}  // namespace
}  // namespace cottl::rules
