// English words, from WordNet's index and exception files (Debian's wordnet-base), so that a
// real word is never "corrected" into a domain word ("branch" is not a typo of "ranch").
// Without WordNet the set is empty and only the grounder's own short list protects words.
// Synonyms come from the noun index and the synset records it points to (data.noun, read at
// the byte offsets the index gives).

#include "english.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>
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

std::string wordnet_dir() {
  const char* env = std::getenv("COTTL_WORDNET_DIR");
  return env != nullptr && *env != '\0' ? env : COTTL_WORDNET_DIR;
}

word_set load_words() {
  word_set words;
  const std::string dir = wordnet_dir();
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

// The noun index: lemma -> the byte offsets of its first two senses in data.noun.
using noun_index = std::unordered_map<std::string, std::vector<long>, word_hash, std::equal_to<>>;

noun_index load_nouns() {
  noun_index nouns;
  std::ifstream in(wordnet_dir() + "/index.noun");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == ' ') continue;
    // lemma pos synset_cnt p_cnt [ptr_symbol...] sense_cnt tagsense_cnt synset_offset...
    std::vector<std::string_view> f;
    std::string_view rest = line;
    while (!rest.empty()) {
      const std::size_t sp = rest.find(' ');
      if (sp != 0) f.push_back(rest.substr(0, sp));
      if (sp == std::string_view::npos) break;
      rest.remove_prefix(sp + 1);
    }
    if (f.size() < 4) continue;
    const std::size_t pointers = static_cast<std::size_t>(std::atoi(std::string(f[3]).c_str()));
    std::vector<long> offsets;
    for (std::size_t k = 4 + pointers + 2; k < f.size() && offsets.size() < 2; ++k) {
      offsets.push_back(std::atol(std::string(f[k]).c_str()));
    }
    nouns.emplace(std::string(f[0]), std::move(offsets));
  }
  return nouns;
}

const noun_index& nouns() {
  static const noun_index index = load_nouns();
  return index;
}

bool plain_word(std::string_view w) {
  if (w.size() < 3) return false;
  for (const char c : w) {
    if (!((c >= 'a' && c <= 'z') || c == '_')) return false;
  }
  return true;
}

}  // namespace

bool is_english_noun(std::string_view lemma) { return nouns().contains(lemma); }

bool is_english_verb(std::string_view lemma) {
  static const word_set verbs = [] {
    word_set out;
    std::ifstream in(wordnet_dir() + "/index.verb");
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line[0] != ' ') out.insert(line.substr(0, line.find(' ')));
    }
    return out;
  }();
  return verbs.contains(lemma);
}

std::vector<std::string> place_synonyms(std::string_view lemma) {
  std::vector<std::string> out;
  const auto it = nouns().find(lemma);
  if (it == nouns().end()) return out;
  static std::mutex data_mutex;
  const std::lock_guard lock(data_mutex);
  static std::ifstream data(wordnet_dir() + "/data.noun");
  for (const long offset : it->second) {
    data.clear();
    data.seekg(offset);
    std::string line;
    if (!std::getline(data, line)) continue;
    // synset_offset lex_filenum ss_type w_cnt (word lex_id)...
    std::vector<std::string> f;
    std::size_t at = 0;
    while (at < line.size() && f.size() < 4 + 2 * 16) {
      const std::size_t sp = line.find(' ', at);
      f.push_back(line.substr(at, sp - at));
      if (sp == std::string::npos) break;
      at = sp + 1;
    }
    if (f.size() < 4) continue;
    const int file = std::atoi(f[1].c_str());
    if (file != 6 && file != 15 && file != 17) continue;  // noun.artifact, .location, .object
    const std::size_t count = std::strtoul(f[3].c_str(), nullptr, 16);
    for (std::size_t k = 0; k < count && 4 + 2 * k < f.size(); ++k) {
      const std::string& w = f[4 + 2 * k];
      if (w == lemma || !plain_word(w)) continue;
      if (std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
    }
  }
  return out;
}

bool is_english_word(std::string_view w) {
  static const word_set words = load_words();
  return words.contains(w);
}

}  // namespace cottl::nlp::detail
