// dem-surrogate: the GA-initialised 3-5-1 neural-network surrogate of DOP
// (train / predict / cv / seeds) and the critical striking velocity search
// (critical).  A thin CLI over tools/lib (doc/dem_surrogate.md): the
// studies are tools/lib/surrogate_study.h's, this file parses the command
// line and prints what they return.

#include "analytic.h"
#include "ballistic.h"
#include "critical.h"
#include "projectile_geometry.h"
#include "surrogate.h"
#include "surrogate_study.h"
#include "table.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

using namespace runwaydem::post;

namespace {

struct Common {
  std::string data;
  std::string inputs = "mass_kg,slab_thickness_m,striking_velocity_m_s";
  std::string output = "dop_m";
  unsigned seed = 1;
  int ensemble = 1;
  double goal = 0.005;
  int epochs = 1000;
  int population = 100;
  int generations = 500;
  bool no_ga = false;
  bool quiet = false;
  bool force = false;
  std::string features = "raw";
  // the inputs that are the mass, slab and velocity (stored in the model)
  std::string mass_input = TrainOptions().mass_input, slab_input = TrainOptions().slab_input,
              velocity_input = TrainOptions().velocity_input;
  std::vector<CLI::Option *> role_options;
};

void add_common(CLI::App *app, Common &c, bool need_data = true)
{
  auto *d = app->add_option("--data", c.data, "CSV data set (header with column names)")->check(CLI::ExistingFile);
  if (need_data) d->required();
  app->add_option("--inputs", c.inputs, "comma-separated input columns")->capture_default_str();
  app->add_option("--output", c.output, "output column")->capture_default_str();
  app->add_option("--seed", c.seed, "random seed (split, GA)")->capture_default_str();
  app->add_option("--ensemble", c.ensemble, "networks per model (mean +- spread)")->check(CLI::PositiveNumber)->capture_default_str();
  app->add_option("--goal", c.goal, "LM goal on the normalised MSE")->check(CLI::NonNegativeNumber)->capture_default_str();
  app->add_option("--epochs", c.epochs, "LM epochs at most")->check(CLI::PositiveNumber)->capture_default_str();
  app->add_option("--population", c.population, "GA population")->check(CLI::Range(2, 100000))->capture_default_str();
  app->add_option("--generations", c.generations, "GA generations")->check(CLI::PositiveNumber)->capture_default_str();
  app->add_flag("--no-ga", c.no_ga, "random initial weights instead of the GA");
  app->add_flag("--quiet", c.quiet, "no progress messages");
  app->add_flag("--force", c.force, "overwrite existing output files");
  app->add_option("--features", c.features, "raw inputs, or dimensionless (impact function, h/d, mass ratio)")
      ->check(CLI::IsMember({"raw", "dimensionless"}))->capture_default_str();
  c.role_options = {
      app->add_option("--mass-input", c.mass_input, "the input that is the projectile mass [kg]")->capture_default_str(),
      app->add_option("--slab-input", c.slab_input, "the input that is the slab thickness [m]")->capture_default_str(),
      app->add_option("--velocity-input", c.velocity_input, "the input that is the striking velocity [m/s]")
          ->capture_default_str()};
}

TrainOptions options(const Common &c)
{
  TrainOptions o;
  o.seed = c.seed;
  o.ensemble = c.ensemble;
  o.goal = c.goal;
  o.max_epochs = c.epochs;
  o.ga.population = c.population;
  o.ga.generations = c.generations;
  o.use_ga = !c.no_ga;
  o.features = c.features;
  o.mass_input = c.mass_input;
  o.slab_input = c.slab_input;
  o.velocity_input = c.velocity_input;
  return o;
}

// the data set of a command, its role options checked against --inputs
Dataset load(const Common &c)
{
  const std::vector<std::string> inputs = split_names(c.inputs);
  if (inputs.empty()) throw InputError("--inputs: no column names");
  // a role given on the command line must be one of the inputs
  const std::string *names[] = {&c.mass_input, &c.slab_input, &c.velocity_input};
  for (int k = 0; k < 3; k++)
    if (c.role_options[k]->count() > 0 && index_of(inputs, *names[k]) < 0)
      throw InputError(c.role_options[k]->get_name() + " " + *names[k] + ": not among --inputs " + c.inputs);
  return load_dataset(c.data, inputs, c.output);
}

Progress progress(const Common &c)
{
  if (c.quiet) return nullptr;
  return [](const std::string &s) { std::cerr << "  " << s << "\n"; };
}

void print_metrics(const char *name, const Metrics &m)
{
  std::printf("%-9s n=%-3d RMSE %.4f m  R^2 %.4f  MAE %.4f m\n", name, m.n, m.rmse, m.r2, m.mae);
}

// ------------------------------------------------------------------ train
int cmd_train(const Common &c, const std::string &model_path, const std::string &pred_csv,
              const std::string &png, double fraction)
{
  const Dataset d = load(c);
  const TrainOptions opt = options(c);
  if (!c.quiet)
    std::cerr << "dem-surrogate: training on " << fraction << " of " << d.X.size() << " rows (seed " << c.seed
              << ")\n";
  const SplitReport r = train_split(d, fraction, opt, progress(c));
  if (!c.quiet)
    std::cerr << "dem-surrogate: trained on " << r.split.train.size() << " rows, tested on " << r.split.test.size()
              << "\n";
  print_metrics("training", r.training);
  if (r.testing.n > 0) print_metrics("testing", r.testing);
  write_text_atomic(model_path, split_json(r, fraction).dump(2) + "\n", c.force);
  std::printf("model written to %s\n", model_path.c_str());
  if (!pred_csv.empty()) write_text_atomic(pred_csv, split_csv(d, r), c.force);
  if (!png.empty()) plot_parity(d, r, png);
  return 0;
}

// ------------------------------------------------------------------ predict
// one point, with the analytic band beside it where the model has the roles
void print_point(const Model &m, const std::vector<double> &x)
{
  if (x.size() != m.inputs.size()) {
    std::string names;
    for (const auto &n : m.inputs) names += " " + n;
    throw InputError("--x needs " + std::to_string(m.inputs.size()) + " values (" + names.substr(1) + "), got " +
                     std::to_string(x.size()));
  }
  double sp = 0.0;
  const double p = m.predict(x, &sp);
  std::printf("%s = %.6g +- %.3g (%zu members)\n", m.output.c_str(), p, sp, m.members.size());
  // outside sanity band (ogive 76 mm CRH 3 into 23 MPa concrete, doc/dem_surrogate.md)
  const int im = m.i_mass, ih = m.i_slab, iv = m.i_vel;    // the model's roles (-1: none)
  if (im < 0 || iv < 0) return;
  const double x_ndrc = ndrc_dop(x[im], 0.076, 23e6, x[iv]);
  const double s_young = young_s_concrete(23e6, 0.076, 1.8, 6 * 0.076);
  std::printf("analytic band (semi-infinite concrete): Forrestal DOP %.3f m, modified NDRC DOP %.3f m, Young DOP %.3f m",
              forrestal_dop(x[im], 0.076, 3.0, 2380.0, 23e6, x[iv]), x_ndrc, young_dop(x[im], 0.076, 3.0, s_young, x[iv]));
  if (ih >= 0)
    std::printf(", Degen perforation thickness %.3f m (slab %.3g m)", degen_perforation_thickness(x_ndrc, 0.076), x[ih]);
  std::printf("\n");
}

int cmd_predict(const std::string &model_path, const std::vector<double> &x, const std::string &data,
                bool force, const std::string &out)
{
  const Model m = load_model(model_path);
  if (data.empty()) {
    print_point(m, x);
    return 0;
  }
  const std::string csv = predict_csv(m, read_csv(data));
  if (out.empty())
    std::cout << csv;
  else
    write_text_atomic(out, csv, force);
  return 0;
}

// ------------------------------------------------------------------ cv
int cmd_cv(const Common &c, int folds, int repeats, const std::string &json_out)
{
  const Dataset d = load(c);
  if (!c.quiet)
    std::cerr << "dem-surrogate: " << repeats << " x " << folds << "-fold cross-validation, ensemble of "
              << c.ensemble << "\n";
  const CVResult cv = cross_validate(d.X, d.y, options(c), folds, repeats, progress(c), d.inputs);
  for (size_t r = 0; r < cv.per_repeat.size(); r++) {
    std::printf("repeat %zu: ", r + 1);
    print_metrics("pooled", cv.per_repeat[r]);
  }
  print_metrics("all", cv.pooled);
  if (!json_out.empty()) {
    nlohmann::json j;
    j["folds"] = folds;
    j["repeats"] = repeats;
    j["ensemble"] = c.ensemble;
    j["goal"] = c.goal;
    j["seed"] = c.seed;
    j["features"] = c.features;
    for (const auto &m : cv.per_repeat) j["per_repeat"].push_back({{"rmse_m", m.rmse}, {"r2", m.r2}, {"mae_m", m.mae}});
    j["pooled"] = {{"rmse_m", cv.pooled.rmse}, {"r2", cv.pooled.r2}, {"mae_m", cv.pooled.mae}, {"n", cv.pooled.n}};
    write_text_atomic(json_out, j.dump(2) + "\n", c.force);
  }
  return 0;
}

// ------------------------------------------------------------------ seeds
int cmd_seeds(const Common &c, int nseeds, double fraction, const std::string &csv_out)
{
  const Dataset d = load(c);
  const std::vector<SeedRow> rows = seed_study(d, options(c), nseeds, fraction, progress(c));
  std::vector<double> tr_rmse, tr_r2, te_rmse, te_r2;
  for (const auto &r : rows)
    tr_rmse.push_back(r.training.rmse), tr_r2.push_back(r.training.r2), te_rmse.push_back(r.testing.rmse),
        te_r2.push_back(r.testing.r2);
  auto med = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  };
  auto line = [&](const char *what, const std::vector<double> &rmse, const std::vector<double> &r2) {
    const auto [rlo, rhi] = std::minmax_element(rmse.begin(), rmse.end());
    const auto [qlo, qhi] = std::minmax_element(r2.begin(), r2.end());
    std::printf("  %s RMSE %.4f [%.4f, %.4f] m, R^2 %.4f [%.4f, %.4f]\n", what, med(rmse), *rlo, *rhi, med(r2), *qlo,
                *qhi);
  };
  std::printf("over %d seeds (median [min, max]):\n", nseeds);
  line("training", tr_rmse, tr_r2);
  line("testing ", te_rmse, te_r2);
  if (!csv_out.empty()) write_text_atomic(csv_out, seeds_csv(rows), c.force);
  return 0;
}

// ------------------------------------------------------------------ critical
// one row of the printed table
void print_case(const CriticalCase &c, const CriticalOptions &opt, size_t nmembers)
{
  const auto &r = c.result;
  char ms[64], root[32], diff[32];
  if (c.member_v.empty())
    std::snprintf(ms, sizeof(ms), "- (0/%zu)", nmembers);
  else
    std::snprintf(ms, sizeof(ms), "%.1f +- %.1f (%zu/%zu)", c.member_mean, c.member_sd, c.member_v.size(), nmembers);
  const bool below = r.outside < 0;
  if (r.bracketed)
    std::snprintf(root, sizeof(root), "%.3f", r.v_root);
  else
    std::snprintf(root, sizeof(root), "%s %g", below ? "<" : ">", below ? opt.vmin : opt.vmax);
  std::snprintf(diff, sizeof(diff), "%.3f", std::fabs(r.v_root - r.v_ga));
  std::printf("%8g %8g %12.4f %12s %10.3f %8s %18s %12.1f\n", c.mass, c.slab, r.target_depth, root, r.v_ga,
              r.bracketed ? diff : "-", ms, c.v_ndrc);
}

int cmd_critical(const std::string &model_path, const std::vector<double> &masses,
                 const std::vector<double> &slabs, const std::string &crit, double vmin, double vmax,
                 double caliber, double length, double crh, double fc, unsigned seed, const std::string &csv_out,
                 const std::string &png_prefix, bool force)
{
  const Model m = load_model(model_path);
  // which model input is which: the roles the model stores
  const ModelRoles roles{m.role("mass", model_path), m.role("slab", model_path), m.role("velocity", model_path)};

  runwaydem::ProjectileShape shape;
  const std::string msg = shape.set_ogive(caliber, length, crh);
  if (!msg.empty()) throw InputError("projectile: " + msg);
  CriticalOptions opt;
  opt.criterion = parse_criterion(crit);
  opt.s_com = shape.mass_properties(7850.0).s_com;
  opt.length = length;
  opt.vmin = vmin;
  opt.vmax = vmax;
  opt.ga.seed = seed;
  std::printf("criterion: %s\n", criterion_name(opt.criterion).c_str());
  std::printf("projectile: ogive CRH %g, caliber %g m, length %g m, centre of mass %.4f m behind the tip\n", crh,
              caliber, length, opt.s_com);
  std::printf("%8s %8s %12s %12s %10s %8s %18s %12s\n", "mass_kg", "slab_m", "target_DOP_m", "v_root_m_s", "v_GA_m_s",
              "|diff|", "members mean+-sd", "NDRC/Degen");
  std::vector<CriticalCase> cases;
  int n_outside[2] = {0, 0};    // outside the range: 0 below vmin, 1 above vmax
  for (double mass : masses)
    for (double h : slabs) {
      cases.push_back(critical_case(m, roles, mass, h, opt, caliber, fc));
      print_case(cases.back(), opt, m.members.size());
      if (!cases.back().result.bracketed) n_outside[cases.back().result.outside < 0 ? 0 : 1]++;
    }
  const char *mark[2] = {"<", ">"}, *where[2] = {"below", "above"}, *change[2] = {"lower --vmin", "raise --vmax"};
  const char *reach[2] = {"reach the target DOP already at vmin", "stay short of the target DOP up to vmax"};
  for (int k = 0; k < 2; k++)
    if (n_outside[k] > 0)
      std::printf("%d case(s) marked '%s %g' %s: the critical velocity lies %s the range searched (%s); the GA's "
                  "value there is where the DOP comes nearest the target, not a critical velocity\n",
                  n_outside[k], mark[k], k == 0 ? vmin : vmax, reach[k], where[k], change[k]);
  if (!csv_out.empty()) write_text_atomic(csv_out, critical_csv(cases, crit), force);
  if (!png_prefix.empty()) plot_critical(m, roles, cases, masses, slabs, opt, crit, png_prefix);
  return 0;
}

// ------------------------------------------------------------------ ballistic
int cmd_ballistic(const std::string &data, const std::string &vs_col, const std::string &vr_col,
                  const std::string &group, int boot, unsigned seed)
{
  const auto groups = ballistic_groups(read_csv(data), vs_col, vr_col, split_names(group));
  std::printf("Recht-Ipson Vr = a (Vs^p - Vbl^p)^(1/p); %d bootstrap resamples, 95%% interval\n", boot);
  for (const auto &g : groups) {
    const char *name = g.name.empty() ? "all" : g.name.c_str();
    try {
      const auto fit = fit_recht_ipson(g.vs, g.vr);
      // the resamples keep the full fit's choice: p held, or p fitted
      const auto bi = bootstrap_vbl(g.vs, g.vr, boot, seed, 0.95, fit.p_held ? fit.p : -1.0);
      const bool outside = (fit.v_stopped > 0.0 && fit.vbl < fit.v_stopped) || fit.vbl > fit.v_perforated;
      char bracket[96];
      if (fit.v_stopped > 0.0)
        std::snprintf(bracket, sizeof(bracket), "data bracket (%g, %g]%s", fit.v_stopped, fit.v_perforated,
                      outside ? " (Vbl outside it)" : "");
      else
        std::snprintf(bracket, sizeof(bracket), "no stopped shot (Vbl extrapolated below %g)", fit.v_perforated);
      std::printf("%s: Vbl = %.1f m/s [%.1f, %.1f] (%d fits), a = %.3f, p = %.2f%s, RMSE %.2f m/s, %zu shots, "
                  "%d perforating; %s\n",
                  name, fit.vbl, bi.lo, bi.hi, bi.samples, fit.a, fit.p, fit.p_held ? " (held: 2 perforating velocities)" : "",
                  fit.rmse, g.vs.size(), fit.perforating, bracket);
    } catch (const InputError &e) {
      std::printf("%s: %s\n", name, e.what());
    }
  }
  return 0;
}

}    // namespace

int main(int argc, char **argv)
{
  CLI::App app{"dem-surrogate: GA-initialised 3-5-1 neural-network surrogate of the DOP, and the critical\n"
               "striking velocity (doc/dem_surrogate.md)."};
  app.require_subcommand(1);

  Common tc;
  std::string model = "model.json", pred_csv, png;
  double fraction = 0.8;
  auto *train_cmd = app.add_subcommand("train", "train a model (one random train/test split)");
  add_common(train_cmd, tc);
  train_cmd->add_option("--model", model, "model file to write (JSON)")->capture_default_str();
  train_cmd->add_option("--predictions", pred_csv, "CSV of every row's prediction");
  train_cmd->add_option("--plot", png, "PNG of predicted vs actual");
  train_cmd->add_option("--train-fraction", fraction, "fraction of rows for training")->check(CLI::Range(0.1, 1.0))->capture_default_str();

  std::string pmodel, pdata, pout;
  std::vector<double> px;
  bool pforce = false;
  auto *pred_cmd = app.add_subcommand("predict", "predict with a saved model");
  pred_cmd->add_option("--model", pmodel, "model file (JSON)")->required()->check(CLI::ExistingFile);
  pred_cmd->add_option("--x", px, "input values in the model's input order");
  pred_cmd->add_option("--data", pdata, "CSV with the model's input columns")->check(CLI::ExistingFile);
  pred_cmd->add_option("--out", pout, "CSV to write (default: stdout)");
  pred_cmd->add_flag("--force", pforce, "overwrite --out");

  Common cc;
  int folds = 5, repeats = 3;
  std::string cvjson;
  auto *cv_cmd = app.add_subcommand("cv", "pooled repeated k-fold cross-validation");
  add_common(cv_cmd, cc);
  cv_cmd->add_option("--folds", folds, "folds")->check(CLI::Range(2, 1000))->capture_default_str();
  cv_cmd->add_option("--repeats", repeats, "repeats (reshuffled)")->check(CLI::PositiveNumber)->capture_default_str();
  cv_cmd->add_option("--json", cvjson, "write the summary as JSON");

  Common sc;
  int nseeds = 20;
  std::string seedcsv;
  auto *seeds_cmd = app.add_subcommand("seeds", "the paper's protocol (one 80/20 split) over many seeds");
  add_common(seeds_cmd, sc);
  seeds_cmd->add_option("--seeds", nseeds, "number of seeds")->check(CLI::PositiveNumber)->capture_default_str();
  seeds_cmd->add_option("--csv", seedcsv, "per-seed metrics CSV");

  std::string cmodel, crit = "com", ccsv, cpng;
  std::vector<double> masses = {9, 10, 11, 12, 13}, slabs = {0.2, 0.25, 0.3, 0.35, 0.4};
  double vmin = 150, vmax = 300, caliber = 0.076, length = 0.48, crh = 3.0;
  unsigned cseed = 1;
  bool cforce = false;
  auto *crit_cmd = app.add_subcommand("critical", "critical striking velocity per mass and slab thickness");
  crit_cmd->add_option("--model", cmodel, "model file (JSON)")->required()->check(CLI::ExistingFile);
  crit_cmd->add_option("--criterion", crit, "tip | com | tail: which point rests at the interface")
      ->check(CLI::IsMember({"tip", "com", "tail"}))->capture_default_str();
  crit_cmd->add_option("--masses", masses, "projectile masses [kg]")->capture_default_str();
  crit_cmd->add_option("--slabs", slabs, "slab thicknesses [m]")->capture_default_str();
  crit_cmd->add_option("--vmin", vmin, "lowest velocity searched [m/s]")->capture_default_str();
  crit_cmd->add_option("--vmax", vmax, "highest velocity searched [m/s]")->capture_default_str();
  crit_cmd->add_option("--caliber", caliber, "projectile caliber [m] (ogive, for the centre of mass)")->capture_default_str();
  crit_cmd->add_option("--length", length, "projectile length [m]")->capture_default_str();
  crit_cmd->add_option("--crh", crh, "ogive CRH")->capture_default_str();
  crit_cmd->add_option("--seed", cseed, "GA seed")->capture_default_str();
  crit_cmd->add_option("--csv", ccsv, "table of critical velocities (CSV)");
  crit_cmd->add_option("--plot", cpng, "prefix for PNG plots (GA convergence, DOP curves)");
  crit_cmd->add_flag("--force", cforce, "overwrite existing outputs");
  double cfc = 23e6;
  crit_cmd->add_option("--fc", cfc, "concrete strength for the NDRC/Degen cross-check [Pa]")->capture_default_str();

  // ballistic limit from residual velocities
  std::string bdata, bvs = "striking_velocity_m_s", bvr = "residual_velocity_m_s", bgroup = "mass_kg,slab_thickness_m";
  int bboot = 500;
  unsigned bseed = 1;
  auto *bal_cmd = app.add_subcommand("ballistic", "Recht-Ipson ballistic limit per group, with a bootstrap interval");
  bal_cmd->add_option("--data", bdata, "CSV data set (e.g. from dem-collect)")->required()->check(CLI::ExistingFile);
  bal_cmd->add_option("--vs", bvs, "striking velocity column")->capture_default_str();
  bal_cmd->add_option("--vr", bvr, "residual velocity column (0 when not perforated)")->capture_default_str();
  bal_cmd->add_option("--group", bgroup, "columns that define a group (comma-separated, may be empty)")->capture_default_str();
  bal_cmd->add_option("--bootstrap", bboot, "bootstrap resamples")->check(CLI::PositiveNumber)->capture_default_str();
  bal_cmd->add_option("--seed", bseed, "bootstrap seed")->capture_default_str();

  // analytic cross-checks
  double amass = 13, avel = 250, aslab = 0.3, acal = 0.0762, acrh = 3.0, afc = 23e6, arho = 2380, awidth = 1.8;
  auto *ana_cmd = app.add_subcommand("analytic", "Forrestal / modified NDRC / Degen / Young estimates for one shot");
  ana_cmd->add_option("--width", awidth, "target width [m] (Young's edge factor)")->check(CLI::PositiveNumber)->capture_default_str();
  ana_cmd->add_option("--mass", amass, "projectile mass [kg]")->check(CLI::PositiveNumber)->capture_default_str();
  ana_cmd->add_option("--velocity", avel, "striking velocity [m/s]")->check(CLI::PositiveNumber)->capture_default_str();
  ana_cmd->add_option("--slab", aslab, "slab thickness [m]")->check(CLI::PositiveNumber)->capture_default_str();
  ana_cmd->add_option("--caliber", acal, "caliber [m]")->check(CLI::PositiveNumber)->capture_default_str();
  ana_cmd->add_option("--crh", acrh, "ogive CRH")->check(CLI::Range(0.5, 100.0))->capture_default_str();
  ana_cmd->add_option("--fc", afc, "concrete compressive strength [Pa]")->check(CLI::PositiveNumber)->capture_default_str();
  ana_cmd->add_option("--rho", arho, "concrete density [kg/m^3]")->check(CLI::PositiveNumber)->capture_default_str();

  CLI11_PARSE(app, argc, argv);
  try {
    if (*train_cmd) return cmd_train(tc, model, pred_csv, png, fraction);
    if (*pred_cmd) {
      if (px.empty() && pdata.empty()) throw InputError("predict needs --x values or --data");
      return cmd_predict(pmodel, px, pdata, pforce, pout);
    }
    if (*cv_cmd) return cmd_cv(cc, folds, repeats, cvjson);
    if (*seeds_cmd) return cmd_seeds(sc, nseeds, fraction, seedcsv);
    if (*crit_cmd) {
      if (masses.empty() || slabs.empty()) throw InputError("--masses and --slabs need values");
      return cmd_critical(cmodel, masses, slabs, crit, vmin, vmax, caliber, length, crh, cfc, cseed, ccsv, cpng, cforce);
    }
    if (*bal_cmd) return cmd_ballistic(bdata, bvs, bvr, bgroup, bboot, bseed);
    if (*ana_cmd) {
      std::printf("Forrestal et al. (1994) DOP, semi-infinite concrete: %.4f m\n",
                  forrestal_dop(amass, acal, acrh, arho, afc, avel));
      const double x = ndrc_dop(amass, acal, afc, avel);
      std::printf("modified NDRC DOP:                                  %.4f m\n", x);
      std::printf("Degen perforation thickness:                        %.4f m (slab %.3f m: %s)\n",
                  degen_perforation_thickness(x, acal), aslab,
                  degen_perforation_thickness(x, acal) >= aslab ? "perforated" : "not perforated");
      std::printf("NDRC/Degen perforation velocity for the slab:       %.1f m/s\n",
                  ndrc_degen_perforation_velocity(amass, acal, afc, aslab));
      const double s_thick = young_s_concrete(afc, acal, awidth, 6 * acal);
      std::printf("Young (1997) DOP, thick concrete (S = %.3f):         %.4f m\n", s_thick,
                  young_dop(amass, acal, acrh, s_thick, avel));

      return 0;
    }
  } catch (const InputError &e) {
    std::cerr << "dem-surrogate: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception &e) {
    std::cerr << "dem-surrogate: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
