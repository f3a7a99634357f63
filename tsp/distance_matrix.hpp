// Edge costs of a symmetric TSP: the dense DistanceMatrix the pipeline produces (shortest-path
// lengths between guards), and CostFunction, which also evaluates TSPLIB coordinate metrics
// (EUC_2D, CEIL_2D, ATT, GEO) on the fly with the integer rounding TSPLIB prescribes, or asks a
// caller's callback (costs computed on demand, no n x n storage: the pipeline's sparse mode).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace vigil::tsp {

// n x n symmetric matrix of non-negative doubles, row-major, zero diagonal expected.
class DistanceMatrix {
 public:
  DistanceMatrix() = default;
  explicit DistanceMatrix(int n, double fill = 0.0)
      : n_(n), data_(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), fill) {
    if (n < 0) throw std::invalid_argument("DistanceMatrix: negative size");
  }

  int size() const { return n_; }
  double operator()(int i, int j) const { return data_[index(i, j)]; }
  double& at(int i, int j) { return data_[index(i, j)]; }
  // Sets both (i,j) and (j,i), which keeps the matrix symmetric by construction.
  void set(int i, int j, double value) {
    data_[index(i, j)] = value;
    data_[index(j, i)] = value;
  }
  const std::vector<double>& data() const { return data_; }

 private:
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(j);
  }
  int n_ = 0;
  std::vector<double> data_;
};

// How a CostFunction computes d(i,j). The coordinate kinds follow TSPLIB (Reinelt 1991);
// Euclidean is the plain unrounded distance, for coordinate inputs outside TSPLIB. Callback asks a
// function of the caller for every cost (which may compute and cache it).
enum class Metric { Matrix, Euc2D, Ceil2D, Att, Geo, Euclidean, Callback };

// d(i, j) for a Callback cost: symmetric, non-negative, d(i, i) = 0, deterministic.
using CostCallback = std::function<double(int, int)>;

struct Point {
  double x = 0;
  double y = 0;
};

// The one cost abstraction the solvers use. A switch on the metric per call is cheaper than
// storing n^2 doubles for the large TSPLIB instances (fnl4461 would need 160 MB), and the branch
// is perfectly predicted inside one solve.
class CostFunction {
 public:
  explicit CostFunction(DistanceMatrix matrix)
      : metric_(Metric::Matrix),
        n_(matrix.size()),
        matrix_(std::make_shared<const DistanceMatrix>(std::move(matrix))) {
    integral_ = true;
    for (double v : matrix_->data()) {
      if (v != std::floor(v)) {
        integral_ = false;
        break;
      }
    }
  }

  CostFunction(Metric metric, std::vector<Point> points)
      : metric_(metric), n_(static_cast<int>(points.size())), points_(std::move(points)) {
    if (metric == Metric::Matrix) throw std::invalid_argument("CostFunction: Matrix metric needs a matrix");
    integral_ = metric != Metric::Euclidean;
    if (metric == Metric::Geo) {
      // TSPLIB GEO: coordinates are DDD.MM (degrees, minutes); converted once to radians.
      for (Point& p : points_) p = Point{geo_radians(p.x), geo_radians(p.y)};
    }
  }

  // n nodes whose costs come from `callback`. `integral`: every cost is an integer; `largest`: an
  // upper bound on every cost (the caller's, since n^2 costs are not scanned).
  CostFunction(int n, CostCallback callback, bool integral, double largest)
      : metric_(Metric::Callback),
        n_(n),
        integral_(integral),
        largest_(largest),
        callback_(std::make_shared<const CostCallback>(std::move(callback))) {
    if (n < 0) throw std::invalid_argument("CostFunction: negative size");
    if (!*callback_) throw std::invalid_argument("CostFunction: empty callback");
  }

  int size() const { return n_; }
  Metric metric() const { return metric_; }
  // The caller's bound on every cost (Callback only).
  double largest() const { return largest_; }
  // True when every cost is an integer, so a lower bound may be rounded up.
  bool integral() const { return integral_; }
  bool has_coordinates() const {
    return metric_ != Metric::Matrix && metric_ != Metric::Geo && metric_ != Metric::Callback;
  }
  const std::vector<Point>& points() const { return points_; }

  double operator()(int i, int j) const {
    switch (metric_) {
      case Metric::Matrix:
        return (*matrix_)(i, j);
      case Metric::Euc2D:
        return std::floor(planar(i, j) + 0.5);
      case Metric::Ceil2D:
        return std::ceil(planar(i, j));
      case Metric::Euclidean:
        return planar(i, j);
      case Metric::Att: {
        const double dx = points_[i].x - points_[j].x, dy = points_[i].y - points_[j].y;
        const double r = std::sqrt((dx * dx + dy * dy) / 10.0);
        const double t = std::floor(r + 0.5);
        return t < r ? t + 1.0 : t;
      }
      case Metric::Callback:
        return (*callback_)(i, j);
      case Metric::Geo: {
        if (i == j) return 0.0;
        constexpr double kRadius = 6378.388;
        const double q1 = std::cos(points_[i].y - points_[j].y);
        const double q2 = std::cos(points_[i].x - points_[j].x);
        const double q3 = std::cos(points_[i].x + points_[j].x);
        return std::floor(kRadius * std::acos(0.5 * ((1.0 + q1) * q2 - (1.0 - q1) * q3)) + 1.0);
      }
    }
    return 0.0;
  }

 private:
  double planar(int i, int j) const {
    const double dx = points_[i].x - points_[j].x, dy = points_[i].y - points_[j].y;
    return std::sqrt(dx * dx + dy * dy);
  }
  static double geo_radians(double v) {
    constexpr double kPi = 3.141592;  // TSPLIB's truncated pi, part of the GEO definition
    const double deg = std::trunc(v);
    return kPi * (deg + 5.0 * (v - deg) / 3.0) / 180.0;
  }

  Metric metric_;
  int n_;
  bool integral_ = false;
  double largest_ = 0;
  std::shared_ptr<const DistanceMatrix> matrix_;
  std::shared_ptr<const CostCallback> callback_;
  std::vector<Point> points_;
};

// The solver's number type: costs are integers (TSPLIB, or millimetres from the pipeline) held in
// doubles, and every tour length or 1-tree weight is a sum of at most n of them. Such sums are
// exact while they stay below 2^53, so no single cost may exceed 2^53 / n. Larger (or infinite)
// costs are refused: the readers report them as input errors, the solver as invalid_argument.
inline double max_cost(int n) { return 9007199254740992.0 / static_cast<double>(n < 1 ? 1 : n); }

// An upper bound on every cost of `cost` (exact for matrices; from the coordinates' bounding box for
// the coordinate metrics; the earth's half circumference for GEO). Infinite when a cost overflows.
inline double max_cost_bound(const CostFunction& cost) {
  if (cost.metric() == Metric::Geo) return 20039.0 + 1.0;  // floor(6378.388 * pi + 1)
  if (cost.metric() == Metric::Callback) return cost.largest();
  double largest = 0;
  if (cost.metric() == Metric::Matrix) {
    for (int i = 0; i < cost.size(); ++i)
      for (int j = 0; j < cost.size(); ++j) {
        const double c = cost(i, j);
        if (!(c <= largest)) largest = std::isnan(c) ? std::numeric_limits<double>::infinity() : c;
      }
    return largest;
  }
  if (cost.points().empty()) return 0;
  double x0 = cost.points()[0].x, x1 = x0, y0 = cost.points()[0].y, y1 = y0;
  for (const Point& p : cost.points()) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  // hypot of the spans (inf when a span overflows); + 1 covers CEIL_2D, EUC_2D and ATT rounding.
  return std::hypot(x1 - x0, y1 - y0) + 1.0;
}

// Length of the closed tour `order` (a permutation of 0..n-1) under `cost`.
inline double tour_length(const CostFunction& cost, const std::vector<int>& order) {
  double sum = 0;
  const std::size_t n = order.size();
  for (std::size_t i = 0; i < n; ++i) sum += cost(order[i], order[(i + 1) % n]);
  return sum;
}

// True when `order` holds each of 0..n-1 exactly once.
inline bool is_permutation_of(const std::vector<int>& order, int n) {
  if (static_cast<int>(order.size()) != n) return false;
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  for (int v : order) {
    if (v < 0 || v >= n || seen[v]) return false;
    seen[v] = 1;
  }
  return true;
}

}  // namespace vigil::tsp
