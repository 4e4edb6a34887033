#include "surrogate_study.h"

#include "analytic.h"
#include "plot.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace runwaydem::post {

std::vector<std::string> split_names(const std::string &s)
{
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

Dataset load_dataset(const std::string &csv, const std::vector<std::string> &inputs, const std::string &output)
{
  const Table t = read_csv(csv);
  Dataset d;
  d.inputs = inputs;
  d.output = output;
  std::vector<int> cols;
  for (const auto &n : d.inputs) cols.push_back(t.numeric_column(n));
  const int yc = t.numeric_column(output);
  for (const auto &r : t.rows) {
    std::vector<double> x;
    for (int k : cols) x.push_back(r[k]);
    d.X.push_back(x);
    d.y.push_back(r[yc]);
  }
  return d;
}

Model load_model(const std::string &path)
{
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception &e) {
    throw InputError(path + ": not JSON: " + e.what());
  }
  return Model::from_json(j, path);
}

// ------------------------------------------------------------------ split
SplitReport train_split(const Dataset &d, double train_fraction, const TrainOptions &opt, const Progress &progress)
{
  SplitReport r;
  r.seed = opt.seed;
  r.split = random_split(static_cast<int>(d.X.size()), train_fraction, opt.seed);
  std::vector<std::vector<double>> Xt;
  std::vector<double> yt;
  for (int k : r.split.train) {
    Xt.push_back(d.X[k]);
    yt.push_back(d.y[k]);
  }
  r.model = train(Xt, yt, d.inputs, d.output, opt, progress);
  r.is_test.assign(d.X.size(), false);
  for (int k : r.split.test) r.is_test[k] = true;
  std::vector<double> ptr, atr, pte, ate;
  for (size_t k = 0; k < d.X.size(); k++) {
    double spread = 0.0;
    const double p = r.model.predict(d.X[k], &spread);
    r.predicted.push_back(p);
    r.spread.push_back(spread);
    (r.is_test[k] ? pte : ptr).push_back(p);
    (r.is_test[k] ? ate : atr).push_back(d.y[k]);
  }
  r.training = metrics(ptr, atr);
  r.testing = metrics(pte, ate);
  return r;
}

std::string split_csv(const Dataset &d, const SplitReport &r)
{
  std::ostringstream csv;
  csv.precision(10);
  csv << "row,set";
  for (const auto &n : d.inputs) csv << "," << n;
  csv << "," << d.output << ",predicted,spread\n";
  for (size_t k = 0; k < d.X.size(); k++) {
    csv << k << "," << (r.is_test[k] ? "test" : "train");
    for (double v : d.X[k]) csv << "," << v;
    csv << "," << d.y[k] << "," << r.predicted[k] << "," << r.spread[k] << "\n";
  }
  return csv.str();
}

nlohmann::json split_json(const SplitReport &r, double train_fraction)
{
  auto j = r.model.to_json();
  j["split"] = {{"seed", r.seed}, {"train_fraction", train_fraction}, {"train_rows", r.split.train},
                {"test_rows", r.split.test}};
  j["metrics"] = {{"training", {{"rmse_m", r.training.rmse}, {"r2", r.training.r2}, {"mae_m", r.training.mae}}},
                  {"testing", {{"rmse_m", r.testing.rmse}, {"r2", r.testing.r2}, {"mae_m", r.testing.mae}}}};
  return j;
}

bool plot_parity(const Dataset &d, const SplitReport &r, const std::string &png)
{
  const std::string dat = png + ".dat";
  write_text_atomic(dat, split_csv(d, r), true);
  const int yc = 2 + static_cast<int>(d.inputs.size()) + 1;
  std::ostringstream gp;
  gp << "set datafile separator ','\nset key top left\nset grid\n"
     << "set xlabel 'DEM " << d.output << " [m]'\nset ylabel 'surrogate " << d.output << " [m]'\n"
     << "set title 'GABP surrogate: training R^2 = " << r.training.r2 << ", testing R^2 = " << r.testing.r2 << "'\n"
     << "plot x title 'y = x' lc rgb 'gray', '" << dat << "' every ::1 using (strcol(2) eq 'train' ? $" << yc
     << " : 1/0):" << yc + 1 << " title 'training' pt 7 ps 1.2, '" << dat
     << "' every ::1 using (strcol(2) eq 'test' ? $" << yc << " : 1/0):" << yc + 1
     << " title 'testing' pt 5 ps 1.2\n";
  return gnuplot(gp.str(), png);
}

// ------------------------------------------------------------------ predict
std::string predict_csv(const Model &m, const Table &t)
{
  std::vector<int> cols;
  for (const auto &n : m.inputs) cols.push_back(t.numeric_column(n));
  std::ostringstream os;
  os.precision(10);
  for (const auto &n : m.inputs) os << n << ",";
  os << m.output << "_predicted," << m.output << "_spread\n";
  for (const auto &r : t.rows) {
    std::vector<double> xx;
    for (int k : cols) xx.push_back(r[k]);
    double sp = 0.0;
    const double p = m.predict(xx, &sp);
    for (double v : xx) os << v << ",";
    os << p << "," << sp << "\n";
  }
  return os.str();
}

// ------------------------------------------------------------------ seeds
std::vector<SeedRow> seed_study(const Dataset &d, const TrainOptions &opt, int nseeds, double train_fraction,
                                const Progress &progress)
{
  std::vector<SeedRow> rows;
  for (int s = 0; s < nseeds; s++) {
    TrainOptions o = opt;
    o.seed = opt.seed + s;
    const SplitReport r = train_split(d, train_fraction, o, nullptr);
    SeedRow row;
    row.seed = o.seed;
    row.training = r.training;
    row.testing = r.testing;
    for (int k : r.split.test)
      if (d.y[k] > 1.0) row.perforating_test_rows++;
    rows.push_back(row);
    if (progress) {
      std::ostringstream msg;
      msg << "seed " << row.seed << ": train R^2 " << row.training.r2 << ", test R^2 " << row.testing.r2 << " ("
          << row.perforating_test_rows << " perforating test rows)";
      progress(msg.str());
    }
  }
  return rows;
}

std::string seeds_csv(const std::vector<SeedRow> &rows)
{
  std::ostringstream os;
  os << "seed,train_rmse_m,train_r2,test_rmse_m,test_r2,test_perforating_rows\n";
  for (const auto &r : rows)
    os << r.seed << "," << r.training.rmse << "," << r.training.r2 << "," << r.testing.rmse << "," << r.testing.r2
       << "," << r.perforating_test_rows << "\n";
  return os.str();
}

// ------------------------------------------------------------------ critical
double model_dop(const Model &m, const ModelRoles &roles, double mass, double slab, double v)
{
  std::vector<double> x(m.inputs.size());
  x[roles.mass] = mass;
  x[roles.slab] = slab;
  x[roles.velocity] = v;
  return m.predict(x);
}

CriticalCase critical_case(const Model &m, const ModelRoles &roles, double mass, double slab,
                           const CriticalOptions &opt, double caliber, double fc)
{
  CriticalCase c;
  c.mass = mass;
  c.slab = slab;
  c.result = critical_velocity([&](double v) { return model_dop(m, roles, mass, slab, v); }, slab, opt);
  // uncertainty: the critical velocity of every member on its own (root finder only)
  for (const auto &mem : m.members) {
    Model one = m;
    one.members = {mem};
    CriticalOptions o1 = opt;
    o1.ga.generations = 1;
    o1.ga.population = 2;
    const auto r1 = critical_velocity([&](double v) { return model_dop(one, roles, mass, slab, v); }, slab, o1);
    if (r1.bracketed) c.member_v.push_back(r1.v_root);
  }
  for (double v : c.member_v) c.member_mean += v;
  if (!c.member_v.empty()) c.member_mean /= c.member_v.size();
  for (double v : c.member_v) c.member_sd += (v - c.member_mean) * (v - c.member_mean);
  if (c.member_v.size() > 1) c.member_sd = std::sqrt(c.member_sd / (c.member_v.size() - 1));
  c.v_ndrc = ndrc_degen_perforation_velocity(mass, caliber, fc, slab);
  return c;
}

std::string critical_csv(const std::vector<CriticalCase> &cases, const std::string &criterion)
{
  std::ostringstream os;
  os << "mass_kg,slab_thickness_m,criterion,target_dop_m,v_critical_root_m_s,v_critical_ga_m_s,bracketed,"
        "members_mean_m_s,members_sd_m_s,members_bracketed,ndrc_degen_perforation_m_s,range\n";
  for (const auto &c : cases) {
    const auto &r = c.result;
    const bool none = c.member_v.empty();
    os << c.mass << "," << c.slab << "," << criterion << "," << r.target_depth << ","
       << (r.bracketed ? std::to_string(r.v_root) : "nan") << "," << r.v_ga << "," << (r.bracketed ? 1 : 0) << ","
       << (none ? std::string("nan") : std::to_string(c.member_mean)) << ","
       << (none ? std::string("nan") : std::to_string(c.member_sd)) << "," << c.member_v.size() << "," << c.v_ndrc
       << "," << (r.bracketed ? "in" : r.outside < 0 ? "below_vmin" : "above_vmax") << "\n";
  }
  return os.str();
}

void plot_critical(const Model &m, const ModelRoles &roles, const std::vector<CriticalCase> &cases,
                   const std::vector<double> &masses, const std::vector<double> &slabs, const CriticalOptions &opt,
                   const std::string &criterion, const std::string &prefix)
{
  std::ostringstream conv;
  for (const auto &c : cases) {
    for (size_t g = 0; g < c.result.ga.history.size(); g++) conv << g << " " << c.result.ga.history[g] << "\n";
    conv << "\n\n";
  }
  write_text_atomic(prefix + "_ga.dat", conv.str(), true);
  std::ostringstream g1;
  g1 << "set logscale y\nset grid\nset xlabel 'generation'\nset ylabel '|DOP(v) - target| [m]'\n"
     << "set title 'GA convergence of the critical-velocity search'\nunset key\n"
     << "plot for [i=0:" << static_cast<int>(cases.size()) - 1 << "] '" << prefix
     << "_ga.dat' index i using 1:($2+1e-12) with lines\n";
  gnuplot(g1.str(), prefix + "_ga.png");
  for (double mass : masses) {
    std::ostringstream curves, marks;
    for (const auto &c : cases) {
      if (c.mass != mass) continue;
      curves << "# mass " << mass << " kg, slab " << c.slab << " m\n";
      for (double v = opt.vmin; v <= opt.vmax + 1e-9; v += 1.0)
        curves << v << " " << model_dop(m, roles, mass, c.slab, v) << "\n";
      curves << "\n\n";
      if (c.result.bracketed) marks << c.result.v_root << " " << c.result.target_depth << "\n";
    }
    char tag[32];
    std::snprintf(tag, sizeof(tag), "%g", mass);
    const std::string base = prefix + "_dop_m" + tag;
    write_text_atomic(base + ".dat", curves.str(), true);
    write_text_atomic(base + "_crit.dat", marks.str() + "\n", true);
    std::ostringstream g2;
    g2 << "set grid\nset xlabel 'striking velocity [m/s]'\nset ylabel 'DOP [m]'\nset key top left\n"
       << "set title 'surrogate DOP, mass " << tag << " kg; points: critical velocity (" << criterion << ")'\nplot ";
    for (size_t k = 0; k < slabs.size(); k++)
      g2 << "'" << base << ".dat' index " << k << " using 1:2 with lines lw 2 title 'h_c = " << slabs[k] << " m', ";
    g2 << "'" << base << "_crit.dat' using 1:2 with points pt 7 ps 1.5 lc rgb 'black' title 'critical'\n";
    gnuplot(g2.str(), base + ".png");
  }
}

// ------------------------------------------------------------------ ballistic
std::vector<BallisticGroup> ballistic_groups(const Table &t, const std::string &vs_column, const std::string &vr_column,
                                             const std::vector<std::string> &group_columns)
{
  const int cs = t.numeric_column(vs_column), cr = t.numeric_column(vr_column);
  std::vector<int> gcols;
  for (const auto &g : group_columns)
    if (!g.empty()) gcols.push_back(t.numeric_column(g));
  std::map<std::vector<double>, BallisticGroup> groups;
  for (const auto &r : t.rows) {
    std::vector<double> key;
    for (int c : gcols) key.push_back(r[c]);
    auto &g = groups[key];
    g.vs.push_back(r[cs]);
    g.vr.push_back(std::isnan(r[cr]) ? 0.0 : r[cr]);
  }
  std::vector<BallisticGroup> out;
  for (auto &[key, g] : groups) {
    for (size_t k = 0; k < gcols.size(); k++) {
      std::ostringstream v;
      v << key[k];
      g.name += (k ? ", " : "") + t.header[gcols[k]] + " " + v.str();
    }
    out.push_back(std::move(g));
  }
  return out;
}

}    // namespace runwaydem::post
