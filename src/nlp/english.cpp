// English words, from WordNet's index and exception files (Debian's wordnet-base), so that a
// real word is never "corrected" into a domain word ("branch" is not a typo of "ranch").
// Without WordNet the set is empty and only the grounder's own short list protects words.

#include "english.hpp"

#include <cstdlib>
#include <fstream>
#include <string>
#include <unordered_set>

#ifndef COTTL_WORDNET_DIR
#define COTTL_WORDNET_DIR "/usr/share/wordnet"
#endif

namespace cottl::nlp::detail {

namespace {

std::unordered_set<std::string> load_words() {
  std::unordered_set<std::string> words;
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
  static const std::unordered_set<std::string> words = load_words();
  return words.contains(std::string(w));
}

}  // namespace cottl::nlp::detail
