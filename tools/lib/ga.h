// Real-coded genetic algorithm with the operators of the reference study:
// normalised geometric ranking selection (selection factor q), arithmetic
// crossover with a factor drawn in [0, 1], Michalewicz's non-uniform mutation,
// elitism. Seeded, so runs are reproducible. (pagmo's sga has no non-uniform
// mutation, hence this small implementation; see doc/dem_surrogate.md.)
#ifndef RUNWAYDEM_TOOLS_GA_H
#define RUNWAYDEM_TOOLS_GA_H

#include <functional>
#include <vector>

namespace runwaydem::post {

struct GAOptions {
  int population = 100;
  int generations = 500;
  double crossover_prob = 0.8;
  double mutation_prob = 0.2;     // per individual
  double selection_q = 0.09;      // normalised geometric selection factor
  double nonuniform_b = 3.0;      // shape of the non-uniform mutation
  unsigned seed = 1;
  double target = -1e300;         // stop once the best value is at or below this
};

struct GAResult {
  std::vector<double> best;
  double fbest = 0.0;
  std::vector<double> history;    // best value after each generation
  int generations = 0;
};

GAResult ga_minimize(const std::function<double(const std::vector<double> &)> &f,
                     const std::vector<double> &lo, const std::vector<double> &hi, const GAOptions &opt);

}    // namespace runwaydem::post

#endif
