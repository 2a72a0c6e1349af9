// The rule-based lemmatiser: irregular forms, suffix rules, and words it must leave alone.

#include <gtest/gtest.h>

#include "cottl/nlp/ground.hpp"

namespace {

using cottl::nlp::lemmatize;

struct lemma_case {
  const char* word;
  const char* lemma;
};

class lemma_table : public ::testing::TestWithParam<lemma_case> {};

TEST_P(lemma_table, base_form) { EXPECT_EQ(lemmatize(GetParam().word), GetParam().lemma); }

INSTANTIATE_TEST_SUITE_P(
    words, lemma_table,
    ::testing::Values(lemma_case{"rooms", "room"}, lemma_case{"boxes", "box"},
                      lemma_case{"passes", "pass"}, lemma_case{"reaches", "reach"},
                      lemma_case{"entries", "entry"}, lemma_case{"went", "go"},
                      lemma_case{"going", "go"}, lemma_case{"moving", "move"},
                      lemma_case{"moved", "move"}, lemma_case{"stopped", "stop"},
                      lemma_case{"getting", "get"}, lemma_case{"taking", "take"},
                      lemma_case{"placing", "place"}, lemma_case{"circling", "circle"},
                      lemma_case{"navigating", "navigate"}, lemma_case{"locating", "locate"},
                      lemma_case{"avoiding", "avoid"}, lemma_case{"avoids", "avoid"},
                      lemma_case{"including", "include"}, lemma_case{"skipping", "skip"},
                      lemma_case{"landmarks", "landmark"}, lemma_case{"joe's", "joe"},
                      lemma_case{"red", "red"}, lemma_case{"speed", "speed"},
                      lemma_case{"always", "always"}, lemma_case{"is", "be"},
                      lemma_case{"gas", "gas"}, lemma_case{"bus", "bus"},
                      lemma_case{"thing", "thing"}, lemma_case{"building", "building"},
                      lemma_case{"colour", "color"}, lemma_case{"theatre", "theater"},
                      lemma_case{"caf\u00e9s", "caf\u00e9s"}, lemma_case{"", ""},
                      lemma_case{"1st", "1st"}));

}  // namespace
