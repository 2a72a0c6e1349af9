#pragma once
// Whether a lower-case word is an English word (WordNet's lemmas and irregular forms), and
// what WordNet says of nouns that name places: their synonyms, and the nouns they are made of.

#include <string>
#include <string_view>
#include <vector>

namespace cottl::nlp::detail {

/// True for a lemma or irregular form WordNet lists ("branch", "geese"). Loaded once, on first
/// use, from $COTTL_WORDNET_DIR or /usr/share/wordnet; false for everything when absent.
[[nodiscard]] bool is_english_word(std::string_view w);

/// True for a lemma WordNet lists as a noun ("camp", "stairwell", "fire_tower").
[[nodiscard]] bool is_english_noun(std::string_view lemma);

/// True when a noun's first sense is an act, an event, a state, a message or another
/// abstraction (WordNet's files for them): "check", "rule", "spill" name no place.
[[nodiscard]] bool names_an_abstraction(std::string_view lemma);
/// True for a word WordNet lists as an adjective ("broken", "wet").
[[nodiscard]] bool is_english_adjective(std::string_view w);
/// A noun's singular by WordNet's exceptions ("cacti" -> "cactus"); the word itself otherwise.
[[nodiscard]] std::string singular_noun(std::string_view w);
/// True for a lemma WordNet lists as a verb ("fall", "camp").
[[nodiscard]] bool is_english_verb(std::string_view lemma);

/// The other words for a noun (words joined by '_', as WordNet writes them) in its first two
/// senses, where that sense is a made thing, a location or a natural object (WordNet's
/// artifact, location and object files): "falls" for "waterfall", "campground" for
/// "campsite"; not "response" for "reception" (an act). Lower-case words of three letters or
/// more only; empty without WordNet.
[[nodiscard]] std::vector<std::string> place_synonyms(std::string_view lemma);

/// True when a noun's first sense is a person, an animal, a plant, a food, a body part or a
/// group (WordNet's files for them): "fans", "staff", "palm", "orchid" name no place.
[[nodiscard]] bool names_a_being(std::string_view lemma);
/// True when a noun's first or second sense is a person ("planner", "operator").
[[nodiscard]] bool may_name_a_person(std::string_view lemma);
/// Everyday words for the same kind of room or facility that WordNet files under different
/// senses: "bathroom" and "loo" for "restroom", "front door" for "entrance", "car park" for
/// "garage". Words joined by '_'; built in, so the same with or without WordNet.
[[nodiscard]] std::vector<std::string> everyday_synonyms(std::string_view lemma);

}  // namespace cottl::nlp::detail
