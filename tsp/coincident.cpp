#include "tsp/coincident.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace vigil::tsp {

CoincidentNodes coincident_nodes(const CostFunction& cost) {
  CoincidentNodes groups;
  const int n = cost.size();
  const Metric m = cost.metric();
  const bool applies = m == Metric::Euc2D || m == Metric::Ceil2D || m == Metric::Att || m == Metric::Euclidean;
  if (!applies || n < 2) return groups;
  const std::vector<Point>& p = cost.points();
  // Finite coordinates only (solve_tsp refuses the others before; a NaN would break the sort).
  for (const Point& q : p)
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) return groups;
  std::vector<int> by_point(static_cast<std::size_t>(n));
  std::iota(by_point.begin(), by_point.end(), 0);
  // Sorted by (x, y, node): equal points become runs, each in ascending node order.
  std::sort(by_point.begin(), by_point.end(), [&](int a, int b) {
    if (p[a].x != p[b].x) return p[a].x < p[b].x;
    if (p[a].y != p[b].y) return p[a].y < p[b].y;
    return a < b;
  });
  std::vector<int> first(static_cast<std::size_t>(n));  // node -> smallest node at its point
  for (int k = 0; k < n; ++k) {
    const int v = by_point[k];
    const bool same = k > 0 && p[v].x == p[by_point[k - 1]].x && p[v].y == p[by_point[k - 1]].y;
    first[v] = same ? first[by_point[k - 1]] : v;
  }
  groups.representative.assign(static_cast<std::size_t>(n), -1);
  for (int v = 0; v < n; ++v) {
    if (first[v] == v) {
      groups.representative[v] = static_cast<int>(groups.members.size());
      groups.members.push_back({});
      groups.points.push_back(p[v]);
    } else {
      groups.representative[v] = groups.representative[first[v]];
    }
    groups.members[groups.representative[v]].push_back(v);
  }
  return groups;
}

std::vector<int> expand_tour(const CoincidentNodes& groups, const std::vector<int>& reduced_order) {
  std::vector<int> order;
  order.reserve(groups.representative.size());
  for (int q : reduced_order) order.insert(order.end(), groups.members[q].begin(), groups.members[q].end());
  return order;
}

std::vector<int> reduce_tour(const CoincidentNodes& groups, const std::vector<int>& order) {
  std::vector<char> seen(groups.members.size(), 0);
  std::vector<int> reduced;
  reduced.reserve(groups.members.size());
  for (int v : order) {
    const int q = groups.representative[v];
    if (!seen[q]) {
      seen[q] = 1;
      reduced.push_back(q);
    }
  }
  return reduced;
}

}  // namespace vigil::tsp
