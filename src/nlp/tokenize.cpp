// Tokenisation of noisy instructions: the data has "do n't", "don t", "dont", stray
// punctuation, capitals, slashes between alternatives and the odd UTF-8 quote or dash.

#include <algorithm>
#include <array>
#include <string>
#include <string_view>
#include <unordered_map>

#include "cottl/nlp/ground.hpp"

namespace cottl::nlp {

namespace {

bool ascii_alnum(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

// Byte length of the UTF-8 sequence starting with `lead` (1 for a stray byte).
std::size_t utf8_length(unsigned char lead) {
  if (lead >= 0xF0 && lead <= 0xF4) return 4;
  if (lead >= 0xE0) return 3;
  if (lead >= 0xC2 && lead < 0xE0) return 2;
  return 1;
}

enum class kind { space, word, apostrophe, punct };

// Classifies the (possibly multi-byte) character at `at`; `length` gets its byte length.
kind classify(std::string_view s, std::size_t at, std::size_t& length) {
  const auto c = static_cast<unsigned char>(s[at]);
  length = 1;
  if (c < 0x80) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') return kind::space;
    if (ascii_alnum(c)) return kind::word;
    if (c == '\'' || c == '`') return kind::apostrophe;
    if (c < 0x20 || c == 0x7F) return kind::space;  // control characters separate words
    return kind::punct;
  }
  std::size_t n = utf8_length(c);
  if (at + n > s.size()) n = 1;
  for (std::size_t i = 1; i < n; ++i) {
    if ((static_cast<unsigned char>(s[at + i]) & 0xC0) != 0x80) {
      n = 1;
      break;
    }
  }
  length = n;
  if (n == 1) return kind::word;  // a stray byte: kept inside the word, never dropped
  const std::string_view ch = s.substr(at, n);
  if (ch == "\u2019" || ch == "\u2018") return kind::apostrophe;
  if (ch == "\u00A0" || ch == "\u2009" || ch == "\u200B" || ch == "\u3000") return kind::space;
  if (ch == "\u201C" || ch == "\u201D" || ch == "\u2013" || ch == "\u2014" || ch == "\u2026" ||
      ch == "\u00AB" || ch == "\u00BB" || ch == "\u00BF" || ch == "\u00A1") {
    return kind::punct;
  }
  return kind::word;
}

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  // The common Latin-1 capitals (U+00C0..U+00DE, except U+00D7) lower-case by +0x20.
  for (std::size_t i = 0; i + 1 < out.size(); ++i) {
    if (static_cast<unsigned char>(out[i]) == 0xC3) {
      const auto next = static_cast<unsigned char>(out[i + 1]);
      if (next >= 0x80 && next <= 0x9E && next != 0x97) out[i + 1] = static_cast<char>(next + 0x20);
      ++i;
    }
  }
  // The accented Latin-1 letters read as their plain letters: "café" is "cafe", "naïve" is
  // "naive" (names in formulas are plain ASCII).
  // (U+00E0 to U+00FF; æ, ð, ÷ and þ stay as they are)
  static constexpr std::string_view plain = "aaaaaaaceeeeiiiidnooooo-ouuuuyty";
  if (out.find('\xC3') != std::string::npos) {
    std::size_t to = 0;  // (in place: a letter is never longer plain)
    for (std::size_t i = 0; i < out.size(); ++i) {
      const auto c = static_cast<unsigned char>(out[i]);
      const auto next = i + 1 < out.size() ? static_cast<unsigned char>(out[i + 1]) : 0;
      if (c == 0xC3 && next >= 0xA0 && next <= 0xBF && next != 0xB7 && next != 0xA6 &&
          next != 0xBE && next != 0xB0) {
        out[to++] = plain[next - 0xA0];
        ++i;
      } else {
        out[to++] = out[i];
      }
    }
    out.resize(to);
  }
  for (std::size_t i = 0; i + 2 < out.size(); ++i) {  // curly apostrophes read as '
    if (out.compare(i, 3, "\u2019") == 0 || out.compare(i, 3, "\u2018") == 0) out.replace(i, 3, "'");
  }
  std::erase(out, '`');
  return out;
}

const std::unordered_map<std::string_view, std::string_view>& number_words() {
  static const std::unordered_map<std::string_view, std::string_view> words = {
      {"zero", "0"},     {"one", "1"},        {"two", "2"},       {"three", "3"},
      {"four", "4"},     {"five", "5"},       {"six", "6"},       {"seven", "7"},
      {"eight", "8"},    {"nine", "9"},       {"ten", "10"},      {"eleven", "11"},
      {"twelve", "12"},  {"thirteen", "13"},  {"fourteen", "14"}, {"fifteen", "15"},
      {"sixteen", "16"}, {"seventeen", "17"}, {"eighteen", "18"}, {"nineteen", "19"},
      {"twenty", "20"}};
  return words;
}

// The first half of a negative contraction written apart ("don t", "do n't") or fused
// ("dont"), and its full form.
const std::unordered_map<std::string_view, std::string_view>& negated_auxiliaries() {
  static const std::unordered_map<std::string_view, std::string_view> words = {
      {"do", "do"},         {"don", "do"},         {"does", "does"},    {"doesn", "does"},
      {"did", "did"},       {"didn", "did"},       {"is", "is"},        {"isn", "is"},
      {"are", "are"},       {"aren", "are"},       {"was", "was"},      {"wasn", "was"},
      {"were", "were"},     {"weren", "were"},     {"ca", "can"},       {"can", "can"},
      {"wo", "will"},       {"won", "will"},       {"should", "should"}, {"shouldn", "should"},
      {"could", "could"},   {"couldn", "could"},   {"would", "would"},  {"wouldn", "would"},
      {"has", "has"},       {"hasn", "has"},       {"have", "have"},    {"haven", "have"},
      {"must", "must"},     {"mustn", "must"},     {"need", "need"},    {"needn", "need"},
      {"ai", "am"},         {"ain", "am"}};
  return words;
}

// Fused negative contractions without the apostrophe ("dont" -> "do" + "not").
const std::unordered_map<std::string_view, std::string_view>& fused_negations() {
  static const std::unordered_map<std::string_view, std::string_view> words = {
      {"dont", "do"},     {"doesnt", "does"},   {"didnt", "did"},     {"isnt", "is"},
      {"arent", "are"},   {"wasnt", "was"},     {"werent", "were"},   {"cant", "can"},
      {"cannot", "can"},  {"shouldnt", "should"}, {"couldnt", "could"}, {"wouldnt", "would"},
      {"hasnt", "has"},   {"havent", "have"},   {"mustnt", "must"}};
  return words;
}

token make_word(std::string_view instruction, std::size_t begin, std::size_t end,
                std::string norm) {
  token t;
  t.text = std::string(instruction.substr(begin, end - begin));
  if (const auto it = number_words().find(norm); it != number_words().end()) {
    norm = std::string(it->second);
  }
  t.norm = std::move(norm);
  t.lemma = lemmatize(t.norm);
  t.begin = begin;
  t.end = end;
  return t;
}

void push_word(std::vector<token>& out, std::string_view instruction, std::size_t begin,
               std::size_t end) {
  std::string norm = lower(instruction.substr(begin, end - begin));
  // Trim apostrophes at the edges ("'blue'", "rooms'") but keep "n't" whole.
  while (!norm.empty() && norm.front() == '\'' && norm != "'s") {
    norm.erase(0, 1);
    ++begin;
  }
  if (norm.empty()) return;
  if (norm == "n't" || norm == "nt") {
    if (!out.empty() && !out.back().punct &&
        negated_auxiliaries().contains(out.back().norm)) {
      token& aux = out.back();
      aux.norm = std::string(negated_auxiliaries().at(aux.norm));
      aux.lemma = lemmatize(aux.norm);
      out.push_back(make_word(instruction, begin, end, "not"));
      return;
    }
    if (norm == "n't") {
      out.push_back(make_word(instruction, begin, end, "not"));
      return;
    }
  }
  // "don t", "isn t": a lone "t" after the first half of a negative contraction.
  if (norm == "t" && !out.empty() && !out.back().punct) {
    token& aux = out.back();
    if (const auto it = negated_auxiliaries().find(aux.norm); it != negated_auxiliaries().end()) {
      aux.norm = std::string(it->second);
      aux.lemma = lemmatize(aux.norm);
      out.push_back(make_word(instruction, begin, end, "not"));
      return;
    }
  }
  // "don't" in one piece.
  if (norm.size() > 3 && norm.ends_with("n't")) {
    std::string head = norm.substr(0, norm.size() - 3);
    const std::size_t split = end - 3;
    if (const auto it = negated_auxiliaries().find(head); it != negated_auxiliaries().end()) {
      head = std::string(it->second);
    } else if (const auto it2 = negated_auxiliaries().find(head + "n");
               it2 != negated_auxiliaries().end()) {
      head = std::string(it2->second);
    }
    out.push_back(make_word(instruction, begin, split, head));
    out.push_back(make_word(instruction, split, end, "not"));
    return;
  }
  if (const auto it = fused_negations().find(norm); it != fused_negations().end()) {
    const std::size_t split = end - (norm == "cannot" ? 3 : 2);
    out.push_back(make_word(instruction, begin, split, std::string(it->second)));
    out.push_back(make_word(instruction, split, end, "not"));
    return;
  }
  // Text-message spellings of the words that carry structure: "can u go", "u r in X", "stay
  // ther", "evry time", "go bak and forth".
  static const std::unordered_map<std::string_view, std::string_view> texting = {
      {"u", "you"},      {"ya", "you"},   {"ur", "your"}, {"ther", "there"},
      {"evry", "every"}, {"bak", "back"}, {"rm", "room"}};
  if (const auto it = texting.find(norm); it != texting.end()) norm = std::string(it->second);
  // "stay their." — "their" always has a noun after it; before the end it is "there"
  if (norm == "their") {
    std::size_t k = end;
    while (k < instruction.size() && instruction[k] == ' ') ++k;
    if (k == instruction.size() || instruction[k] == '.' || instruction[k] == ',' ||
        instruction[k] == '!' || instruction[k] == '?' || instruction[k] == ';') {
      norm = "there";
    }
  }
  // "everytime" is "every time"
  if (norm == "everytime") {
    out.push_back(make_word(instruction, begin, begin + 5, "every"));
    out.push_back(make_word(instruction, begin + 5, end, "time"));
    return;
  }
  if (norm == "r" && !out.empty() && out.back().norm == "you") {
    out.push_back(make_word(instruction, begin, end, "are"));
    return;
  }
  // "one st floor", "3 rd floor": an ordinal suffix written apart joins its number.
  if ((norm == "st" || norm == "nd" || norm == "rd" || norm == "th") && !out.empty() &&
      !out.back().punct && !out.back().norm.empty() &&
      std::all_of(out.back().norm.begin(), out.back().norm.end(),
                  [](char ch) { return ch >= '0' && ch <= '9'; })) {
    token& number = out.back();
    number.norm += norm;
    number.lemma = lemmatize(number.norm);
    number.text = std::string(instruction.substr(number.begin, end - number.begin));
    number.end = end;
    return;
  }
  // "no sooner than X" and a clause opening "not until X" are "only after X" ("Y may be
  // entered no sooner than X is checked", "Not until X is visited may Y be entered").
  if (norm == "than" && out.size() >= 2 && out[out.size() - 1].norm == "sooner" &&
      out[out.size() - 2].norm == "no") {
    token& no = out[out.size() - 2];
    no = make_word(instruction, no.begin, no.end, "only");
    out.back() = make_word(instruction, out.back().begin, end, "after");
    return;
  }
  // (after a comma it repeats a negation: "do not enter X, not until Y" is "… until Y")
  if (norm == "until" && !out.empty() && out.back().norm == "not" &&
      (out.size() == 1 || out[out.size() - 2].punct)) {
    if (out.size() >= 2 && out[out.size() - 2].norm == ",") {
      out.back() = make_word(instruction, out.back().begin, end, "until");
      return;
    }
    out.back() = make_word(instruction, out.back().begin, out.back().end, "only");
    out.push_back(make_word(instruction, begin, end, "after"));
    return;
  }
  // "prior to X" is "before X".
  if (norm == "to" && !out.empty() && out.back().norm == "prior") {
    const std::size_t from = out.back().begin;
    out.back() = make_word(instruction, from, end, "before");
    return;
  }
  while (norm.size() > 1 && norm.back() == '\'') {
    norm.pop_back();
    --end;
  }
  out.push_back(make_word(instruction, begin, end, std::move(norm)));
}

}  // namespace

std::vector<token> tokenize(std::string_view instruction) {
  std::vector<token> out;
  out.reserve(instruction.size() / 5 + 1);
  std::size_t i = 0;
  const std::size_t n = instruction.size();
  while (i < n) {
    std::size_t len = 1;
    const kind k = classify(instruction, i, len);
    if (k == kind::space) {
      i += len;
      continue;
    }
    if (k == kind::punct) {
      // A hyphen inside a word separates its parts ("non-blue", "landmark-one").
      const char c = instruction[i];
      std::size_t end = i + len;
      if (c == '-' && len == 1) {
        std::size_t next_len = 1;
        const bool before = !out.empty() && !out.back().punct && out.back().end == i;
        const bool after = end < n && classify(instruction, end, next_len) == kind::word;
        if (before && after) {
          i = end;
          continue;
        }
      }
      // "&" is "and", a word, so that a name written with it is one phrase ("Baker & Sons")
      if (c == '&' && len == 1) {
        out.push_back(make_word(instruction, i, end, "and"));
        i = end;
        continue;
      }
      // "w/o" is "without".
      std::size_t after_o = 1;
      if (c == '/' && !out.empty() && out.back().norm == "w" && out.back().end == i && end < n &&
          (instruction[end] == 'o' || instruction[end] == 'O') &&
          (end + 1 == n || classify(instruction, end + 1, after_o) != kind::word)) {
        const std::size_t from = out.back().begin;
        out.back() = make_word(instruction, from, end + 1, "without");
        i = end + 1;
        continue;
      }
      // A run of the same mark ("...", "!!") is one token.
      while (len == 1 && end < n && instruction[end] == c) ++end;
      token t;
      t.text = std::string(instruction.substr(i, end - i));
      t.norm = t.text;
      t.lemma = t.norm;
      t.begin = i;
      t.end = end;
      t.punct = true;
      out.push_back(std::move(t));
      i = end;
      continue;
    }
    // A word: letters, digits, non-ASCII letters, apostrophes inside ("joe's", "don't").
    const std::size_t begin = i;
    std::size_t end = i;
    while (end < n) {
      std::size_t l = 1;
      const kind kk = classify(instruction, end, l);
      if (kk == kind::word || kk == kind::apostrophe) {
        end += l;
      } else {
        break;
      }
    }
    push_word(out, instruction, begin, end);
    i = end;
  }
  // "No. 2 road", "no 3 gate": "no" before a number is "number" (and its period no full stop).
  std::size_t to = 0;  // (in place, once over: a long run of them is no square)
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (to != k) out[to] = std::move(out[k]);
    token& t = out[to++];
    if (t.norm != "no" || k + 1 >= out.size()) continue;
    const std::size_t at = out[k + 1].norm == "." && k + 2 < out.size() ? k + 2 : k + 1;
    const std::string& next = out[at].norm;
    if (out[at].punct || next.empty() || next[0] < '0' || next[0] > '9') continue;
    t.norm = t.lemma = "number";
    if (at == k + 2) ++k;  // (the period goes)
  }
  out.resize(to);
  return out;
}

}  // namespace cottl::nlp
