#include "ga.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

namespace runwaydem::post {

GAResult ga_minimize(const std::function<double(const std::vector<double> &)> &f,
                     const std::vector<double> &lo, const std::vector<double> &hi, const GAOptions &opt)
{
  const int n = static_cast<int>(lo.size());
  const int P = opt.population;
  if (n == 0 || hi.size() != lo.size()) throw std::invalid_argument("GA: bounds must be non-empty and of equal size");
  if (P < 2) throw std::invalid_argument("GA: population must be >= 2");
  for (int k = 0; k < n; k++)
    if (!(hi[k] > lo[k])) throw std::invalid_argument("GA: upper bound must exceed lower bound");

  std::mt19937_64 rng(opt.seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);

  std::vector<std::vector<double>> pop(P, std::vector<double>(n));
  for (auto &ind : pop)
    for (int k = 0; k < n; k++) ind[k] = lo[k] + (hi[k] - lo[k]) * U(rng);
  std::vector<double> fit(P);
  for (int i = 0; i < P; i++) fit[i] = f(pop[i]);

  // normalised geometric ranking: P(rank r) = q' (1 - q)^r, q' = q / (1 - (1 - q)^P)
  std::vector<double> cum(P);
  {
    const double q = opt.selection_q;
    const double qn = q / (1.0 - std::pow(1.0 - q, P));
    double s = 0.0;
    for (int r = 0; r < P; r++) {
      s += qn * std::pow(1.0 - q, r);
      cum[r] = s;
    }
    cum[P - 1] = 1.0;
  }

  GAResult res;
  std::vector<int> order(P);
  for (int g = 0; g < opt.generations; g++) {
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return fit[a] < fit[b]; });
    const int ibest = order[0];
    res.history.push_back(fit[ibest]);
    res.generations = g + 1;
    if (fit[ibest] <= opt.target) break;

    // selection
    std::vector<std::vector<double>> next(P);
    for (int i = 0; i < P; i++) {
      const double r = U(rng);
      const int rank = static_cast<int>(std::lower_bound(cum.begin(), cum.end(), r) - cum.begin());
      next[i] = pop[order[std::min(rank, P - 1)]];
    }
    // arithmetic crossover of consecutive pairs, factor a ~ U[0, 1]
    for (int i = 0; i + 1 < P; i += 2) {
      if (U(rng) >= opt.crossover_prob) continue;
      const double a = U(rng);
      for (int k = 0; k < n; k++) {
        const double x1 = next[i][k], x2 = next[i + 1][k];
        next[i][k] = a * x1 + (1.0 - a) * x2;
        next[i + 1][k] = (1.0 - a) * x1 + a * x2;
      }
    }
    // non-uniform mutation (Michalewicz): step (range) (1 - r^((1 - t/T)^b)), shrinking with t
    const double tfrac = static_cast<double>(g) / opt.generations;
    for (auto &ind : next) {
      if (U(rng) >= opt.mutation_prob) continue;
      const int k = static_cast<int>(U(rng) * n) % n;
      const double shrink = 1.0 - std::pow(U(rng), std::pow(1.0 - tfrac, opt.nonuniform_b));
      if (U(rng) < 0.5)
        ind[k] += (hi[k] - ind[k]) * shrink;
      else
        ind[k] -= (ind[k] - lo[k]) * shrink;
    }
    // elitism: the best individual survives unchanged
    next[0] = pop[ibest];
    const double fb = fit[ibest];
    pop.swap(next);
    fit[0] = fb;
    for (int i = 1; i < P; i++) fit[i] = f(pop[i]);
  }
  const int ib = static_cast<int>(std::min_element(fit.begin(), fit.end()) - fit.begin());
  res.best = pop[ib];
  res.fbest = fit[ib];
  if (res.history.empty() || res.history.back() != res.fbest) res.history.push_back(res.fbest);
  return res;
}

}    // namespace runwaydem::post
