#include "cottl/planner/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

#include <unistd.h>

namespace cottl::planner {

namespace {

constexpr double box_w = 132, box_h = 56;
constexpr const char* step_colour = "#1f5fbf";
constexpr const char* loop_colour = "#e0701a";

std::string esc(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Room colours from the words of the id, name and propositions (CleanUp letters included).
std::string fill_of(const region& r) {
  static const std::pair<const char*, const char*> colours[] = {
      {"red", "#f6c6c0"},    {"yellow", "#f9eca6"}, {"green", "#c4e8c0"},
      {"blue", "#c3d9f4"},   {"purple", "#dccaf0"}, {"orange", "#fbd5ab"},
      {"pink", "#f7cde3"},   {"landmark", "#e4e4dc"}};
  std::string words = lower(r.id + " " + r.name);
  for (const std::string& p : r.propositions) {
    words += " " + lower(p);
    if (p == "B") words += " blue";
    if (p == "C") words += " green";
    if (p == "R") words += " red";
    if (p == "Y") words += " yellow";
  }
  for (const auto& [word, colour] : colours) {
    if (words.find(word) != std::string::npos) return colour;
  }
  return "#f4f4f4";
}

struct point {
  double x = 0, y = 0;
};

// Positions in layout units: given ones, else breadth-first layers from the start.
std::vector<point> layout(const map& m) {
  const std::size_t n = m.regions.size();
  std::vector<point> at(n);
  bool all_given = true;
  for (const region& r : m.regions) all_given = all_given && r.x.has_value();
  if (all_given) {
    for (std::size_t i = 0; i < n; ++i) at[i] = {*m.regions[i].x, *m.regions[i].y};
    return at;
  }
  std::vector<int> layer(n, -1);
  std::vector<int> row_count;
  std::deque<std::uint32_t> queue{m.start};
  layer[m.start] = 0;
  auto place = [&](std::uint32_t r) {
    const auto l = static_cast<std::size_t>(layer[r]);
    if (row_count.size() <= l) row_count.resize(l + 1, 0);
    at[r] = {double(l), double(row_count[l]++)};
  };
  while (!queue.empty()) {
    const std::uint32_t r = queue.front();
    queue.pop_front();
    place(r);
    for (const arc& a : m.out[r]) {
      if (layer[a.to] < 0) {
        layer[a.to] = layer[r] + 1;
        queue.push_back(a.to);
      }
    }
  }
  // Unreachable regions: one more column.
  const int spare = static_cast<int>(row_count.size());
  for (std::uint32_t r = 0; r < n; ++r) {
    if (layer[r] < 0) {
      layer[r] = spare;
      place(r);
    }
  }
  return at;
}

// The point where the segment from the centre `c` towards `to` leaves the box around `c`.
point border(point c, point to, double pad = 0) {
  const double dx = to.x - c.x, dy = to.y - c.y;
  const double hw = box_w / 2 + pad, hh = box_h / 2 + pad;
  if (dx == 0 && dy == 0) return c;
  const double t = std::min(dx != 0 ? hw / std::abs(dx) : 1e9, dy != 0 ? hh / std::abs(dy) : 1e9);
  return {c.x + dx * t, c.y + dy * t};
}

// Whether the straight line between two region centres crosses a third region's box.
bool obstructed(const std::vector<point>& at, std::size_t from, std::size_t to) {
  for (std::size_t k = 0; k < at.size(); ++k) {
    if (k == from || k == to) continue;
    for (int i = 1; i < 40; ++i) {
      const double t = i / 40.0;
      const double x = at[from].x + (at[to].x - at[from].x) * t;
      const double y = at[from].y + (at[to].y - at[from].y) * t;
      if (std::abs(x - at[k].x) < box_w / 2 + 4 && std::abs(y - at[k].y) < box_h / 2 + 4) return true;
    }
  }
  return false;
}

// The control point of the curve drawn for a move: the midpoint, or, when the straight line
// would cross other regions, a point beside it (always on the same side for a pair of regions).
point base_control(const std::vector<point>& at, std::uint32_t from, std::uint32_t to, double lift) {
  const std::uint32_t lo = std::min(from, to), hi = std::max(from, to);
  point mid{(at[lo].x + at[hi].x) / 2, (at[lo].y + at[hi].y) / 2};
  if (!obstructed(at, lo, hi)) return mid;
  const double dx = at[hi].x - at[lo].x, dy = at[hi].y - at[lo].y, len = std::hypot(dx, dy);
  point nrm{-dy / len, dx / len};
  if (nrm.y > 0 || (nrm.y == 0 && nrm.x > 0)) nrm = {-nrm.x, -nrm.y};  // upwards / leftwards
  return {mid.x + nrm.x * lift, mid.y + nrm.y * lift};
}

std::string trimmed(double v) {
  std::string t = num(v);
  if (t.ends_with(".0")) t.resize(t.size() - 2);
  return t;
}

}  // namespace

std::string render_svg(const map& m, const lasso_plan* p, const svg_options& o) {
  const std::size_t n = m.regions.size();
  const std::vector<point> units = layout(m);
  bool floors = false;
  for (const region& r : m.regions) floors = floors || !r.floor.empty();
  double min_x = 1e18, min_y = 1e18, max_x = -1e18, max_y = -1e18;
  for (const point& u : units) {
    min_x = std::min(min_x, u.x);
    min_y = std::min(min_y, u.y);
    max_x = std::max(max_x, u.x);
    max_y = std::max(max_y, u.y);
  }
  const double left = floors ? 150 : 40, top = 92;
  std::vector<point> at(n);
  for (std::size_t i = 0; i < n; ++i) {
    at[i] = {left + box_w / 2 + (units[i].x - min_x) * o.cell_x,
             top + box_h / 2 + (units[i].y - min_y) * o.cell_y};
  }
  const double width = left + (max_x - min_x) * o.cell_x + box_w + 60;
  const double legend_h = p != nullptr ? 70 : 20;
  const double height = top + (max_y - min_y) * o.cell_y + box_h + 40 + legend_h;

  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\""
    << num(height) << "\" viewBox=\"0 0 " << num(width) << ' ' << num(height)
    << "\" font-family=\"Helvetica, Arial, sans-serif\">\n";
  s << "<defs>\n";
  for (const auto& [id, colour] : {std::pair{"move", "#9a9a9a"}, std::pair{"step", step_colour},
                                   std::pair{"loop", loop_colour}}) {
    s << "<marker id=\"arrow-" << id << "\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" "
      << "markerWidth=\"7\" markerHeight=\"7\" orient=\"auto-start-reverse\"><path d=\"M0,0 L10,5 "
      << "L0,10 z\" fill=\"" << colour << "\"/></marker>\n";
  }
  s << "</defs>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const std::string title = o.title.empty() ? m.name : o.title;
  s << "<text x=\"20\" y=\"32\" font-size=\"20\" font-weight=\"bold\" fill=\"#222\">"
    << esc(title) << "</text>\n";
  if (p != nullptr) {
    auto count = [](std::size_t k, const char* what) {
      return std::to_string(k) + " " + what + (k == 1 ? "" : "s");
    };
    std::string sub = p->exists ? "plan: " + count(p->steps.size(), "step") + ", then a loop of " +
                                      count(p->loop.size(), "region") + " — cost " + trimmed(p->cost)
                                : "no plan: " + p->reason;
    s << "<text x=\"20\" y=\"58\" font-size=\"14\" fill=\"" << (p->exists ? "#444" : "#b00020")
      << "\">" << esc(sub) << "</text>\n";
  }

  // Floors: one band per floor, over the rows its regions occupy.
  if (floors) {
    std::map<std::string, std::pair<double, double>> band;  // floor -> (min y, max y)
    for (std::size_t i = 0; i < n; ++i) {
      const std::string& f = m.regions[i].floor;
      if (f.empty()) continue;
      auto [it, fresh] = band.try_emplace(f, at[i].y, at[i].y);
      it->second.first = std::min(it->second.first, at[i].y);
      it->second.second = std::max(it->second.second, at[i].y);
    }
    int k = 0;
    for (const auto& [name, range] : band) {
      const double y0 = range.first - box_h / 2 - 18, y1 = range.second + box_h / 2 + 18;
      s << "<rect x=\"12\" y=\"" << num(y0) << "\" width=\"" << num(width - 24) << "\" height=\""
        << num(y1 - y0) << "\" rx=\"10\" fill=\"" << (k++ % 2 == 0 ? "#f3f6fa" : "#f7f5ef")
        << "\" stroke=\"#d5dbe3\"/>\n";
      s << "<text x=\"26\" y=\"" << num((y0 + y1) / 2 + 5) << "\" font-size=\"15\" "
        << "font-weight=\"bold\" fill=\"#56606e\">" << esc(name) << "</text>\n";
    }
  }

  // Moves, once per pair of regions.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> drawn;
  for (const move& mv : m.moves) {
    if (mv.from == mv.to) continue;
    const auto key = std::minmax(mv.from, mv.to);
    if (drawn.contains({key.first, key.second}) && !mv.directed) continue;
    drawn[{key.first, key.second}]++;
    const point ctrl = base_control(at, mv.from, mv.to, o.cell_y * 0.55);
    const point a = border(at[mv.from], ctrl), b = border(at[mv.to], ctrl);
    s << "<path d=\"M" << num(a.x) << ',' << num(a.y) << " Q" << num(ctrl.x) << ',' << num(ctrl.y)
      << ' ' << num(b.x) << ',' << num(b.y) << "\" fill=\"none\" stroke=\"#9a9a9a\" stroke-width=\"2\""
      << (mv.directed ? " marker-end=\"url(#arrow-move)\"" : "") << "/>\n";
    if (mv.cost != 1.0) {
      // The curve's midpoint: halfway between the chord's midpoint and the control point.
      const point mid{((a.x + b.x) / 2 + ctrl.x) / 2, ((a.y + b.y) / 2 + ctrl.y) / 2};
      s << "<rect x=\"" << num(mid.x - 13) << "\" y=\"" << num(mid.y - 10)
        << "\" width=\"26\" height=\"17\" rx=\"4\" fill=\"white\" stroke=\"#bbb\"/>"
        << "<text x=\"" << num(mid.x) << "\" y=\"" << num(mid.y + 3) << "\" font-size=\"11\" "
        << "text-anchor=\"middle\" fill=\"#666\">" << trimmed(mv.cost) << "</text>\n";
    }
  }

  // Regions.
  for (std::size_t i = 0; i < n; ++i) {
    const region& r = m.regions[i];
    const bool start = i == m.start;
    s << "<g><rect x=\"" << num(at[i].x - box_w / 2) << "\" y=\"" << num(at[i].y - box_h / 2)
      << "\" width=\"" << num(box_w) << "\" height=\"" << num(box_h) << "\" rx=\"9\" fill=\""
      << fill_of(r) << "\" stroke=\"" << (start ? "#222" : "#8a8f98") << "\" stroke-width=\""
      << (start ? 3 : 1.2) << "\"/>\n";
    s << "<text x=\"" << num(at[i].x) << "\" y=\"" << num(at[i].y - 4) << "\" font-size=\"14\" "
      << "font-weight=\"bold\" text-anchor=\"middle\" fill=\"#222\">" << esc(r.label())
      << "</text>\n";
    std::string props;
    for (const std::string& q : r.propositions) {
      if (!r.floor.empty() && q.find("floor") != std::string::npos) continue;  // the band says it
      if (q == r.label()) continue;
      props += (props.empty() ? "" : ", ") + q;
    }
    if (props.size() > 26) props = props.substr(0, 25) + "…";
    if (!props.empty()) {
      s << "<text x=\"" << num(at[i].x) << "\" y=\"" << num(at[i].y + 15) << "\" font-size=\"11\" "
        << "text-anchor=\"middle\" fill=\"#555\">" << esc(props) << "</text>\n";
    }
    if (start) {
      s << "<text x=\"" << num(at[i].x - box_w / 2 + 4) << "\" y=\"" << num(at[i].y - box_h / 2 - 5)
        << "\" font-size=\"11\" font-weight=\"bold\" fill=\"#222\">START</text>\n";
    }
    s << "</g>\n";
  }

  if (p != nullptr && p->exists) {
    // The walk: steps, then one turn of the loop, each move a curve bent to its right so that
    // going and coming back show as two lines.
    std::vector<std::pair<std::uint32_t, bool>> walk;  // (region, in loop)
    for (const plan_step& st : p->steps) walk.push_back({st.region, false});
    for (const plan_step& st : p->loop) walk.push_back({st.region, true});
    walk.push_back({p->loop.front().region, true});
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> used;
    for (std::size_t i = 0; i + 1 < walk.size(); ++i) {
      const std::uint32_t from = walk[i].first, to = walk[i + 1].first;
      // Moves 0 .. |steps|-1 lead from the start into the loop; the rest go around it.
      const char* colour = i >= p->steps.size() ? loop_colour : step_colour;
      const std::string marker = colour == loop_colour ? "loop" : "step";
      if (from == to) {
        const point c = at[from];
        s << "<path d=\"M" << num(c.x + box_w / 2 - 14) << ',' << num(c.y - box_h / 2) << " a 13 13 0 1 1 "
          << "14 14\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2.5\" marker-end=\"url(#arrow-"
          << marker << ")\"/>\n";
        continue;
      }
      const int again = used[{from, to}]++;
      const point a0 = at[from], b0 = at[to];
      const double dx = b0.x - a0.x, dy = b0.y - a0.y, len = std::hypot(dx, dy);
      const double bend = 16 + 9 * again;
      const point nrm{-dy / len, dx / len};
      const point base = base_control(at, from, to, o.cell_y * 0.55);
      const point ctrl{base.x + nrm.x * bend, base.y + nrm.y * bend};
      const point a = border(a0, ctrl, 2), b = border(b0, ctrl, 4);
      s << "<path d=\"M" << num(a.x) << ',' << num(a.y) << " Q" << num(ctrl.x) << ',' << num(ctrl.y)
        << ' ' << num(b.x) << ',' << num(b.y) << "\" fill=\"none\" stroke=\"" << colour
        << "\" stroke-width=\"2.5\" stroke-opacity=\"0.9\" marker-end=\"url(#arrow-" << marker
        << ")\"/>\n";
    }
    // Numbered badges: steps 1.., loop instants L1..; several visits of one region side by side.
    std::map<std::uint32_t, int> badges;
    auto badge = [&](std::uint32_t r, const std::string& label, const char* colour) {
      const int k = badges[r]++;
      const double x = at[r].x - box_w / 2 + 2 + k * 25, y = at[r].y + box_h / 2 + 1;
      const double w = label.size() > 2 ? 26 : 20;
      s << "<rect x=\"" << num(x - 10) << "\" y=\"" << num(y - 10) << "\" width=\"" << num(w)
        << "\" height=\"20\" rx=\"10\" fill=\"" << colour << "\" stroke=\"white\" stroke-width=\"1.5\"/>"
        << "<text x=\"" << num(x - 10 + w / 2) << "\" y=\"" << num(y + 4) << "\" font-size=\"11\" "
        << "font-weight=\"bold\" text-anchor=\"middle\" fill=\"white\">" << esc(label) << "</text>\n";
    };
    for (std::size_t i = 0; i < p->steps.size(); ++i) badge(p->steps[i].region, std::to_string(i + 1), step_colour);
    for (std::size_t i = 0; i < p->loop.size(); ++i) badge(p->loop[i].region, "L" + std::to_string(i + 1), loop_colour);

    const double ly = height - legend_h + 22;
    s << "<line x1=\"24\" y1=\"" << num(ly) << "\" x2=\"64\" y2=\"" << num(ly) << "\" stroke=\""
      << step_colour << "\" stroke-width=\"3\" marker-end=\"url(#arrow-step)\"/>"
      << "<text x=\"74\" y=\"" << num(ly + 5) << "\" font-size=\"13\" fill=\"#333\">steps 1, 2, … "
      << "from the start</text>\n";
    s << "<line x1=\"294\" y1=\"" << num(ly) << "\" x2=\"334\" y2=\"" << num(ly) << "\" stroke=\""
      << loop_colour << "\" stroke-width=\"3\" marker-end=\"url(#arrow-loop)\"/>"
      << "<text x=\"344\" y=\"" << num(ly + 5) << "\" font-size=\"13\" fill=\"#333\">loop L1, L2, … "
      << "repeated forever (one region: stay there)</text>\n";
    std::string inv;
    for (const std::string& i : p->invariants) inv += (inv.empty() ? "" : ", ") + i;
    if (!inv.empty()) {
      s << "<text x=\"24\" y=\"" << num(ly + 30) << "\" font-size=\"13\" fill=\"#333\">throughout: "
        << esc(inv) << "</text>\n";
    }
  }
  s << "</svg>\n";
  return s.str();
}

result<void> write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  namespace fs = std::filesystem;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const fs::path temp = dir / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()));
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) return fail(errc::io, "cannot write the file", path.string());
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(temp, ec);
      return fail(errc::io, "cannot write the file", path.string());
    }
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    fs::remove(temp, ec);
    return fail(errc::io, "cannot replace the file (" + ec.message() + ")", path.string());
  }
  return {};
}

}  // namespace cottl::planner
