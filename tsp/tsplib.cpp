#include "tsp/tsplib.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "common/input_error.hpp"
#include "common/input_file.hpp"
#include "common/output_file.hpp"

namespace vigil::tsp {

namespace {

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> split_ws(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  std::string tok;
  while (in >> tok) out.push_back(tok);
  return out;
}

// A whole token as a finite number (strtod accepts TSPLIB's "1.2e+03" and plain integers).
std::optional<double> to_number(const std::string& tok) {
  if (tok.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(tok.c_str(), &end);
  if (end != tok.c_str() + tok.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> to_integer(const std::string& tok) {
  long long v = 0;
  const char* first = tok.data();
  if (!tok.empty() && tok[0] == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, tok.data() + tok.size(), v);
  if (ec != std::errc() || ptr != tok.data() + tok.size()) return std::nullopt;
  return v;
}

struct Lines {
  std::string source;
  std::vector<std::string> text;  // text[i] is line i+1
};

Lines load(const std::string& path) {
  // Not found, a directory, unreadable, or larger than kMaxInputBytes (/dev/zero): InputError.
  std::istringstream in(read_input_file(path));
  Lines lines{path, {}};
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.text.push_back(line);
  }
  return lines;
}

// The same split as load(), of text already in memory.
Lines split_lines(std::string_view text, const std::string& source) {
  Lines lines{source, {}};
  std::istringstream in{std::string(text)};
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.text.push_back(line);
  }
  return lines;
}

// Splits "KEY : VALUE" / "KEY: VALUE" / "KEY" into upper-case key and trimmed value.
std::pair<std::string, std::string> key_value(const std::string& line) {
  const std::size_t colon = line.find(':');
  if (colon == std::string::npos) return {upper(trim(line)), ""};
  return {upper(trim(line.substr(0, colon))), trim(line.substr(colon + 1))};
}

bool is_section(const std::string& key) {
  return key.size() > 8 && key.compare(key.size() - 8, 8, "_SECTION") == 0;
}

// A keyword that may appear once: `first_line` is the line it was first seen on (0: not yet).
void reject_repeat(const std::string& path, int line_no, const std::string& keyword, int first_line) {
  if (first_line > 0)
    throw InputError(path, line_no, "second " + keyword + " (the first is on line " + std::to_string(first_line) + ")");
}

struct Header {
  std::string name, comment, type, weight_type, weight_format;
  int dimension = -1;
  int dimension_line = 0, weight_type_line = 0, weight_format_line = 0;
};

// Reads whitespace-separated numbers from line `*line_index` on, until `count` are read. The
// numbers may wrap lines freely (as TSPLIB matrices do). Stops with an error at a keyword line.
std::vector<double> read_numbers(const Lines& lines, std::size_t* line_index, std::size_t count,
                                 const std::string& what, std::vector<int>* value_lines = nullptr) {
  std::vector<double> values;
  // `count` comes from DIMENSION (FULL_MATRIX at DIMENSION 1e6: 10^12 entries, 8 TB); reserve only
  // what the text can hold, one entry per two characters at most, so a short file fails as short.
  std::size_t chars = 0;
  for (std::size_t k = *line_index; k < lines.text.size(); ++k) chars += lines.text[k].size() + 1;
  values.reserve(std::min(count, chars / 2 + 1));
  std::size_t& i = *line_index;
  for (; i < lines.text.size() && values.size() < count; ++i) {
    const auto tokens = split_ws(lines.text[i]);
    if (tokens.empty()) continue;
    if (!to_number(tokens[0])) {
      // A keyword (or garbage) before all numbers were read.
      const std::string key = key_value(lines.text[i]).first;
      if (key == "EOF" || is_section(key) || key.find_first_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ") == 0)
        throw InputError(lines.source, static_cast<int>(i + 1),
                         what + " has " + std::to_string(values.size()) + " entries, expected " +
                             std::to_string(count));
    }
    for (std::size_t t = 0; t < tokens.size(); ++t) {
      const auto v = to_number(tokens[t]);
      if (!v) throw InputError(lines.source, static_cast<int>(i + 1), "non-numeric entry '" + tokens[t] + "' in " + what);
      if (values.size() == count)
        throw InputError(lines.source, static_cast<int>(i + 1),
                         what + " has more than the expected " + std::to_string(count) + " entries");
      values.push_back(*v);
      if (value_lines) value_lines->push_back(static_cast<int>(i + 1));
    }
  }
  if (values.size() < count)
    throw InputError(lines.source, static_cast<int>(lines.text.size()),
                     what + " has " + std::to_string(values.size()) + " entries, expected " + std::to_string(count));
  return values;
}

// Reads "id x y" lines of NODE_COORD_SECTION (2D only).
std::vector<Point> read_coords(const Lines& lines, std::size_t* line_index, int n, std::vector<int>& seen_at) {
  std::vector<Point> points(static_cast<std::size_t>(n));
  seen_at.assign(static_cast<std::size_t>(n), 0);
  int count = 0;
  std::size_t& i = *line_index;
  for (; i < lines.text.size() && count < n; ++i) {
    const int line_no = static_cast<int>(i + 1);
    const auto tokens = split_ws(lines.text[i]);
    if (tokens.empty()) continue;
    const auto id = to_integer(tokens[0]);
    if (!id) {
      if (to_number(tokens[0]))
        throw InputError(lines.source, line_no, "node id '" + tokens[0] + "' is not an integer");
      throw InputError(lines.source, line_no,
                       "NODE_COORD_SECTION has " + std::to_string(count) + " nodes, DIMENSION says " + std::to_string(n));
    }
    if (tokens.size() != 3)
      throw InputError(lines.source, line_no,
                       "expected 'id x y' (2D coordinates), got " + std::to_string(tokens.size()) + " fields");
    if (*id < 1 || *id > n)
      throw InputError(lines.source, line_no,
                       "node id " + tokens[0] + " out of range 1.." + std::to_string(n));
    if (seen_at[*id - 1] != 0)
      throw InputError(lines.source, line_no,
                       "duplicate node id " + tokens[0] + " (first on line " + std::to_string(seen_at[*id - 1]) + ")");
    const auto x = to_number(tokens[1]);
    const auto y = to_number(tokens[2]);
    if (!x || !y)
      throw InputError(lines.source, line_no, "non-numeric coordinate '" + (x ? tokens[2] : tokens[1]) + "'");
    seen_at[*id - 1] = line_no;
    points[*id - 1] = Point{*x, *y};
    ++count;
  }
  if (count < n)
    throw InputError(lines.source, static_cast<int>(lines.text.size()),
                     "NODE_COORD_SECTION has " + std::to_string(count) + " nodes, DIMENSION says " + std::to_string(n));
  return points;
}

DistanceMatrix matrix_from_weights(const Lines& lines, const Header& h, const std::vector<double>& w, int section_line) {
  const int n = h.dimension;
  DistanceMatrix m(n);
  std::size_t k = 0;
  const std::string& f = h.weight_format;
  if (f == "FULL_MATRIX") {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m.at(i, j) = w[k++];
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (m(i, j) != m(j, i))
          throw InputError(lines.source, section_line,
                           "FULL_MATRIX is not symmetric: d(" + std::to_string(i + 1) + "," + std::to_string(j + 1) +
                               ") != d(" + std::to_string(j + 1) + "," + std::to_string(i + 1) +
                               "); only symmetric TSP is supported");
  } else if (f == "UPPER_ROW") {
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) m.set(i, j, w[k++]);
  } else if (f == "LOWER_ROW") {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j) m.set(i, j, w[k++]);
  } else if (f == "UPPER_DIAG_ROW") {
    for (int i = 0; i < n; ++i)
      for (int j = i; j < n; ++j) m.set(i, j, w[k++]);
  } else {  // LOWER_DIAG_ROW
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j) m.set(i, j, w[k++]);
  }
  for (int i = 0; i < n; ++i) m.at(i, i) = 0.0;  // TSPLIB diagonals are sometimes 9999 etc.
  return m;
}

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// Coordinates so far apart that a distance could exceed max_cost(n) (or overflow to inf) are an
// input error naming the lines of the two nodes that span the widest coordinate.
void check_coordinate_span(const std::string& path, const std::vector<Point>& points, const std::vector<int>& lines) {
  const int n = static_cast<int>(points.size());
  if (n == 0) return;
  const double limit = max_cost(n);
  std::size_t xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  for (std::size_t k = 1; k < points.size(); ++k) {
    if (points[k].x < points[xmin].x) xmin = k;
    if (points[k].x > points[xmax].x) xmax = k;
    if (points[k].y < points[ymin].y) ymin = k;
    if (points[k].y > points[ymax].y) ymax = k;
  }
  const double dx = points[xmax].x - points[xmin].x, dy = points[ymax].y - points[ymin].y;
  const double span = std::hypot(dx, dy) + 1.0;  // bounds every EUC_2D, CEIL_2D and ATT distance
  if (span <= limit) return;
  const bool wide = !(dy > dx);
  const std::size_t a = wide ? xmin : ymin, b = wide ? xmax : ymax;
  throw InputError(path, lines[b],
                   "node " + std::to_string(b + 1) + " is " + number_text(wide ? dx : dy) + " away from node " +
                       std::to_string(a + 1) + " (line " + std::to_string(lines[a]) +
                       "): distances may exceed the solver's limit 2^53 / DIMENSION = " + number_text(limit) +
                       " (tour lengths must stay exact integers in a double)");
}

std::size_t weight_count(const std::string& format, std::size_t n) {
  if (format == "FULL_MATRIX") return n * n;
  if (format == "UPPER_ROW" || format == "LOWER_ROW") return n * (n - 1) / 2;
  return n * (n + 1) / 2;  // the DIAG_ROW formats
}

// Parses the lines of a TSPLIB instance; `lines.source` names it in messages.
TsplibInstance parse_lines(const Lines& lines) {
  const std::string& path = lines.source;
  Header h;
  std::optional<std::vector<Point>> points;
  std::optional<std::vector<double>> weights;
  int weights_line = 0;
  int coords_line = 0;
  std::vector<int> weight_lines, coord_lines;  // the line of each weight / of each node's coordinates
  std::size_t i = 0;
  while (i < lines.text.size()) {
    const int line_no = static_cast<int>(i + 1);
    const std::string line = trim(lines.text[i]);
    if (line.empty()) {
      ++i;
      continue;
    }
    const auto [key, value] = key_value(line);
    ++i;
    if (key == "EOF") break;
    if (to_number(split_ws(line)[0]))
      throw InputError(path, line_no,
                       "unexpected data line outside a section (more entries than DIMENSION allows?)");
    if (key == "NAME") {
      h.name = value;
    } else if (key == "COMMENT") {
      h.comment += (h.comment.empty() ? "" : "; ") + value;
    } else if (key == "TYPE") {
      h.type = upper(value);
      if (h.type != "TSP")
        throw InputError(path, line_no,
                         "TYPE " + value + " is not supported (only symmetric TSP, TYPE: TSP)");
    } else if (key == "DIMENSION") {
      // Once only: a section is read with the DIMENSION of its time, so a later one would leave
      // the data and the instance's size apart (a fuzz finding: tests/data/fuzz/tsplib/).
      reject_repeat(path, line_no, "DIMENSION", h.dimension_line);
      const auto d = to_integer(value);
      if (!d || *d < 1 || *d > 1000000)
        throw InputError(path, line_no, "DIMENSION must be a positive integer, got '" + value + "'");
      h.dimension = static_cast<int>(*d);
      h.dimension_line = line_no;
    } else if (key == "EDGE_WEIGHT_TYPE") {
      reject_repeat(path, line_no, "EDGE_WEIGHT_TYPE", h.weight_type_line);
      h.weight_type = upper(value);
      h.weight_type_line = line_no;
      static const std::vector<std::string> ok = {"EUC_2D", "CEIL_2D", "ATT", "GEO", "EXPLICIT"};
      if (std::find(ok.begin(), ok.end(), h.weight_type) == ok.end())
        throw InputError(path, line_no,
                         "unsupported EDGE_WEIGHT_TYPE '" + value + "' (supported: EUC_2D, CEIL_2D, ATT, GEO, EXPLICIT)");
    } else if (key == "EDGE_WEIGHT_FORMAT") {
      reject_repeat(path, line_no, "EDGE_WEIGHT_FORMAT", h.weight_format_line);
      if (weights)
        throw InputError(path, line_no,
                         "EDGE_WEIGHT_FORMAT after the EDGE_WEIGHT_SECTION of line " + std::to_string(weights_line) +
                             ", which was read as " + h.weight_format);
      h.weight_format = upper(value);
      h.weight_format_line = line_no;
      static const std::vector<std::string> ok = {"FULL_MATRIX", "UPPER_ROW", "LOWER_ROW", "UPPER_DIAG_ROW",
                                                  "LOWER_DIAG_ROW"};
      if (std::find(ok.begin(), ok.end(), h.weight_format) == ok.end())
        throw InputError(path, line_no,
                         "unsupported EDGE_WEIGHT_FORMAT '" + value +
                             "' (supported: FULL_MATRIX, UPPER_ROW, LOWER_ROW, UPPER_DIAG_ROW, LOWER_DIAG_ROW)");
    } else if (key == "NODE_COORD_TYPE") {
      if (upper(value) != "TWOD_COORDS" && upper(value) != "NO_COORDS")
        throw InputError(path, line_no, "NODE_COORD_TYPE " + value + " is not supported (only TWOD_COORDS)");
    } else if (key == "DISPLAY_DATA_TYPE" || key == "CAPACITY") {
      // Irrelevant to the TSP.
    } else if (key == "NODE_COORD_SECTION") {
      if (h.dimension < 0) throw InputError(path, line_no, "NODE_COORD_SECTION before DIMENSION");
      reject_repeat(path, line_no, "NODE_COORD_SECTION", coords_line);
      coords_line = line_no;
      points = read_coords(lines, &i, h.dimension, coord_lines);
    } else if (key == "DISPLAY_DATA_SECTION") {
      if (h.dimension < 0) throw InputError(path, line_no, "DISPLAY_DATA_SECTION before DIMENSION");
      read_numbers(lines, &i, static_cast<std::size_t>(h.dimension) * 3, "DISPLAY_DATA_SECTION");
    } else if (key == "EDGE_WEIGHT_SECTION") {
      if (h.dimension < 0) throw InputError(path, line_no, "EDGE_WEIGHT_SECTION before DIMENSION");
      if (h.weight_type != "EXPLICIT")
        throw InputError(path, line_no, "EDGE_WEIGHT_SECTION needs EDGE_WEIGHT_TYPE: EXPLICIT");
      // Once only, like the coordinates: a second section would silently replace the first's weights.
      reject_repeat(path, line_no, "EDGE_WEIGHT_SECTION", weights_line);
      if (h.weight_format.empty()) h.weight_format = "LOWER_DIAG_ROW";  // TSPLIB/Concorde default
      weights_line = line_no;
      weights = read_numbers(lines, &i, weight_count(h.weight_format, static_cast<std::size_t>(h.dimension)),
                             "EDGE_WEIGHT_SECTION (" + h.weight_format + ")", &weight_lines);
    } else if (is_section(key)) {
      throw InputError(path, line_no, key + " is not supported");
    } else {
      throw InputError(path, line_no, "unknown keyword '" + key + "'");
    }
  }

  if (h.dimension < 0) throw InputError(path, 0, "missing DIMENSION");
  if (h.weight_type.empty()) throw InputError(path, 0, "missing EDGE_WEIGHT_TYPE");
  std::string name = h.name.empty() ? std::filesystem::path(path).stem().string() : h.name;
  if (h.weight_type == "EXPLICIT") {
    if (!weights) throw InputError(path, 0, "missing EDGE_WEIGHT_SECTION (EDGE_WEIGHT_TYPE is EXPLICIT)");
    const double limit = max_cost(h.dimension);
    for (std::size_t k = 0; k < weights->size(); ++k) {
      const double v = (*weights)[k];
      if (v < 0) throw InputError(path, weight_lines[k], "negative edge weight " + number_text(v));
      if (v > limit)
        throw InputError(path, weight_lines[k],
                         "edge weight " + number_text(v) + " exceeds the solver's limit 2^53 / DIMENSION = " +
                             number_text(limit) + " (tour lengths must stay exact integers in a double)");
    }
    // The keywords above fix DIMENSION and the format before the section is read; a count that
    // still differed would index past the weights.
    if (weights->size() != weight_count(h.weight_format, static_cast<std::size_t>(h.dimension)))
      throw std::logic_error("parse_tsplib: " + std::to_string(weights->size()) + " edge weights for DIMENSION " +
                             std::to_string(h.dimension) + " in " + h.weight_format);
    return TsplibInstance{name, h.comment, CostFunction(matrix_from_weights(lines, h, *weights, weights_line))};
  }
  if (!points) throw InputError(path, 0, "missing NODE_COORD_SECTION (EDGE_WEIGHT_TYPE is " + h.weight_type + ")");
  (void)coords_line;
  if (h.weight_type != "GEO") check_coordinate_span(path, *points, coord_lines);
  const Metric metric = h.weight_type == "EUC_2D"    ? Metric::Euc2D
                        : h.weight_type == "CEIL_2D" ? Metric::Ceil2D
                        : h.weight_type == "ATT"     ? Metric::Att
                                                     : Metric::Geo;
  return TsplibInstance{name, h.comment, CostFunction(metric, std::move(*points))};
}

}  // namespace

TsplibInstance read_tsplib(const std::string& path) { return parse_lines(load(path)); }

TsplibInstance parse_tsplib(std::string_view text, const std::string& source) {
  return parse_lines(split_lines(text, source));
}

void write_tour(const std::string& path, const std::string& name, const std::vector<int>& order,
                const std::string& comment) {
  std::ostringstream out;
  out << "NAME : " << name << "\n";
  if (!comment.empty()) out << "COMMENT : " << comment << "\n";
  out << "TYPE : TOUR\nDIMENSION : " << order.size() << "\nTOUR_SECTION\n";
  for (int v : order) out << v + 1 << "\n";
  out << "-1\nEOF\n";
  write_output_file(path, out.str());
}

std::vector<int> read_tour(const std::string& path, int expected_n) {
  const Lines lines = load(path);
  int dimension = -1, dimension_line = 0, section_line = 0;
  std::vector<int> order;
  std::size_t i = 0;
  while (i < lines.text.size()) {
    const int line_no = static_cast<int>(i + 1);
    const std::string line = trim(lines.text[i]);
    ++i;
    if (line.empty()) continue;
    const auto [key, value] = key_value(line);
    if (key == "EOF") break;
    if (key == "NAME" || key == "COMMENT") continue;
    if (key == "TYPE") {
      if (upper(value) != "TOUR") throw InputError(path, line_no, "TYPE " + value + " is not TOUR");
    } else if (key == "DIMENSION") {
      // Once only, and before the section, as in the instance reader: a later one would not say
      // how many nodes the tour that was read has.
      reject_repeat(path, line_no, "DIMENSION", dimension_line);
      if (section_line > 0)
        throw InputError(path, line_no, "DIMENSION after the TOUR_SECTION of line " + std::to_string(section_line));
      const auto d = to_integer(value);
      if (!d || *d < 1) throw InputError(path, line_no, "DIMENSION must be a positive integer, got '" + value + "'");
      dimension = static_cast<int>(*d);
      dimension_line = line_no;
    } else if (key == "TOUR_SECTION") {
      reject_repeat(path, line_no, "TOUR_SECTION", section_line);
      section_line = line_no;
      if (dimension < 0) dimension = expected_n;
      if (dimension <= 0) throw InputError(path, line_no, "TOUR_SECTION before DIMENSION");
      std::vector<int> seen_at(static_cast<std::size_t>(dimension), 0);
      bool ended = false;
      for (; i < lines.text.size() && !ended; ++i) {
        for (const std::string& tok : split_ws(lines.text[i])) {
          const int tok_line = static_cast<int>(i + 1);
          const auto v = to_integer(tok);
          if (!v) throw InputError(path, tok_line, "non-integer node id '" + tok + "' in TOUR_SECTION");
          if (*v == -1) {
            ended = true;
            break;
          }
          if (*v < 1 || *v > dimension)
            throw InputError(path, tok_line, "node id " + tok + " out of range 1.." + std::to_string(dimension));
          if (seen_at[*v - 1] != 0)
            throw InputError(path, tok_line,
                             "node " + tok + " appears twice (first on line " + std::to_string(seen_at[*v - 1]) + ")");
          seen_at[*v - 1] = tok_line;
          order.push_back(static_cast<int>(*v - 1));
        }
      }
      if (!ended) throw InputError(path, static_cast<int>(lines.text.size()), "TOUR_SECTION not terminated by -1");
      if (static_cast<int>(order.size()) != dimension)
        throw InputError(path, static_cast<int>(i),
                         "tour has " + std::to_string(order.size()) + " nodes, DIMENSION says " + std::to_string(dimension));
    } else {
      throw InputError(path, line_no, "unexpected line '" + line + "' in tour file");
    }
  }
  if (section_line == 0) throw InputError(path, 0, "missing TOUR_SECTION");
  if (expected_n > 0 && static_cast<int>(order.size()) != expected_n)
    throw InputError(path, 0,
                     "tour has " + std::to_string(order.size()) + " nodes, the instance has " + std::to_string(expected_n));
  return order;
}

}  // namespace vigil::tsp
