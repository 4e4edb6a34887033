// Critical striking velocity: the velocity at which the projectile just
// perforates the slab, i.e. a reference point of the body (nose tip, centre
// of mass = the charge, or tail) comes to rest at the concrete/sand
// interface: DOP(v) = h_c + offset, offset = 0, s_com or L.  Found by a
// bracketing root finder and by a GA on the same DOP function.
#ifndef RUNWAYDEM_TOOLS_CRITICAL_H
#define RUNWAYDEM_TOOLS_CRITICAL_H

#include "ga.h"

#include <functional>
#include <string>

namespace runwaydem::post {

enum class Criterion { Tip, Com, Tail };
Criterion parse_criterion(const std::string &s);    // tip | com | tail
std::string criterion_name(Criterion c);

struct CriticalOptions {
  Criterion criterion = Criterion::Com;
  double s_com = 0.0;       // centre of mass behind the tip [m]
  double length = 0.0;      // body length [m]
  double vmin = 150.0, vmax = 300.0, vstep = 0.5;
  GAOptions ga;             // population 100, at most 100 generations, crossover 0.8, mutation 0.2
  CriticalOptions()
  {
    ga.population = 100;
    ga.generations = 100;
    ga.crossover_prob = 0.8;
    ga.mutation_prob = 0.2;
  }
};

struct CriticalResult {
  double target_depth = 0.0;   // DOP at which the reference point sits at the interface
  bool bracketed = false;      // the root finder found a sign change in [vmin, vmax]
  int outside = 0;             // not bracketed: -1 the DOP at vmin already reaches the target (the critical
                               // velocity lies below vmin), +1 it stays below the target up to vmax
  double v_root = 0.0;         // bracketing root finder
  double v_ga = 0.0;           // GA minimising |DOP(v) - target|
  double ga_residual = 0.0;
  GAResult ga;
};

double criterion_offset(const CriticalOptions &opt);

CriticalResult critical_velocity(const std::function<double(double)> &dop, double slab, const CriticalOptions &opt);

}    // namespace runwaydem::post

#endif
