#pragma once
// Whether a lower-case word is an English word (WordNet's lemmas and irregular forms).

#include <string_view>

namespace cottl::nlp::detail {

/// True for a lemma or irregular form WordNet lists ("branch", "geese"). Loaded once, on first
/// use, from $COTTL_WORDNET_DIR or /usr/share/wordnet; false for everything when absent.
[[nodiscard]] bool is_english_word(std::string_view w);

}  // namespace cottl::nlp::detail
