#pragma once
// The compact frame lexicon behind the role labeller: English verbs of motion, manipulation,
// perception and maintenance with a VerbNet-like class, and the function words that mark roles
// (prepositions, negators, scope adverbs) and clause links (connectives).

#include <string>
#include <string_view>

#include "cottl/nlp/ground.hpp"

namespace cottl::nlp::detail {

/// What a verb does to the roles of its arguments.
enum class verb_kind : unsigned char {
  none,
  motion,        ///< go, move, navigate, fly, visit, enter, reach ...
  traverse,      ///< pass, cross, traverse, touch: the object is a path
  take,          ///< pick up, grab, collect: the object is a theme
  put,           ///< put, place, drop, deposit: the object is a theme, "in X" a destination
  carry,         ///< push, bring, carry, drag: a theme moved to a destination
  perceive,      ///< scan, search, look, find, locate
  avoid,         ///< avoid, skip, bypass, ignore: the object is avoided
  maintain,      ///< stay, remain, wait, keep: the location is kept
  depart,        ///< leave, exit: the object is a source (negated: a place to stay in)
};

struct verb_entry {
  verb_kind kind = verb_kind::none;
  const char* lemma = "";
  const char* frame = "";  ///< VerbNet-like class name
};

/// The verb entry for a token (by lemma, then norm, then a light suffix strip), or kind none.
[[nodiscard]] verb_entry lookup_verb(const token& t);

/// A word form reduced to a guessed base form ("avoiding" -> "avoid", "passed" -> "pass").
[[nodiscard]] std::string base_form(std::string_view word);

/// The structure word a misspelt word stands for ("remian" -> "remain", "visitng" ->
/// "visiting", "nevr" -> "never"), or empty when none is near or two are as near.
[[nodiscard]] std::string corrected_word(std::string_view w);
/// Negators: not, never, no, without, except, excluding, non, nor, "n't" (normalised).
[[nodiscard]] bool is_negator(std::string_view norm);
/// Path prepositions: through, via, thru, across, past.
[[nodiscard]] bool is_path_preposition(std::string_view norm);
/// Containment prepositions that mark a stay role after "only"/stay verbs: within, inside.
[[nodiscard]] bool is_within_preposition(std::string_view norm);
/// Words that make an avoid/stay global: always, never, ever, forever, constantly.
[[nodiscard]] bool is_always_adverb(std::string_view norm);
/// Words that ask for repetition: repeatedly, forever, continually, infinitely, patrol.
[[nodiscard]] bool is_repeat_word(std::string_view norm);
/// Modal words that turn a clause into a permission: may, can, could, allowed, free, optionally.
[[nodiscard]] bool is_permission_word(std::string_view norm);
/// Words that never carry a role (articles, fillers): the, a, an, please, ...
[[nodiscard]] bool is_filler(std::string_view norm);
/// Movable things that can be the theme of a carry verb: chair, object, box, item, ...
[[nodiscard]] bool is_object_noun(std::string_view norm);
/// Punctuation tokens.
[[nodiscard]] bool is_punctuation(std::string_view norm);

}  // namespace cottl::nlp::detail
