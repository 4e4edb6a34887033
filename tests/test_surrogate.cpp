// The GABP surrogate on the paper's runway table (decks/data/runway_dop.csv):
// pooled repeated 5-fold cross-validation of an ensemble, agreement of the
// root finder and the GA on the critical velocity, model round trip, metrics.
#include "critical.h"
#include "surrogate.h"
#include "surrogate_study.h"
#include "table.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace runwaydem::post;

#ifndef RUNWAYDEM_DATA_DIR
#error "RUNWAYDEM_DATA_DIR must point at decks/data"
#endif

namespace {
struct Runway {
  std::vector<std::vector<double>> X;
  std::vector<double> y;
  std::vector<std::string> inputs = {"mass_kg", "slab_thickness_m", "striking_velocity_m_s"};
  Runway()
  {
    const Table t = read_csv(std::string(RUNWAYDEM_DATA_DIR) + "/runway_dop.csv");
    for (const auto &r : t.rows) {
      X.push_back({r[t.column("mass_kg")], r[t.column("slab_thickness_m")], r[t.column("striking_velocity_m_s")]});
      y.push_back(r[t.column("dop_m")]);
    }
  }
};
}    // namespace

TEST(Surrogate, MetricsByHand)
{
  const auto m = metrics({1.0, 2.0, 4.0}, {1.0, 3.0, 3.0});
  EXPECT_NEAR(m.rmse, std::sqrt(2.0 / 3.0), 1e-12);
  EXPECT_NEAR(m.mae, 2.0 / 3.0, 1e-12);
  // mean 7/3, SST = (16 + 4 + 4)/9 = 24/9, SSE = 2
  EXPECT_NEAR(m.r2, 1.0 - 2.0 / (24.0 / 9.0), 1e-12);
}

TEST(Surrogate, PooledCrossValidationOfAnEnsemble)
{
  const Runway d;
  ASSERT_EQ(d.X.size(), 42u);
  TrainOptions opt;
  opt.ensemble = 5;
  opt.goal = 0.001;
  opt.seed = 1;
  const CVResult cv = cross_validate(d.X, d.y, opt, 5, 3);
  ASSERT_EQ(cv.pooled.n, 126);
  EXPECT_GE(cv.pooled.r2, 0.90);
  EXPECT_LE(cv.pooled.rmse, 0.40);
}

TEST(Surrogate, ModelRoundTripAndSplit)
{
  const Runway d;
  TrainOptions opt;
  opt.ga.generations = 50;
  opt.ensemble = 2;
  const Model m = train(d.X, d.y, d.inputs, "dop_m", opt);
  const Model back = Model::from_json(nlohmann::json::parse(m.to_json().dump()), "memory");
  for (const auto &x : d.X) EXPECT_DOUBLE_EQ(back.predict(x), m.predict(x));
  // the roles: which input is the mass, the slab, the velocity, stored and read back
  ASSERT_EQ(d.inputs, (std::vector<std::string>{"mass_kg", "slab_thickness_m", "striking_velocity_m_s"}));
  EXPECT_EQ(m.i_mass, 0);
  EXPECT_EQ(m.i_slab, 1);
  EXPECT_EQ(m.i_vel, 2);
  EXPECT_EQ(back.role("velocity", "memory"), 2);
  EXPECT_EQ(back.role("slab", "memory"), 1);
  // a file without roles (written before they were stored): the RESULT names
  nlohmann::json old = m.to_json();
  old.erase("roles");
  old["features"]["i_velocity"] = -1;
  EXPECT_EQ(Model::from_json(old, "old").role("velocity", "old"), 2);
  // inputs of other names and order: the roles follow the names given
  std::vector<std::vector<double>> X2;
  for (const auto &x : d.X) X2.push_back({x[2], x[0], x[1]});
  TrainOptions o2 = opt;
  o2.velocity_input = "v";
  o2.mass_input = "m";
  o2.slab_input = "h";
  o2.ensemble = 1;
  const Model m2 = train(X2, d.y, {"v", "m", "h"}, "dop_m", o2);
  EXPECT_EQ(m2.i_vel, 0);
  EXPECT_EQ(m2.i_mass, 1);
  EXPECT_EQ(m2.i_slab, 2);
  EXPECT_THROW(Model::from_json(nlohmann::json::parse("{\"format\": \"other\"}"), "x.json"), InputError);
  const Split s = random_split(42, 0.8, 3);
  EXPECT_EQ(s.train.size(), 34u);
  EXPECT_EQ(s.test.size(), 8u);
  const Split s2 = random_split(42, 0.8, 3);
  EXPECT_EQ(s.test, s2.test);
}

TEST(Critical, RootFinderAndGAAgree)
{
  const Runway d;
  TrainOptions opt;
  opt.ensemble = 3;
  opt.goal = 0.001;
  const Model m = train(d.X, d.y, d.inputs, "dop_m", opt);
  CriticalOptions co;
  co.criterion = Criterion::Com;
  co.s_com = 0.2676;
  co.length = 0.48;
  int bracketed = 0;
  for (double mass : {9.0, 13.0})
    for (double h : {0.2, 0.3, 0.4}) {
      const auto r = critical_velocity([&](double v) { return m.predict({mass, h, v}); }, h, co);
      if (!r.bracketed) continue;
      bracketed++;
      EXPECT_NEAR(r.v_ga, r.v_root, 0.5) << "mass " << mass << " slab " << h;
      EXPECT_NEAR(m.predict({mass, h, r.v_root}), h + 0.2676, 1e-6);
    }
  EXPECT_GE(bracketed, 5);
  // criteria: the tip needs a lower velocity than the centre of mass
  co.criterion = Criterion::Tip;
  const auto tip = critical_velocity([&](double v) { return m.predict({13.0, 0.3, v}); }, 0.3, co);
  co.criterion = Criterion::Com;
  const auto com = critical_velocity([&](double v) { return m.predict({13.0, 0.3, v}); }, 0.3, co);
  ASSERT_TRUE(tip.bracketed && com.bracketed);
  EXPECT_LT(tip.v_root, com.v_root);
  EXPECT_THROW(parse_criterion("nose"), InputError);
}

// a DOP linear in the velocity, 2 mm per m/s: the tip criterion's root at 0.5 m
// is 250 m/s by hand; a range that starts above it, or ends below it, says so
TEST(Critical, RootByHandAndTheSideOfAMissedRange)
{
  const auto dop = [](double v) { return 0.002 * v; };
  CriticalOptions co;
  co.criterion = Criterion::Tip;
  auto r = critical_velocity(dop, 0.5, co);
  ASSERT_TRUE(r.bracketed);
  EXPECT_EQ(r.outside, 0);
  EXPECT_NEAR(r.v_root, 250.0, 1e-6);
  EXPECT_NEAR(r.v_ga, 250.0, 0.5);
  co.vmin = 260.0;
  co.vmax = 400.0;
  r = critical_velocity(dop, 0.5, co);
  EXPECT_FALSE(r.bracketed);
  EXPECT_EQ(r.outside, -1);
  EXPECT_NEAR(r.v_ga, 260.0, 0.5);    // the range's end nearest the target
  co.vmin = 100.0;
  co.vmax = 240.0;
  r = critical_velocity(dop, 0.5, co);
  EXPECT_FALSE(r.bracketed);
  EXPECT_EQ(r.outside, 1);
  EXPECT_NEAR(r.v_ga, 240.0, 0.5);
}

// the studies of dem-surrogate (surrogate_study.h) as data: the split
// report's rows and metrics, the seed study's seeds, the critical table of
// an ensemble with its members' spread, the ballistic groups
TEST(SurrogateStudy, SplitSeedsCriticalAndGroups)
{
  const Dataset d = load_dataset(std::string(RUNWAYDEM_DATA_DIR) + "/runway_dop.csv",
                                 {"mass_kg", "slab_thickness_m", "striking_velocity_m_s"}, "dop_m");
  ASSERT_EQ(d.X.size(), 42u);
  TrainOptions o;
  o.ensemble = 3;
  o.ga.generations = 30;
  const SplitReport r = train_split(d, 0.8, o, nullptr);
  EXPECT_EQ(r.split.train.size() + r.split.test.size(), d.X.size());
  EXPECT_EQ(r.training.n, static_cast<int>(r.split.train.size()));
  EXPECT_EQ(r.testing.n, static_cast<int>(r.split.test.size()));
  EXPECT_GT(r.training.r2, 0.8);
  // every row's prediction is the model's
  for (size_t k = 0; k < d.X.size(); k += 7) EXPECT_DOUBLE_EQ(r.predicted[k], r.model.predict(d.X[k]));
  const std::string csv = split_csv(d, r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "row,set,mass_kg,slab_thickness_m,striking_velocity_m_s,dop_m,predicted,spread");
  EXPECT_EQ(split_json(r, 0.8)["split"]["test_rows"].size(), r.split.test.size());

  // two seeds: the first is the split report's
  const auto seeds = seed_study(d, o, 2, 0.8, nullptr);
  ASSERT_EQ(seeds.size(), 2u);
  EXPECT_EQ(seeds[0].seed, o.seed);
  EXPECT_EQ(seeds[1].seed, o.seed + 1);
  EXPECT_DOUBLE_EQ(seeds[0].testing.rmse, r.testing.rmse);

  // the critical velocity of 13 kg on 30 cm within the searched range, the
  // three members each bracketing their own, their mean near the ensemble's
  CriticalOptions co;
  co.criterion = Criterion::Com;
  co.s_com = 0.2676;
  co.length = 0.48;
  const ModelRoles roles{0, 1, 2};
  const CriticalCase c = critical_case(r.model, roles, 13.0, 0.3, co, 0.076, 23e6);
  ASSERT_TRUE(c.result.bracketed);
  EXPECT_NEAR(model_dop(r.model, roles, 13.0, 0.3, c.result.v_root), c.result.target_depth, 1e-3);
  EXPECT_EQ(c.member_v.size(), 3u);
  EXPECT_NEAR(c.member_mean, c.result.v_root, 3.0 * c.member_sd + 1.0);
  const std::string ccsv = critical_csv({c}, "com");
  EXPECT_NE(ccsv.find("\n13,0.3,com,"), std::string::npos);
  EXPECT_NE(ccsv.find(",in\n"), std::string::npos);

  // groups by mass: the residual velocity nan (no crossing) counts as 0
  Table t;
  t.header = {"mass_kg", "striking_velocity_m_s", "residual_velocity_m_s"};
  t.rows = {{13, 200, std::nan("")}, {9, 250, 40}, {13, 260, 80}};
  const auto groups = ballistic_groups(t, "striking_velocity_m_s", "residual_velocity_m_s", {"mass_kg"});
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].name, "mass_kg 9");
  EXPECT_EQ(groups[1].name, "mass_kg 13");
  EXPECT_EQ(groups[1].vr, (std::vector<double>{0.0, 80.0}));
  EXPECT_EQ(ballistic_groups(t, "striking_velocity_m_s", "residual_velocity_m_s", {}).at(0).name, "");
}
