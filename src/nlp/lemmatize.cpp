// A small rule-based English lemmatiser for planning instructions: irregular forms from a
// table, then suffix rules for plurals, -ing, -ed and third-person -s. It errs on the side of
// leaving a word alone (a wrong lemma hurts matching more than a missing one).

#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "cottl/nlp/ground.hpp"

namespace cottl::nlp {

namespace {

const std::unordered_map<std::string_view, std::string_view>& irregular() {
  static const std::unordered_map<std::string_view, std::string_view> words = {
      {"went", "go"},
      {"gone", "go"},
      {"goes", "go"},
      {"going", "go"},
      {"took", "take"},
      {"taken", "take"},
      {"brought", "bring"},
      {"ran", "run"},
      {"made", "make"},
      {"found", "find"},
      {"got", "get"},
      {"gotten", "get"},
      {"came", "come"},
      {"was", "be"},
      {"were", "be"},
      {"is", "be"},
      {"are", "be"},
      {"am", "be"},
      {"been", "be"},
      {"being", "be"},
      {"has", "have"},
      {"had", "have"},
      {"does", "do"},
      {"did", "do"},
      {"done", "do"},
      {"kept", "keep"},
      {"held", "hold"},
      {"led", "lead"},
      {"flew", "fly"},
      {"flown", "fly"},
      {"flies", "fly"},
      {"put", "put"},
      {"saw", "see"},
      {"seen", "see"},
      {"stood", "stand"},
      {"caught", "catch"},
      {"sought", "seek"},
      {"drove", "drive"},
      {"driven", "drive"},
      {"rode", "ride"},
      {"thrown", "throw"},
      {"threw", "throw"},
      {"placed", "place"},
      {"dropped", "drop"},
      {"children", "child"},
      {"men", "man"},
      {"women", "woman"},
      {"feet", "foot"},
      {"stairs", "stair"},
      {"boxes", "box"},
      {"ones", "one"},
      {"its", "its"},
      {"this", "this"},
      {"his", "his"},
      {"always", "always"},
      {"perhaps", "perhaps"},
      {"across", "across"},
      {"less", "less"},
      {"unless", "unless"},
      {"thus", "thus"},
      {"plus", "plus"},
      {"yes", "yes"},
      {"as", "as"},
      {"us", "us"},
      {"whereas", "whereas"},
      {"news", "news"},
      {"series", "series"},
      {"during", "during"},
      {"nothing", "nothing"},
      {"something", "something"},
      {"anything", "anything"},
      {"everything", "everything"},
      {"thing", "thing"},
      {"things", "thing"},
      {"ceiling", "ceiling"},
      {"building", "building"},
      {"morning", "morning"},
      {"evening", "evening"},
      {"bring", "bring"},
      {"string", "string"},
      {"king", "king"},
      {"ring", "ring"},
      {"wing", "wing"},
      {"sing", "sing"},
      {"swing", "swing"},
      {"spring", "spring"},
      {"sling", "sling"},
      {"red", "red"},
      {"bed", "bed"},
      {"need", "need"},
      {"speed", "speed"},
      {"feed", "feed"},
      {"seed", "seed"},
      {"proceed", "proceed"},
      {"exceed", "exceed"},
      {"succeed", "succeed"},
      {"shed", "shed"},
      {"sled", "sled"},
      {"hundred", "hundred"},
      {"colored", "colored"},
      {"coloured", "colored"},
      {"bus", "bus"},
      {"gas", "gas"},
      {"glass", "glass"},
      {"pass", "pass"},
      {"lens", "lens"},
      {"towards", "toward"},
      {"afterwards", "afterward"},
      {"backwards", "backward"},
      {"forwards", "forward"},
      {"downstairs", "downstairs"},
      {"upstairs", "upstairs"},
      {"sometimes", "sometimes"},
      {"besides", "besides"},
      {"left", "left"},
      {"lying", "lie"},
      {"dying", "die"},
      {"tying", "tie"},
      {"gray", "gray"},
      {"grey", "gray"},
      {"colour", "color"},
      {"colours", "color"},
      {"centre", "center"},
      {"theatre", "theater"},
      {"metres", "meter"},
      {"metre", "meter"},
      {"centres", "center"},
      {"theatres", "theater"},
      {"tyre", "tire"},
      {"tyres", "tire"},
      {"kerb", "curb"},
      {"storey", "story"},
      {"storeys", "story"},
      {"aluminium", "aluminum"},
      {"favourite", "favorite"},
      {"travelling", "travel"},
      {"travelled", "travel"},
      {"traveling", "travel"},
      {"traveled", "travel"},
      {"cancelled", "cancel"},
      {"labelled", "label"},
      {"visiting", "visit"},
      {"visited", "visit"},
      {"exiting", "exit"},
      {"exited", "exit"},
      {"entering", "enter"},
      {"entered", "enter"},
      {"staying", "stay"},
      {"using", "use"},
      {"used", "use"},
      {"leaving", "leave"},
      {"arriving", "arrive"},
      {"having", "have"},
      {"ignoring", "ignore"},
      {"ignored", "ignore"},
      {"exploring", "explore"},
      {"explored", "explore"},
      {"storing", "store"},
      {"stored", "store"},
      {"excluding", "exclude"},
      {"excluded", "exclude"},
      {"including", "include"},
      {"included", "include"},
      {"scoring", "score"},
      {"monitoring", "monitor"},
      {"coloring", "color"},
      {"colouring", "color"},
      {"declining", "decline"},
      {"continuing", "continue"},
      {"continued", "continue"},
  };
  return words;
}

bool vowel(char c) { return c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u'; }

bool has_vowel(std::string_view s) {
  for (const char c : s) {
    if (vowel(c) || c == 'y') return true;
  }
  return false;
}

bool ascii_word(std::string_view s) {
  for (const char c : s) {
    if (!((c >= 'a' && c <= 'z') || c == '\'')) return false;
  }
  return true;
}

// After stripping -ing or -ed: "stopp" -> "stop", "mov" -> "move", "plac" -> "place".
std::string restore_stem(std::string stem) {
  const std::size_t n = stem.size();
  if (n >= 3 && stem[n - 1] == stem[n - 2] && !vowel(stem[n - 1]) && stem[n - 1] != 'l' &&
      stem[n - 1] != 's' && stem[n - 1] != 'z' && stem[n - 1] != 'f') {
    stem.pop_back();
    return stem;
  }
  const char last = stem.back();
  if (last == 'v' || last == 'c' || last == 'u' || last == 'z') return stem + 'e';
  if (stem.ends_with("ud") || (stem.ends_with("id") && n >= 5 && stem[n - 3] != 'o')) {
    return stem + 'e';  // "includ" -> "include", "decid" -> "decide"; "avoid" stays
  }
  // consonant + "l"/"r" after a consonant: "circl" -> "circle", "handl" -> "handle".
  if (n >= 3 && (last == 'l') && !vowel(stem[n - 2]) && stem[n - 2] != 'l' &&
      stem[n - 2] != 'r') {
    return stem + 'e';
  }
  // A short consonant-vowel-consonant stem takes an e: "tak" -> "take", "mak" -> "make".
  if (n == 3 && !vowel(stem[0]) && vowel(stem[1]) && !vowel(stem[2]) && stem[2] != 'w' &&
      stem[2] != 'x' && stem[2] != 'y') {
    return stem + 'e';
  }
  // -at, -ot, -it stems of longer verbs: "locat" -> "locate", "rotat" -> "rotate", "not"
  // excluded by length.
  if (n >= 5 && last == 't' && stem[n - 2] == 'a' && !vowel(stem[n - 3])) return stem + 'e';
  if (n >= 4 && (stem.ends_with("as") || stem.ends_with("is") || stem.ends_with("os") ||
                 stem.ends_with("us"))) {
    return stem + 'e';  // "clos" -> "close", "rais" -> "raise", "paus" -> "pause"
  }
  return stem;
}

}  // namespace

std::string lemmatize(std::string_view norm) {
  if (const auto it = irregular().find(norm); it != irregular().end()) return std::string(it->second);
  std::string w(norm);
  if (w.size() > 2 && w.ends_with("'s")) return lemmatize(w.substr(0, w.size() - 2));
  if (!ascii_word(w) || w.size() <= 3) return w;
  const std::size_t n = w.size();
  if (w.ends_with("ies") && n > 4) return w.substr(0, n - 3) + "y";
  if (w.ends_with("ing") && n >= 6) {
    const std::string stem = w.substr(0, n - 3);
    if (has_vowel(stem)) return restore_stem(stem);
    return w;
  }
  if (w.ends_with("ied") && n > 4) return w.substr(0, n - 3) + "y";
  if (w.ends_with("eed")) return w;
  if (w.ends_with("ed") && n >= 5) {
    const std::string stem = w.substr(0, n - 2);
    if (has_vowel(stem)) {
      // "moved" -> "move" directly when the e was the verb's own ("mov" + "ed").
      return restore_stem(stem);
    }
    return w;
  }
  if (w.ends_with("sses") || w.ends_with("shes") || w.ends_with("ches") || w.ends_with("xes") ||
      w.ends_with("zzes")) {
    return w.substr(0, n - 2);
  }
  if (w.ends_with("ss") || w.ends_with("us") || w.ends_with("is") || w.ends_with("'s")) return w;
  if (w.back() == 's' && n >= 4) return w.substr(0, n - 1);
  return w;
}

}  // namespace cottl::nlp
