// Grounding: longest match of the domain's phrases over the instruction's match keys, with
// typo tolerance scaled to word length, contexts ("except ... blue"), and reports of the
// words that look like a place but name none, or several.

#include "cottl/nlp/ground.hpp"

#include <algorithm>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "english.hpp"
#include "lexicon_internal.hpp"
#include "srl_lexicon.hpp"

namespace cottl::nlp {

using detail::entry;
using detail::lexicon;

namespace {

// Common words one or two edits away from a domain word; never corrected ("greet" is not
// "green", "there" is not "three").
const std::unordered_set<std::string_view>& protected_words() {
  static const std::unordered_set<std::string_view> words = {
      "greet", "great", "greed", "grown", "bloom", "blues", "flour", "flood", "flower", "level",
      "lever", "never", "fever", "seven", "eleven", "other", "order", "range", "orang", "rooms",
      "proom", "broom", "groom", "floors", "rather", "reach", "ready", "really", "yell",
      "purpose", "circle", "couple", "people", "simple", "sample", "single", "corner", "border",
      "mellow", "fellow", "hollow", "follow", "yellowish", "greens", "cheer", "chain", "chart",
      "object", "objects", "block", "blocks", "black", "blank", "brick", "stock", "clock",
      "track", "stack", "check", "there", "where", "three", "these", "those", "their", "while",
      "white", "whole", "water", "later", "after", "under", "enter", "inter", "outer", "upper",
      "lower", "lowest", "tower", "power", "cover", "cross", "close", "those", "whose", "house",
      "horse", "first", "third", "fifth", "tenth", "forth", "north", "south", "sixth", "hence",
      "since", "stair", "stairs", "start", "state", "stand", "store", "story", "stone", "scene",
      "theme", "there's", "place", "plane", "plate", "space", "table", "cable", "stable",
      "carry", "marry", "berry", "every", "avoid", "about", "above", "along", "among", "again",
      "going", "doing", "being", "moving", "having", "taking", "making", "visit", "exits",
      "still", "until", "spill", "green", "yellow", "purple", "orange", "floor", "landmark",
  };
  return words;
}

std::size_t allowed_edits(std::size_t length) {
  if (length >= 8) return 2;
  if (length >= 5) return 1;
  return 0;
}

// A token's candidate keys with their scores: the exact key, else near keys, else a
// compound ending in a key ("cologreen" -> "green").
struct candidates {
  std::uint32_t exact = UINT32_MAX;
  std::vector<std::pair<std::uint32_t, double>> near;
};

candidates token_candidates(const lexicon& lex, const token& t, std::string& key_out) {
  candidates c;
  if (t.punct) return c;
  key_out = detail::match_key(t.lemma);
  if (const auto* id = lex.find(key_out); id != nullptr) {
    c.exact = *id;
    return c;
  }
  // The written form may be a key where the lemma is not ("leaving" vs a phrase "leaving").
  if (key_out != t.norm) {
    if (const auto* id = lex.find(detail::match_key(t.norm)); id != nullptr) {
      c.exact = *id;
      return c;
    }
  }
  const std::string& w = key_out;
  // A real English word is what it says, not a slip for a domain word ("branch", "ranch").
  if (detail::is_english_word(w) || detail::is_english_word(t.norm)) return c;
  // A doubled letter written once, or a letter doubled, in a short word ("spil" for "spill",
  // "sillo" for "silo"): the one slip that words under five letters are allowed.
  if (w.size() >= 3 && w.size() <= 5 && !detail::function_word(w) &&
      !protected_words().contains(w)) {
    for (std::size_t k = 0; k < w.size(); ++k) {
      if (w[k] < 'a' || w[k] > 'z') break;
      // (or two letters swapped: "gmy", "snad")
      if (k + 1 < w.size() && w[k + 1] != w[k]) {
        std::string swapped = w;
        std::swap(swapped[k], swapped[k + 1]);
        // (by its key: "tyer" is "tyre", whose key is "tire")
        swapped = detail::match_key(lemmatize(swapped));
        if (const auto* id = lex.find(swapped); id != nullptr && !detail::function_word(swapped)) {
          c.near.emplace_back(*id, 0.85);
          return c;
        }
      }
      std::string other = w;
      if (k + 1 < w.size() && w[k + 1] == w[k]) {
        other.erase(k, 1);
      } else if (w.size() < 5) {
        other.insert(k, 1, w[k]);
      } else {
        continue;
      }
      if (const auto* id = lex.find(other); id != nullptr && !detail::function_word(other)) {
        c.near.emplace_back(*id, 0.85);
        return c;
      }
    }
  }
  // (the written form counts when the lemma of a misspelt word is shorter: "livng" -> "liv")
  const std::string& longer = t.norm.size() > w.size() ? t.norm : w;
  const bool alpha = longer.size() >= 5 && std::all_of(longer.begin(), longer.end(), [](char ch) {
                       return ch >= 'a' && ch <= 'z';
                     });
  if (!alpha || detail::function_word(w) || protected_words().contains(w) ||
      protected_words().contains(t.norm)) {
    return c;
  }
  for (const std::uint32_t k : lex.fuzzy_keys) {
    const std::string& key = lex.keys[k];
    const std::size_t cap = allowed_edits(std::min(w.size(), key.size()));
    if (cap == 0) continue;
    // The lemma of a misspelt word may be odd ("beehvies" -> "beehvy"): the written form too.
    std::size_t dist = detail::edit_distance(w, key, cap);
    if (dist > cap && t.norm != w) dist = detail::edit_distance(t.norm, key, cap);
    if (dist > cap && t.norm.size() > 5 && t.norm.back() == 's') {
      dist = detail::edit_distance(std::string_view(t.norm).substr(0, t.norm.size() - 1), key, cap);
    }
    if (dist <= cap) c.near.emplace_back(k, dist == 1 ? 0.85 : 0.7);
  }
  if (c.near.empty()) {
    // A stray prefix glued to a key: "cologreen", "theblue". The key must be long enough that
    // the split is not a coincidence, and the prefix at least two letters.
    for (const std::uint32_t k : lex.fuzzy_keys) {
      const std::string& key = lex.keys[k];
      if (w.size() >= key.size() + 2 && w.ends_with(key)) c.near.emplace_back(k, 0.75);
    }
  }
  return c;
}

bool matches(const candidates& c, const std::vector<std::uint32_t>& slot, double& score) {
  for (const std::uint32_t k : slot) {
    if (k == c.exact) return true;
  }
  for (const auto& [k, s] : c.near) {
    for (const std::uint32_t want : slot) {
      if (k == want) {
        score = std::min(score, s);
        return true;
      }
    }
  }
  return false;
}

bool sentence_end(const token& t) {
  return t.punct && (t.norm == "." || t.norm == ";" || t.norm == "!" || t.norm == "?");
}

// The context slots of `e` occur, in order, within the window before token `first`.
bool context_holds(const entry& e, const std::vector<token>& tokens,
                   const std::vector<candidates>& cand, std::size_t first) {
  if (e.context.empty()) return true;
  std::size_t slot = e.context.size();
  std::size_t words = 0;
  std::size_t i = first;
  while (i > 0 && slot > 0 && words < e.window) {
    --i;
    if (sentence_end(tokens[i])) return false;
    if (tokens[i].punct) continue;
    ++words;
    double unused_score = 1.0;
    if (matches(cand[i], e.context[slot - 1], unused_score)) --slot;
  }
  return slot == 0;
}

struct match {
  const entry* best = nullptr;
  std::size_t length = 0;
  double score = 0;
  std::vector<std::uint32_t> tied;  // other propositions that match as well
};

// Better = longer, then with a context, then closer, then not derived.
bool better(const entry& a, std::size_t alen, double ascore, const entry& b, std::size_t blen,
            double bscore) {
  if (alen != blen) return alen > blen;
  if (a.context.empty() != b.context.empty()) return !a.context.empty();
  if (ascore != bscore) return ascore > bscore;
  return !a.derived && b.derived;
}

// Token i stands after "<preposition> the" or "<verb of motion, passing, avoiding, looking>
// the", or after "the" in a list that such a phrase opens ("near the printers", "visit the
// elevators", "to the kitchen and the printers"): where one goes, not what one takes.
bool located_after(const std::vector<token>& tokens, std::size_t i) {
  if (i < 1) return false;
  std::size_t b = i - 1;  // the word before, past an article
  bool bare_plural = false;
  const std::string_view det = tokens[b].norm;
  if (det == "the" || det == "those" || det == "your" || det == "its" || det == "our") {
    if (b == 0) return false;
    --b;
  } else if (!tokens[i].norm.ends_with("ing")) {
    // ("moving containers"; but "to packing", "between the bay and packing", and a
    // department in the plural after a preposition, "to collections", "at valuations")
    if (!tokens[i].norm.ends_with('s')) return false;
    bare_plural = true;
  }
  if (bare_plural) {
    const std::string_view p = tokens[b].norm;
    return p == "to" || p == "at" || p == "into" || p == "from" || p == "via" || p == "through" ||
           p == "between" || p == "near" || p == "towards" || p == "toward" || p == "past";
  }
  const std::string_view before = tokens[b].norm;
  // ("visit the printers", "pass the elevators", "avoid the stairs", "check the toilets")
  const detail::verb_kind k = detail::lookup_verb(tokens[b]).kind;
  if (k == detail::verb_kind::motion || k == detail::verb_kind::traverse ||
      k == detail::verb_kind::avoid || k == detail::verb_kind::perceive ||
      k == detail::verb_kind::depart) {
    return true;
  }
  // ("Never the servers.", "not the printers")
  if (before == "never" || before == "not" || before == "no") return true;
  // ("head for the lifeboats", "make for the stairs")
  if (before == "for" && b > 0 &&
      (tokens[b - 1].norm == "make" ||
       detail::lookup_verb(tokens[b - 1]).kind == detail::verb_kind::motion)) {
    return true;
  }
  return detail::is_path_preposition(before) || before == "to" || before == "at" ||
         before == "near" || before == "towards" || before == "toward" || before == "into" ||
         before == "from" || before == "by" || before == "around" || before == "beside" ||
         before == "over" || before == "above" || before == "under" || before == "and" ||
         before == "or" || before == "in" || before == "between" || before == "either" ||
         (before == "of" && b > 0 && tokens[b - 1].norm == "way");  // "by way of packing"
}

// Whether a word is written with a digit first: "3", "12", "3rd".
bool starts_with_digit(std::string_view w) { return !w.empty() && w[0] >= '0' && w[0] <= '9'; }

bool coordinator(const token& t) {
  return t.norm == "and" || t.norm == "or" || t.norm == "," || t.norm == "/" || t.norm == "&" ||
         t.norm == "nor";
}

// A verb that takes a thing somewhere: "take", "bring", "drop".
bool carries(detail::verb_kind k) {
  return k == detail::verb_kind::take || k == detail::verb_kind::carry ||
         k == detail::verb_kind::put;
}

// Whether a derived entry (a word of a longer name, a synonym, a compound's first noun) names
// its place at token i.
bool derived_names_place(const entry& e, const std::vector<token>& tokens, std::size_t i) {
  const token& t = tokens[i];
  if (e.capital && (t.text.empty() || t.text[0] < 'A' || t.text[0] > 'Z')) return false;
  if (e.located) {
    const std::string_view before = i > 0 ? std::string_view(tokens[i - 1].norm) : "";
    const bool capitals =
        t.text.size() == 2 &&
        std::all_of(t.text.begin(), t.text.end(), [](char c) { return c >= 'A' && c <= 'Z'; });
    // (or in a list: "between sl and sr", "sl first then sr")
    const std::string_view next = i + 1 < tokens.size() ? std::string_view(tokens[i + 1].norm) : "";
    const bool listed =
        e.body.size() == 1 && e.phrase.size() == 2 &&
        (before == "and" || before == "or" || before == "then" || before == "between" ||
         (i == 0 && (next == "first" || next == "then" || next == "and")));
    // ("keep out of hq", "away from the qm's")
    const bool out_of = before == "of" && i >= 2 && tokens[i - 2].norm == "out";
    return capitals || listed || located_after(tokens, i) || detail::is_path_preposition(before) ||
           before == "to" || before == "at" || before == "near" || before == "into" ||
           before == "towards" || before == "from" || out_of;
  }
  if (!e.context.empty()) {
    // (one of a kind is no place: "there's a sale on" beside the saleroom)
    if (i > 0 && (tokens[i - 1].norm == "a" || tokens[i - 1].norm == "an")) return false;
    // Read after an article ("the camp" of "campsite"), it is not the first noun of a compound
    // itself ("the water tower").
    const std::size_t after = i + e.body.size();
    return !(after < tokens.size() && !tokens[after].punct &&
             !detail::function_word(tokens[after].lemma) &&
             detail::is_english_noun(tokens[after].lemma));
  }
  // A lone word in the plural names things ("moving containers" in a port whose place is
  // "container terminal"), an inflected one a verb ("dad is cooking" with a "cooking area") —
  // unless the entry writes it so ("falls") or it stands where one goes ("near the printers",
  // "to packing").
  const std::string& written = t.norm;
  const bool opens_command = i == 0 || tokens[i - 1].punct || tokens[i - 1].norm == "and" ||
                             tokens[i - 1].norm == "then" || tokens[i - 1].norm == "please";
  const std::string_view next = i + 1 < tokens.size() ? std::string_view(tokens[i + 1].norm) : "";
  // A word that opens a command and takes a verb's particle is the verb: "hold position" with
  // a "cargo hold", "park there" with a "car park", "dock at the pier".
  if (e.body.size() == 1 && opens_command && written == t.lemma &&
      detail::is_english_verb(t.lemma) &&
      (next == "position" || next == "station" || next == "steady" || next == "still" ||
       next == "there" || next == "here" || next == "at" || next == "in" || next == "on" ||
       next == "over" || next == "up" || next == "off" || next == "back" || next == "tight" ||
       next == "your")) {
    return false;
  }
  // A word of a name that is a verb's particle after a verb is the particle: "stay away" with
  // an away stand, "come back" with a back office.
  if (e.lone_word != detail::entry::lone::none && i > 0 &&
      detail::lookup_verb(tokens[i - 1]).kind != detail::verb_kind::none &&
      (written == "away" || written == "back" || written == "out" || written == "off" ||
       written == "up" || written == "down" || written == "over" || written == "home" ||
       written == "around")) {
    return false;
  }
  // (a possessive written without its apostrophe is the name still: "st marys")
  const auto bare = [](std::string w) {
    std::erase(w, '\'');
    return w;
  };
  // "A visitor lost a hat": a modifier of a name after "a" and before no noun is a person or
  // a thing ("the visitor hut" is the place).
  if (e.lone_word == detail::entry::lone::modifier && i > 0 &&
      (tokens[i - 1].norm == "a" || tokens[i - 1].norm == "an") &&
      (next.empty() || tokens[i + 1].punct || !detail::is_english_noun(tokens[i + 1].lemma) ||
       (tokens[i + 1].norm != tokens[i + 1].lemma &&
        detail::is_english_verb(tokens[i + 1].lemma)))) {
    return false;
  }
  // "there's broken glass all round", "theres glass all over": a modifier of a name after a
  // describing word, with no noun after it, is the thing itself.
  if (e.lone_word == detail::entry::lone::modifier && i > 0 && !tokens[i - 1].punct &&
      (next.empty() || tokens[i + 1].punct || !detail::is_english_noun(tokens[i + 1].lemma))) {
    const token& before = tokens[i - 1];
    const std::string key = detail::match_key(before.lemma);
    if (before.norm == "theres" || before.norm == "there's" ||
        (!detail::function_word(key) && !detail::numeric_key(key) &&
         detail::is_english_adjective(before.norm) &&
         detail::lookup_verb(before).kind == detail::verb_kind::none && !coordinator(before) &&
         !detail::is_negator(before.norm) && !detail::is_path_preposition(before.norm))) {
      return false;
    }
  }
  // "Irrigation check today", "Custody rule for today", "a fuel spill": a modifier of a name
  // before a noun of an act, an event or a rule modifies that, not the place.
  if (e.lone_word == detail::entry::lone::modifier && !next.empty() && !tokens[i + 1].punct &&
      !detail::function_word(detail::match_key(tokens[i + 1].lemma)) &&
      !detail::numeric_key(detail::match_key(tokens[i + 1].lemma)) &&
      detail::names_an_abstraction(tokens[i + 1].lemma)) {
    return false;
  }
  // "take the mail to reception", "drop the coffee at X": what a carrying verb takes is a
  // thing, even when its word is a name's modifier (the mail room, the coffee bar) or its head
  // noun ("take this cage to bay 2" beside a damaged goods cage)
  // ("take the ramp up to level 3" is the way there)
  if (e.lone_word != detail::entry::lone::none && i >= 2 &&
      !(e.lone_word == detail::entry::lone::head && (next == "up" || next == "down"))) {
    const std::string_view det = tokens[i - 1].norm;
    const detail::verb_kind k = detail::lookup_verb(tokens[i - 2]).kind;
    if ((det == "the" || det == "this" || det == "that" || det == "my" || det == "your" ||
         det == "our" || det == "his" || det == "her" || det == "their") &&
        carries(k)) {
      return false;
    }
  }
  // (and one of a kind is no one place: "bring us an empty cage", "drop a cage at bay 1")
  if (e.lone_word == detail::entry::lone::head && i >= 1) {
    const std::size_t det = i >= 2 && detail::is_english_adjective(tokens[i - 1].norm) &&
                                    !detail::function_word(detail::match_key(tokens[i - 1].lemma))
                                ? i - 2
                                : i - 1;
    if (tokens[det].norm == "a" || tokens[det].norm == "an") return false;
  }
  // (and so is a bare plural right after it: "drop books at study room 2")
  if (e.lone_word == detail::entry::lone::modifier && i >= 1 && written != t.lemma &&
      written.ends_with('s') &&
      (next.empty() || tokens[i + 1].punct ||
       detail::function_word(detail::match_key(tokens[i + 1].lemma)) ||
       !detail::is_english_noun(tokens[i + 1].lemma))) {
    if (carries(detail::lookup_verb(tokens[i - 1]).kind)) return false;
  }
  // A lone word before a number names that number's place, not its own ("class 2" where
  // "class 1" is a phrase of the first classroom).
  if (e.lone_word != detail::entry::lone::none && starts_with_digit(next) &&
      !(i + 2 < tokens.size() && (tokens[i + 2].norm == "." || tokens[i + 2].norm == ")"))) {
    return false;  // (but "3. customs 4. ramp office" numbers a list)
  }
  // ("stay there for good" beside a goods yard)
  if (written == "good" && i > 0 && tokens[i - 1].norm == "for") return false;
  // (a word said only as written: "go to returns", not "return to X"; in -ing, not as a verb:
  // "go to sorting", not "a helicopter is landing" or "without crossing X")
  if (e.written_only) {
    if (bare(written) != bare(e.written)) return false;
    if (!written.ends_with("ing") || i == 0) return true;
    const std::string_view b = tokens[i - 1].norm;
    return !(b == "is" || b == "are" || b == "was" || b == "were" || b == "be" || b == "been" ||
             b == "being" || b == "am" || b == "keep" || b == "keeps" || b == "start" ||
             b == "stop" || b == "without" || b == "while" || b == "when" || b == "by" ||
             b == "not" || b == "t" || b == "never" || b == "avoid");
  }
  // (a name's word in -ing said in another form is the verb: "we'll load you up" beside a
  // loading bay)
  // (but a noun after "the" is the place: "head for the dock" beside a docking port)
  const auto determined = [&] {
    return i > 0 &&
           (tokens[i - 1].norm == "the" || tokens[i - 1].norm == "your" ||
            tokens[i - 1].norm == "its") &&
           written == t.lemma && detail::is_english_noun(written) &&
           !detail::names_a_being(written) && !detail::may_name_a_person(written) &&
           (next.empty() || tokens[i + 1].punct || !detail::is_english_noun(tokens[i + 1].lemma) ||
            detail::function_word(detail::match_key(tokens[i + 1].lemma)));
  };
  if (e.body.size() == 1 && e.written.ends_with("ing") && bare(written) != bare(e.written) &&
      detail::is_english_word(written) && !determined()) {
    return false;
  }
  const bool inflected = e.body.size() == 1 && written != t.lemma && written != e.phrase &&
                         (written.ends_with("ing") || written.ends_with("ed") ||
                          (written.ends_with('s') && written != e.written &&
                           (e.written.empty() || bare(written) != bare(e.written))));
  // An item of a list of places stands where one goes: "gym, galley, quarters, cupola", "the
  // bay, then packing."
  auto list_item = [&] {
    std::size_t b = i;
    if (b > 0 && tokens[b - 1].norm == "the") --b;
    // (or a numbered item: "3. customs 4. ramp office")
    const bool numbered_item = b >= 2 && (tokens[b - 1].norm == "." || tokens[b - 1].norm == ")") &&
                               starts_with_digit(tokens[b - 2].norm);
    const bool after_list =
        b > 0 && (tokens[b - 1].norm == "," || tokens[b - 1].norm == "then" || numbered_item);
    return after_list && (next.empty() || tokens[i + 1].punct || coordinator(tokens[i + 1]) ||
                          next == "then" || (numbered_item && starts_with_digit(next)));
  };
  // (and so does one a list's order or a bound ends: "before housekeeping", "after sorting.")
  const bool bound = i > 0 &&
                     (tokens[i - 1].norm == "before" || tokens[i - 1].norm == "after" ||
                      tokens[i - 1].norm == "until" || tokens[i - 1].norm == "till") &&
                     (next.empty() || tokens[i + 1].punct || coordinator(tokens[i + 1]));
  return !inflected ||
         (!written.ends_with("ed") && (located_after(tokens, i) || list_item() || bound));
}

bool generic_place_noun(std::string_view w) {
  return w == "area" || w == "zone" || w == "store" || w == "section" || w == "building" ||
         w == "site" || w == "facility" || w == "space" || w == "region" || w == "corner" ||
         w == "location" || w == "spot";
}

bool same_slots(const std::vector<std::vector<std::uint32_t>>& a, std::size_t a_from,
                const std::vector<std::vector<std::uint32_t>>& b, std::size_t b_from,
                std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) {
    if (a[a_from + k] != b[b_from + k]) return false;
  }
  return true;
}

// Coordination with an elided head: "the first and third floor" (the first floor), "landmark
// one or two" (landmark two). A lone word next to a coordinator borrows the rest of the phrase
// from the neighbouring mention when the domain has a phrase that differs only in that word.
template <class TextOf>
void add_elided(const lexicon& lex, const std::vector<token>& tokens,
                const std::vector<candidates>& cand, std::vector<bool>& used,
                std::vector<const entry*>& matched, grounding& g, TextOf&& text_of) {
  const std::size_t count = g.mentions.size();
  for (std::size_t mi = 0; mi < count; ++mi) {
    const entry& e = *matched[mi];
    const std::size_t len = e.body.size();
    if (len < 2 || !e.context.empty()) continue;
    auto find_variant = [&](std::size_t at, bool first_slot) -> const entry* {
      if (cand[at].exact == UINT32_MAX) return nullptr;
      // (a capital letter is a letter, not the article: "A, B and C wings")
      if (detail::function_word(lex.keys[cand[at].exact]) && tokens[at].text != "A") return nullptr;
      for (const auto& other : lex.entries) {
        if (other.body.size() != len || !other.context.empty() || other.proposition == e.proposition ||
            other.proposition == detail::ignored) {
          continue;
        }
        const auto& slot = first_slot ? other.body.front() : other.body.back();
        if (std::find(slot.begin(), slot.end(), cand[at].exact) == slot.end()) continue;
        if (first_slot ? same_slots(other.body, 1, e.body, 1, len - 1)
                       : same_slots(other.body, 0, e.body, 0, len - 1)) {
          return &other;
        }
      }
      return nullptr;
    };
    auto add = [&](std::size_t at, const entry* variant) {
      mention mt;
      mt.proposition = lex.propositions[variant->proposition];
      mt.first = at;
      mt.last = at + 1;
      mt.text = text_of(at, at + 1);
      mt.score = 0.9;
      mt.phrase = variant->phrase;
      g.mentions.push_back(std::move(mt));
      matched.push_back(variant);
      used[at] = true;
    };
    // Backwards: "first , second and [third floor]".
    std::size_t at = g.mentions[mi].first;
    while (at >= 2 && coordinator(tokens[at - 1]) && !used[at - 2] && !tokens[at - 2].punct) {
      const entry* variant = find_variant(at - 2, true);
      if (variant == nullptr) break;
      add(at - 2, variant);
      at -= 2;
    }
    // Forwards: "[landmark one] and two".
    at = g.mentions[mi].last;
    auto number = [&](std::size_t k) {
      return k < tokens.size() && !tokens[k].punct && starts_with_digit(tokens[k].norm);
    };
    while (at + 1 < tokens.size()) {
      // (numbers listed without commas: "stands 1 2 and 3")
      if (number(at) && !used[at] && number(g.mentions[mi].last - 1) &&
          coordinator(tokens[at + 1])) {
        const entry* variant = find_variant(at, false);
        if (variant == nullptr) break;
        add(at, variant);
        at += 1;
        continue;
      }
      if (!coordinator(tokens[at]) || used[at + 1] || tokens[at + 1].punct) break;
      const entry* variant = find_variant(at + 1, false);
      if (variant == nullptr) break;
      add(at + 1, variant);
      at += 2;
    }
  }
  if (g.mentions.size() != count) {
    std::vector<std::size_t> order(g.mentions.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return g.mentions[a].first < g.mentions[b].first;
    });
    std::vector<mention> sorted;
    std::vector<const entry*> sorted_entries;
    for (const std::size_t k : order) {
      sorted.push_back(std::move(g.mentions[k]));
      sorted_entries.push_back(matched[k]);
    }
    g.mentions = std::move(sorted);
    matched = std::move(sorted_entries);
  }
}

}  // namespace

std::vector<std::string> grounding::mentioned() const {
  std::vector<std::string> out;
  for (const auto& m : mentions) {
    if (std::find(out.begin(), out.end(), m.proposition) == out.end()) out.push_back(m.proposition);
  }
  return out;
}

std::vector<std::string> grounding::propositions() const {
  std::vector<std::string> out = mentioned();
  for (const auto& p : implied) {
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  }
  return out;
}

namespace {

// The places whose names share a word ("gate" of gate_1 and gate_2, "stand" of home_stand and
// away_stand), and each place's name as tokens, for spelling out "both gates".
struct families {
  std::unordered_map<std::string, std::vector<std::uint32_t>> by_word;
  std::vector<std::vector<token>> names;

  explicit families(const lexicon& lex) {
    for (std::uint32_t p = 0; p < lex.propositions.size(); ++p) {
      std::string spaced = lex.propositions[p];
      std::replace(spaced.begin(), spaced.end(), '_', ' ');
      names.push_back(tokenize(spaced));
      const std::vector<token>& words = names.back();
      for (std::size_t k = 0; k < words.size(); ++k) {
        const std::string key = detail::match_key(words[k].lemma);
        // (a head noun counts even when a function word elsewhere: "point" of "water point 1")
        const bool head =
            k + 1 == words.size() ||
            (k + 2 == words.size() && detail::numeric_key(detail::match_key(words[k + 1].lemma)));
        if (key.size() < 2 || (detail::function_word(key) && !head) || detail::numeric_key(key))
          continue;
        auto& members = by_word[key];
        if (members.empty() || members.back() != p) members.push_back(p);
      }
    }
    // (and the other words a numbered place is said with: "fermenter" of "fermenter 1" for
    // tank_1, and of "fermenter 2" derived for tank_2)
    for (const entry& e : lex.entries) {
      if (!e.context.empty() || e.body.size() < 2 || e.proposition == detail::ignored ||
          !detail::numeric_key(lex.keys[e.body.back().front()])) {
        continue;
      }
      for (std::size_t k = 0; k + 1 < e.body.size(); ++k) {
        const std::string& key = lex.keys[e.body[k].front()];
        if (key.size() < 2 || detail::function_word(key) || detail::numeric_key(key)) continue;
        by_word[key].push_back(e.proposition);
      }
    }
    for (auto& [word, members] : by_word) {
      std::sort(members.begin(), members.end());
      members.erase(std::unique(members.begin(), members.end()), members.end());
    }
    std::erase_if(by_word, [](const auto& kv) { return kv.second.size() < 2; });
  }
};

// A quantifier over a family: where its words start and end, the family's noun, how the places
// join, and how many places it says there are (0: any number).
struct quantified {
  std::size_t first = 0;  // the first word replaced
  std::size_t noun = 0;
  bool disjoint = false;
  std::size_t count = 0;
  bool plural = true;  // "both gates", not "either gate"
};

// "both (the) gates", "either gate", "either of the gates", "one of the (two) rocks", "each
// gate", "every gate", "each of the gates", "all (of) (the) (four) arrays", "the three blocks".
std::optional<quantified> quantifier_at(const std::vector<token>& tokens, std::size_t i) {
  const std::size_t n = tokens.size();
  auto word = [&](std::size_t k) {
    return k < n ? std::string_view(tokens[k].norm) : std::string_view();
  };
  auto count_at = [&](std::size_t k) -> std::size_t {
    const std::string_view w = word(k);
    if (w.size() != 1 || w[0] < '2' || w[0] > '9') return 0;
    return static_cast<std::size_t>(w[0] - '0');
  };
  quantified q;
  std::size_t k = i;
  const std::string_view w = word(i);
  bool plural = true;
  if (w == "both") {
    q.first = i + 1;  // "both" stays: "both gate 1 and gate 2"
    q.count = 2;
    k = i + 1;
    if (word(k) == "of") ++k;
    if (word(k) == "the") ++k;
  } else if (w == "either" || w == "each" || w == "every" || w == "one" || w == "1") {
    q.disjoint = w == "either" || w == "one" || w == "1";
    if (w == "either") q.count = 2;
    q.first = w == "either" ? i + 1 : i;
    k = i + 1;
    if (word(k) == "of" && word(k + 1) == "the") {
      k += 2;
      q.first = i;
    } else if (w == "one" || w == "1") {
      return std::nullopt;
    } else {
      plural = false;
    }
    if (const std::size_t c = count_at(k); c != 0 && plural) {
      q.count = c;
      ++k;
    }
  } else if ((w == "a" && tokens[i].text == "a") || w == "any") {
    // "go to a water point, either one", "any gate": one of them ("A bay" is bay a)
    q.first = i;
    q.disjoint = true;
    plural = false;
    k = i + 1;
  } else if (w == "all") {
    q.first = i;
    k = i + 1;
    if (word(k) == "of") ++k;
    if (word(k) == "the") ++k;
    if (const std::size_t c = count_at(k); c != 0) {
      q.count = c;
      ++k;
    }
  } else if (w == "the" || w == "these" || w == "those") {
    // "the three blocks"; and "the benches", "the locker rooms": all of them
    q.count = count_at(i + 1);
    q.first = i + 1;
    k = q.count == 0 ? i + 1 : i + 2;
  } else {
    return std::nullopt;
  }
  if (k >= n || tokens[k].punct) return std::nullopt;
  q.noun = k;
  q.plural = plural;
  return q;
}

// "both gates" is "both gate 1 and gate 2", "either kiosk" "either kiosk 1 or kiosk 2", "the
// three blocks" "the block 1, block 2 and block 3": a quantifier over the places whose names
// share a noun, when it says as many places as the family has, is their list. Followed by the
// places' names ("both halls, A and B") it is only their heading and stays as it is.
std::vector<token> spell_out_families(const families& fam, std::vector<token> tokens) {
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    std::optional<quantified> q = quantifier_at(tokens, i);
    if (!q) continue;
    // The family's noun, after the words all its names share: "both settling tanks", "either
    // filter bed".
    // (the places whose names have all those words: "dressing room" beside a green room)
    std::vector<std::uint32_t> members;
    for (std::size_t k = q->noun; k < tokens.size() && k < q->noun + 3 && !tokens[k].punct; ++k) {
      const auto it = fam.by_word.find(detail::match_key(tokens[k].lemma));
      if (it == fam.by_word.end()) break;
      std::vector<std::uint32_t> shared;
      for (const std::uint32_t p : it->second) {
        if (k == q->noun || std::find(members.begin(), members.end(), p) != members.end()) {
          shared.push_back(p);
        }
      }
      if (shared.size() < 2) break;
      members = std::move(shared);
      q->noun = k;
    }
    const token& noun = tokens[q->noun];
    const bool plural = noun.norm != noun.lemma && noun.norm.ends_with('s');
    if (members.empty() || plural != q->plural) continue;
    // ("a bay" where bay a is a place is that place; "a cow is calving" is no cow shed: after
    // "a" the noun is the head of every name)
    // (so must a bare plural after "the": "the benches", not "the cows" of cow sheds)
    const bool bare_plural =
        (tokens[i].norm == "the" || tokens[i].norm == "these" || tokens[i].norm == "those") &&
        q->count == 0;
    if (tokens[i].norm == "a" || tokens[i].norm == "any" || bare_plural) {
      const std::string key = detail::match_key(noun.lemma);
      const bool heads = std::all_of(members.begin(), members.end(), [&](std::uint32_t p) {
        const std::vector<token>& name = fam.names[p];
        std::size_t last = name.size();
        while (last > 0 && (detail::numeric_key(detail::match_key(name[last - 1].lemma)) ||
                            name[last - 1].norm.size() == 1)) {
          --last;
        }
        return last > 0 && detail::match_key(name[last - 1].lemma) == key;
      });
      // ("bay a", and "a wing" beside "b wing": the name itself)
      const bool lettered = std::any_of(members.begin(), members.end(), [&](std::uint32_t p) {
        return fam.names[p].size() == 2 &&
               (fam.names[p][1].norm == "a" || fam.names[p][0].norm == "a");
      });
      if (!heads || (tokens[i].norm == "a" && lettered)) continue;
    }
    if (q->count != 0 && q->count != members.size()) continue;
    // A noun that goes on is one place ("either apartment 2b", "both gate keepers"); a family
    // whose places are all named later in the sentence is only their heading ("both halls, A
    // and B", "both rocks need sampling, alpha and bravo").
    // (each member's own words: those of its name that not every member's name has)
    std::vector<std::unordered_set<std::string>> own(members.size());
    for (std::size_t m = 0; m < members.size(); ++m) {
      for (const token& t : fam.names[members[m]]) own[m].insert(detail::match_key(t.lemma));
    }
    for (const std::string& key : std::unordered_set<std::string>(own[0])) {
      if (std::all_of(own.begin(), own.end(), [&](const auto& o) { return o.contains(key); })) {
        for (auto& o : own) o.erase(key);
      }
    }
    const auto names_member = [&](std::size_t at, std::size_t m) {
      return own[m].contains(detail::match_key(tokens[at].lemma));
    };
    std::size_t a = q->noun + 1;
    const auto code = [](const std::string& w) {  // "A", "2b": a letter or a number names one
      return (w.size() == 1 && w[0] >= 'A' && w[0] <= 'Z') ||
             std::any_of(w.begin(), w.end(), [](char c) { return c >= '0' && c <= '9'; });
    };
    if (a < tokens.size() && !tokens[a].punct &&
        (code(tokens[a].text) || fam.by_word.contains(detail::match_key(tokens[a].lemma)) ||
         std::any_of(own.begin(), own.end(), [&](const auto& o) {
           return o.contains(detail::match_key(tokens[a].lemma));
         }))) {
      continue;
    }
    std::size_t end = a;
    while (end < tokens.size() && !sentence_end(tokens[end])) ++end;
    // (bare numbers after it are no names: "either society room will do, 1 or 2")
    bool all_named = true;
    for (std::size_t m = 0; m < members.size() && all_named; ++m) {
      bool named = false;
      for (std::size_t at = a; at < end && !named; ++at) {
        named = !tokens[at].punct && !detail::numeric_key(detail::match_key(tokens[at].lemma)) &&
                names_member(at, m);
      }
      all_named = named;
    }
    if (all_named) continue;
    std::vector<token> list;
    for (std::size_t m = 0; m < members.size(); ++m) {
      if (m != 0) {
        token join;
        join.text = join.norm = join.lemma =
            m + 1 < members.size() ? "," : (q->disjoint ? "or" : "and");
        join.punct = join.norm == ",";
        list.push_back(std::move(join));
      }
      for (token t : fam.names[members[m]]) list.push_back(std::move(t));
    }
    for (token& t : list) {
      t.begin = noun.begin;
      t.end = noun.end;
    }
    const auto first = tokens.begin() + static_cast<std::ptrdiff_t>(q->first);
    const auto last = tokens.begin() + static_cast<std::ptrdiff_t>(q->noun + 1);
    const std::size_t at = q->first;
    tokens.erase(first, last);
    tokens.insert(tokens.begin() + static_cast<std::ptrdiff_t>(at), list.begin(), list.end());
    i = at + list.size() - 1;
  }
  return tokens;
}

}  // namespace

struct grounder::impl {
  explicit impl(const domain& d) : lex(d), fam(lex) {}
  lexicon lex;
  families fam;
};

grounder::grounder(const domain& d) : impl_(std::make_unique<impl>(d)) {}
grounder::~grounder() = default;
grounder::grounder(grounder&&) noexcept = default;
grounder& grounder::operator=(grounder&&) noexcept = default;

grounding grounder::ground(std::string_view instruction) const {
  const lexicon& lex = impl_->lex;
  grounding g;
  g.tokens = spell_out_families(impl_->fam, tokenize(instruction));
  const std::vector<token>& tokens = g.tokens;
  const std::size_t n = tokens.size();
  std::vector<candidates> cand(n);
  std::vector<std::string> keys(n);
  for (std::size_t i = 0; i < n; ++i) cand[i] = token_candidates(lex, tokens[i], keys[i]);
  // The written form after an article, when a phrase has it and the lemma is a function word:
  // "the crossing" of a level crossing, whose lemma "cross" is a planning verb (not "a
  // chopper is landing").
  for (std::size_t i = 1; i < n; ++i) {
    const std::string_view before = tokens[i - 1].norm;
    if (cand[i].exact == UINT32_MAX || keys[i] == tokens[i].norm ||
        !detail::function_word(keys[i]) ||
        (before != "the" && before != "a" && before != "this" && before != "that")) {
      continue;
    }
    if (const auto* w = lex.find(detail::match_key(tokens[i].norm));
        w != nullptr && *w != cand[i].exact) {
      cand[i].near.emplace_back(*w, 1.0);
    }
  }
  // A slip in a word that carries structure, where it is near no place's word: "remian at",
  // "keep visitng", "nevr go".
  for (std::size_t i = 0; i < n; ++i) {
    token& t = g.tokens[i];
    if (t.punct || cand[i].exact != UINT32_MAX || !cand[i].near.empty() ||
        detail::is_english_word(t.norm) || detail::is_english_word(t.lemma) ||
        detail::function_word(keys[i]) || detail::lookup_verb(t).kind != detail::verb_kind::none) {
      continue;
    }
    if (std::string word = detail::corrected_word(t.norm); !word.empty()) {
      t.lemma = lemmatize(word);
      t.norm = std::move(word);
    }
  }

  auto text_of = [&](std::size_t first, std::size_t last) {
    return std::string(instruction.substr(tokens[first].begin,
                                          tokens[last - 1].end - tokens[first].begin));
  };

  std::vector<bool> used(n, false);
  std::vector<const entry*> matched;  // the entry of each mention
  // The best entry that matches at token i.
  auto best_at = [&](const std::size_t i) {
    match m;
    auto consider = [&](std::uint32_t key) {
      for (const std::uint32_t ei : lex.by_first[key]) {
        const entry& e = lex.entries[ei];
        double score = 1.0;
        std::size_t j = 0;
        for (; j < e.body.size(); ++j) {
          if (i + j >= n || tokens[i + j].punct || !matches(cand[i + j], e.body[j], score)) break;
        }
        if (j != e.body.size()) continue;
        if (!context_holds(e, tokens, cand, i)) continue;
        if (e.derived && !derived_names_place(e, tokens, i)) continue;
        if (e.derived) score *= 0.9;
        if (m.best == nullptr || better(e, j, score, *m.best, m.length, m.score)) {
          m.best = &e;
          m.length = j;
          m.score = score;
          m.tied.clear();
        } else if (!better(*m.best, m.length, m.score, e, j, score) &&
                   e.proposition != detail::ignored && m.best->proposition != detail::ignored &&
                   e.proposition != m.best->proposition &&
                   std::find(m.tied.begin(), m.tied.end(), e.proposition) == m.tied.end()) {
          m.tied.push_back(e.proposition);
        }
      }
    };
    if (cand[i].exact != UINT32_MAX) consider(cand[i].exact);
    for (const auto& [k, s] : cand[i].near) consider(k);
    return m;
  };
  std::size_t i = 0;
  while (i < n) {
    if (tokens[i].punct) {
      ++i;
      continue;
    }
    match m = best_at(i);
    // "the spill area" with phrases "the spill" and "spill area": a phrase that starts at the
    // article and ends sooner gives way to the one after it that covers more.
    if (m.best != nullptr && i + 1 < n &&
        (tokens[i].norm == "the" || tokens[i].norm == "a" || tokens[i].norm == "an")) {
      const match after = best_at(i + 1);
      if (after.best != nullptr && i + 1 + after.length > i + m.length) {
        ++i;
        continue;
      }
    }
    if (m.best == nullptr) {
      ++i;
      continue;
    }
    if (m.best->proposition == detail::ignored) {
      // consumed: words that look like a mention but are none
    } else if (!m.tied.empty()) {
      ambiguity a;
      a.first = i;
      a.last = i + m.length;
      a.text = text_of(i, i + m.length);
      a.candidates.push_back(lex.propositions[m.best->proposition]);
      for (const auto p : m.tied) a.candidates.push_back(lex.propositions[p]);
      std::sort(a.candidates.begin(), a.candidates.end());
      g.ambiguous.push_back(std::move(a));
    } else {
      mention mt;
      mt.proposition = lex.propositions[m.best->proposition];
      mt.first = i;
      mt.last = i + m.length;
      mt.text = text_of(i, i + m.length);
      mt.score = m.score;
      mt.phrase = m.best->phrase;
      // "the raw materials store", "the pool area": a generic place noun after the name
      // belongs to the mention (so lists and choices read on past it).
      // So does the head word of another place's name after this one's name or modifier:
      // "the host station" is the host stand, not the host stand and the dish station; "the
      // left luggage office" is left luggage, not left luggage and the ticket office.
      const std::size_t after = i + m.length;
      const auto joins = [&] {
        if (after >= n || tokens[after].punct) return false;
        if (generic_place_noun(tokens[after].norm)) return true;
        // ("the ice cream place or …"; but "… room place the block" is a verb). So does a
        // noun no name uses after a whole name, at the end of a list item: "the duty free shop
        // or the lounge", "the baby changing room, the exit" (not "the blue colored chair", a
        // colour and the object).
        const bool item_ends = after + 1 == n || coordinator(tokens[after + 1]) ||
                               (tokens[after + 1].punct && tokens[after + 1].norm != ":");
        if (tokens[after].norm == "place" && item_ends) return true;
        const std::string key = detail::match_key(tokens[after].lemma);
        const auto* id = lex.find(key);
        if (item_ends && !m.best->derived && !detail::function_word(key) &&
            !detail::numeric_key(key) && (id == nullptr || lex.users[*id].empty()) &&
            detail::is_english_noun(tokens[after].lemma)) {
          return true;
        }
        if (m.best->lone_word == detail::entry::lone::head) return false;
        const match next = best_at(after);
        return next.best != nullptr && next.length == 1 && next.tied.empty() &&
               next.best->lone_word == detail::entry::lone::head &&
               next.best->proposition != m.best->proposition;
      };
      if (joins()) {
        mt.last = after + 1;
        mt.text = text_of(i, after + 1);
        ++m.length;
      }
      g.mentions.push_back(std::move(mt));
      matched.push_back(m.best);
    }
    for (std::size_t j = i; j < i + m.length; ++j) used[j] = true;
    i += m.length;
  }

  add_elided(lex, tokens, cand, used, matched, g, text_of);

  // Words shared by several propositions ("room", "floor", "landmark") that no mention took:
  // alone they are ambiguous ("the room"); with a content word that is no key they are an
  // unknown place ("the black room", "landmark 4").
  for (std::size_t k = 0; k < n; ++k) {
    if (used[k] || cand[k].exact == UINT32_MAX) continue;
    const auto& props = lex.users[cand[k].exact];
    if (props.size() < 2 || detail::function_word(keys[k]) || detail::numeric_key(keys[k])) continue;
    auto content = [&](std::size_t at) {
      return at < n && !used[at] && !tokens[at].punct && !detail::function_word(keys[at]) &&
             !detail::near_function_word(keys[at]) && cand[at].exact == UINT32_MAX &&
             cand[at].near.empty();
    };
    std::size_t first = k;
    std::size_t last = k + 1;
    if (k > 0 && content(k - 1) && !detail::numeric_key(keys[k - 1])) first = k - 1;
    if (content(k + 1) && detail::numeric_key(keys[k + 1])) last = k + 2;
    ambiguity a;
    a.first = first;
    a.last = last;
    a.text = text_of(first, last);
    if (first == k && last == k + 1) {
      for (const auto p : props) a.candidates.push_back(lex.propositions[p]);
      g.ambiguous.push_back(std::move(a));
    } else {
      g.unknown.push_back(std::move(a));
    }
    for (std::size_t j = first; j < last; ++j) used[j] = true;
    k = last - 1;
  }
  auto by_position = [](const ambiguity& a, const ambiguity& b) { return a.first < b.first; };
  std::sort(g.ambiguous.begin(), g.ambiguous.end(), by_position);
  std::sort(g.unknown.begin(), g.unknown.end(), by_position);

  // Implied propositions: by the mentioned ones ("implies"), by the domain ("always"), and,
  // when nothing else is grounded, by a set of words ("implied_by") or as the default
  // ("otherwise").
  const std::size_t np = lex.propositions.size();
  std::vector<bool> said(np, false);
  std::vector<bool> implied(np, false);
  for (const auto& m : g.mentions) {
    const auto it = std::find(lex.propositions.begin(), lex.propositions.end(), m.proposition);
    said[static_cast<std::size_t>(it - lex.propositions.begin())] = true;
  }
  bool other = false;
  for (std::size_t p = 0; p < np; ++p) {
    if (!said[p]) continue;
    if (lex.implied[p] != "always") other = true;
    for (const auto q : lex.implies[p]) implied[q] = true;
  }
  for (std::size_t p = 0; p < np; ++p) {
    if (lex.implied[p] == "always") implied[p] = true;
  }
  if (!other) {
    for (std::size_t p = 0; p < np; ++p) {
      if (lex.implied_by[p].empty()) continue;
      const bool all = std::all_of(lex.implied_by[p].begin(), lex.implied_by[p].end(),
                                   [&](std::uint32_t key) {
                                     for (std::size_t k = 0; k < n; ++k) {
                                       if (cand[k].exact == key) return true;
                                       for (const auto& [id, s] : cand[k].near) {
                                         if (id == key) return true;
                                       }
                                     }
                                     return false;
                                   });
      if (all) {
        implied[p] = true;
        other = true;
      }
    }
  }
  for (std::size_t p = 0; p < np; ++p) {
    if (lex.implied[p] == "otherwise" && !other) implied[p] = true;
    if (implied[p] && !said[p]) g.implied.push_back(lex.propositions[p]);
  }
  return g;
}

}  // namespace cottl::nlp
