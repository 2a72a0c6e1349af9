// Every gold formula of the three datasets parses with the dataset's proposition names, prints
// in every round-tripping style and reads back as the same formula. Lines that do not parse are
// reported, and must be the data's own typos: a token that is neither an operator nor one of
// the dataset's propositions.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cottl/base/text.hpp"
#include "cottl/ltl/parse.hpp"
#include "cottl/ltl/print.hpp"
#include "cottl/ltl/rewrite.hpp"

namespace cottl::ltl {
namespace {

struct dataset {
  const char* file;
  syntax notation;
  std::vector<std::string> propositions;
  std::size_t expected_failures;  // the typos of this sample, found by running this test
};

const std::vector<dataset>& datasets() {
  static const std::vector<dataset> d = {
      {"drone_plan.txt", syntax::infix,
       {"landmark_1", "landmark_2", "landmark_3", "red_room", "yellow_room", "green_room",
        "blue_room", "purple_room", "orange_room", "first_floor", "second_floor", "third_floor"},
       0},
      {"clean_up.txt", syntax::prefix, {"B", "C", "R", "Y", "X", "Z"}, 0},
      {"pick_and_place.txt", syntax::prefix, {"S", "A", "R", "Y", "C", "B"}, 0},
  };
  return d;
}

// Splits into tokens: parentheses alone, everything else at spaces.
std::vector<std::string> tokens(std::string_view text) {
  std::vector<std::string> out;
  std::string cur;
  for (const char c : text) {
    if (c == ' ' || c == '(' || c == ')') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
      if (c != ' ') out.emplace_back(1, c);
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool has_typo_token(std::string_view gold, const std::vector<std::string>& names) {
  static const std::set<std::string> operators = {"!", "&", "|", "->", "<->", "X", "F",
                                                  "G", "U", "R", "W", "M", "(", ")"};
  for (const std::string& t : tokens(gold)) {
    if (!operators.count(t) && std::find(names.begin(), names.end(), t) == names.end()) {
      return true;
    }
  }
  return false;
}

TEST(DatasetTypos, AreRejectedAndRecognised) {
  const dataset& drone = datasets()[0];
  parse_options o;
  o.propositions = drone.propositions;
  const std::string typo = "F ( second_floor s& ! purple_room )";  // the README's example
  const parse_result r = parse(typo, o);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.diagnostics.front().column, 18u);
  EXPECT_TRUE(has_typo_token(typo, drone.propositions));
  EXPECT_FALSE(has_typo_token("F ( second_floor & ! purple_room )", drone.propositions));
}

class Datasets : public ::testing::TestWithParam<dataset> {};

TEST_P(Datasets, GoldFormulasParseAndRoundTrip) {
  const dataset& d = GetParam();
  const std::filesystem::path path = std::filesystem::path(COTTL_DATASETS_DIR) / d.file;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "datasets not found at " << path;
  std::ifstream in(path);
  parse_options options;
  options.notation = d.notation;
  options.propositions = d.propositions;
  std::string line;
  std::size_t number = 0, parsed = 0, verbatim = 0;
  std::vector<std::string> failures;
  while (std::getline(in, line)) {
    ++number;
    const std::size_t semi = line.rfind(';');
    ASSERT_NE(semi, std::string::npos) << d.file << ":" << number;
    const std::string gold = line.substr(semi + 1);
    const parse_result r = parse(gold, options);
    if (!r) {
      std::ostringstream msg;
      msg << d.file << ":" << number << ": column " << r.diagnostics.front().column << ": "
          << r.diagnostics.front().message << ": " << gold;
      failures.push_back(msg.str());
      EXPECT_TRUE(has_typo_token(gold, d.propositions)) << msg.str();
      continue;
    }
    ++parsed;
    // Every proposition is one of the dataset's.
    for (const std::string& p : atomic_propositions(r.value)) {
      EXPECT_NE(std::find(d.propositions.begin(), d.propositions.end(), p), d.propositions.end())
          << d.file << ":" << number << ": " << p;
    }
    for (const notation n : {notation::spot, notation::prefix, notation::spaced, notation::utf8}) {
      parse_options back = options;
      back.notation = n == notation::prefix ? syntax::prefix : syntax::infix;
      const std::string text = print(r.value, n, d.propositions);
      EXPECT_EQ(parse(text, back).value, r.value) << d.file << ":" << number << ": " << text;
      // Without the names, the quoted form reads back too.
      back.propositions.clear();
      const std::string quoted = print(r.value, n);
      EXPECT_EQ(parse(quoted, back).value, r.value) << d.file << ":" << number << ": " << quoted;
    }
    // The data's own notation: the same operators and names (operands of & may come out in
    // the canonical order; parentheses aside: a few drone lines write `! (a)`).
    const notation own = d.notation == syntax::prefix ? notation::prefix : notation::spaced;
    const std::string mine = print(r.value, own, d.propositions);
    verbatim += mine == trim(gold);
    const auto words = [](std::string_view t) {
      std::vector<std::string> w = tokens(t);
      std::erase_if(w, [](const std::string& x) { return x == "(" || x == ")"; });
      std::sort(w.begin(), w.end());
      return w;
    };
    EXPECT_EQ(words(mine), words(gold)) << d.file << ":" << number << ": " << gold << " vs "
                                        << mine;
  }
  for (const std::string& f : failures) std::cout << "gold does not parse: " << f << "\n";
  std::cout << d.file << ": " << parsed << " of " << number << " gold formulas parse, "
            << verbatim << " print back verbatim in the data's notation\n";
  EXPECT_EQ(failures.size(), d.expected_failures);
  EXPECT_GT(number, 100u);
}

INSTANTIATE_TEST_SUITE_P(Gold, Datasets, ::testing::ValuesIn(datasets()),
                         [](const auto& info) {
                           std::string n = info.param.file;
                           return n.substr(0, n.find('.'));
                         });

}  // namespace
}  // namespace cottl::ltl
