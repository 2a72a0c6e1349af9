// English words, from WordNet's index and exception files (Debian's wordnet-base), so that a
// real word is never "corrected" into a domain word ("branch" is not a typo of "ranch").
// Without WordNet the set is empty and only the grounder's own short list protects words.

#include "english.hpp"

#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>
#include <string_view>
#include <unordered_set>

#ifndef COTTL_WORDNET_DIR
#define COTTL_WORDNET_DIR "/usr/share/wordnet"
#endif

namespace cottl::nlp::detail {

namespace {

// Looked up by string_view without building a string (C++20 heterogeneous lookup).
struct word_hash {
  using is_transparent = void;
  std::size_t operator()(std::string_view w) const noexcept {
    return std::hash<std::string_view>{}(w);
  }
};
using word_set = std::unordered_set<std::string, word_hash, std::equal_to<>>;

word_set load_words() {
  word_set words;
  const char* env = std::getenv("COTTL_WORDNET_DIR");
  const std::string dir = env != nullptr && *env != '\0' ? env : COTTL_WORDNET_DIR;
  for (const char* file : {"index.noun", "index.verb", "index.adj", "index.adv", "noun.exc",
                           "verb.exc", "adj.exc", "adv.exc"}) {
    std::ifstream in(dir + "/" + file);
    std::string line;
    while (std::getline(in, line)) {
      // License header lines start with spaces; each entry starts with its lemma.
      if (line.empty() || line[0] == ' ') continue;
      const std::size_t end = line.find(' ');
      std::string w = line.substr(0, end);
      if (w.find('_') != std::string::npos || w.find('-') != std::string::npos) continue;
      words.insert(std::move(w));
    }
  }
  return words;
}

}  // namespace

bool is_english_word(std::string_view w) {
  static const word_set words = load_words();
  return words.contains(w);
}

}  // namespace cottl::nlp::detail
