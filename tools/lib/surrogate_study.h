// The studies dem-surrogate runs on a data set or a saved model, as data
// (doc/dem_surrogate.md): a model trained on one random split with every
// row's prediction, the seed study, the batch prediction of a CSV, the
// critical-velocity table with its ensemble spread and plots, and the
// ballistic groups of a data set. tools/dem_surrogate.cpp parses the
// command line, calls these and prints what they return.
#ifndef RUNWAYDEM_TOOLS_SURROGATE_STUDY_H
#define RUNWAYDEM_TOOLS_SURROGATE_STUDY_H

#include "critical.h"
#include "surrogate.h"
#include "table.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace runwaydem::post {

using Progress = std::function<void(const std::string &)>;

// "a,b,c" -> {a, b, c}
std::vector<std::string> split_names(const std::string &s);

// the input columns and the output column of a CSV data set
struct Dataset {
  std::vector<std::vector<double>> X;
  std::vector<double> y;
  std::vector<std::string> inputs;
  std::string output;
};
Dataset load_dataset(const std::string &csv, const std::vector<std::string> &inputs, const std::string &output);

// a model file (JSON); InputError naming the file when it cannot be read
Model load_model(const std::string &path);

// train on a random split of the rows (train_fraction of them, seed
// opt.seed), predict every row
struct SplitReport {
  Model model;
  unsigned seed = 0;    // the split's (and the training's) seed
  Split split;
  std::vector<bool> is_test;
  std::vector<double> predicted, spread;
  Metrics training, testing;
};
SplitReport train_split(const Dataset &d, double train_fraction, const TrainOptions &opt, const Progress &progress);
// row,set,<inputs>,<output>,predicted,spread
std::string split_csv(const Dataset &d, const SplitReport &r);
// the model file: the model, its split and its metrics
nlohmann::json split_json(const SplitReport &r, double train_fraction);
// predicted against actual, training and testing rows (gnuplot); the data
// beside it as png + ".dat"
bool plot_parity(const Dataset &d, const SplitReport &r, const std::string &png);

// a CSV's rows through a model: <inputs>,<output>_predicted,<output>_spread
std::string predict_csv(const Model &m, const Table &t);

// the split of train_split repeated for seeds opt.seed, opt.seed + 1, ...
struct SeedRow {
  unsigned seed = 0;
  Metrics training, testing;
  int perforating_test_rows = 0;    // test rows whose DOP exceeds 1 m
};
std::vector<SeedRow> seed_study(const Dataset &d, const TrainOptions &opt, int nseeds, double train_fraction,
                                const Progress &progress);
std::string seeds_csv(const std::vector<SeedRow> &rows);

// the critical striking velocity of one mass and slab on the model (roles
// im, ih, iv: the inputs that are mass, slab, velocity), and that of each
// ensemble member on its own (the spread)
struct CriticalCase {
  double mass = 0.0, slab = 0.0;
  CriticalResult result;
  std::vector<double> member_v;    // the members that bracket a root
  double member_mean = 0.0, member_sd = 0.0;
  double v_ndrc = 0.0;             // NDRC / Degen perforation velocity (fc, caliber)
};
struct ModelRoles {
  int mass = -1, slab = -1, velocity = -1;
};
double model_dop(const Model &m, const ModelRoles &roles, double mass, double slab, double v);
CriticalCase critical_case(const Model &m, const ModelRoles &roles, double mass, double slab,
                           const CriticalOptions &opt, double caliber, double fc);
// the table's CSV (criterion as given on the command line)
std::string critical_csv(const std::vector<CriticalCase> &cases, const std::string &criterion);
// plots under prefix: _ga.png (the GA's convergence of every case) and,
// per mass, _dop_m<mass>.png (the DOP against velocity per slab with the
// critical velocities)
void plot_critical(const Model &m, const ModelRoles &roles, const std::vector<CriticalCase> &cases,
                   const std::vector<double> &masses, const std::vector<double> &slabs, const CriticalOptions &opt,
                   const std::string &criterion, const std::string &prefix);

// a data set's striking and residual velocities grouped by the values of
// the group columns (a residual velocity of nan, no crossing recorded,
// counts as 0: stopped)
struct BallisticGroup {
  std::string name;    // "mass_kg 13, slab_thickness_m 0.3", or empty for one group
  std::vector<double> vs, vr;
};
std::vector<BallisticGroup> ballistic_groups(const Table &t, const std::string &vs_column, const std::string &vr_column,
                                             const std::vector<std::string> &group_columns);

}    // namespace runwaydem::post

#endif
