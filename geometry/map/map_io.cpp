// TriVis map reading, writing and validation (see ../shared/maps/README.md for the format).
// Unlike the TriVis loader, every file that TriVis would misread (obstacle before border,
// [SCALE] after coordinates, trailing empty section, non-numeric token) is rejected with a
// message naming the line, and the geometry is checked before anything else sees it.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <optional>
#include <sstream>
#include <system_error>

#include "common/input_error.hpp"
#include "common/input_file.hpp"
#include "common/output_file.hpp"
#include "geometry/map/map.hpp"
#include "geometry/map/segments.hpp"

namespace vigil::geometry {
namespace {

using detail::Contact;

std::string shortest(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string point_text(Point p) { return "(" + shortest(p.x) + ", " + shortest(p.y) + ")"; }

std::string ring_name(std::size_t ring) {
  return ring == 0 ? std::string("border") : "obstacle " + std::to_string(ring);
}

// A token as shown in a message: bounded length, and garbage bytes made visible.
std::string shown(std::string_view token) {
  std::string out;
  for (std::size_t i = 0; i < token.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  if (token.size() > 40) out += "...";
  return out;
}

struct Token {
  std::string_view text;
  int line;
};

std::vector<Token> tokenize(std::string_view text) {
  std::vector<Token> tokens;
  int line = 1;
  std::size_t i = 0;
  const auto is_space = [](char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
  };
  while (i < text.size()) {
    if (is_space(text[i])) {
      if (text[i] == '\n') ++line;
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < text.size() && !is_space(text[i])) ++i;
    tokens.push_back({text.substr(start, i - start), line});
  }
  return tokens;
}

enum class NumberStatus { ok, not_a_number, out_of_range };

// The whole token must be a decimal or scientific number (std::stod would accept "1abc").
NumberStatus parse_number(std::string_view token, double& value) {
  std::string_view body = token;
  if (!body.empty() && body.front() == '+') {
    body.remove_prefix(1);
    if (!body.empty() && body.front() == '-') return NumberStatus::not_a_number;
  }
  if (body.empty()) return NumberStatus::not_a_number;
  const auto res = std::from_chars(body.data(), body.data() + body.size(), value);
  if (res.ptr != body.data() + body.size()) return NumberStatus::not_a_number;
  if (res.ec == std::errc::result_out_of_range) {
    // from_chars reports both overflow and underflow; only overflow is an error.
    const std::string copy(body);
    value = std::strtod(copy.c_str(), nullptr);
    return std::isfinite(value) ? NumberStatus::ok : NumberStatus::out_of_range;
  }
  if (res.ec != std::errc()) return NumberStatus::not_a_number;
  return NumberStatus::ok;
}

bool is_section(std::string_view t) { return t == "[SCALE]" || t == "[BORDER]" || t == "[OBSTACLE]"; }

std::string upper(std::string_view t) {
  std::string u(t);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

// ---------------------------------------------------------------------------------------------
// Validation. `lines` (per ring, per vertex) and `section_lines` (per ring) are present when the
// map came from a file; then problems name file lines, otherwise vertex indices.

struct Where {
  const std::string& source;
  const std::vector<std::vector<int>>* lines;
  const std::vector<int>* section_lines;

  int vertex_line(std::size_t ring, std::size_t i) const { return lines ? (*lines)[ring][i] : 0; }
  int ring_line(std::size_t ring) const { return section_lines ? (*section_lines)[ring] : 0; }
  std::string vertex(std::size_t ring, std::size_t i) const {
    return lines ? "line " + std::to_string((*lines)[ring][i]) : "vertex " + std::to_string(i);
  }
  // Edges are named by their two vertices, which reads right whatever the ring's direction was
  // in the file; an edge's line is the first of its two.
  std::pair<int, int> edge_ends(std::size_t ring, std::size_t i) const {
    const std::size_t n = lines ? (*lines)[ring].size() : 0;
    if (!lines) return {static_cast<int>(i), -1};
    const int a = (*lines)[ring][i], b = (*lines)[ring][(i + 1) % n];
    return {std::min(a, b), std::max(a, b)};
  }
  int edge_line(std::size_t ring, std::size_t i) const { return lines ? edge_ends(ring, i).first : 0; }
  std::pair<std::size_t, int> edge_key(std::size_t ring, std::size_t i) const {
    return lines ? std::pair<std::size_t, int>{0, edge_line(ring, i)} : std::pair<std::size_t, int>{ring, static_cast<int>(i)};
  }
  std::string edge(std::size_t ring, std::size_t i, std::size_t n) const {
    if (!lines) return "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n);
    const auto [a, b] = edge_ends(ring, i);
    return "lines " + std::to_string(a) + " and " + std::to_string(b);
  }
  [[noreturn]] void fail(int line, const std::string& problem) const {
    throw InputError(source, line, problem);
  }
};

struct Edge {
  int ring;
  int index;  // edge from vertex index to index + 1 (cyclic)
  double xmin, xmax, ymin, ymax;
};

// Checks every pair of edges whose bounding boxes overlap, found by a sweep over x: edges of one
// ring may only share the vertex between consecutive edges, edges of different rings nothing.
void check_edges(const Map& map, const Where& where) {
  std::vector<const Ring*> rings{&map.border};
  for (const Ring& h : map.holes) rings.push_back(&h);
  std::vector<Edge> edges;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const Ring& ring = *rings[r];
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point a = ring[i], b = ring[(i + 1) % ring.size()];
      edges.push_back({static_cast<int>(r), static_cast<int>(i), std::min(a.x, b.x), std::max(a.x, b.x),
                       std::min(a.y, b.y), std::max(a.y, b.y)});
    }
  }
  std::vector<int> order(edges.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return edges[a].xmin != edges[b].xmin ? edges[a].xmin < edges[b].xmin : a < b;
  });

  const auto endpoints = [&](const Edge& e) {
    const Ring& ring = *rings[e.ring];
    return std::pair{ring[e.index], ring[(e.index + 1) % ring.size()]};
  };

  std::vector<int> active;
  for (int id : order) {
    const Edge& e = edges[id];
    const auto [a, b] = endpoints(e);
    for (std::size_t k = 0; k < active.size();) {
      const Edge& f = edges[active[k]];
      if (f.xmax < e.xmin) {
        active[k] = active.back();
        active.pop_back();
        continue;
      }
      ++k;
      if (f.ymax < e.ymin || e.ymax < f.ymin) continue;
      const auto [c, d] = endpoints(f);
      bool bad;
      Contact contact = Contact::touch;
      if (e.ring == f.ring) {
        const int n = static_cast<int>(rings[e.ring]->size());
        const int i = std::min(e.index, f.index), j = std::max(e.index, f.index);
        const Ring& ring = *rings[e.ring];
        if (j == i + 1) {
          bad = detail::adjacent_overlap(ring[i], ring[j], ring[(j + 1) % n]);
        } else if (i == 0 && j == n - 1) {
          bad = detail::adjacent_overlap(ring[j], ring[0], ring[1]);
        } else {
          bad = detail::segment_contact(a, b, c, d) != Contact::none;
        }
      } else {
        contact = detail::segment_contact(a, b, c, d);
        bad = contact != Contact::none;
      }
      if (!bad) continue;
      // The edge that comes later in the file (or in the map) is the offending one.
      const bool e_later = where.edge_key(e.ring, e.index) > where.edge_key(f.ring, f.index);
      const Edge& late = e_later ? e : f;
      const Edge& early = e_later ? f : e;
      const std::string which = ": the edge between " + where.edge(late.ring, late.index, rings[late.ring]->size()) + " meets the edge between " +
                                 where.edge(early.ring, early.index, rings[early.ring]->size());
      if (e.ring == f.ring) {
        where.fail(where.edge_line(late.ring, late.index), ring_name(e.ring) + " is self-intersecting" + which);
      } else {
        const Edge& hole = e.ring > f.ring ? e : f;
        const Edge& other = e.ring > f.ring ? f : e;
        const std::string verb = contact == Contact::cross ? " crosses " : " touches ";
        where.fail(where.edge_line(late.ring, late.index),
                   ring_name(hole.ring) + verb + (other.ring == 0 ? "the border" : ring_name(other.ring)) + which);
      }
    }
    active.push_back(id);
  }
}

// Exact orientation of a simple ring: the turn at its lexicographically lowest vertex.
int ring_orientation(const Ring& ring) {
  const std::size_t n = ring.size();
  if (n < 3) return 0;
  std::size_t m = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (ring[i].y < ring[m].y || (ring[i].y == ring[m].y && ring[i].x < ring[m].x)) m = i;
  return orientation(ring[(m + n - 1) % n], ring[m], ring[(m + 1) % n]);
}

void validate_impl(const Map& map, const Where& where, bool check_orientation) {
  const std::size_t rings = map.holes.size() + 1;
  const auto ring_at = [&](std::size_t r) -> const Ring& { return r == 0 ? map.border : map.holes[r - 1]; };
  for (std::size_t r = 0; r < rings; ++r) {
    const Ring& ring = ring_at(r);
    if (ring.size() < 3)
      where.fail(where.ring_line(r), ring_name(r) + " has " + std::to_string(ring.size()) +
                                         " vertices, needs at least 3");
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point p = ring[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y))
        where.fail(where.vertex_line(r, i), ring_name(r) + " has a non-finite coordinate at " + where.vertex(r, i));
      if (std::abs(p.x) > kMaxAbsCoordinate || std::abs(p.y) > kMaxAbsCoordinate)
        where.fail(where.vertex_line(r, i), ring_name(r) + " has a coordinate above " +
                                                shortest(kMaxAbsCoordinate) + " m at " + where.vertex(r, i));
      if (p == ring[(i + 1) % ring.size()])
        where.fail(where.vertex_line(r, i), ring_name(r) + " repeats the vertex " + point_text(p) + " at " +
                                                where.vertex(r, i));
    }
  }
  check_edges(map, where);
  for (std::size_t r = 0; r < rings; ++r) {
    const Ring& ring = ring_at(r);
    if (signed_area(ring) == 0.0) where.fail(where.ring_line(r), ring_name(r) + " has zero area");
    if (check_orientation) {
      const int want = r == 0 ? 1 : -1;
      if (ring_orientation(ring) != want)
        where.fail(where.ring_line(r), ring_name(r) + (r == 0 ? " must be counter-clockwise" : " must be clockwise"));
    }
  }
  // No two rings meet, so each hole lies wholly inside or wholly outside any other ring and one
  // vertex decides.
  for (std::size_t h = 1; h < rings; ++h)
    if (locate_in_ring(map.border, ring_at(h)[0]) < 0)
      where.fail(where.ring_line(h), ring_name(h) + " lies outside the border");
  std::vector<BBox> boxes;
  for (const Ring& hole : map.holes) boxes.push_back(bbox(hole));
  std::vector<std::size_t> by_x(map.holes.size());
  std::iota(by_x.begin(), by_x.end(), 0);
  std::sort(by_x.begin(), by_x.end(), [&](std::size_t a, std::size_t b) { return boxes[a].xmin < boxes[b].xmin; });
  for (std::size_t k = 0; k < by_x.size(); ++k) {
    for (std::size_t l = k + 1; l < by_x.size() && boxes[by_x[l]].xmin <= boxes[by_x[k]].xmax; ++l) {
      for (auto [inner, outer] : {std::pair{by_x[l], by_x[k]}, std::pair{by_x[k], by_x[l]}}) {
        const BBox &bi = boxes[inner], &bo = boxes[outer];
        if (bi.xmin < bo.xmin || bi.xmax > bo.xmax || bi.ymin < bo.ymin || bi.ymax > bo.ymax) continue;
        if (locate_in_ring(map.holes[outer], map.holes[inner][0]) > 0)
          where.fail(where.ring_line(inner + 1),
                     ring_name(inner + 1) + " lies inside " + ring_name(outer + 1));
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Parsing.

struct RawRing {
  int section_line = 0;
  std::vector<double> numbers;
  std::vector<int> number_lines;
};

struct Warning {
  int line;
  std::string text;
};

// Removes (in file units, with the file's coordinates) repeated consecutive vertices (keeping the first occurrence) and exactly collinear
// vertices until none are left, with a linked list and a work stack so that it is linear.
// Returns the problem when the ring collapses below 3 vertices.
std::optional<std::string> clean_ring(Ring& pts, std::vector<int>& lines, std::size_t r,
                                      std::vector<Warning>& warnings) {
  const int n = static_cast<int>(pts.size());
  std::vector<int> next(n), prev(n);
  std::vector<char> alive(n, 1);
  for (int i = 0; i < n; ++i) next[i] = (i + 1) % n, prev[i] = (i + n - 1) % n;
  int count = n;
  std::vector<int> work(n);
  for (int i = 0; i < n; ++i) work[i] = n - 1 - i;  // pop in file order
  const auto remove = [&](int v) {
    alive[v] = 0;
    next[prev[v]] = next[v];
    prev[next[v]] = prev[v];
    --count;
    work.push_back(next[v]);
    work.push_back(prev[v]);
  };
  while (!work.empty() && count >= 3) {
    const int i = work.back();
    work.pop_back();
    if (!alive[i]) continue;
    const int j = next[i], p = prev[i];
    if (pts[i] == pts[j]) {
      const int v = std::max(i, j);  // the later one in the file is the repeat
      warnings.push_back({lines[v], "removed repeated vertex " + point_text(pts[v]) + " of " + ring_name(r)});
      remove(v);
    } else if (pts[p] != pts[i] && orientation(pts[p], pts[i], pts[j]) == 0) {
      warnings.push_back({lines[i], "removed collinear vertex " + point_text(pts[i]) + " of " + ring_name(r)});
      remove(i);
    }
  }
  if (count < 3) {
    Ring distinct = pts;
    std::sort(distinct.begin(), distinct.end(), [](Point a, Point b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
    const auto distinct_count = std::unique(distinct.begin(), distinct.end()) - distinct.begin();
    return distinct_count < 3 ? ring_name(r) + " has fewer than 3 distinct vertices"
                              : ring_name(r) + " has zero area: all its vertices are collinear";
  }
  Ring kept;
  std::vector<int> kept_lines;
  for (int i = 0; i < n; ++i)
    if (alive[i]) kept.push_back(pts[i]), kept_lines.push_back(lines[i]);
  pts = std::move(kept);
  lines = std::move(kept_lines);
  return std::nullopt;
}

}  // namespace

void validate_map(const Map& map, const std::string& source) {
  validate_impl(map, Where{source, nullptr, nullptr}, true);
}

Map parse_map(std::string_view text, const std::string& source, LoadReport* report) {
  const auto fail = [&](int line, const std::string& problem) -> void { throw InputError(source, line, problem); };
  const std::vector<Token> tokens = tokenize(text);
  if (tokens.empty()) fail(0, "empty file");

  Map map;
  map.name = std::filesystem::path(source).stem().string();
  std::vector<std::vector<int>> lines;
  std::vector<int> section_lines;
  std::vector<Warning> warnings;
  int raw_vertices = 0;

  std::optional<double> scale;
  int scale_line = 0, border_line = 0;
  std::optional<RawRing> open;  // the section being read

  const auto close = [&] {
    if (!open) return;
    const std::size_t r = section_lines.size();
    if (open->numbers.size() % 2 != 0)
      fail(open->number_lines.back(), "odd number of coordinates in " + ring_name(r) + " (" +
                                          std::to_string(open->numbers.size()) + " numbers)");
    Ring ring;
    std::vector<int> ring_lines;
    for (std::size_t k = 0; k + 1 < open->numbers.size(); k += 2) {
      ring.push_back({open->numbers[k], open->numbers[k + 1]});
      ring_lines.push_back(open->number_lines[k]);
    }
    raw_vertices += static_cast<int>(ring.size());
    if (ring.size() < 3)
      fail(open->section_line, ring_name(r) + " has " + std::to_string(ring.size()) + " vertices, needs at least 3");
    // Cleaning decides collinearity in file units: scaling by 0.01 rounds, and would hide a
    // vertex that is exactly collinear as written (potholes.txt has one).
    if (const auto problem = clean_ring(ring, ring_lines, r, warnings)) fail(open->section_line, *problem);
    for (Point& p : ring) p = {p.x * *scale, p.y * *scale};
    if (ring_orientation(ring) == (r == 0 ? -1 : 1)) {
      std::reverse(ring.begin(), ring.end());
      std::reverse(ring_lines.begin(), ring_lines.end());
    }
    if (r == 0) {
      map.border = std::move(ring);
    } else {
      map.holes.push_back(std::move(ring));
    }
    lines.push_back(std::move(ring_lines));
    section_lines.push_back(open->section_line);
    open.reset();
  };

  for (std::size_t t = 0; t < tokens.size(); ++t) {
    const Token& tok = tokens[t];
    if (tok.text == "[SCALE]") {
      if (scale) fail(tok.line, "repeated [SCALE] (first on line " + std::to_string(scale_line) + ")");
      if (t + 1 == tokens.size() || is_section(tokens[t + 1].text)) fail(tok.line, "[SCALE] has no value");
      const Token& value = tokens[t + 1];
      double s = 0;
      const NumberStatus status = parse_number(value.text, s);
      if (status == NumberStatus::not_a_number)
        fail(value.line, "[SCALE] value '" + shown(value.text) + "' is not a number");
      if (status == NumberStatus::out_of_range || !std::isfinite(s))
        fail(value.line, "[SCALE] value '" + shown(value.text) + "' is not finite");
      if (s <= 0) fail(value.line, "[SCALE] must be positive, got " + shown(value.text));
      scale = s;
      scale_line = tok.line;
      ++t;
    } else if (tok.text == "[BORDER]") {
      close();
      if (border_line) fail(tok.line, "repeated [BORDER] (first on line " + std::to_string(border_line) + ")");
      border_line = tok.line;
      open = RawRing{tok.line, {}, {}};
    } else if (tok.text == "[OBSTACLE]") {
      if (!border_line) fail(tok.line, "[OBSTACLE] before [BORDER]: the border must be the first polygon");
      close();
      open = RawRing{tok.line, {}, {}};
    } else if (tok.text.front() == '[' && tok.text.back() == ']' && tok.text.size() > 1) {
      const std::string u = upper(tok.text);
      const bool wrong_case = is_section(u);
      fail(tok.line, "unknown section " + shown(tok.text) + (wrong_case ? " (section names are upper case)" : ""));
    } else {
      double v = 0;
      const NumberStatus status = parse_number(tok.text, v);
      if (status == NumberStatus::not_a_number) fail(tok.line, "not a number: '" + shown(tok.text) + "'");
      if (status == NumberStatus::out_of_range) fail(tok.line, "coordinate '" + shown(tok.text) + "' is out of range");
      if (!std::isfinite(v)) fail(tok.line, "non-finite coordinate '" + shown(tok.text) + "'");
      if (!scale) {
        for (std::size_t u = t + 1; u < tokens.size(); ++u)
          if (tokens[u].text == "[SCALE]")
            fail(tokens[u].line, "[SCALE] must come before the first coordinate (line " + std::to_string(tok.line) + ")");
        fail(tok.line, "missing [SCALE] before the first coordinate");
      }
      if (!open) fail(tok.line, "coordinate outside a [BORDER] or [OBSTACLE] section");
      const double scaled = v * *scale;
      if (!std::isfinite(scaled))
        fail(tok.line, "coordinate '" + shown(tok.text) + "' times [SCALE] is not finite");
      if (std::abs(scaled) > kMaxAbsCoordinate)
        fail(tok.line, "coordinate " + shortest(scaled) + " m exceeds the limit of " + shortest(kMaxAbsCoordinate) + " m");
      open->numbers.push_back(v);
      open->number_lines.push_back(tok.line);
    }
  }
  close();
  if (!border_line) fail(0, "missing [BORDER]");

  validate_impl(map, Where{source, &lines, &section_lines}, false);

  if (report) {
    std::stable_sort(warnings.begin(), warnings.end(), [](const Warning& a, const Warning& b) { return a.line < b.line; });
    for (const Warning& w : warnings) report->warnings.push_back(source + ":" + std::to_string(w.line) + ": " + w.text);
    report->raw_vertices = raw_vertices;
    report->removed_vertices = static_cast<int>(warnings.size());
  }
  return map;
}

Map load_map(const std::filesystem::path& path, LoadReport* report) {
  const std::string source = path.string();
  // Not found, a directory, unreadable, or larger than kMaxInputBytes (/dev/zero): InputError.
  Map map = parse_map(read_input_file(path), source, report);
  map.name = path.stem().string();
  map.source = source;
  return map;
}

std::string format_map(const Map& map) {
  std::string out = "[SCALE]\n1\n\n[BORDER]\n";
  const auto ring = [&](const Ring& r) {
    for (Point p : r) out += shortest(p.x) + " " + shortest(p.y) + "\n";
  };
  ring(map.border);
  for (const Ring& h : map.holes) {
    out += "\n[OBSTACLE]\n";
    ring(h);
  }
  return out;
}

void save_map(const Map& map, const std::filesystem::path& path) { write_output_file(path, format_map(map)); }

MapInfo map_info(const Map& map) {
  MapInfo info;
  const BBox box = bbox(map.border);
  info.width = box.empty() ? 0 : box.width();
  info.height = box.empty() ? 0 : box.height();
  info.holes = static_cast<int>(map.holes.size());
  info.vertices = static_cast<int>(map.border.size());
  for (const Ring& h : map.holes) info.vertices += static_cast<int>(h.size());
  info.raw_vertices = info.vertices;
  info.free_area = area(PolygonWithHoles{map.border, map.holes});
  return info;
}

MapInfo map_info(const Map& map, const LoadReport& report) {
  MapInfo info = map_info(map);
  info.raw_vertices = report.raw_vertices;
  return info;
}

}  // namespace vigil::geometry
