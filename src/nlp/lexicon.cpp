// Compiling a domain's phrases into match keys, the lone distinctive words ("blue" for
// "blue room" when no other proposition says blue), and the typo-tolerance helpers.

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <unordered_set>

#include "cottl/base/text.hpp"
#include "english.hpp"
#include "lexicon_internal.hpp"

namespace cottl::nlp::detail {

namespace {

const std::unordered_map<std::string_view, std::string_view>& ordinals() {
  static const std::unordered_map<std::string_view, std::string_view> words = {
      {"first", "1st"},    {"second", "2nd"},  {"third", "3rd"},    {"fourth", "4th"},
      {"fifth", "5th"},    {"sixth", "6th"},   {"seventh", "7th"},  {"eighth", "8th"},
      {"ninth", "9th"},    {"tenth", "10th"},  {"1th", "1st"},      {"2th", "2nd"},
      {"3th", "3rd"},      {"frist", "1st"},   {"fisrt", "1st"},    {"secnd", "2nd"},
      {"secound", "2nd"},  {"thrid", "3rd"},   {"thirth", "3rd"},
  };
  return words;
}

// Number words fused with an ordinal suffix: "onest", "twond", "threerd", "oneth".
const std::unordered_map<std::string_view, std::string_view>& fused_ordinals() {
  static const std::unordered_map<std::string_view, std::string_view> words = {
      {"one", "1st"}, {"two", "2nd"}, {"three", "3rd"}, {"four", "4th"}, {"five", "5th"},
      {"six", "6th"}, {"seven", "7th"}, {"eight", "8th"}, {"nine", "9th"}, {"ten", "10th"}};
  return words;
}

// clang-format off
const std::unordered_set<std::string_view>& function_words() {
  static const std::unordered_set<std::string_view> words = {
      // determiners, pronouns, prepositions, conjunctions
      "the", "a", "an", "this", "that", "these", "those", "another", "other", "same", "any",
      "each", "every", "all", "some", "no", "its", "it", "them", "they", "you", "your", "me",
      "my", "i", "we", "our", "there", "here", "which", "what", "where", "who", "one", "1",
      "to", "of", "in", "on", "at", "into", "onto", "from", "by", "via", "through", "thru",
      "with", "without", "for", "over", "under", "up", "down", "out", "off", "toward",
      "towards", "around", "near", "next", "past", "across", "between", "inside", "outside",
      "within", "behind", "before", "after", "until", "till", "then", "and", "or", "but",
      "nor", "not", "never", "if", "when", "while", "once", "as", "so", "than", "also",
      "only", "just", "again", "always", "first", "finally", "now", "back", "be", "do",
      "can", "will", "should", "must", "may", "might", "could", "would", "shall", "please",
      "way", "else", "either",
      "neither", "both", "more", "less", "very", "too", "ever", "also", "anywhere",
      "somewhere", "everywhere", "except", "until", "unless", "whilst", "along",
      // planning verbs: they precede a place but never describe one
      "go", "move", "enter", "reach", "visit", "leave", "exit", "pass", "avoid", "stay",
      "navigate", "fly", "head", "walk", "drive", "get", "come", "return", "push", "pull",
      "take", "bring", "carry", "pick", "put", "place", "drop", "find", "make", "proceed",
      "continue", "travel", "remain", "keep", "arrive", "start", "stop", "end", "finish",
      "touch", "cross", "use", "have", "let", "wait", "turn", "follow", "grab", "search",
      "scan", "look", "locate", "avoiding", "going", "run", "land", "hover", "circle",
      "ignore", "skip", "choose", "select", "want", "need", "like", "try", "see", "hit",
      "explore", "patrol", "deliver", "fetch", "retrieve", "transport", "locate", "being",
      "change", "switch", "climb", "descend", "ascend", "enter", "walk", "step", "pass",
      // positions: "on top of", "in front of" name no place alone
      "front", "top", "bottom", "side", "middle", "center", "edge", "upper", "lower", "inner",
      "outer", "highest", "lowest", "ground",
      // generic nouns of time, place and manner: "at some point", "a lot", "in any order"
      "point", "time", "times", "moment", "day", "today", "place", "spot", "part", "area",
      "zone", "location", "position", "lot", "order", "sequence", "route", "path", "trip",
      "visit", "thing", "things", "bit", "rest", "kind",
      // the one addressed, and what it is asked to do there: "hi robot", "check the toilets"
      // (a word of "robot charger" or "check in hall" that names no place alone)
      "robot", "drone", "bot", "unit", "vehicle", "check", "inspect", "monitor", "clean",
      "help", "report", "service",
  };
  return words;
}
// clang-format on

// Generic adjectives: they describe a place without naming one ("the small room").
const std::unordered_set<std::string_view>& generic_adjectives() {
  static const std::unordered_set<std::string_view> words = {
      "small",   "smaller",    "large",       "larger",    "big",      "bigger",    "little",
      "huge",    "tiny",       "rectangular", "round",     "circular", "nearby",    "nearest",
      "closest", "far",        "farthest",    "adjacent",  "empty",    "whole",     "entire",
      "certain", "particular", "specific",    "new",       "old",      "different", "main",
      "final",   "last",       "previous",    "following", "current",  "correct",   "right",
      "left",    "wrong",      "opposite",    "separate",  "single",   "colored",   "coloured",
      "own",
  };
  return words;
}

// "RedRoom" -> "Red Room", "landmark1" -> "landmark 1": names written as one word in formulas.
std::string split_name(std::string_view name) {
  std::string out;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (i > 0) {
      const char p = name[i - 1];
      const bool lower_upper = (p >= 'a' && p <= 'z') && (c >= 'A' && c <= 'Z');
      const bool alpha_digit = ((p >= 'a' && p <= 'z') || (p >= 'A' && p <= 'Z')) && (c >= '0' && c <= '9');
      const bool digit_alpha = (p >= '0' && p <= '9') && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')) &&
                               !(name.substr(i, 2) == "st" || name.substr(i, 2) == "nd" ||
                                 name.substr(i, 2) == "rd" || name.substr(i, 2) == "th");
      if (lower_upper || alpha_digit || digit_alpha) out += ' ';
    }
    out += c;
  }
  return out;
}

std::vector<std::string> word_keys(std::string_view text) {
  std::vector<std::string> out;
  for (const token& t : tokenize(text)) {
    if (!t.punct) out.push_back(match_key(t.lemma));
  }
  return out;
}

// Where a word written as one splits into two nouns, the first at least `from` letters and the
// second at least three ("glass|house", "switch|yard", "clean|room"); 0 where none does.
std::size_t noun_split(const std::string& w, std::size_t from) {
  for (std::size_t k = from; k + 3 <= w.size(); ++k) {
    if (is_english_noun(w.substr(0, k)) && is_english_noun(w.substr(k))) return k;
  }
  return 0;
}

// The digits a key begins with: "2" of "2nd" and of "2".
std::string leading_digits(std::string_view key) {
  std::size_t k = 0;
  while (k < key.size() && key[k] >= '0' && key[k] <= '9') ++k;
  return std::string(key.substr(0, k));
}

// Words from `from` on, a space between each: {"the", "tool", "shed"}, 1 -> "tool shed".
std::string spaced(const std::vector<std::string>& words, std::size_t from = 0) {
  std::string text;
  for (std::size_t j = from; j < words.size(); ++j) text += (j == from ? "" : " ") + words[j];
  return text;
}

// Two-letter words of everyday English that are no initials ("am", "ok", "ex").
bool common_two_letter_word(std::string_view w) {
  static const std::unordered_set<std::string_view> words = {
      "am", "pm", "ok", "ad", "ex", "id", "ma", "pa", "oh", "ah", "hi", "ow", "ox",
      "yo", "us", "we", "me", "he", "be", "do", "so", "to", "of", "by", "an", "if",
      "is", "it", "my", "no", "on", "or", "up", "as", "at", "go", "in", "tv", "uh",
      "um", "eh", "ha", "lo", "ur", "en", "mr", "ms", "dr", "st", "im", "em", "ya"};
  return words.contains(w);
}

// Context patterns of derived phrases: right after an article, or an article or a preposition.
constexpr std::string_view after_article = "the|a|an|this|that|these|those ...1 ";
constexpr std::string_view after_the = "the|this|that ...1 ";
constexpr std::string_view after_the_or_yours = "the|this|that|your|its ...1 ";
constexpr std::string_view after_article_or_preposition =
    "the|a|an|this|that|these|those|via|through|by|to|into|at|from|near|past ...1 ";

bool lower_word(std::string_view w) {
  return !w.empty() && std::all_of(w.begin(), w.end(), [](char c) { return c >= 'a' && c <= 'z'; });
}

// Derived phrases and the propositions that claim each: a phrase two of them claim is no one's.
struct claims {
  explicit claims(std::size_t propositions) : of(propositions) {}
  std::unordered_map<std::string, std::vector<std::uint32_t>> users;
  std::vector<std::vector<std::string>> of;  ///< per proposition, in the order claimed
  void claim(std::uint32_t prop, std::string text) {
    auto& u = users[text];
    if (std::find(u.begin(), u.end(), prop) == u.end()) u.push_back(prop);
    of[prop].push_back(std::move(text));
  }
  [[nodiscard]] bool sole(const std::string& text) const { return users.at(text).size() == 1; }
};

// A number of three digits as people say it: "310" -> "three ten", "three one oh", "three
// hundred and ten"; "204" -> "two oh four", "two zero four", "two hundred four". (The
// tokenizer turns the number words into digits again, so these match "three ten" and "3 10".)
std::vector<std::string> spoken_numbers(std::string_view key) {
  std::vector<std::string> out;
  if (key.size() != 3 || !std::all_of(key.begin(), key.end(), [](char c) { return c >= '0' && c <= '9'; }) ||
      key[0] == '0') {
    return out;
  }
  static const std::array<std::string_view, 20> small = {
      "zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten",
      "eleven", "twelve", "thirteen", "fourteen", "fifteen", "sixteen", "seventeen", "eighteen",
      "nineteen"};
  static const std::array<std::string_view, 10> tens = {
      "", "", "twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety"};
  auto digit = [](char c) { return static_cast<std::size_t>(c - '0'); };
  auto two = [&](std::size_t n) {
    if (n < 20) return std::string(small[n]);
    return std::string(tens[n / 10]) + (n % 10 != 0 ? " " + std::string(small[n % 10]) : "");
  };
  const std::string first(small[digit(key[0])]);
  const std::size_t rest = digit(key[1]) * 10 + digit(key[2]);
  for (const std::string_view z : {"oh", "zero"}) {
    std::string each = first;
    for (std::size_t k = 1; k < 3; ++k) each += " " + (key[k] == '0' ? std::string(z) : std::string(small[digit(key[k])]));
    out.push_back(each);
  }
  if (rest >= 10) out.push_back(first + " " + two(rest));
  if (rest == 0) {
    out.push_back(first + " hundred");
  } else {
    out.push_back(first + " hundred " + two(rest));
    out.push_back(first + " hundred and " + two(rest));
  }
  return out;
}

// A numbered name said with an ordinal: "table 3" -> "3rd table", "gate 12" -> "12th gate".
std::string ordinal_form(const std::vector<slot_words>& phrase) {
  const std::string& last = phrase.back().front();
  if (phrase.size() < 2 || last.size() > 2 ||
      !std::all_of(last.begin(), last.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return {};
  }
  const int n = std::stoi(last);
  if (n == 0) return {};
  // ("11th" to "13th" are the exceptions to "1st", "2nd", "3rd")
  static const std::array<std::string_view, 4> suffixes = {"th", "st", "nd", "rd"};
  const int unit = n % 10;
  const bool teen = n % 100 / 10 == 1;
  std::string out = last + std::string(suffixes[!teen && unit <= 3 ? unit : 0]);
  for (std::size_t k = 0; k + 1 < phrase.size(); ++k) out += " " + phrase[k].front();
  return out;
}

// What a description says of the place it names, by match keys: the noun phrases of one to
// three words after an article ("the tropical glasshouse", "a tap", "the reception desk"), and
// all its content words ("palms", "medical", "cctv").
struct description_words {
  std::vector<std::vector<std::string>> phrases;
  std::set<std::string> words;
  /// A noun phrase said with a number: "the first fermentation vessel", "Fermentation tank 1".
  std::vector<std::pair<std::vector<std::string>, std::string>> numbered;
  /// Other names in parentheses after a word: "The parade ring (the paddock)", "The loading bay
  /// (loading dock, goods in)", by the key of the word before them.
  std::vector<std::pair<std::string, std::string>> aliases;
  /// Those of them in the opening noun phrase, which name the place whatever the word before.
  std::set<std::string> opening_aliases;
  /// The words it says in the plural ("the berth planners").
  std::set<std::string> plurals;
  /// The noun phrases of two words or more that say what the place is, not where: "the big
  /// plenary hall" (not "next to the main hall").
  std::vector<std::vector<std::string>> headed;
  /// The noun phrase that renames the place after its name and a comma: "The brewery, the
  /// brewhouse where …".
  std::vector<std::string> renamed;
  /// A noun phrase with a number inside: "the floor 3 service pantry" is {"floor"}, "3",
  /// {"service", "pantry"}.
  struct numbered_inside {
    std::string before, number;
    std::vector<std::string> after;
  };
  std::vector<numbered_inside> inside;
  /// Which of a family it is: "the second of the three lettered blocks" is "2nd".
  std::string ordinal_of;
};

// The other names a description gives in parentheses after the word at `open - 1`: each of
// one to four words, separated by commas, "or" or slashes, without its article; none that
// opens with a function word ("(where the horses wait)") or is one word that is no noun
// ("(optional)").
void read_aliases(const std::vector<token>& tokens, std::size_t open,
                  std::vector<std::pair<std::string, std::string>>& out,
                  const std::string& before) {
  std::size_t close = open + 1;
  while (close < tokens.size() && close < open + 24 && tokens[close].norm != ")") ++close;
  if (close >= tokens.size() || tokens[close].norm != ")") return;
  std::vector<std::string> part;
  auto flush = [&] {
    while (!part.empty() && (part.front() == "the" || part.front() == "a" || part.front() == "an" ||
                             part.front() == "also" || part.front() == "aka")) {
      part.erase(part.begin());
    }
    const bool fits =
        !part.empty() && part.size() <= 4 && !function_word(part.front()) &&
        !numeric_key(part.front()) &&
        (part.size() > 1 || is_english_noun(singular_noun(part[0])) || !is_english_word(part[0]));
    // (and without the describing words it opens with: "the old hospital wing")
    for (std::size_t from = 0; fits && from < part.size(); ++from) {
      out.emplace_back(before, spaced(part, from));
      if (from + 1 == part.size() || !generic_adjective(part[from])) break;
    }
    part.clear();
  };
  for (std::size_t k = open + 1; k < close; ++k) {
    const std::string& w = tokens[k].norm;
    if (w == "," || w == "/" || w == "or" || w == ";") {
      flush();
    } else if (tokens[k].punct && w != "'" && w != "-") {
      return;  // (a sentence in parentheses names nothing)
    } else {
      part.push_back(w);
    }
  }
  flush();
}

// A word that is no place's alone but opens the name of one: one of position, "the back block",
// "the top paddock"; the verb "clean" as an adjective, "the clean room".
bool opening_modifier(std::string_view w) {
  return w == "front" || w == "back" || w == "rear" || w == "top" || w == "bottom" ||
         w == "middle" || w == "upper" || w == "lower" || w == "inner" || w == "outer" ||
         w == "side" || w == "clean";
}

// Whether a word is a possessive with its apostrophe kept: "porter's".
bool possessive(std::string_view w) { return w.size() > 2 && w.ends_with("'s"); }

description_words read_description(std::string_view text) {
  description_words out;
  const std::vector<token> tokens = tokenize(text);
  // (where the opening noun phrase, the one that names the place, ends)
  const std::size_t first_punct = static_cast<std::size_t>(
      std::find_if(tokens.begin(), tokens.end(), [](const token& t) { return t.punct; }) -
      tokens.begin());
  // (irregular plurals by WordNet: "cacti")
  auto key_of = [&](std::size_t k) {
    const std::string& lemma = tokens[k].lemma;
    std::string key = match_key(is_english_noun(lemma) ? lemma : singular_noun(lemma));
    // (a noun in -ing whose verb names no place is the noun before a noun: "the landing
    // pad", not "a conservatory looking onto the garden")
    if (const std::string& w = tokens[k].norm;
        function_word(key) && w.ends_with("ing") && !function_word(w) && is_english_noun(w) &&
        k + 1 < tokens.size() && !tokens[k + 1].punct && is_english_noun(tokens[k + 1].lemma) &&
        !function_word(tokens[k + 1].lemma)) {
      key = w;
    }
    // (and a plural whose singular is a verb of planning is the things as written: "the
    // skips", not "skip")
    if (const std::string& w = tokens[k].norm; function_word(key) && w.size() >= 5 &&
                                               w.ends_with('s') && w != tokens[k].lemma &&
                                               !function_word(w) && is_english_noun(key)) {
      key = w;
    }
    return key;
  };
  auto content = [&](std::size_t k) {
    if (k >= tokens.size() || tokens[k].punct) return false;
    const std::string key = key_of(k);
    return key.size() >= 2 && !function_word(key) && !numeric_key(key);
  };
  for (std::size_t k = 0; k < tokens.size(); ++k) {
    if (content(k)) {
      out.words.insert(key_of(k));
      if (tokens[k].norm != tokens[k].lemma && tokens[k].norm.ends_with('s')) {
        out.plurals.insert(key_of(k));
      }
      // (and as written, where a name has it so: "media" of "media centre", not "medium")
      if (const std::string written = match_key(tokens[k].norm);
          written != key_of(k) && !function_word(written)) {
        out.words.insert(written);
      }
    }
    if (tokens[k].norm == "(" && k > 0 && !tokens[k - 1].punct) {
      // (in the opening noun phrase, the one that names the place, they name it whatever
      // the word before: "The fruit and veg stalls (the greengrocers)")
      const bool opening = k <= 6 && k <= first_punct;
      const std::size_t had = out.aliases.size();
      read_aliases(tokens, k, out.aliases, key_of(k - 1));
      for (std::size_t a = had; opening && a < out.aliases.size(); ++a) {
        out.opening_aliases.insert(out.aliases[a].second);
      }
    }
    // ("Fermentation tank 1, the first fermentation vessel")
    if ((k == 0 || tokens[k - 1].punct) && content(k)) {
      std::size_t end = k;
      while (content(end) && end < k + 3) ++end;
      // (its head noun may be a word that is a function word elsewhere: "unit" of "Generating
      // unit 1")
      if (end < tokens.size() && end + 1 < tokens.size() && !tokens[end].punct &&
          !numeric_key(key_of(end)) && numeric_key(key_of(end + 1))) {
        ++end;
      }
      if (end < tokens.size() && !tokens[end].punct && numeric_key(key_of(end)) &&
          leading_digits(key_of(end)) == key_of(end)) {
        std::vector<std::string> phrase;
        for (std::size_t j = k; j < end; ++j) phrase.push_back(key_of(j));
        out.numbered.emplace_back(std::move(phrase), key_of(end));
      }
    }
    const std::string_view w = tokens[k].norm;
    const std::string ordinal = k + 2 < tokens.size() ? key_of(k + 1) : std::string();
    if (w == "the" && numeric_key(ordinal) && leading_digits(ordinal) != ordinal &&
        !leading_digits(ordinal).empty()) {
      std::size_t end = k + 2;
      while (content(end) && end < k + 5) ++end;
      if (end > k + 2 && !tokens[end - 1].punct) {
        std::vector<std::string> phrase;
        for (std::size_t j = k + 2; j < end; ++j) phrase.push_back(key_of(j));
        out.numbered.emplace_back(std::move(phrase), leading_digits(ordinal));
      }
    }
    if (w == "the" && k + 2 < tokens.size() && tokens[k + 2].norm == "of" && numeric_key(ordinal) &&
        leading_digits(ordinal) != ordinal) {
      out.ordinal_of = ordinal;
    }
    if (w != "the" && w != "a" && w != "an" && w != "its" && w != "their") continue;
    // (a word and a number after an article: "the Year 1 class")
    if (content(k + 1) && k + 2 < tokens.size() && !tokens[k + 2].punct &&
        numeric_key(key_of(k + 2)) && leading_digits(key_of(k + 2)) == key_of(k + 2)) {
      out.numbered.emplace_back(std::vector<std::string>{key_of(k + 1)}, key_of(k + 2));
      // (and the nouns after the number: "the floor 3 service pantry")
      std::size_t last = k + 3;
      while (last < tokens.size() && last < k + 5 && !tokens[last].punct &&
             is_english_noun(key_of(last)) && !numeric_key(key_of(last))) {
        ++last;
      }
      if (last > k + 3 && is_english_noun(key_of(last - 1))) {
        description_words::numbered_inside in{key_of(k + 1), key_of(k + 2), {}};
        for (std::size_t j = k + 3; j < last; ++j) in.after.push_back(key_of(j));
        out.inside.push_back(std::move(in));
      }
    }
    // (what is said after a word of relation is another place: "next to the main hall", "at
    // the back of the auditorium")
    const std::string_view before = k > 0 ? std::string_view(tokens[k - 1].norm) : "";
    const bool related = before == "to" || before == "of" || before == "from" || before == "by" ||
                         before == "beside" || before == "behind" || before == "near" ||
                         before == "opposite" || before == "off" || before == "outside" ||
                         before == "past" || before == "across" || before == "above" ||
                         before == "below" || before == "under" || before == "between" ||
                         before == "towards" || before == "beyond" || before == "facing";
    std::size_t end = k + 1;
    // (whose place it is comes before it: "the monks' dining hall", "the abbey's reading room";
    // with its noun that is a name too, "the porter's lodge")
    std::size_t possessor = tokens.size();
    if (end + 1 < tokens.size() && (content(end + 1) || generic_adjective(key_of(end + 1))) &&
        (possessive(tokens[end].norm) ||
         (tokens[end].norm.ends_with('s') && tokens[end].end < text.size() &&
          text[tokens[end].end] == '\''))) {
      possessor = end++;
    }
    const std::size_t described_from = end;
    while (end < tokens.size() && !tokens[end].punct && generic_adjective(key_of(end))) ++end;
    // (and a second one joined to it: "the gym and sports hall")
    for (int joined = 0; joined < 2; ++joined) {
      const std::size_t first = end;
      // (a word of position may open it: "the back block", "the top paddock")
      if (end + 1 < tokens.size() && opening_modifier(tokens[end].norm) && content(end + 1) &&
          is_english_noun(key_of(end + 1))) {
        out.words.insert(tokens[end].norm);
        ++end;
      }
      // (a plural ends a noun phrase: "where the directors meet"; "reading" does not)
      while (content(end) && (end == first || tokens[end - 1].norm == tokens[end - 1].lemma ||
                              !tokens[end - 1].norm.ends_with('s'))) {
        ++end;
      }
      // (a word after its head noun that is none ends it: "the landing pad below the hut")
      while (end > first + 1 && !is_english_noun(key_of(end - 1)) &&
             is_english_word(key_of(end - 1)) && is_english_noun(key_of(end - 2))) {
        --end;
      }
      if (end == first || end - first > 3) break;
      const std::string head = key_of(end - 1);
      if (!is_english_noun(head) && is_english_word(head)) break;
      std::vector<std::string> phrase;
      for (std::size_t j = first; j < end; ++j) phrase.push_back(key_of(j));
      if (!related && phrase.size() >= 2) out.headed.push_back(phrase);
      if (joined == 0 && k >= 2 && k <= 5 && tokens[k - 1].norm == "," && first_punct == k - 1) {
        out.renamed = phrase;
        // (with the describing word it opens with: "Entrance 1, the main doors")
        if (first == described_from + 1 && phrase.size() == 1) {
          out.renamed.insert(out.renamed.begin(), key_of(described_from));
          out.phrases.push_back(out.renamed);
        }
      }
      if (joined == 0 && possessor < tokens.size() && phrase.size() <= 2 &&
          tokens[possessor].norm.ends_with("'s")) {
        std::vector<std::string> owned{tokens[possessor].norm};
        owned.insert(owned.end(), phrase.begin(), phrase.end());
        out.phrases.push_back(std::move(owned));
      }
      // (but what belongs to someone, in the plural, is a thing there: "the trams' underframes")
      const bool owned_things = possessor < tokens.size() && joined == 0 && phrase.size() == 1 &&
                                tokens[end - 1].norm != tokens[end - 1].lemma &&
                                tokens[end - 1].norm.ends_with('s');
      if (!owned_things) out.phrases.push_back(std::move(phrase));
      if (end + 1 >= tokens.size() || tokens[end].norm != "and" || !content(end + 1)) break;
      ++end;
    }
  }
  return out;
}

}  // namespace

std::string match_key(std::string_view lemma) {
  if (const auto it = ordinals().find(lemma); it != ordinals().end()) return std::string(it->second);
  for (const std::string_view suffix : {"st", "nd", "rd", "th"}) {
    if (lemma.size() > suffix.size() + 2 && lemma.ends_with(suffix)) {
      const auto it = fused_ordinals().find(lemma.substr(0, lemma.size() - suffix.size()));
      if (it != fused_ordinals().end()) return std::string(it->second);
    }
  }
  return std::string(lemma);
}

bool function_word(std::string_view key) {
  return function_words().contains(key) || generic_adjectives().contains(key);
}

bool generic_adjective(std::string_view key) { return generic_adjectives().contains(key); }

bool near_function_word(std::string_view key) {
  if (key.size() < 5) return false;
  const std::size_t cap = key.size() >= 8 ? 2 : 1;
  for (const auto* words : {&function_words(), &generic_adjectives()}) {
    for (const std::string_view w : *words) {
      if (w.size() >= 5 && edit_distance(key, w, cap) <= cap) return true;
    }
  }
  return false;
}

bool numeric_key(std::string_view key) {
  if (key.empty() || key[0] < '0' || key[0] > '9') return false;
  std::size_t i = 0;
  while (i < key.size() && key[i] >= '0' && key[i] <= '9') ++i;
  const std::string_view rest = key.substr(i);
  return rest.empty() || rest == "st" || rest == "nd" || rest == "rd" || rest == "th";
}

std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t cap) {
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  if ((n > m ? n - m : m - n) > cap) return cap + 1;
  // Three rolling rows of the optimal-string-alignment recurrence; words are short.
  std::vector<std::size_t> prev2(m + 1), prev(m + 1), cur(m + 1);
  for (std::size_t j = 0; j <= m; ++j) prev[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    cur[0] = i;
    std::size_t row_min = cur[0];
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      std::size_t v = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        v = std::min(v, prev2[j - 2] + 1);
      }
      cur[j] = v;
      row_min = std::min(row_min, v);
    }
    if (row_min > cap) return cap + 1;
    std::swap(prev2, prev);
    std::swap(prev, cur);
  }
  return std::min(prev[m], cap + 1);
}

result<phrase_pattern> compile_phrase(std::string_view phrase) {
  phrase_pattern out;
  bool seen_gap = false;
  std::vector<slot_words> current;
  std::size_t i = 0;
  while (i < phrase.size()) {
    while (i < phrase.size() && (phrase[i] == ' ' || phrase[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < phrase.size() && phrase[j] != ' ' && phrase[j] != '\t') ++j;
    if (j == i) break;
    const std::string_view chunk = phrase.substr(i, j - i);
    i = j;
    if (chunk.starts_with("...")) {
      const std::string_view digits = chunk.substr(3);
      if (!digits.empty()) {
        std::size_t w = 0;
        for (const char c : digits) {
          if (c < '0' || c > '9' || w > max_context_window) {
            return fail(errc::invalid_input, "'" + std::string(chunk) +
                                                 "': a window is '...' followed by a number of words");
          }
          w = w * 10 + static_cast<std::size_t>(c - '0');
        }
        if (w == 0 || w > max_context_window) {
          return fail(errc::invalid_input, "'" + std::string(chunk) + "': the window must be 1 to " +
                                               std::to_string(max_context_window) + " words");
        }
        out.window = w;
      }
      if (seen_gap) return fail(errc::invalid_input, "a phrase may contain only one '...'");
      if (current.empty()) return fail(errc::invalid_input, "'...' needs words before it");
      seen_gap = true;
      out.context = std::move(current);
      current.clear();
      continue;
    }
    if (chunk.find('|') != std::string_view::npos) {
      slot_words alternatives;
      std::size_t start = 0;
      while (start <= chunk.size()) {
        std::size_t bar = chunk.find('|', start);
        if (bar == std::string_view::npos) bar = chunk.size();
        const auto keys = word_keys(chunk.substr(start, bar - start));
        if (keys.size() != 1) {
          return fail(errc::invalid_input, "each alternative in '" + std::string(chunk) +
                                               "' must be exactly one word");
        }
        alternatives.push_back(keys.front());
        start = bar + 1;
      }
      current.push_back(std::move(alternatives));
      continue;
    }
    auto keys = word_keys(chunk);
    // The written form is a key too when its lemma differs ("living" of "living room", whose
    // lemma is "live"), so that a slip in it ("livng") is still near a key.
    std::string surface;
    for (const char c : chunk) surface += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    // ("living_room" is two words, each with its written form)
    std::vector<std::string> parts;
    if (keys.size() == 1) {
      if (lower_word(surface)) parts.push_back(surface);
    } else {
      for (std::string_view part : split(surface, '_')) parts.emplace_back(part);
    }
    for (std::size_t k = 0; k < keys.size(); ++k) {
      slot_words slot{keys[k]};
      // (only for verb forms: "rooms" and "one" read as "room" and "1" anyway)
      if (parts.size() == keys.size() && parts[k] != keys[k] && lower_word(parts[k]) &&
          (parts[k].ends_with("ing") || parts[k].ends_with("ed"))) {
        slot.push_back(parts[k]);
      }
      current.push_back(std::move(slot));
    }
  }
  if (current.empty()) {
    return fail(errc::invalid_input,
                seen_gap ? "'...' needs words after it" : "the phrase has no words");
  }
  out.body = std::move(current);
  return out;
}

std::uint32_t lexicon::id(const std::string& key) {
  const auto [it, inserted] = key_ids.emplace(key, static_cast<std::uint32_t>(keys.size()));
  if (inserted) keys.push_back(key);
  return it->second;
}

const std::uint32_t* lexicon::find(std::string_view key) const {
  const auto it = key_ids.find(std::string(key));
  return it == key_ids.end() ? nullptr : &it->second;
}

lexicon::lexicon(const domain& d) {
  // Plain (context-free) phrases per proposition, to find the distinctive words.
  std::vector<std::set<std::string>> plain_words(d.propositions.size());
  std::vector<std::set<std::string>> single_words(d.propositions.size());
  // (the names themselves, not the phrases listed)
  std::vector<std::vector<std::vector<slot_words>>> name_phrases(d.propositions.size());
  std::vector<std::vector<std::vector<slot_words>>> plain_phrases(d.propositions.size());
  std::vector<std::unordered_map<std::string, std::string>> written_as(d.propositions.size());
  auto add = [&](std::uint32_t prop, const phrase_pattern& p, std::string phrase, bool derived) {
    entry e;
    e.proposition = prop;
    e.phrase = std::move(phrase);
    e.window = p.window;
    e.derived = derived;
    for (const auto& s : p.context) {
      std::vector<std::uint32_t> ids;
      for (const auto& k : s) ids.push_back(id(k));
      e.context.push_back(std::move(ids));
    }
    for (const auto& s : p.body) {
      std::vector<std::uint32_t> ids;
      for (const auto& k : s) ids.push_back(id(k));
      e.body.push_back(std::move(ids));
    }
    entries.push_back(std::move(e));
  };
  for (std::uint32_t pi = 0; pi < d.propositions.size(); ++pi) {
    const proposition& prop = d.propositions[pi];
    propositions.push_back(prop.name);
    implied.push_back(prop.implied);
    std::vector<std::uint32_t> needed;
    for (const auto& w : prop.implied_by) {
      for (const auto& k : word_keys(w)) needed.push_back(id(k));
    }
    implied_by.push_back(std::move(needed));
    // A one-letter name ("B") is how formulas write it, not how instructions say it.
    std::vector<std::string> phrases;
    if (prop.name.size() > 1) {
      phrases.push_back(prop.name);
      if (const std::string split = split_name(prop.name); split != prop.name) phrases.push_back(split);
    }
    const std::size_t names = phrases.size();
    phrases.insert(phrases.end(), prop.phrases.begin(), prop.phrases.end());
    for (std::size_t t = 0; t < phrases.size(); ++t) {
      const std::string& text = phrases[t];
      auto compiled = compile_phrase(text);
      if (!compiled) continue;  // parse_domain rejects these; an in-memory domain skips them
      if (compiled->context.empty()) {
        for (const auto& s : compiled->body) {
          for (const auto& k : s) plain_words[pi].insert(k);
        }
        if (t < names) name_phrases[pi].push_back(compiled->body);
        // (and the plurals as written, by their keys: "toilets" of "portable toilets"; not
        // "cooking" of "cooking area", which is as often a verb)
        std::string spaced = text;
        std::replace(spaced.begin(), spaced.end(), '_', ' ');
        for (const token& t : tokenize(spaced)) {
          // (and a word in -ing as written: "loading" of "loading bay" is not "load")
          if (!t.punct && (t.norm.ends_with('s') || t.norm.ends_with("ing")) &&
              t.norm != match_key(t.lemma)) {
            written_as[pi][match_key(t.lemma)] = t.norm;
          }
        }
        if (compiled->body.size() == 1 && compiled->body[0].size() == 1) {
          single_words[pi].insert(compiled->body[0][0]);
        }
      }
      add(pi, *compiled, text, false);
      if (compiled->context.empty()) plain_phrases[pi].push_back(compiled->body);
    }
  }
  // The words two phrases of one proposition begin with name it too ("check in" of "check in
  // hall" and "check in counter"), and so does a name of three words or more without its head
  // noun ("first aid" of "first aid tent", "St Mary's" of "St Mary's Church"), unless another
  // proposition has a phrase beginning so.
  std::set<std::pair<std::uint32_t, std::vector<slot_words>>> prefixes;
  auto add_prefix = [&](std::uint32_t pi, std::vector<slot_words> head) {
    for (std::uint32_t qi = 0; qi < plain_phrases.size(); ++qi) {
      if (qi == pi) continue;
      for (const auto& q : plain_phrases[qi]) {
        if (q.size() >= head.size() && std::equal(head.begin(), head.end(), q.begin())) return;
      }
    }
    if (!prefixes.emplace(pi, head).second) return;
    phrase_pattern derived;
    std::string text;
    for (const auto& slot : head) text += (text.empty() ? "" : " ") + slot.front();
    derived.body = std::move(head);
    add(pi, derived, text, true);
  };
  for (std::uint32_t pi = 0; pi < plain_phrases.size(); ++pi) {
    const auto& ps = plain_phrases[pi];
    for (std::size_t a = 0; a < ps.size(); ++a) {
      if (ps[a].size() >= 3) add_prefix(pi, {ps[a].begin(), ps[a].end() - 1});
      for (std::size_t b = a + 1; b < ps.size(); ++b) {
        std::size_t common = 0;
        while (common < ps[a].size() && common < ps[b].size() && ps[a][common] == ps[b][common]) {
          ++common;
        }
        if (common < 2 || common == ps[a].size() || common == ps[b].size()) continue;
        add_prefix(pi, {ps[a].begin(), ps[a].begin() + static_cast<long>(common)});
      }
    }
  }
  for (const auto& prop : d.propositions) {
    std::vector<std::uint32_t> targets;
    for (const auto& name : prop.implies) {
      for (std::uint32_t k = 0; k < d.propositions.size(); ++k) {
        if (d.propositions[k].name == name) targets.push_back(k);
      }
    }
    implies.push_back(std::move(targets));
  }
  for (const auto& text : d.ignore) {
    if (auto compiled = compile_phrase(text); compiled) add(ignored, *compiled, text, false);
  }
  // A word of a longer phrase that no other proposition uses names its proposition alone
  // ("blue" for blue_room), unless it is a function word or a number ("1" of "landmark 1").
  std::unordered_map<std::string, std::vector<std::uint32_t>> word_users;
  for (std::uint32_t pi = 0; pi < plain_words.size(); ++pi) {
    for (const auto& w : plain_words[pi]) word_users[w].push_back(pi);
  }
  // (and so does the head noun of one proposition's name that the others use only in the
  // phrases they list, and not in their descriptions: "the shop" is the visitor shop, not the
  // cooperage, "the cooper's shop"; but "station" is not the packing station's alone where the
  // battery swap is "the battery swap station where ...")
  // (each description read once, here and for what it says of its place below)
  std::vector<description_words> descriptions(d.propositions.size());
  for (std::uint32_t pi = 0; pi < d.propositions.size(); ++pi) {
    descriptions[pi] = read_description(d.propositions[pi].description);
  }
  // (how many descriptions use each word)
  std::unordered_map<std::string, std::size_t> descriptions_using;
  for (const description_words& dw : descriptions) {
    for (const std::string& w : dw.words) ++descriptions_using[w];
  }
  auto in_name = [&](const std::string& w, std::uint32_t pi, bool head_only) {
    return std::any_of(name_phrases[pi].begin(), name_phrases[pi].end(), [&](const auto& body) {
      return std::any_of(head_only ? body.end() - 1 : body.begin(), body.end(),
                         [&](const slot_words& slot) {
                           return std::find(slot.begin(), slot.end(), w) != slot.end();
                         });
    });
  };
  // (and so does one the others' names have only before their head, where no description
  // makes it a head: "the stage" is the main stage, not the stage door)
  auto heads_a_phrase = [&](const std::string& w, std::uint32_t q) {
    return std::any_of(descriptions[q].phrases.begin(), descriptions[q].phrases.end(),
                       [&](const std::vector<std::string>& p) { return p.back() == w; });
  };
  // (not a word of the domain's own name, which is the whole place: "the market" in a
  // markethall beside its fish market and market office)
  std::set<std::string> domain_words;
  for (const std::string& w : word_keys(d.name)) {
    domain_words.insert(w);
    if (const std::size_t k = noun_split(w, 3); k != 0) {
      domain_words.insert(w.substr(0, k));
      domain_words.insert(w.substr(k));
    }
  }
  auto sole_name_head = [&](const std::string& w, std::uint32_t pi) {
    if (!in_name(w, pi, true)) return false;
    const std::vector<std::uint32_t>& users = word_users[w];
    return std::none_of(users.begin(), users.end(), [&](std::uint32_t q) {
      if (q == pi) return false;
      if (in_name(w, q, false)) {
        return in_name(w, q, true) || heads_a_phrase(w, q) || domain_words.contains(w);
      }
      return descriptions[q].words.contains(w);
    });
  };
  // (and so does the head noun of the one name whose other words are only the setting's:
  // "the office" is the school office in a primary school, beside the head teacher's office)
  std::set<std::string> setting;  // the domain's name, and where it is ("in a primary school")
  for (const std::string& w : word_keys(d.name)) setting.insert(w);
  {
    const std::vector<token> tokens = tokenize(d.description);
    for (std::size_t k = 0; k + 2 < tokens.size(); ++k) {
      const std::string_view w = tokens[k].norm, article = tokens[k + 1].norm;
      if ((w != "in" && w != "at" && w != "on") ||
          (article != "a" && article != "an" && article != "the")) {
        continue;
      }
      std::size_t end = k + 2;
      while (end < tokens.size() && end < k + 5 && !tokens[end].punct &&
             !function_word(match_key(tokens[end].lemma))) {
        ++end;
      }
      if (end > k + 2) setting.insert(match_key(tokens[end - 1].lemma));
    }
  }
  auto named_in_setting = [&](const std::string& w, std::uint32_t pi) {
    return std::any_of(name_phrases[pi].begin(), name_phrases[pi].end(), [&](const auto& body) {
      return body.size() >= 2 &&
             std::find(body.back().begin(), body.back().end(), w) != body.back().end() &&
             std::all_of(body.begin(), body.end() - 1,
                         [&](const slot_words& slot) { return setting.contains(slot.front()); });
    });
  };
  auto setting_head = [&](const std::string& w, std::uint32_t pi) {
    if (!named_in_setting(w, pi)) return false;
    const std::vector<std::uint32_t>& users = word_users[w];
    return std::none_of(users.begin(), users.end(),
                        [&](std::uint32_t q) { return q != pi && named_in_setting(w, q); });
  };
  for (std::uint32_t pi = 0; pi < plain_words.size(); ++pi) {
    for (const auto& w : plain_words[pi]) {
      if ((word_users[w].size() != 1 && !sole_name_head(w, pi) && !setting_head(w, pi)) ||
          single_words[pi].contains(w))
        continue;
      // (a room number of three digits or more does: "bring it to 310")
      const bool long_number = numeric_key(w) && w.size() >= 3 && w.back() >= '0' && w.back() <= '9';
      // (and so does a code of digits and letters: "2b" of "apartment 2b", "b7" of "gate b7")
      const bool code =
          std::any_of(w.begin(), w.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
          std::any_of(w.begin(), w.end(), [](char c) { return c >= 'a' && c <= 'z'; }) &&
          !numeric_key(w);
      // (two letters that are no everyday word are initials, a place where one goes or in
      // capitals: "HQ" of "hq building", "to the qm's")
      const bool initials = w.size() == 2 && lower_word(w) && !common_two_letter_word(w);
      // (a word whose lemma is a function word but not as the name writes it is that word as
      // written: "returns" of "returns room", "sorting" of "sorting room")
      const auto as_written = written_as[pi].find(w);
      const bool written_only = function_word(w) && as_written != written_as[pi].end() &&
                                !function_word(as_written->second) && is_english_noun(w);
      if ((function_word(w) && !written_only) || (numeric_key(w) && !long_number) ||
          (w.size() < 3 && !code && !initials)) {
        continue;
      }
      const bool ends_one =
          std::any_of(plain_phrases[pi].begin(), plain_phrases[pi].end(), [&](const auto& phrase) {
            return std::find(phrase.back().begin(), phrase.back().end(), w) != phrase.back().end();
          });
      // (a name's describing word that three other places' descriptions use names where they
      // all are, not this one: "the hut" of the hut terrace, at a refuge whose rooms are all
      // "of the hut")
      if (!ends_one) {
        const auto it = descriptions_using.find(w);
        const std::size_t elsewhere =
            it == descriptions_using.end() ? 0 : it->second - descriptions[pi].words.contains(w);
        if (elsewhere >= 3) continue;
      }
      phrase_pattern p;
      p.body.push_back(slot_words{w});
      add(pi, p, w, true);
      entries.back().located = initials;
      entries.back().written_only = written_only;
      entries.back().lone_word = ends_one ? entry::lone::head : entry::lone::modifier;
      if (const auto it = written_as[pi].find(w); it != written_as[pi].end()) {
        entries.back().written = it->second;
      }
    }
  }
  // What WordNet adds: the other words for a place ("falls" for "waterfall"), and the first
  // noun of a compound name after an article ("the camp" for "campsite"; the grounder wants no
  // noun after it: "the water tower" is not the waterfall); and other ways to say a name: its
  // initials ("qc" for quality control), its words run together ("paintshop"), a long word
  // clipped ("med bay", "info desk"), a room number spoken ("three ten", "two oh four"), a
  // numbered name with an ordinal ("the third table"). Each only where no other proposition
  // claims it, and not of words all used by other names ("dressing room" is the changing rooms
  // beside a control room, "room" alone is no one's).
  auto others_use = [&](const std::string& w, std::uint32_t pi) {
    const auto it = word_users.find(w);
    return it != word_users.end() &&
           std::any_of(it->second.begin(), it->second.end(), [&](std::uint32_t q) { return q != pi; });
  };
  claims synonyms(d.propositions.size()), spoken(d.propositions.size());
  std::set<std::string> two_letters;    // initials of two letters
  std::set<std::string> capital_first;  // said with a capital letter first ("A bay")
  std::vector<std::vector<std::string>> parts_of(d.propositions.size());
  std::vector<std::vector<std::string>> tails_of(d.propositions.size());
  for (std::uint32_t pi = 0; pi < plain_phrases.size(); ++pi) {
    std::set<std::string> names, written;
    for (const auto& phrase : plain_phrases[pi]) {
      std::string lemma, as_written;
      for (const auto& slot : phrase) {
        lemma += (lemma.empty() ? "" : "_") + slot.front();
        as_written += (as_written.empty() ? "" : "_") + slot.back();
      }
      names.insert(lemma);
      written.insert(as_written);
    }
    // (the everyday words by the name as written: "charging station", whose lemma is "charge")
    for (const std::string& name : written) {
      for (const std::string& syn : everyday_synonyms(name)) {
        if (!names.contains(syn) && !written.contains(syn)) synonyms.claim(pi, syn);
      }
    }
    for (const std::string& lemma : names) {
      for (const auto& words :
           {place_synonyms(lemma),
            written.contains(lemma) ? std::vector<std::string>{} : everyday_synonyms(lemma)}) {
        for (const std::string& syn : words) {
          if (!names.contains(syn)) synonyms.claim(pi, syn);
        }
      }
      if (lemma.find('_') != std::string::npos || lemma.size() < 7) continue;
      // (its last noun even where WordNet lacks the compound: "the yard" of a switchyard)
      const bool listed = is_english_noun(lemma);
      if (const std::size_t k = noun_split(lemma, 4); k != 0) {
        const std::string head = lemma.substr(0, k);
        if (listed && !function_word(head)) parts_of[pi].push_back(head);
        tails_of[pi].push_back(lemma.substr(k));
      }
    }
    for (const auto& phrase : plain_phrases[pi]) {
      // The head noun of a longer name has WordNet's other words too when only this
      // proposition uses it ("lift" for the service elevator).
      const std::string& head = phrase.back().front();
      if (phrase.size() >= 2 && !others_use(head, pi) && !function_word(head) && !numeric_key(head)) {
        // (WordNet's one-word synonyms only; the everyday words as they are: "front door"
        // for "main entrance")
        for (const std::string& syn : place_synonyms(head)) {
          if (syn.find('_') == std::string::npos) synonyms.claim(pi, syn);
        }
        for (const std::string& syn : everyday_synonyms(head)) synonyms.claim(pi, syn);
      }
      std::string initials, fused;
      bool words_only = phrase.size() >= 2;
      for (const auto& slot : phrase) {
        const std::string& w = slot.back();  // the written form when it differs from the lemma
        words_only = words_only && lower_word(w);
        if (!w.empty()) initials += w[0];
        fused += w;
      }
      // (a name of one word that is two nouns, said apart: "pit head" for the pithead)
      if (phrase.size() == 1 && lower_word(phrase[0].back())) {
        const std::string& w = phrase[0].back();
        if (const std::size_t k = noun_split(w, 3); k != 0 && w.size() - k >= 3) {
          spoken.claim(pi, w.substr(0, k) + " " + w.substr(k));
        }
      }
      // (a name of one long word clipped to a short form that is no word: "the pav" for the
      // pavilion)
      if (phrase.size() == 1 && lower_word(phrase[0].back()) && phrase[0].back().size() >= 7) {
        for (std::size_t len = 3; len <= 4; ++len) {
          const std::string clipped = phrase[0].back().substr(0, len);
          if (!is_english_word(clipped) && !function_word(clipped) &&
              !common_two_letter_word(clipped))
            spoken.claim(pi, clipped);
        }
      }
      // ("p2" for "platform 2", "b7" for "berth 7")
      if (phrase.size() == 2 && lower_word(phrase[0].back()) && numeric_key(phrase[1].front()) &&
          phrase[1].front().back() >= '0' && phrase[1].front().back() <= '9') {
        spoken.claim(pi, phrase[0].back().substr(0, 1) + phrase[1].front());
      }
      // (a numbered name clips too: "class 2" for "classroom 2")
      const bool numbered = phrase.size() >= 2 && numeric_key(phrase.back().front()) &&
                            std::all_of(phrase.begin(), phrase.end() - 1,
                                        [](const slot_words& sl) { return lower_word(sl.back()); });
      // (two letters WordNet lists are mostly abbreviations themselves: "sr" for stage right)
      if (words_only && !function_word(initials) &&
          (!is_english_word(initials) ||
           (initials.size() == 2 && !common_two_letter_word(initials)))) {
        spoken.claim(pi, initials);
        if (initials.size() == 2) two_letters.insert(initials);
      }
      if (words_only && phrase.size() == 2) spoken.claim(pi, fused);
      if (numbered && phrase.size() >= 3) {
        // ("dr1" and "dr 1" for "dressing room 1"; "tank 1" for "settling tank 1")
        const std::string& number = phrase.back().front();
        const std::string letters = initials.substr(0, initials.size() - 1);
        spoken.claim(pi, letters + number);
        spoken.claim(pi, letters + " " + number);
        spoken.claim(pi, phrase[phrase.size() - 2].back() + " " + number);
        spoken.claim(pi, phrase[0].back() + " " + number);  // "consult 1" for "consult room 1"
        // ("the second block" for "stable block 2"; after an article, as "first" opens a
        // list too: "first tank two, then …")
        const std::string ordinal = ordinal_form({phrase[phrase.size() - 2], phrase.back()});
        if (!ordinal.empty()) spoken.claim(pi, std::string(after_article) + ordinal);
      }
      // (a place named for a person's office or room, by the possessive: "the head's office"
      // for the head teacher office)
      if (phrase.size() == 3 && lower_word(phrase[0].back()) && names_a_being(phrase[1].front()) &&
          !function_word(phrase[2].front())) {
        spoken.claim(pi, phrase[0].back() + "'s " + phrase[2].back());
      }
      // (the device named for what is done there, after "the": "the charger" for the
      // charging bay; not one who does it, "the loader")
      if (phrase.size() == 2 && lower_word(phrase[0].back()) && phrase[0].back().ends_with("ing")) {
        const std::string& done = phrase[0].front();
        const std::string device = done.ends_with('e') ? done + "r" : done + "er";
        if (device != phrase[0].back() && is_english_noun(device) && !names_a_being(device) &&
            !may_name_a_person(device) && !others_use(device, pi)) {
          spoken.claim(pi, std::string(after_the_or_yours) + device);
        }
      }
      // (the number before the head noun, as in "2 Block", "number 3 warehouse")
      if (numbered && lower_word(phrase[phrase.size() - 2].back()) &&
          !function_word(phrase[phrase.size() - 2].front())) {
        const std::string& number = phrase.back().front();
        if (!number.empty() && number.back() >= '0' && number.back() <= '9') {
          spoken.claim(pi, number + " " + phrase[phrase.size() - 2].back());
          spoken.claim(pi, "number " + number + " " + phrase[phrase.size() - 2].back());
        }
      }
      // (a word written as one that is a letter and a noun, said apart: "x ray room", "x ray"
      // for "xray room" — "x-ray" is two tokens)
      for (std::size_t k = 0; k < phrase.size(); ++k) {
        const std::string& w = phrase[k].back();
        if (w.size() < 4 || !lower_word(w) || !is_english_noun(w.substr(1)) || is_english_word(w))
          continue;
        std::string apart;
        for (std::size_t j = 0; j < phrase.size(); ++j) {
          apart += (j == 0 ? "" : " ") +
                   (j == k ? w.substr(0, 1) + " " + w.substr(1) : phrase[j].back());
        }
        spoken.claim(pi, apart);
        if (phrase.size() == 2 && k == 0) spoken.claim(pi, w.substr(0, 1) + " " + w.substr(1));
      }
      if (numbered && phrase.size() == 2) {
        // (a numbered compound by its parts: "clean room 1", "cr1", "cr 1" for "cleanroom 1")
        const std::string& w = phrase[0].back();
        const std::string& number = phrase[1].front();
        if (const std::size_t k = noun_split(w, 3); k != 0) {
          const std::string letters = {w[0], w[k]};
          spoken.claim(pi, w.substr(0, k) + " " + w.substr(k) + " " + number);
          spoken.claim(pi, letters + number);
          spoken.claim(pi, letters + " " + number);
        }
      }
      // (a lettered name with its letter first, in capitals: "C bay", "A bay" for "bay a"; a
      // longer one by its head noun, too: "block B", "B block" for "stable block b")
      const std::string& last = phrase.back().front();
      if (phrase.size() >= 2 && last.size() == 1 && last[0] >= 'a' && last[0] <= 'z' &&
          std::all_of(phrase.begin(), phrase.end() - 1,
                      [](const slot_words& sl) { return lower_word(sl.back()); })) {
        const std::string& head = phrase[phrase.size() - 2].back();
        if (phrase.size() > 2) spoken.claim(pi, head + " " + last);
        const std::string letter_first = last + " " + head;
        spoken.claim(pi, letter_first);
        // ("a" and "i" are words too: "go to a bay" is any bay)
        if (last == "a" || last == "i") capital_first.insert(letter_first);
      }
      // (a name that opens with an ordinal, by its number: "stage 2" for "second stage")
      if (phrase.size() >= 2 && numeric_key(phrase[0].front()) && phrase[0].front().size() > 1 &&
          !(phrase[0].front().back() >= '0' && phrase[0].front().back() <= '9')) {
        const std::string digits = leading_digits(phrase[0].front());
        std::string rest;
        for (std::size_t k = 1; k < phrase.size(); ++k) rest += phrase[k].back() + " ";
        if (!digits.empty()) spoken.claim(pi, rest + digits);
      }
      if (words_only || numbered) {
        // A long word of the name clipped to its first three to five letters, the rest as
        // written: "med bay" and "medbay" for "medical bay", "info desk".
        for (std::size_t k = 0; k < phrase.size(); ++k) {
          const std::string& w = phrase[k].back();
          if (!lower_word(w)) continue;
          for (std::size_t len = 3; len <= 5 && len + 2 <= w.size() && w.size() >= 6; ++len) {
            const std::string clipped = w.substr(0, len);
            if (function_word(clipped)) continue;
            std::string spaced;
            for (std::size_t j = 0; j < phrase.size(); ++j) {
              spaced += (j == 0 ? "" : " ") + (j == k ? clipped : phrase[j].back());
            }
            spoken.claim(pi, spaced);
            if (phrase.size() == 2 && words_only) {
              spoken.claim(pi, k == 0 ? clipped + phrase[1].back() : phrase[0].back() + clipped);
            }
          }
        }
      }
      for (const auto& slot : phrase) {
        for (std::string& form : spoken_numbers(slot.front())) spoken.claim(pi, std::move(form));
      }
      // A name that ends in where it is, a numbered place, says so before or after: "deck 7
      // cabins" and "cabins on deck 7" for "cabins deck 7".
      if (numbered && phrase.size() >= 3) {
        const std::string locator = phrase[phrase.size() - 2].back() + " " + phrase.back().front();
        std::string what;
        for (std::size_t k = 0; k + 2 < phrase.size(); ++k)
          what += (what.empty() ? "" : " ") + phrase[k].back();
        spoken.claim(pi, locator + " " + what);
        spoken.claim(pi, what + " on|at|in|of " + locator);
      }
      if (std::string ordinal = ordinal_form(phrase); !ordinal.empty()) {
        // (and the ordinal alone after an article, unless another name says it: "head over to
        // the 3rd" on a course of numbered holes, but not in a building whose floors are
        // "first floor", "second floor")
        const std::string alone = ordinal.substr(0, ordinal.find(' '));
        if (!others_use(alone, pi)) spoken.claim(pi, std::string(after_article) + alone);
        spoken.claim(pi, std::move(ordinal));
      }
    }
  }
  // A numbered or lettered family says its members alike: with "classroom 1", "classroom 2"
  // and "room 2" for the second, "room 1" is the first; with "pontoon a", "pontoon b" and "a
  // pontoon" for the first, "b pontoon" is the second. A family is the propositions with a
  // phrase that differs only in its number or letter (its first or last word); every way one
  // member is said with its own is said of the others with theirs. (Grouped by the shared
  // words, so a family of hundreds is no square.)
  struct marked {
    std::string id;   // "1", "b"
    std::string way;  // the phrase with '#' for the id: "room #", "# pontoon"
  };
  auto marked_of = [](const std::vector<slot_words>& p) -> marked {
    if (p.size() < 2) return {};
    auto is_id = [](const std::string& w) {
      return numeric_key(w) || (w.size() == 1 && w[0] >= 'a' && w[0] <= 'z');
    };
    const bool last = is_id(p.back().front());
    if (!last && !is_id(p.front().front())) return {};
    marked m;
    const std::size_t at = last ? p.size() - 1 : 0;
    m.id = p[at].front();
    for (std::size_t k = 0; k < p.size(); ++k) {
      m.way += (k == 0 ? "" : " ") + (k == at ? std::string("#") : p[k].back());
    }
    return m;
  };
  auto said_with = [](const std::string& way, const std::string& id) {
    const std::size_t at = way.find('#');
    return way.substr(0, at) + id + way.substr(at + 1);
  };
  struct member {
    std::uint32_t proposition;
    std::string id;
  };
  std::map<std::string, std::vector<member>> families;  // by the way of saying them
  for (std::uint32_t pi = 0; pi < plain_phrases.size(); ++pi) {
    for (const auto& p : plain_phrases[pi]) {
      if (marked m = marked_of(p); !m.id.empty()) families[m.way].push_back({pi, std::move(m.id)});
    }
  }
  for (const auto& [way_of_family, members] : families) {
    // (a family is of numbers or of letters, not one number and a word "a")
    if (members.size() < 2) continue;
    // the other ways the members are said with their ids ("room #" beside "classroom #")
    std::set<std::string> ways;
    for (const member& mb : members) {
      for (const auto& p : plain_phrases[mb.proposition]) {
        const marked m = marked_of(p);
        if (m.id == mb.id && m.way != way_of_family) ways.insert(m.way);
      }
    }
    for (const member& mb : members) {
      for (const std::string& way : ways) spoken.claim(mb.proposition, said_with(way, mb.id));
    }
  }
  for (std::uint32_t pi = 0; pi < spoken.of.size(); ++pi) {
    for (const std::string& text : spoken.of[pi]) {
      if (!spoken.sole(text)) continue;
      if (auto compiled = compile_phrase(text); compiled) {
        add(pi, *compiled, text, true);
        // (two letters are a place only where one goes, or in capitals: "to sl", "SR")
        entries.back().located = two_letters.contains(text);
        entries.back().capital = capital_first.contains(text);
      }
    }
  }
  // (a word of another compound name is that place, not this one's synonym: "the slip" is
  // the slipway, though WordNet has "slip" for a berth)
  std::unordered_map<std::string, std::size_t> tail_count;  // how many propositions end so
  for (const auto& tails : tails_of) {
    for (const std::string& t : std::set<std::string>(tails.begin(), tails.end())) ++tail_count[t];
  }
  auto part_of_another = [&](const std::string& w, std::uint32_t pi) {
    for (std::uint32_t qi = 0; qi < parts_of.size(); ++qi) {
      if (qi != pi &&
          std::find(parts_of[qi].begin(), parts_of[qi].end(), w) != parts_of[qi].end()) {
        return true;
      }
    }
    return false;
  };
  // Whether a phrase (match keys) is another place's name or has one inside; the names by
  // their first word, so that a domain of hundreds is no square.
  std::unordered_map<std::string,
                     std::vector<std::pair<std::uint32_t, const std::vector<slot_words>*>>>
      names_by_first;
  for (std::uint32_t qi = 0; qi < plain_phrases.size(); ++qi) {
    for (const auto& name : plain_phrases[qi]) {
      if (!name.empty()) names_by_first[name[0].front()].emplace_back(qi, &name);
    }
  }
  auto someones_name = [&](const std::vector<std::string>& phrase, std::uint32_t pi) {
    for (std::size_t at = 0; at < phrase.size(); ++at) {
      const auto it = names_by_first.find(phrase[at]);
      if (it == names_by_first.end()) continue;
      for (const auto& [qi, name] : it->second) {
        if (qi == pi || at + name->size() > phrase.size()) continue;
        bool all = true;
        for (std::size_t j = 1; j < name->size() && all; ++j)
          all = (*name)[j].front() == phrase[at + j];
        if (all) return true;
      }
    }
    return false;
  };
  for (std::uint32_t pi = 0; pi < synonyms.of.size(); ++pi) {
    for (const std::string& syn : synonyms.of[pi]) {
      // (nor another place's one-word name: "mooring" of a fuel berth beside the moorings)
      if (part_of_another(syn, pi) || someones_name({syn}, pi)) continue;
      std::string text = syn;
      std::replace(text.begin(), text.end(), '_', ' ');
      std::replace(text.begin(), text.end(), '-', ' ');  // WordNet's "merry-go-round"
      const auto words = word_keys(text);
      if (!synonyms.sole(syn) || words.empty() ||
          (words.size() == 1 && (function_word(words[0]) || single_words[pi].contains(words[0]))) ||
          std::all_of(words.begin(), words.end(),
                      [&](const std::string& w) { return others_use(w, pi); })) {
        continue;
      }
      // (a word that is also a verb names the place after an article or a preposition: "the
      // falls", "via lift", not "it falls")
      const bool verb = words.size() == 1 && is_english_verb(words[0]);
      if (auto compiled = compile_phrase(verb ? std::string(after_article_or_preposition) + text : text);
          compiled) {
        add(pi, *compiled, text, true);
      }
    }
    for (const std::string& head : parts_of[pi]) {
      if (others_use(head, pi) || part_of_another(head, pi)) continue;
      if (const auto it = synonyms.users.find(head);
          it != synonyms.users.end() &&
          std::find(it->second.begin(), it->second.end(), pi) != it->second.end()) {
        continue;
      }
      if (auto compiled = compile_phrase(std::string(after_article) + head); compiled) {
        add(pi, *compiled, head, true);
      }
    }
    // (and its last noun the same way, when a place: "the yard" for the boatyard; not "the
    // way" of a slipway)
    for (const std::string& tail : tails_of[pi]) {
      if (tail.size() < 4 || function_word(tail) || names_a_being(tail) || others_use(tail, pi) ||
          synonyms.users.contains(tail) || tail_count[tail] > 1) {
        continue;
      }
      if (auto compiled = compile_phrase(std::string(after_article) + tail); compiled) {
        add(pi, *compiled, tail, true);
      }
    }
  }
  // What a proposition's description says of its place, when it names the place ("The tool
  // shed where ...", "Glasshouse 1, the tropical glasshouse with the palms and orchids"), in
  // its own words where no other description or name uses them: its other noun phrases
  // ("tropical glasshouse", "reception desk", initials "ccr" of "central control room"), a
  // noun of it where one goes ("fill up at the tap", "down at the touchline"), a word of it
  // before the name's head noun ("palm house", "medical room", "cctv room"), and a place noun
  // of it after the name's modifier ("away end").
  {
    std::vector<description_words> said(d.propositions.size());
    std::unordered_map<std::string, std::vector<std::uint32_t>> said_by;
    std::set<std::string> everywhere;  // the domain's own words ("stadium", "ship")
    for (const std::string& w : read_description(d.description).words) everywhere.insert(w);
    for (const std::string& w : word_keys(d.name)) everywhere.insert(w);
    for (std::uint32_t pi = 0; pi < d.propositions.size(); ++pi) {
      description_words dw = std::move(descriptions[pi]);
      const bool names_it = std::any_of(
          dw.words.begin(), dw.words.end(),
          [&](const std::string& w) { return plain_words[pi].contains(w) && !numeric_key(w); });
      if (!names_it) continue;
      for (const std::string& w : dw.words) said_by[w].push_back(pi);
      said[pi] = std::move(dw);
    }
    auto own_word = [&](const std::string& w, std::uint32_t pi) {
      if (plain_words[pi].contains(w)) return true;
      const auto it = said_by.find(w);
      return it != said_by.end() && it->second.size() == 1 && !others_use(w, pi) &&
             !everywhere.contains(w);
    };
    claims described(d.propositions.size()), where_one_goes(d.propositions.size());
    for (std::uint32_t pi = 0; pi < said.size(); ++pi) {
      for (std::vector<std::string> phrase : said[pi].phrases) {
        // (the noun phrase that renames it after a comma is its name, whatever its words:
        // "The laundrette, the laundry room with …" where laundry is carried everywhere)
        if (phrase.size() >= 2 && phrase == said[pi].renamed && !someones_name(phrase, pi)) {
          described.claim(pi, spaced(phrase));
          // (and its describing word with the name's head noun: "the main entrance" of
          // "Entrance 1, the main doors")
          if (phrase.size() == 2) {
            for (const auto& name : plain_phrases[pi]) {
              const bool numbered = name.size() >= 2 && numeric_key(name.back().front());
              if (name.size() != (numbered ? 2 : 1)) continue;
              described.claim(pi, phrase[0] + " " + name[0].front());
            }
          }
        }
        // (the domain's own words name no one place: "the marina shop" is "the shop")
        if (phrase.size() >= 2) {
          std::erase_if(phrase, [&](const std::string& w) {
            return everywhere.contains(w) && !plain_words[pi].contains(w);
          });
          if (phrase.empty()) continue;
        }
        // (a phrase with all the words of a name of two or more is that place, whatever else
        // it says: "the hazardous waste store", "the stage left wing")
        const bool has_name =
            std::any_of(plain_phrases[pi].begin(), plain_phrases[pi].end(), [&](const auto& name) {
              return name.size() >= 2 &&
                     std::all_of(name.begin(), name.end(), [&](const slot_words& w) {
                       return std::find(phrase.begin(), phrase.end(), w.front()) != phrase.end();
                     });
            });
        if (!has_name && !std::all_of(phrase.begin(), phrase.end(),
                                      [&](const std::string& w) { return own_word(w, pi); })) {
          continue;
        }
        std::string text, joined, initials;
        for (const std::string& w : phrase) {
          text += (text.empty() ? "" : " ") + w;
          joined += (joined.empty() ? "" : "_") + w;
          initials += w[0];
        }
        if (phrase.size() == 1) {
          if (!plain_words[pi].contains(phrase[0]) && !names_a_being(phrase[0])) {
            // (one noun that renames the place is its name wherever it is said)
            if (phrase == said[pi].renamed && phrase[0].size() >= 4)
              described.claim(pi, text);
            else
              where_one_goes.claim(pi, text);
          }
          continue;
        }
        described.claim(pi, text);
        // (and its head noun after "the", when its own: "the sorter" of "the conveyor sorter";
        // not people there, "the berth planners")
        if (const std::string& head = phrase.back();
            !plain_words[pi].contains(head) && own_word(head, pi) && !names_a_being(head) &&
            !(may_name_a_person(head) && said[pi].plurals.contains(head)) &&
            (head.size() >= 4 || (head.size() == 3 && phrase == said[pi].renamed)) &&
            is_english_noun(head)) {
          described.claim(pi, std::string(after_the) + head);
        }
        for (const std::string& syn : everyday_synonyms(joined)) {
          std::string spaced = syn;
          std::replace(spaced.begin(), spaced.end(), '_', ' ');
          described.claim(pi, spaced);
        }
        if (phrase.size() == 3 && lower_word(initials) && !is_english_word(initials)) {
          described.claim(pi, initials);
        }
      }
      std::vector<std::string> heads;
      std::vector<std::string> modifiers;
      for (const auto& phrase : plain_phrases[pi]) {
        // (the head noun of a numbered name is before its number: "glasshouse" of "glasshouse 1")
        const bool numbered = phrase.size() >= 2 && numeric_key(phrase.back().front());
        const std::string& head = phrase[phrase.size() - (numbered ? 2 : 1)].front();
        if (function_word(head) || numeric_key(head)) continue;
        heads.push_back(head);
        if (phrase.size() == 2 && !numbered && !function_word(phrase[0].front())) {
          modifiers.push_back(phrase[0].front());
        }
        // (a compound's last noun: "house" of "glasshouse")
        if (const std::size_t k = noun_split(head, 3); k != 0) heads.push_back(head.substr(k));
      }
      for (const std::string& w : said[pi].words) {
        if (plain_words[pi].contains(w) || !own_word(w, pi) || w.size() < 3 || !lower_word(w))
          continue;
        for (const std::string& head : heads) described.claim(pi, w + " " + head);
      }
      // (and a phrase of two words before it, where no other place claims the same:
      // "the active collection vault" of "Cold vault 2, … which holds the active collection")
      for (const auto& phrase : said[pi].phrases) {
        if (phrase.size() != 2 || someones_name(phrase, pi) ||
            std::any_of(phrase.begin(), phrase.end(), [&](const std::string& w) {
              return plain_words[pi].contains(w) || !lower_word(w);
            })) {
          continue;
        }
        for (const std::string& head : heads) described.claim(pi, spaced(phrase) + " " + head);
      }
      for (const auto& phrase : said[pi].phrases) {
        const std::string& noun = phrase.back();
        if (plain_words[pi].contains(noun) || !own_word(noun, pi) || names_a_being(noun)) continue;
        for (const std::string& m : modifiers) described.claim(pi, m + " " + noun);
      }
    }
    // (a phrase whose words before its head noun are its own, and whose head is no other
    // place's name: "the big plenary hall", "the gym and sports hall" beside an exhibition
    // hall; and the name's modifier with that head: "main hall" for the main auditorium)
    for (std::uint32_t pi = 0; pi < said.size(); ++pi) {
      for (const auto& phrase : said[pi].headed) {
        const std::string& head = phrase.back();
        if (plain_words[pi].contains(head) || !is_english_noun(head) || names_a_being(head) ||
            someones_name(phrase, pi) ||
            !std::all_of(phrase.begin(), phrase.end() - 1, [&](const std::string& w) {
              return own_word(w, pi) && !plain_words[pi].contains(w);
            })) {
          continue;
        }
        described.claim(pi, spaced(phrase));
        for (const auto& name : plain_phrases[pi]) {
          const std::string& modifier = name[0].front();
          if (name.size() == 2 && !numeric_key(name.back().front()) &&
              (!function_word(modifier) || generic_adjective(modifier)) &&
              !others_use(modifier, pi)) {
            described.claim(pi, modifier + " " + head);
          }
        }
      }
    }
    // (the other names it gives in parentheses after the name: "The parade ring (the paddock)")
    for (std::uint32_t pi = 0; pi < said.size(); ++pi) {
      for (const auto& [before, alias] : said[pi].aliases) {
        if (plain_words[pi].contains(before) || said[pi].opening_aliases.contains(alias)) {
          described.claim(pi, alias);
          // (and its describing word where one goes, when it is its own: "the bins" of "(the
          // bin compound)")
          if (const std::size_t space = alias.find(' ');
              space != std::string::npos && alias.find(' ', space + 1) == std::string::npos) {
            const std::string modifier = match_key(lemmatize(alias.substr(0, space)));
            if (own_word(modifier, pi) && !plain_words[pi].contains(modifier) &&
                is_english_noun(modifier) && !names_a_being(modifier)) {
              where_one_goes.claim(pi, modifier);
            }
          }
        }
        // (after the head noun of a numbered family, with the member's number: "the three
        // numbered team garages (pit boxes)" makes "box 2" of garage 2)
        for (const auto& name : plain_phrases[pi]) {
          if (name.size() < 2 || !numeric_key(name.back().front()) ||
              name[name.size() - 2].front() != before) {
            continue;
          }
          const std::string& number = name.back().front();
          described.claim(pi, alias + " " + number);
          if (const std::size_t space = alias.rfind(' '); space != std::string::npos)
            described.claim(pi, alias.substr(space + 1) + " " + number);
        }
      }
    }
    // (a place named with a number inside: "the floor 3 service pantry" is also the "floor 3
    // pantry", the "3rd floor pantry" and the "third floor service pantry")
    for (std::uint32_t pi = 0; pi < said.size(); ++pi) {
      for (const auto& in : said[pi].inside) {
        const std::string ordinal = ordinal_form({slot_words{in.before}, slot_words{in.number}});
        std::string rest;
        for (const std::string& w : in.after) rest += " " + w;
        std::vector<std::string> tails{rest};
        if (in.after.size() > 1) tails.push_back(" " + in.after.back());
        for (const std::string& tail : tails) {
          described.claim(pi, in.before + " " + in.number + tail);
          if (!ordinal.empty()) described.claim(pi, ordinal + tail);
        }
      }
    }
    // (a lettered place said with the ordinal its description gives: "the third block" for
    // "Block C, the third of the three lettered blocks")
    for (std::uint32_t pi = 0; pi < said.size(); ++pi) {
      if (said[pi].ordinal_of.empty()) continue;
      for (const auto& name : plain_phrases[pi]) {
        const std::string& id = name.back().front();
        if (name.size() < 2 || id.size() != 1 || id[0] < 'a' || id[0] > 'z') continue;
        described.claim(pi, std::string(after_article) + said[pi].ordinal_of + " " +
                                name[name.size() - 2].front());
      }
    }
    // (a numbered place said with its number: "fermentation vessel 1", "fv1", "fv 1")
    for (std::uint32_t pi = 0; pi < said.size(); ++pi) {
      for (const auto& phrase : plain_phrases[pi]) {
        if (phrase.size() < 2 || !numeric_key(phrase.back().front())) continue;
        const std::string& number = phrase.back().front();
        for (const auto& [words, n] : said[pi].numbered) {
          if (n != number) continue;
          std::string text, initials;
          for (const std::string& w : words) {
            text += w + " ";
            initials += w[0];
          }
          described.claim(pi, text + number);
          if (words.size() >= 2) {
            described.claim(pi, words.back() + " " + number);  // "unit 2" of "generating unit 2"
            described.claim(pi, initials + number);
            described.claim(pi, initials + " " + number);
          }
        }
      }
    }
    for (std::uint32_t pi = 0; pi < said.size(); ++pi) {
      for (const std::string& text : described.of[pi]) {
        if (!described.sole(text)) continue;
        if (auto compiled = compile_phrase(text); compiled) {
          add(pi, *compiled, text, true);
          // (one word whose lemma is a function word is said as written: "visits" for the
          // visits hall, not "every visit to X")
          if (compiled->body.size() == 1 && compiled->body[0].size() == 1 &&
              compiled->body[0][0] != text && function_word(compiled->body[0][0])) {
            entries.back().written = text;
            entries.back().written_only = true;
          }
        }
      }
      for (const std::string& text : where_one_goes.of[pi]) {
        if (!where_one_goes.sole(text)) continue;
        if (auto compiled = compile_phrase(text); compiled) {
          add(pi, *compiled, text, true);
          entries.back().located = true;
          // (said as written where its lemma is a function word: "the skips")
          if (compiled->body.size() == 1 && compiled->body[0].size() >= 1 &&
              compiled->body[0][0] != text && function_word(compiled->body[0][0])) {
            entries.back().written = text;
            entries.back().written_only = true;
          }
        }
      }
    }
  }
  users.assign(keys.size(), {});
  for (const auto& [w, props] : word_users) {
    const std::uint32_t k = id(w);
    if (users.size() < keys.size()) users.resize(keys.size());
    users[k] = props;
  }
  users.resize(keys.size());
  by_first.assign(keys.size(), {});
  for (std::uint32_t ei = 0; ei < entries.size(); ++ei) {
    for (const std::uint32_t k : entries[ei].body.front()) by_first[k].push_back(ei);
  }
  for (std::uint32_t k = 0; k < keys.size(); ++k) {
    const std::string& key = keys[k];
    if (lower_word(key) && key.size() >= 5 && !function_word(key)) fuzzy_keys.push_back(k);
  }
}

}  // namespace cottl::nlp::detail
