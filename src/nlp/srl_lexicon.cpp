#include "srl_lexicon.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "lexicon_internal.hpp"

namespace cottl::nlp::detail {

namespace {

using set = std::unordered_set<std::string_view>;

// The frame lexicon. Classes follow VerbNet's numbering where a class exists (run-51.3.2 for
// manner-of-motion verbs, escape-51.1 for directed motion, avoid-52, put-9.1, carry-11.4,
// push-12, get-13.5.1, search-35.2, exist-47.1, leave-51.2, reach-51.8).
const std::unordered_map<std::string_view, verb_entry>& verbs() {
  static const std::unordered_map<std::string_view, verb_entry> table = [] {
    std::unordered_map<std::string_view, verb_entry> t;
    auto add = [&t](verb_kind k, const char* frame, std::initializer_list<const char*> lemmas) {
      for (const char* l : lemmas) t.emplace(l, verb_entry{k, l, frame});
    };
    add(verb_kind::motion, "escape-51.1",
        {"go", "come", "proceed", "head", "advance", "return", "continue", "enter", "goto",
         "arrive", "get", "end", "finish", "approach", "descend", "ascend", "climb", "rise"});
    add(verb_kind::motion, "run-51.3.2",
        {"move", "navigate", "travel", "fly", "walk", "drive", "run", "roll", "hover", "step",
         "journey", "wander", "float", "glide", "hop", "steer", "make", "land", "relocate",
         "patrol", "circle", "tour"});
    add(verb_kind::motion, "reach-51.8", {"reach", "visit", "find", "attain", "hit", "seek"});
    add(verb_kind::traverse, "pass-51.1.2", {"pass", "cross", "traverse", "transit", "touch"});
    add(verb_kind::take, "get-13.5.1", {"pick", "grab", "collect", "grasp", "gather", "take",
                                        "retrieve", "fetch", "lift", "obtain", "pickup", "hold"});
    add(verb_kind::put, "put-9.1", {"put", "place", "drop", "deposit", "insert", "throw",
                                    "toss", "dump", "store", "release", "set", "stack", "load", "bin"});
    add(verb_kind::carry, "carry-11.4", {"bring", "carry", "deliver", "transport", "haul"});
    add(verb_kind::carry, "push-12", {"push", "pull", "drag", "shove", "slide"});
    add(verb_kind::perceive, "search-35.2", {"scan", "search", "look", "locate", "explore",
                                              "inspect", "survey", "check", "examine"});
    add(verb_kind::perceive, "see-30.1", {"see", "sense", "detect", "spot", "notice", "watch",
                                          "observe", "identify"});
    add(verb_kind::avoid, "avoid-52", {"avoid", "skip", "bypass", "evade", "dodge", "shun",
                                       "ignore", "omit", "exclude", "circumvent", "refrain"});
    add(verb_kind::maintain, "exist-47.1", {"stay", "remain", "wait", "keep", "linger", "stick",
                                            "dwell", "reside", "loiter", "settle", "park"});
    add(verb_kind::depart, "leave-51.2", {"leave", "exit", "depart", "quit", "abandon"});
    return t;
  }();
  return table;
}

bool in(const set& s, std::string_view w) { return s.contains(w); }

// The words a slip in which changes what an instruction asks: the frame verbs with their
// forms, and the words of order, scope and repetition.
const std::vector<std::string>& structure_words() {
  static const std::vector<std::string> words = [] {
    std::vector<std::string> out = {
        "never",        "until",      "whenever",  "after",      "afterwards", "afterward",
        "through",      "throughout", "between",   "forever",    "endlessly",  "position",
        "always",       "without",    "before",    "please",     "around",     "repeatedly",
        "continuously", "eventually", "finally",   "either",     "neither",    "otherwise",
        "towards",      "inside",     "outside",   "everywhere", "nowhere",    "every",
        "first",        "second",     "third",     "order",      "again",      "there",
        "limits",       "allowed",    "forbidden", "closed"};
    for (const auto& [lemma, entry] : verbs()) {
      const std::string v(lemma);
      if (v.size() < 4) continue;
      out.push_back(v);
      out.push_back(v + "s");
      out.push_back(v + "ed");
      out.push_back((v.back() == 'e' ? v.substr(0, v.size() - 1) : v) + "ing");
    }
    return out;
  }();
  return words;
}

}  // namespace

std::string corrected_word(std::string_view w) {
  // (two letters swapped in a short word of structure: "adn", "tiem", "wiat")
  if (w.size() >= 3 && w.size() <= 6) {
    static const std::set<std::string, std::less<>> short_words = {
        "and",   "the",   "then",  "time",  "wait",  "stay",  "from",  "into",  "once",  "each",
        "every", "after", "visit", "avoid", "never", "there", "first", "until", "enter", "leave"};
    for (std::size_t k = 0; k + 1 < w.size(); ++k) {
      std::string swapped(w);
      std::swap(swapped[k], swapped[k + 1]);
      if (swapped != w && short_words.contains(swapped)) return swapped;
    }
  }
  if (w.size() < 4 ||
      !std::all_of(w.begin(), w.end(), [](char c) { return c >= 'a' && c <= 'z'; })) {
    return {};
  }
  // one edit from five letters, two from eight; four letters only by a letter left out
  // ("nevr", "afer")
  const std::size_t cap = w.size() >= 8 ? 2 : 1;
  // (of two as near, the one that begins more like it: "limts" is "limits", not "lifts")
  const auto prefix = [&w](const std::string& s) {
    std::size_t k = 0;
    while (k < w.size() && k < s.size() && w[k] == s[k]) ++k;
    return k;
  };
  std::string best;
  std::size_t best_distance = cap + 1;
  std::size_t best_prefix = 0;
  bool tied = false;
  for (const std::string& s : structure_words()) {
    if (w.size() == 4 && s.size() != 5) continue;
    if (s.size() + cap < w.size() || w.size() + cap < s.size()) continue;
    const std::size_t d = edit_distance(w, s, cap);
    if (d > cap || d > best_distance) continue;
    const std::size_t p = prefix(s);
    if (d == 2 && p < 3) continue;  // (two edits only after the same first three letters)
    if (d < best_distance || p > best_prefix) {
      best_distance = d;
      best = s;
      best_prefix = p;
      tied = false;
    } else if (p == best_prefix && s != best && base_form(s) != base_form(best)) {
      tied = true;  // two words as near: no correction
    }
  }
  if (tied) return {};
  return best_distance <= cap ? best : std::string();
}

std::string base_form(std::string_view word) {
  std::string w(word);
  auto ends = [&w](std::string_view suffix) {
    return w.size() > suffix.size() + 2 && w.ends_with(suffix);
  };
  const auto& table = verbs();
  auto known = [&table](const std::string& s) { return table.contains(s); };
  if (known(w)) return w;
  for (std::string_view suffix : {"ing", "ed", "es", "s"}) {
    if (!ends(suffix)) continue;
    std::string stem = w.substr(0, w.size() - suffix.size());
    if (known(stem)) return stem;
    if (known(stem + "e")) return stem + "e";
    // Doubled final consonant: "stopping" -> "stop", "dropped" -> "drop".
    if (stem.size() > 2 && stem[stem.size() - 1] == stem[stem.size() - 2] &&
        known(stem.substr(0, stem.size() - 1))) {
      return stem.substr(0, stem.size() - 1);
    }
    if (suffix == "ed" && stem.ends_with("i") && known(stem.substr(0, stem.size() - 1) + "y")) {
      return stem.substr(0, stem.size() - 1) + "y";
    }
  }
  // A few irregular forms that instructions use.
  static const std::unordered_map<std::string_view, std::string_view> irregular = {
      {"went", "go"},      {"gone", "go"},     {"going", "go"},    {"came", "come"},
      {"got", "get"},      {"gotten", "get"},  {"left", "leave"},  {"took", "take"},
      {"taken", "take"},   {"brought", "bring"}, {"flew", "fly"},  {"flown", "fly"},
      {"found", "find"},   {"ran", "run"},     {"kept", "keep"},   {"held", "hold"},
      {"seen", "see"},     {"saw", "see"},     {"thrown", "throw"}, {"threw", "throw"},
      {"made", "make"},    {"heading", "head"}, {"been", "be"}};
  if (auto it = irregular.find(word); it != irregular.end()) return std::string(it->second);
  return w;
}

verb_entry lookup_verb(const token& t) {
  const auto& table = verbs();
  for (const std::string* s : {&t.lemma, &t.norm}) {
    if (auto it = table.find(*s); it != table.end()) return it->second;
  }
  if (auto it = table.find(base_form(t.norm)); it != table.end()) return it->second;
  return {};
}

bool is_negator(std::string_view w) {
  static const set s = {"not", "never", "no", "without", "except", "excluding", "excepting",
                        "non", "nor", "n't", "dont", "don't", "cannot", "nt", "neither",
                        "besides", "minus", "barring", "save"};
  return in(s, w);
}

bool is_path_preposition(std::string_view w) {
  static const set s = {"through", "via", "thru", "across", "past", "throughout", "thorough",
                        "trough", "threw", "passing", "touching", "crossing", "traversing"};
  return in(s, w);
}

bool is_within_preposition(std::string_view w) {
  static const set s = {"within", "inside", "confined", "restricted", "limited"};
  return in(s, w);
}

bool is_always_adverb(std::string_view w) {
  static const set s = {"always", "never", "ever", "constantly", "continuously", "throughout",
                        "permanently", "entirely", "completely", "whole"};
  return in(s, w);
}

bool is_repeat_word(std::string_view w) {
  static const set s = {"repeatedly",   "forever",     "continually", "infinitely", "indefinitely",
                        "periodically", "regularly",   "patrol",      "patrolling", "patrolled",
                        "endlessly",    "perpetually", "ceaselessly", "nonstop",    "cyclically",
                        "incessantly",  "eternally"};
  if (in(s, w)) return true;
  // A slip in one of the long ones: "repetedly", "continualy", "indefinately".
  if (w.size() < 8) return false;
  for (std::string_view long_word : {"repeatedly", "continually", "indefinitely", "periodically",
                                     "perpetually", "endlessly"}) {
    if (edit_distance(w, long_word, 2) <= 2) return true;
  }
  return false;
}

bool is_permission_word(std::string_view w) {
  static const set s = {"may", "can", "could", "allowed", "permitted", "free", "optionally",
                        "optional", "ok", "okay", "fine", "welcome"};
  return in(s, w);
}

bool is_filler(std::string_view w) {
  static const set s = {"the", "a", "an", "please", "to", "of", "in", "on", "at", "into",
                        "onto", "toward", "towards", "this", "that", "these", "those", "some",
                        "your", "its", "their", "any", "all", "each", "every", "either",
                        "both", "also", "just", "then", "and", "or", "way", "spot", "area",
                        "one", "ones", "s", "you", "robot", "drone", "there"};
  return in(s, w);
}

bool is_object_noun(std::string_view w) {
  static const set s = {"chair", "chairs", "object", "objects", "item", "items", "thing",
                        "things", "block", "blocks", "cube", "cubes", "ball", "balls", "package",
                        "parcel", "crate", "stool", "toy", "it", "them", "bag", "box",
                        "boxes"};
  return in(s, w);
}

bool is_punctuation(std::string_view w) {
  return !w.empty() && std::none_of(w.begin(), w.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || (static_cast<unsigned char>(c) & 0x80);
  });
}

}  // namespace cottl::nlp::detail
