#pragma once
// The compiled form of a domain's phrases, shared by the grounder and the domain loader
// (which validates phrases with compile_phrase so that a bad one is reported with its line).

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "cottl/base/error.hpp"
#include "cottl/nlp/domain.hpp"
#include "cottl/nlp/ground.hpp"

namespace cottl::nlp::detail {

/// One word position of a phrase: its alternatives, as match keys ("except|not" -> 2 keys).
using slot_words = std::vector<std::string>;

/// A phrase "cue ... words": `context` must occur before the mention (within a few words,
/// not consumed), `body` is the mention itself.
struct phrase_pattern {
  std::vector<slot_words> context;
  std::vector<slot_words> body;
  std::size_t window = 6;  ///< `...N`: how many words before the body the context may start
};

/// Parses a domain phrase: words separated by spaces, `a|b` alternatives for one word, and at
/// most one ` ... ` (or ` ...N `, N from 1 to 20 words) separating a context from the body.
/// Errors say what is wrong.
[[nodiscard]] result<phrase_pattern> compile_phrase(std::string_view phrase);

/// The key a token is matched by: its lemma, with ordinals canonical ("first", "onest" -> "1st").
[[nodiscard]] std::string match_key(std::string_view lemma);

/// Words that never start, end or fuzzily match a mention on their own ("the", "go", "to").
[[nodiscard]] bool function_word(std::string_view key);
/// "small", "big", "old", "main": a word that describes a place without naming one.
[[nodiscard]] bool generic_adjective(std::string_view key);

/// A misspelt function word ("rectanglular" for "rectangular"), by the same length-scaled
/// edit distance as the typo tolerance; never true for words under five letters.
[[nodiscard]] bool near_function_word(std::string_view key);

/// True for "1", "12", "1st", "3rd".
[[nodiscard]] bool numeric_key(std::string_view key);

/// Optimal-string-alignment distance (Damerau with adjacent transpositions), capped: returns
/// `cap + 1` as soon as the distance must exceed `cap`.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t cap);

/// How far a context may stand before the mention, in words, unless the phrase says `...N`.
inline constexpr std::size_t context_window = 6;
inline constexpr std::size_t max_context_window = 20;

/// The proposition of an `ignore` entry: consumed, but no mention.
inline constexpr std::uint32_t ignored = UINT32_MAX;

struct entry {
  std::uint32_t proposition = 0;
  std::vector<std::vector<std::uint32_t>> context;  ///< key ids per slot
  std::vector<std::vector<std::uint32_t>> body;     ///< key ids per slot
  std::string phrase;
  std::size_t window = context_window;
  bool derived = false;  ///< a lone distinctive word taken from a longer phrase
  /// A noun of the proposition's description: it names the place only where one goes ("at
  /// the tap", "to the touchline"), not as a thing ("take the tap").
  bool located = false;
  /// Said with its first word in capitals only ("A bay", not "a bay").
  bool capital = false;
  /// A lone word that ends its phrase ("station" of "dish station"), or only modifies
  /// ("host" of "host stand").
  enum class lone { none, head, modifier } lone_word = lone::none;
  std::string written;  ///< a lone word as its name writes it, when that is inflected ("toilets")
  /// Said only as written: "returns" of a returns room, whose lemma "return" is a verb.
  bool written_only = false;
};

/// A domain's phrases, compiled for matching. Immutable after construction.
struct lexicon {
  explicit lexicon(const domain& d);

  std::vector<std::string> propositions;
  std::vector<std::string> implied;  ///< per proposition: "", "always", "otherwise"
  std::vector<std::vector<std::uint32_t>> implied_by;  ///< per proposition: key ids, all needed
  std::vector<std::vector<std::uint32_t>> implies;     ///< per proposition: proposition indices
  std::unordered_map<std::string, std::uint32_t> key_ids;
  std::vector<std::string> keys;
  std::vector<entry> entries;
  std::vector<std::vector<std::uint32_t>> by_first;  ///< key id -> entries whose body starts with it
  std::vector<std::uint32_t> fuzzy_keys;              ///< keys long enough for typo tolerance
  /// key id -> the propositions whose plain phrases use it (for ambiguity reports).
  std::vector<std::vector<std::uint32_t>> users;

  [[nodiscard]] std::uint32_t id(const std::string& key);  // adds when missing
  [[nodiscard]] const std::uint32_t* find(std::string_view key) const;
};

}  // namespace cottl::nlp::detail
