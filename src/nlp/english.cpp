// English words, from WordNet's index and exception files (Debian's wordnet-base), so that a
// real word is never "corrected" into a domain word ("branch" is not a typo of "ranch").
// Without WordNet the set is empty and only the grounder's own short list protects words.
// Synonyms come from the noun index and the synset records it points to (data.noun, read at
// the byte offsets the index gives).

#include "english.hpp"

#include <algorithm>
#include <array>
#include <charconv>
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

// The noun index: lemma -> the byte offsets of its first three senses in data.noun (0: none;
// data.noun starts with its licence, so no synset is at offset 0).
using senses = std::array<long, 3>;
using noun_index = std::unordered_map<std::string, senses, word_hash, std::equal_to<>>;

// What is read of WordNet, each file once: every word, the nouns with their senses, the verbs.
struct wordnet {
  word_set words;  ///< one-word lemmas and irregular forms of every part of speech
  noun_index nouns;
  word_set verbs;
  word_set adjectives;
  std::unordered_map<std::string, std::string, word_hash, std::equal_to<>> plurals;  ///< noun.exc
};

// The offsets of the first three senses on an index.noun line:
// lemma pos synset_cnt p_cnt [ptr_symbol...] sense_cnt tagsense_cnt synset_offset...
senses first_senses(std::string_view line) {
  senses offsets{0, 0, 0};
  std::size_t field = 0, pointers = 0, n = 0;
  while (!line.empty() && n < offsets.size()) {
    const std::size_t sp = line.find(' ');
    const std::string_view f = line.substr(0, sp);
    if (!f.empty()) {
      if (field == 3) std::from_chars(f.data(), f.data() + f.size(), pointers);
      if (field >= 4 + pointers + 2) std::from_chars(f.data(), f.data() + f.size(), offsets[n++]);
      ++field;
    }
    if (sp == std::string_view::npos) break;
    line.remove_prefix(sp + 1);
  }
  return offsets;
}

wordnet load_wordnet() {
  wordnet wn;
  // (sized for WordNet 3.0 up front: about 150,000 words, 118,000 nouns, 11,500 verbs)
  wn.words.reserve(160'000);
  wn.nouns.reserve(120'000);
  wn.verbs.reserve(12'000);
  const std::string dir = wordnet_dir();
  for (const char* file : {"index.noun", "index.verb", "index.adj", "index.adv", "noun.exc",
                           "verb.exc", "adj.exc", "adv.exc"}) {
    const std::string_view name = file;
    std::ifstream in(dir + "/" + file);
    std::string line;
    while (std::getline(in, line)) {
      // License header lines start with spaces; each entry starts with its lemma.
      if (line.empty() || line[0] == ' ') continue;
      std::string w = line.substr(0, line.find(' '));
      if (name == "index.noun") wn.nouns.emplace(w, first_senses(line));
      if (name == "index.verb") wn.verbs.insert(w);
      if (name == "index.adj") wn.adjectives.insert(w);
      if (name == "noun.exc") {
        const std::size_t sp = line.find(' ');
        if (sp != std::string::npos)
          wn.plurals.emplace(w, line.substr(sp + 1, line.find(' ', sp + 1) - sp - 1));
      }
      if (w.find('_') != std::string::npos || w.find('-') != std::string::npos) continue;
      wn.words.insert(std::move(w));
    }
  }
  return wn;
}

const wordnet& loaded() {
  static const wordnet wn = load_wordnet();
  return wn;
}

bool plain_word(std::string_view w) {
  if (w.size() < 3) return false;
  for (const char c : w) {
    if (!((c >= 'a' && c <= 'z') || c == '_' || c == '-')) return false;
  }
  return true;
}

}  // namespace

bool is_english_noun(std::string_view lemma) { return loaded().nouns.contains(lemma); }

bool is_english_verb(std::string_view lemma) { return loaded().verbs.contains(lemma); }

bool is_english_adjective(std::string_view w) { return loaded().adjectives.contains(w); }

std::string singular_noun(std::string_view w) {
  const auto it = loaded().plurals.find(w);
  return it == loaded().plurals.end() ? std::string(w) : it->second;
}

namespace {

std::mutex data_mutex;

// The synset record at a byte offset of data.noun; the caller holds data_mutex.
std::string synset_at(long offset) {
  static std::ifstream data(wordnet_dir() + "/data.noun");
  data.clear();
  data.seekg(offset);
  std::string line;
  if (!std::getline(data, line)) line.clear();
  return line;
}

}  // namespace

namespace {

// The lexicographer files of a noun's first two senses that are no proper name (data.noun:
// synset_offset lex_filenum ...), -1 where WordNet has none. Read once per lemma: the grounder asks
// of the words of every instruction, so each answer is kept rather than sought in data.noun again.
std::array<int, 2> sense_files(std::string_view lemma) {
  const auto it = loaded().nouns.find(lemma);
  if (it == loaded().nouns.end()) return {-1, -1};
  static std::unordered_map<std::string, std::array<int, 2>, word_hash, std::equal_to<>> known;
  const std::lock_guard lock(data_mutex);
  if (const auto k = known.find(lemma); k != known.end()) return k->second;
  std::array<int, 2> files{-1, -1};
  std::size_t n = 0;
  for (const long offset : it->second) {
    if (offset == 0 || n == files.size()) break;
    const std::string line = synset_at(offset);
    // (a proper name is no sense of the common noun: "Lodge" the physicist before the lodge)
    if (line.find(" @i ") != std::string::npos) continue;
    const std::size_t sp = line.find(' ');
    if (sp != std::string::npos) files[n++] = std::atoi(line.c_str() + sp + 1);
  }
  known.emplace(std::string(lemma), files);
  return files;
}

}  // namespace

bool names_a_being(std::string_view lemma) {
  // person 18, animal 5, plant 20, food 13, body 8, group 14 — unless its second sense is a
  // made thing or a location ("powerhouse": an energetic person, then a power station)
  const auto [first, second] = sense_files(lemma);
  const bool being =
      first == 18 || first == 5 || first == 20 || first == 13 || first == 8 || first == 14;
  return being && second != 6 && second != 15;
}

bool may_name_a_person(std::string_view lemma) {
  const auto [first, second] = sense_files(lemma);
  return first == 18 || second == 18;
}

bool names_an_abstraction(std::string_view lemma) {
  // act 4, attribute 7, cognition 9, communication 10, event 11, feeling 12, motive 16,
  // phenomenon 19, process 22, quantity 23, relation 24, state 26, time 28
  const int file = sense_files(lemma)[0];
  return file == 4 || file == 7 || file == 9 || file == 10 || file == 11 || file == 12 ||
         file == 16 || file == 19 || file == 22 || file == 23 || file == 24 || file == 26 ||
         file == 28;
}

std::vector<std::string> place_synonyms(std::string_view lemma) {
  std::vector<std::string> out;
  const auto it = loaded().nouns.find(lemma);
  if (it == loaded().nouns.end()) return out;
  const std::lock_guard lock(data_mutex);
  for (const long offset : it->second) {
    if (offset == 0) continue;
    const std::string line = synset_at(offset);
    if (line.empty()) continue;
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

bool is_english_word(std::string_view w) { return loaded().words.contains(w); }

std::vector<std::string> everyday_synonyms(std::string_view lemma) {
  // Each group: words a speaker uses for the same place in a building or a site.
  static const std::vector<std::vector<std::string_view>> groups = {
      {"restroom", "bathroom", "toilet", "washroom", "lavatory", "loo", "wc", "powder_room"},
      {"entrance", "front_door", "main_door", "entry", "front_entrance", "way_in"},
      {"exit", "way_out", "exit_door"},
      {"garage", "parking_garage", "car_park", "parking_lot", "parking_deck", "parking"},
      {"reception", "front_desk", "reception_desk"},
      {"information_desk", "info_desk", "help_desk", "information_counter"},
      {"cafeteria", "canteen", "dining_hall", "mess_hall", "lunchroom", "mess"},
      {"break_room", "breakroom", "staff_room", "staffroom"},
      {"stairwell", "stairs", "staircase", "stairway"},
      {"storeroom", "storage_room", "stockroom", "stock_room", "supply_room", "storage",
       "back_room", "backroom"},
      {"checkout", "till", "checkout_counter", "cash_register", "checkouts"},
      {"produce_section", "produce", "fruit_and_veg", "fruit_and_vegetables", "produce_aisle"},
      {"freezer_section", "freezer", "frozen_aisle", "frozen_section", "frozen_food"},
      {"customer_service", "customer_service_desk", "service_desk"},
      {"loading_dock", "loading_bay", "loading_area", "loading_zone"},
      {"charging_station", "charger", "charging_dock", "charging_point", "charging_pad"},
      {"infirmary", "sick_bay", "medical_bay", "first_aid_room", "first_aid", "medical_centre",
       "medical_center"},
      {"bedroom", "bunk_room", "sleeping_quarters", "dormitory", "dorm"},
      {"changing_room", "dressing_room", "locker_room", "changing_rooms", "dressing_rooms",
       "locker_rooms"},
      {"post_room", "mail_room", "mailroom", "postroom"},
      {"cold_store", "cold_room", "chiller", "cold_storage", "coldroom"},
      {"proving_room", "proofing_room", "proofer", "prover"},
  };
  std::vector<std::string> out;
  for (const auto& group : groups) {
    if (std::find(group.begin(), group.end(), lemma) == group.end()) continue;
    for (const std::string_view w : group) {
      if (w != lemma) out.emplace_back(w);
    }
  }
  return out;
}

}  // namespace cottl::nlp::detail
