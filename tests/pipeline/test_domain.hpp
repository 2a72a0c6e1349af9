#pragma once
// Small in-memory domains for the pipeline tests, independent of the shipped data files.

#include <gtest/gtest.h>

#include "cottl/nlp/domain.hpp"

namespace cottl::testing {

inline nlp::domain parse_or_die(const char* toml, const char* name) {
  auto d = nlp::parse_domain(toml, name);
  if (!d) {
    ADD_FAILURE() << d.error().what();
    return {};
  }
  return *d;
}

/// Three rooms, infix, with two examples carrying every reasoning field.
inline nlp::domain rooms_domain() {
  return parse_or_die(R"toml(
name = "rooms"
syntax = "infix"
style = "spaced"
description = "A robot moves between three rooms."

[[proposition]]
name = "red_room"
phrases = ["red room"]

[[proposition]]
name = "blue_room"
phrases = ["blue room"]

[[proposition]]
name = "green_room"
phrases = ["green room"]

[[example]]
instruction = "visit the red room, then the blue room"
formula = "F ( red_room & F ( blue_room ) )"
roles = "visit [arg0] the red room [destination] , then the blue room [destination]"
subgoals = ["first the red room", "then the blue room"]
explanation = { "red room" = "red_room", "then" = "sequence" }
rationale = "Two rooms in order."

[[example]]
instruction = "avoid the green room until the blue room"
formula = "! ( green_room ) U ( blue_room )"
roles = "avoid [arg0] the green room [avoid] until the blue room [destination]"
subgoals = ["the goal is blue", "green is avoided until then"]
explanation = { "until" = "U" }
rationale = "Avoid until the goal."
)toml",
                      "rooms.toml");
}

/// Single letters, prefix: R is a proposition here, not the release operator.
inline nlp::domain letters_domain() {
  return parse_or_die(R"toml(
name = "letters"
syntax = "prefix"
style = "prefix"

[[proposition]]
name = "R"

[[proposition]]
name = "Y"
)toml",
                      "letters.toml");
}

}  // namespace cottl::testing
