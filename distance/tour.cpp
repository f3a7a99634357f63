#include "distance/tour.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vigil::distance {

InspectionTour inspection_tour(const GuardDistances& distances, const tsp::LkOptions& options) {
  InspectionTour tour;
  const int n = distances.size();
  if (n == 0) return tour;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (!std::isfinite(distances(i, j)))
        throw std::invalid_argument("guards[" + std::to_string(i) + "] and guards[" + std::to_string(j) +
                                    "] lie in different connected parts of the workspace: no closed tour");
  const auto start = std::chrono::steady_clock::now();
  if (n <= 3) {
    // Every closed tour over at most three nodes has the same length.
    for (int i = 0; i < n; ++i) tour.order.push_back(i);
    tour.exact = true;
  } else {
    tsp::DistanceMatrix millimetres(n, 0.0);
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) millimetres.set(i, j, std::round(distances(i, j) * 1000.0));
    const tsp::TspResult result = tsp::solve_tsp(millimetres, options);
    tour.order = result.order;
    tour.exact = result.exact;
    tour.lower_bound = std::max(0.0, result.lower_bound - 0.5 * n) / 1000.0;
  }
  tour.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const auto& guards = distances.guards();
  tour.path.push_back(guards[tour.order.front()]);
  if (n >= 2) {
    for (int k = 0; k < n; ++k) {
      const auto leg = distances.path(tour.order[k], tour.order[(k + 1) % n]);
      for (std::size_t m = 1; m < leg.size(); ++m)
        if (!(tour.path.back() == leg[m])) tour.path.push_back(leg[m]);
    }
  }
  if (tour.path.size() == 1) tour.path.push_back(tour.path.front());
  tour.length = polyline_length(tour.path);
  if (n <= 3) tour.lower_bound = tour.length;  // the only tour is optimal
  return tour;
}

}  // namespace vigil::distance
