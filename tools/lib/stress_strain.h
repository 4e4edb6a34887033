// Stress-strain analysis of the calibration decks' curves: the peak (of the
// 3-point running median, so a one-sample burst does not count), and
// Young's modulus as the least-squares slope of the rising branch between
// lo and hi fractions of the peak stress.
#ifndef RUNWAYDEM_TOOLS_STRESS_STRAIN_H
#define RUNWAYDEM_TOOLS_STRESS_STRAIN_H

#include <vector>

namespace runwaydem::post {

struct CurveSummary {
  double peak = 0.0, strain_at_peak = 0.0;
  double modulus = 0.0;    // slope of stress vs strain on [lo, hi] x peak before the peak
  int points_in_fit = 0;
};

CurveSummary analyse_curve(const std::vector<double> &strain, const std::vector<double> &stress, double lo = 0.1,
                           double hi = 0.4);

}    // namespace runwaydem::post

#endif
