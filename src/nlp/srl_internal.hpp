#pragma once
// The parts of the role labeller (srl.cpp): a bounds-checked reader over one grounded
// instruction, the function words it looks for, and the phases of labelling — pronouns
// (srl_pronouns.cpp), asides and clauses (srl_clauses.cpp), roles (srl_roles.cpp).

#include <cstddef>
#include <string_view>
#include <vector>

#include "cottl/nlp/srl.hpp"
#include "srl_lexicon.hpp"

namespace cottl::nlp::detail {

bool is_stop_word(std::string_view w);
/// ".", "!", "?", ";": the end of a sentence.
inline bool sentence_mark(std::string_view w) {
  return w == "." || w == "!" || w == "?" || w == ";";
}
/// Verbs of staying put, base or -ing form ("keep hovering at X", "park there").
bool is_staying_word(std::string_view w);
/// What follows a subject: "X is / was / got / seems …".
bool is_copula(std::string_view w);
/// "X must / should / has …".
bool is_modal(std::string_view w);
/// Words after a place that say it must not be entered: "X is off limits", "X is closed".
bool is_forbidding_word(std::string_view w);
/// The one addressed by a radio call or a message: "Drone, ...", "... to robot:".
bool addressee(std::string_view w);

// Reads one tokenised instruction; all helpers are bounds-checked so that any input is safe.
class reader {
 public:
  reader(const grounding& g) : g_(g), mention_at_(g.tokens.size(), -1) {
    for (std::size_t k = 0; k < g.mentions.size(); ++k) {
      for (std::size_t t = g.mentions[k].first; t < g.mentions[k].last && t < size(); ++t) {
        mention_at_[t] = static_cast<int>(k);
      }
    }
  }

  [[nodiscard]] std::size_t size() const { return g_.tokens.size(); }
  [[nodiscard]] const std::vector<token>& tokens() const { return g_.tokens; }
  [[nodiscard]] std::string_view word(std::size_t i) const {
    return i < size() ? std::string_view(g_.tokens[i].norm) : std::string_view();
  }
  [[nodiscard]] int mention(std::size_t i) const { return i < size() ? mention_at_[i] : -1; }
  [[nodiscard]] detail::verb_entry verb(std::size_t i) const {
    if (i >= size() || mention_at_[i] >= 0) return {};
    // "left to right", "to the left": a direction, not the verb "leave".
    if (g_.tokens[i].norm == "left") {
      const std::string_view p = i > 0 ? std::string_view(g_.tokens[i - 1].norm) : "";
      if (p != "you" && p != "have" && p != "has" && p != "had" && p != "i" && p != "we") {
        return {};
      }
    }
    // "stop by X", "swing past X", "pop into X": a visit (but "never stop visiting" is not).
    const std::string_view w = g_.tokens[i].norm;
    // "no wait, …", "oh wait": a correction, not a pause.
    if (w == "wait" && i > 0 && (word(i - 1) == "no" || word(i - 1) == "oh")) return {};
    // "report to X", "report back to X": going there.
    const std::string_view nx = word(i + 1);
    if ((w == "stop" || w == "swing" || w == "pop" || w == "stopping" || w == "swinging") &&
        visit_particle(nx)) {
      static const detail::verb_entry visit{verb_kind::motion, "stop", "reach-51.8"};
      return visit;
    }
    if ((w == "report" || w == "reporting") && (nx == "to" || nx == "back")) {
      static const detail::verb_entry go{verb_kind::motion, "report", "reach-51.8"};
      return go;
    }
    const detail::verb_entry v = detail::lookup_verb(g_.tokens[i]);
    // "traverse to X", "cross over to X": going there (a verb of passing names a waypoint
    // only when it has an object).
    if (v.kind == verb_kind::traverse && (nx == "to" || nx == "towards" || nx == "toward")) {
      static const detail::verb_entry go{verb_kind::motion, "go", "reach-51.8"};
      return go;
    }
    return v;
  }
  // A negator, including the split contraction "don t" / "isn t".
  [[nodiscard]] bool negator(std::size_t i) const {
    const std::string_view w = word(i);
    // "in no particular order", "no matter which": no negation of a place.
    if (w == "no" &&
        (word(i + 1) == "particular" || word(i + 1) == "specific" || word(i + 1) == "special" ||
         word(i + 1) == "matter" || word(i + 1) == "need" || word(i + 1) == "rush" ||
         word(i + 1) == "problem" || word(i + 1) == "wait")) {
      return false;
    }
    // "never stop visiting X", "without ceasing": the negation cancels the stopping (but
    // "don't stop at X" forbids a visit).
    if (is_stop_word(word(i + 1)) && !visit_particle(word(i + 2))) return false;
    if (detail::is_negator(w)) return true;
    if (w == "t" && i > 0) {
      static const std::array<std::string_view, 12> stems = {
          "don", "doesn", "didn", "isn", "aren", "won", "can", "wasn", "weren", "shouldn",
          "mustn", "haven"};
      return std::find(stems.begin(), stems.end(), word(i - 1)) != stems.end();
    }
    // "all but the green ones", "anything but blue"
    if (w == "but" && i > 0) {
      const std::string_view p = word(i - 1);
      if (p == "all" || p == "everything" || p == "anything" || p == "any" || p == "every" ||
          p == "blocks" || p == "cubes" || p == "objects") {
        return true;
      }
      // "every block but", "any color but", "all the boxes but"
      for (std::size_t k = i - 1; k > 0 && k + 3 >= i; --k) {
        if (mention(k) >= 0 || is(k, ",")) break;
        const std::string_view q = word(k - 1);
        if (q == "every" || q == "any" || q == "all" || q == "each") return true;
      }
    }
    if (w == "other" && word(i + 1) == "than") return true;
    return false;
  }
  [[nodiscard]] bool is(std::size_t i, std::string_view w) const { return word(i) == w; }
  // The particle of a visit: "stop by", "swing past", "pop into".
  [[nodiscard]] static bool visit_particle(std::string_view w) {
    return w == "by" || w == "at" || w == "in" || w == "into" || w == "over" || w == "past" ||
           w == "off";
  }
  // "through", "via", …, and "though" right after a verb of motion ("going though the green
  // room"): a conjunction never follows its verb directly, so that is a misspelt "through".
  [[nodiscard]] bool path_preposition(std::size_t i) const {
    const std::string_view w = word(i);
    if (detail::is_path_preposition(w)) return true;
    if (w != "though" || i == 0) return false;
    const verb_kind k = verb(i - 1).kind;
    return k == verb_kind::motion || k == verb_kind::traverse;
  }

 private:
  const grounding& g_;
  std::vector<int> mention_at_;
};

/// A slip in a long connective that leaves no English word ("befor", "unitl"): the connective.
std::string_view connective_spelling(std::string_view w);
/// Whether `w` links clauses, and how.
bool is_connective(std::string_view w, link& l);
/// Words skipped when looking for the verb that starts a coordinated clause ("and always avoid").
bool is_clause_prefix(std::string_view w);

struct cues {
  bool neg = false, avoid = false, maintain = false, depart = false, within = false;
  bool path = false, source = false, only_path = false, always = false, destination_prep = false;
  bool only = false, route = false, away = false, emphatic_always = false, sometime = false;
  /// "from <words> to X": the source phrase ended before X, which the "to" introduces.
  bool source_closed = false;
  verb_kind last_verb = verb_kind::none;
  bool prep_after_verb = false;
};

/// "drop off at X", "drop this off at X", "hand it off": a delivery, not a departure.
bool dropping_off(const reader& r, std::size_t i);
/// The cues of the words [from, to).
cues read_cues(const reader& r, std::size_t from, std::size_t to);

/// Pronouns for the place named last become mentions of it ("through it", "stay there").
void resolve_pronouns(grounding& g);
/// The tokens of asides ("A or, if you prefer, B", "A or, failing that, B"): a choice goes on.
std::vector<bool> find_asides(const reader& r);
/// Whether the words [from, colon) and the ':' at `colon` are a heading ("Watch order:",
/// "Security rule:", "Step 2:"): they say what kind of text follows.
bool heading_at(const reader& r, std::size_t from, std::size_t colon);
/// Splits the instruction into clauses and reads what each says of itself (permission,
/// order, "first", "only after").
void split_clauses(const reader& r, const std::vector<bool>& aside, labelling& out);
/// The clause of a token (clauses are in token order).
std::size_t clause_of(const std::vector<clause>& clauses, std::size_t tok);
/// Which clauses name a place.
std::vector<bool> clauses_naming(const labelling& out);
/// The role of every mention, and the objects of carrying verbs.
void label_roles(const reader& r, const std::vector<bool>& aside, labelling& out);

}  // namespace cottl::nlp::detail
