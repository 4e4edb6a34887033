// Velocity at depth: the projectile's velocity when its tip first reaches
// given depths, from a deceleration history (fix ave/time of fix projectile's
// outputs: tip depth, output 5, and axial velocity, output 6). Compares runs
// at the same depth (a wider target, a deeper layer, another packing) where
// their times differ.
#ifndef RUNWAYDEM_TOOLS_VDEPTH_H
#define RUNWAYDEM_TOOLS_VDEPTH_H

#include <string>
#include <vector>

namespace runwaydem::post {

struct DepthHistory {
  std::vector<double> depth;       // tip depth [m], file order
  std::vector<double> velocity;    // axial velocity [m/s]
  double max_depth() const;        // the DOP of a run that came to rest
};

// The two columns of a fix ave/time / fix print file by header name
// (read_time_series); a missing column or a malformed line raises InputError.
DepthHistory read_depth_history(const std::string &path, const std::string &depth_column = "f_shot[5]",
                                const std::string &velocity_column = "f_shot[6]");

// Velocity when the tip first reaches depth: linear between the last sample
// above depth and the first at or below it (a run that rebounds and comes
// back counts once); the first sample's velocity if it is already there;
// NaN when the tip never reaches depth.
double velocity_at_depth(const DepthHistory &h, double depth);

// "0.1,0.2,..." -> depths [m]; an empty list, a field that is not a number
// or a negative depth raises InputError naming it.
std::vector<double> parse_depths(const std::string &spec);

// The table: run,dop_m,v_at_<D>... one row per history, in order; run is
// names[k] (quoted when it holds a comma or a quote), dop_m the largest tip
// depth, v_at_<D> in m/s with two decimals, empty where never reached.
std::string vdepth_csv(const std::vector<std::string> &names, const std::vector<DepthHistory> &runs,
                       const std::vector<double> &depths);

}    // namespace runwaydem::post

#endif
