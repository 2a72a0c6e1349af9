#pragma once
// Shared by the eval tests: a three-room test domain, and a small dataset with exactly known
// figures under the scripted answers below (written by the tests, not dataset lines).

#include <string>

#include "cottl/nlp/domain.hpp"

namespace cottl::eval::testing {

inline constexpr const char* rooms_toml = R"toml(
name = "rooms"
syntax = "infix"
style = "spot"

[[proposition]]
name = "red"
phrases = ["red room", "red"]

[[proposition]]
name = "blue"
phrases = ["blue room", "blue"]

[[proposition]]
name = "green"
phrases = ["green room", "green"]
)toml";

inline nlp::domain rooms_domain() {
  auto d = nlp::parse_domain(rooms_toml, "rooms.toml");
  if (!d) throw std::runtime_error(d.error().what());
  return *d;
}

// Line numbers matter: line 8 has no separator, line 9's gold does not parse, line 10 is blank.
inline constexpr const char* small_dataset =
    "go to the red room;F red\n"                                         // 1 correct
    "go to the blue room;F blue\n"                                       // 2 correct (cache)
    "visit the green room and then the red room;F (green & F red)\n"     // 3 wrong_nesting
    "always avoid the blue room;G !blue\n"                               // 4 no answer
    "stay in the red room forever;G red\n"                               // 5 wrong_operator
    "go to the red room without the green room;F red & G !green\n"       // 6 missing_constraint
    "reach blue then green;F (blue & F green)\n"                         // 7 wrong_proposition
    "this line has no separator\n"                                       // 8 malformed
    "head to the red room;F ( red s& blue )\n"                           // 9 gold unparseable
    "\n"                                                                 // 10 blank
    "go to the green room;F green\n"                                     // 11 correct (cache)
    "patrol red and blue;G F red & G F blue\n"                           // 12 correct (equivalent)
    "go to the blue room eventually;F blue\n"                            // 13 extra_constraint
    "avoid green;G !green\n";                                            // 14 other

// What the scripted backend answers ("!..." = the backend fails).
inline constexpr const char* small_script =
    "go to the red room;F red\n"
    "go to the blue room;F blue\n"
    "visit the green room and then the red room;F green & F red\n"
    "always avoid the blue room;!the backend is down\n"
    "stay in the red room forever;F red\n"
    "go to the red room without the green room;F red\n"
    "reach blue then green;F (green & F blue)\n"
    "go to the green room;F green\n"
    "patrol red and blue;G (F red & F blue)\n"
    "go to the blue room eventually;F blue & G !red\n"
    "avoid green;F green\n";

}  // namespace cottl::eval::testing
