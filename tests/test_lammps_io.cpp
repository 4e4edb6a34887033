// Readers of LAMMPS output on hand-made fixtures: logs with several runs and
// RESULT lines, a truncated log, fix ave/time files, dump custom files with
// changing atom counts and columns in another order (plain and gzip), a
// truncated dump, dump local entries.
#include "collect.h"
#include "damage.h"
#include "input_error.h"
#include "lammps_io.h"
#include "vdepth.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

using namespace runwaydem::post;

#ifndef FIXTURES
#error "FIXTURES must point at tests/fixtures"
#endif

namespace {
std::string fx(const char *name)
{
  return std::string(FIXTURES) + "/" + name;
}
}    // namespace

TEST(LammpsIO, LogWithTwoRunsAndResult)
{
  const LogFile log = read_log(fx("log_two_runs.lammps"));
  ASSERT_EQ(log.runs.size(), 2u);
  EXPECT_TRUE(log.runs[0].complete);
  EXPECT_EQ(log.runs[0].rows.size(), 3u);    // the WARNING line is skipped
  const int v = log.runs[0].column("f_shot[6]", log.path);
  EXPECT_EQ(v, 3);
  EXPECT_DOUBLE_EQ(log.runs[0].rows[2][v], 249.0);
  // second run: other columns, found by name
  EXPECT_DOUBLE_EQ(log.runs[1].rows[1][log.runs[1].column("c_nb[1]", log.path)], 12.0);
  ASSERT_EQ(log.results.size(), 1u);
  EXPECT_EQ(log.result_tags[0], "runway");
  EXPECT_EQ(log.results[0].at("crater"), "bulge");
  EXPECT_EQ(log.results[0].at("dop_m"), "0.41");
  EXPECT_NE(error_of([&] { log.runs[0].column("f_shot[99]", log.path); }).find("no column 'f_shot[99]'"),
            std::string::npos);
}

TEST(LammpsIO, TruncatedLogIsAnError)
{
  const auto msg = error_of([] { read_log(fx("log_truncated.lammps")); });
  EXPECT_NE(msg.find("log_truncated.lammps: truncated"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 4"), std::string::npos) << msg;
}

TEST(LammpsIO, TimeSeries)
{
  const Table t = read_time_series(fx("decel.txt"));
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.header[0], "TimeStep");
  const auto g = t.values("f_shot[8]");
  EXPECT_DOUBLE_EQ(g[2], 3500.25);
}

// a column by its names (Table::column_any): the first the file has
TEST(LammpsIO, ColumnAliases)
{
  EXPECT_EQ(column_aliases("v_shot_tip_depth,f_shot[5]"), (std::vector<std::string>{"v_shot_tip_depth", "f_shot[5]"}));
  EXPECT_EQ(column_aliases(" a , b "), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(column_aliases("f_shot[8]"), std::vector<std::string>{"f_shot[8]"});
  EXPECT_NE(error_of([] { column_aliases(""); }).find("an empty name"), std::string::npos);
  EXPECT_NE(error_of([] { column_aliases("a,,b"); }).find("'a,,b': an empty name"), std::string::npos);
  EXPECT_EQ(find_column({"TimeStep", "x", "y"}, {"z", "y", "x"}), 2);    // the first alias found, not the first column
  EXPECT_EQ(find_column({"TimeStep", "x", "y"}, {"z"}), -1);
  Table t;
  t.source = "t.txt";
  t.header = {"TimeStep", "f_shot[1]", "f_shot[5]"};
  t.rows = {{0, 0, 0.5}};
  t.text_example.assign(3, "");
  EXPECT_EQ(t.column_any("v_shot_tip_depth,f_shot[5]"), 2);
  EXPECT_EQ(t.column_any("f_shot[1]"), 1);
  EXPECT_EQ(t.values_any("v_shot_tip_depth,f_shot[5]"), std::vector<double>{0.5});
  // one name: Table::column's message; several: every name and the columns
  EXPECT_EQ(error_of([&] { t.column_any("f_shot[8]"); }), "t.txt: no column 'f_shot[8]' (columns: TimeStep, f_shot[1], f_shot[5])");
  EXPECT_EQ(error_of([&] { t.column_any("a,b,c"); }), "t.txt: no column 'a', 'b' or 'c' (columns: TimeStep, f_shot[1], f_shot[5])");
}

// the shot history's columns (lammps_io.h's shot_history): the decks' names
// (fix projectile ... variables shot) and the fix's numbers of older histories
// give the same values
TEST(LammpsIO, ShotHistoryBothNamings)
{
  const Table old_names = read_time_series(fx("decel.txt"));
  Table new_names = old_names;
  new_names.header = {"TimeStep", "v_shot_time", "v_shot_tip_depth", "v_shot_velocity", "v_shot_decel_g"};
  for (const std::string *c : {&shot_history::time, &shot_history::tip_depth, &shot_history::velocity,
                               &shot_history::decel_g}) {
    EXPECT_EQ(old_names.column_any(*c), new_names.column_any(*c)) << *c;
    EXPECT_EQ(old_names.values_any(*c), new_names.values_any(*c)) << *c;
  }
  EXPECT_EQ(new_names.column_any(shot_history::time), 1);
  EXPECT_EQ(new_names.column_any(shot_history::tip_depth), 2);
  EXPECT_EQ(new_names.column_any(shot_history::velocity), 3);
  EXPECT_EQ(new_names.column_any(shot_history::decel_g), 4);
  EXPECT_DOUBLE_EQ(new_names.values_any(shot_history::decel_g)[2], 3500.25);
  // the two files dem-vdepth's tests use: one with each naming
  const DepthHistory a = read_depth_history(fx("vdepth_decel.txt"));
  const DepthHistory b = read_depth_history(fx("vdepth_decel_named.txt"));
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_DOUBLE_EQ(b.max_depth(), 0.36);
  const std::string miss = error_of([] { read_depth_history(fx("decel.txt"), "v_shot_tip_depth"); });
  EXPECT_NE(miss.find("no column 'v_shot_tip_depth'"), std::string::npos) << miss;
  // dem-collect's peak deceleration and curves from a run folder with the new names
  CollectOptions opt;
  const RunRow row = collect_run(std::string(FIXTURES) + "/runs/run_named", opt);
  EXPECT_DOUBLE_EQ(row.values[5], 3500.25);    // peak_deceleration_G: the history's maximum
  const auto curves = deceleration_curves({row, collect_run(std::string(FIXTURES) + "/runs/run_a", opt)}, opt);
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_EQ(curves[0].t, curves[1].t);
  EXPECT_EQ(curves[0].g, curves[1].g);
}

TEST(LammpsIO, DumpChangingAtomsAndColumnOrder)
{
  const auto frames = read_dump(fx("dump_changing.lammpstrj"));
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].rows.size(), 3u);
  EXPECT_EQ(frames[1].rows.size(), 2u);
  EXPECT_EQ(frames[1].timestep, 100);
  // atom 3's velocity by id, whatever the row and column order
  for (const auto &fr : frames) {
    const auto idx = fr.index_by_id("dump");
    const double vx = fr.rows[idx.at(3)][fr.column("vx", "dump")];
    EXPECT_DOUBLE_EQ(vx, fr.timestep == 0 ? 1.5 : 1.4);
  }
  EXPECT_EQ(frames[1].index_by_id("dump").count(2), 0u);    // atom 2 left
  EXPECT_DOUBLE_EQ(frames[0].box[0][0], -1.0);
}

TEST(LammpsIO, GzipDumpReadsTheSame)
{
  std::ifstream in(fx("dump_changing.lammpstrj"));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string gz = ::testing::TempDir() + "dump_changing.lammpstrj.gz";
  gzFile f = gzopen(gz.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  gzwrite(f, ss.str().data(), static_cast<unsigned>(ss.str().size()));
  gzclose(f);
  const auto a = read_dump(fx("dump_changing.lammpstrj"));
  const auto b = read_dump(gz);
  std::remove(gz.c_str());
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); k++) EXPECT_EQ(a[k].rows, b[k].rows);
}

TEST(LammpsIO, TruncatedAndMalformedDumps)
{
  auto msg = error_of([] { read_dump(fx("dump_truncated.lammpstrj")); });
  EXPECT_NE(msg.find("dump_truncated.lammpstrj: truncated: frame at step 100 announces 2 rows"), std::string::npos)
      << msg;
  msg = error_of([] { read_dump(fx("decel.txt")); });
  EXPECT_NE(msg.find("decel.txt:1: expected 'ITEM: TIMESTEP'"), std::string::npos) << msg;
  msg = error_of([] { read_dump(fx("does_not_exist.dump")); });
  EXPECT_NE(msg.find("does_not_exist.dump: cannot open"), std::string::npos) << msg;
  // a row with fewer values than the ATOMS line names columns: the file and line named
  msg = error_of([] { read_dump(fx("dump_short_row.lammpstrj")); });
  EXPECT_NE(msg.find("dump_short_row.lammpstrj:11: 4 values, expected 5"), std::string::npos) << msg;
}

TEST(LammpsIO, DumpLocalEntries)
{
  const auto frames = read_dump(fx("broken_local.dump"));
  ASSERT_EQ(frames.size(), 1u);
  const int mode = frames[0].column("mode", "d");
  int tension = 0;
  for (const auto &r : frames[0].rows) tension += r[mode] == 1.0;
  EXPECT_EQ(tension, 2);
}

// dem-vdepth's library on a hand-made history (depth 0, 0.1, 0.3, 0.35, then a
// rebound to 0.34 and a second advance to 0.36; velocity 200, 180, 140, 100, -10, 5)
TEST(VelocityAtDepth, InterpolatesAtTheFirstArrival)
{
  const DepthHistory h = read_depth_history(fx("vdepth_decel.txt"));
  ASSERT_EQ(h.depth.size(), 6u);
  EXPECT_DOUBLE_EQ(h.max_depth(), 0.36);
  EXPECT_DOUBLE_EQ(velocity_at_depth(h, 0.0), 200.0);          // already there at the first line
  EXPECT_NEAR(velocity_at_depth(h, 0.2), 160.0, 1e-12);        // half-way from 0.1 (180) to 0.3 (140)
  EXPECT_NEAR(velocity_at_depth(h, 0.35), 100.0, 1e-12);       // a sample exactly at the depth
  EXPECT_NEAR(velocity_at_depth(h, 0.345), 104.0, 1e-12);      // first arrival 0.3 -> 0.35, not the rebound's -6.25
  EXPECT_NEAR(velocity_at_depth(h, 0.355), 1.25, 1e-12);       // reached only after the rebound: 0.34 -> 0.36
  EXPECT_TRUE(std::isnan(velocity_at_depth(h, 0.5)));          // never reached
}

TEST(VelocityAtDepth, TableAndErrors)
{
  const DepthHistory h = read_depth_history(fx("vdepth_decel.txt"));
  EXPECT_EQ(vdepth_csv({"a,b", "plain"}, {h, h}, {0.2, 0.5}),
            "run,dop_m,v_at_0.2,v_at_0.5\n\"a,b\",0.36,160.00,\nplain,0.36,160.00,\n");
  EXPECT_NE(error_of([&] { vdepth_csv({"a"}, {h, h}, {0.2}); }).find("1 names for 2 runs"), std::string::npos);
  EXPECT_NE(error_of([] { read_depth_history(fx("vdepth_decel.txt"), "f_tip"); }).find("f_tip"), std::string::npos);
  const std::string bad = error_of([] { read_depth_history(fx("vdepth_bad.txt")); });
  EXPECT_NE(bad.find("vdepth_bad.txt:4"), std::string::npos) << bad;
  EXPECT_NE(bad.find("'0.1x'"), std::string::npos) << bad;
}

TEST(Resistance, WorkEnergyOverAWindow)
{
  DepthHistory h;
  h.depth = {0.0, 0.1, 0.2};
  h.velocity = {300.0, 200.0, 100.0};
  // sigma = m (v1^2 - v2^2) / (2 A dz) = 1 (90000 - 40000) / (2 1 0.1) = 250000 Pa;
  // rho vbar^2 = 2 (90000 + 40000) / 2 = 130000 Pa
  const ResistancePoint p = mean_resistance(h, 0.0, 0.1, 1.0, 1.0, 2.0);
  EXPECT_DOUBLE_EQ(p.v_from, 300.0);
  EXPECT_DOUBLE_EQ(p.v_to, 200.0);
  EXPECT_NEAR(p.stress, 250000.0, 1e-6);
  EXPECT_NEAR(p.dyn_pressure, 130000.0, 1e-6);
  // [0.05, 0.15]: 250 -> 150 m/s by interpolation: 0.5 (62500 - 22500) / (2 0.1) = 100000 Pa
  EXPECT_NEAR(mean_resistance(h, 0.05, 0.15, 0.5, 1.0, 1.0).stress, 100000.0, 1e-6);
  EXPECT_TRUE(std::isnan(mean_resistance(h, 0.1, 0.3, 1.0, 1.0, 1.0).stress));    // 0.3 never reached
}

TEST(Resistance, PonceletLeastSquares)
{
  // by hand: mean x 2.5, mean y 10.25, Sxx 5, Sxy 10.5: N 2.1, R 5.0;
  // residuals -0.1, 0.3, -0.3, 0.1: SSR 0.2, rms sqrt(0.2 / 2)
  const PonceletFit f = fit_poncelet({1, 2, 3, 4}, {7, 9.5, 11, 13.5});
  EXPECT_EQ(f.n, 4);
  EXPECT_NEAR(f.nose_factor, 2.1, 1e-12);
  EXPECT_NEAR(f.strength, 5.0, 1e-12);
  EXPECT_NEAR(f.rms, std::sqrt(0.1), 1e-12);
  const PonceletFit two = fit_poncelet({1, 3}, {4, 8});    // exact through two points: no rms
  EXPECT_NEAR(two.nose_factor, 2.0, 1e-12);
  EXPECT_NEAR(two.strength, 2.0, 1e-12);
  EXPECT_TRUE(std::isnan(two.rms));
  EXPECT_TRUE(std::isnan(fit_poncelet({2, 2}, {4, 5}).nose_factor));    // one dynamic pressure
  EXPECT_TRUE(std::isnan(fit_poncelet({2}, {4}).strength));
  EXPECT_EQ(fit_poncelet({}, {}).n, 0);
}

TEST(Resistance, TableAndErrors)
{
  DepthHistory fast, slow;
  fast.depth = {0.0, 0.1, 0.2};
  fast.velocity = {300.0, 200.0, 100.0};
  slow.depth = {0.0, 0.1, 0.15};
  slow.velocity = {200.0, 100.0, 0.0};
  // caliber 2/sqrt(pi): A = 1 m^2. Window 0-0.1: fast 0.25 MPa at 0.13, slow
  // m (40000 - 10000) / 0.2 = 0.15 MPa at 0.05: N = 0.1 / 0.08 = 1.25,
  // R = 0.25 - 1.25 0.13 = 0.0875 MPa. Window 0.1-0.2: slow never gets there.
  const std::string csv = resistance_csv({"fast", "slow"}, {fast, slow}, {0.0, 0.1, 0.2}, 1.0,
                                         2.0 / std::sqrt(M_PI), 2.0);
  EXPECT_EQ(csv,
            "from_m,to_m,run,v_from_m_s,v_to_m_s,rho_v2_MPa,sigma_MPa,sigma_over_rho_v2,fit_runs,fit_R_MPa,"
            "fit_N,fit_rms_MPa\n"
            "0,0.1,fast,300.00,200.00,0.13,0.25,1.923,2,0.0875,1.25,\n"
            "0,0.1,slow,200.00,100.00,0.05,0.15,3,2,0.0875,1.25,\n"
            "0.1,0.2,fast,200.00,100.00,0.05,0.15,3,1,,,\n"
            "0.1,0.2,slow,100.00,,,,,1,,,\n");
  const DepthHistory &h = fast;
  EXPECT_NE(error_of([&] { resistance_csv({"a"}, {h}, {0.1, 0.1}, 1, 1, 1); }).find("must increase"),
            std::string::npos);
  EXPECT_NE(error_of([&] { resistance_csv({"a"}, {h}, {0.1}, 1, 1, 1); }).find("at least two"), std::string::npos);
  EXPECT_NE(error_of([&] { resistance_csv({"a"}, {h}, {0, 0.1}, -2, 1, 1); }).find("--mass -2 kg"),
            std::string::npos);
  EXPECT_NE(error_of([&] { resistance_csv({"a"}, {h}, {0, 0.1}, 1, 0, 1); }).find("--caliber 0 m"),
            std::string::npos);
  EXPECT_NE(error_of([&] { resistance_csv({"a"}, {h}, {0, 0.1}, 1, 1, NAN); }).find("--density nan"),
            std::string::npos);
}

TEST(VelocityAtDepth, DepthList)
{
  EXPECT_EQ(parse_depths("0,0.2,1e-1"), (std::vector<double>{0.0, 0.2, 0.1}));
  EXPECT_EQ(parse_depths("0.1, 0.2 "), (std::vector<double>{0.1, 0.2}));    // blanks trimmed as in read_csv
  EXPECT_NE(error_of([] { parse_depths("0.1,-1"); }).find("depth -1 m is negative"), std::string::npos);
  EXPECT_NE(error_of([] { parse_depths("0.1,0.2x"); }).find("'0.2x' is not a number"), std::string::npos);
  EXPECT_NE(error_of([] { parse_depths("0.1,,0.2"); }).find("'' is not a number"), std::string::npos);
  EXPECT_NE(error_of([] { parse_depths(""); }).find("is not a number"), std::string::npos);
  EXPECT_NE(error_of([] { parse_depths("nan"); }).find("'nan' is not a number"), std::string::npos);
}

// dem-damage's library on a hand-made dump local (tests/fixtures/damage_broken.dump):
// two frames, ten bonds at 0.01, 0.02, ..., 0.10 m from the axis (0.3, 0.3) at
// z 0.9-1.0 and one ejected at r 0.5 m, z 1.6
TEST(Damage, RadiiOverFramesAndTheTopFace)
{
  const auto frames = read_dump(fx("damage_broken.dump"));
  ASSERT_EQ(frames.size(), 2u);
  const auto r = broken_bond_radii(frames, "d", 0.3, 0.3, 1.5);
  ASSERT_EQ(r.size(), 10u);
  for (size_t k = 0; k < r.size(); k++) EXPECT_NEAR(r[k], 0.01 * (k + 1), 1e-12) << k;
  const auto all = broken_bond_radii(frames, "d", 0.3, 0.3);
  ASSERT_EQ(all.size(), 11u);
  EXPECT_NEAR(all.back(), 0.5, 1e-12);
  // quantile r[ceil(q n) - 1]: n = 10: q 0.5 -> r[4], 0.9 -> r[8], 0.95 and 0.99 -> r[9]
  EXPECT_NEAR(radius_quantile(r, 0.5), 0.05, 1e-12);
  EXPECT_NEAR(radius_quantile(r, 0.9), 0.09, 1e-12);
  EXPECT_NEAR(radius_quantile(r, 0.95), 0.10, 1e-12);
  EXPECT_NEAR(radius_quantile(r, 1.0), 0.10, 1e-12);
  EXPECT_NEAR(radius_quantile(r, 0.01), 0.01, 1e-12);    // ceil(0.1) - 1 = 0
  EXPECT_EQ(count_between(r, 0.0, 0.045), 4);
  EXPECT_EQ(count_between(r, 0.045, 0.2), 6);
  EXPECT_EQ(count_between(all, 0.2, 0.6), 1);
  EXPECT_EQ(count_between(r, 0.2, 0.6), 0);
}

TEST(Damage, TableAndErrors)
{
  const auto frames = read_dump(fx("damage_broken.dump"));
  const auto r = broken_bond_radii(frames, "d", 0.3, 0.3, 1.5);
  EXPECT_EQ(damage_csv({"a,b"}, {r}, {0.0, 0.045, 0.2}),
            "file,broken,r50_m,r90_m,r95_m,r99_m,n_0-0.045,n_0.045-0.2\n\"a,b\",10,0.0500,0.0900,0.1000,0.1000,4,6\n");
  EXPECT_NE(error_of([&] { damage_csv({"a", "b"}, {r}, {0, 1}); }).find("2 names for 1 runs"), std::string::npos);
  EXPECT_NE(error_of([&] { damage_csv({"empty.dump"}, {{}}, {0, 1}); }).find("empty.dump: no broken bond"),
            std::string::npos);
  EXPECT_NE(error_of([&] { radius_quantile(r, 0.0); }).find("fraction 0 not in (0, 1]"), std::string::npos);
  EXPECT_NE(error_of([&] { radius_quantile({}, 0.5); }).find("no radii"), std::string::npos);
  EXPECT_NE(error_of([&] { broken_bond_radii(frames, "d.dump", 0.3, 0.3, 0.5); })
                .find("d.dump: no broken bond at or below --ztop 0.5 m"),
            std::string::npos);
  EXPECT_EQ(file_labels({}, {"f1", "f2"}), (std::vector<std::string>{"f1", "f2"}));
  EXPECT_EQ(file_labels({"a", "b"}, {"f1", "f2"}), (std::vector<std::string>{"a", "b"}));
  EXPECT_NE(error_of([] { file_labels({"a"}, {"f1", "f2"}); }).find("--name given 1 times for 2 files"),
            std::string::npos);
  DumpFrame noz;
  noz.columns = {"time", "x", "y"};
  noz.rows = {{1, 0, 0}};
  EXPECT_NE(error_of([&] { broken_bond_radii({noz}, "f.dump", 0, 0); }).find("f.dump: no column 'z' (have: time x y)"),
            std::string::npos);
  double ax = 0, ay = 0;
  parse_axis("0.45, 0.6", ax, ay);
  EXPECT_DOUBLE_EQ(ax, 0.45);
  EXPECT_DOUBLE_EQ(ay, 0.6);
  for (const char *bad : {"0.3", "0.3,0.3,1", "a,0", "0,inf", ""})
    EXPECT_NE(error_of([&] { parse_axis(bad, ax, ay); }).find("give X,Y"), std::string::npos) << bad;
  EXPECT_EQ(parse_bins("0,0.1,0.25"), (std::vector<double>{0.0, 0.1, 0.25}));
  EXPECT_NE(error_of([] { parse_bins("0.2,0.1"); }).find("need at least two increasing radii >= 0"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_bins("0.2"); }).find("at least two"), std::string::npos);
  EXPECT_NE(error_of([] { parse_bins("-0.1,0.2"); }).find(">= 0"), std::string::npos);
  EXPECT_NE(error_of([] { parse_bins("0,0.1x"); }).find("'0.1x' is not a number"), std::string::npos);
}

TEST(MovingAverage, CentredBoxByHand)
{
  // samples every 1 ms (the last one 2.5 ms after its neighbour); window 2.2 ms:
  // each sample averages those within 1.1 ms of it
  const std::vector<double> t = {0, 1e-3, 2e-3, 3e-3, 5.5e-3}, y = {0, 6, 3, 9, 100};
  const auto a = moving_average(t, y, 2.2e-3);
  ASSERT_EQ(a.size(), 5u);
  EXPECT_DOUBLE_EQ(a[0], 3.0);            // (0 + 6) / 2: the window shrinks at the start
  EXPECT_DOUBLE_EQ(a[1], 3.0);            // (0 + 6 + 3) / 3
  EXPECT_DOUBLE_EQ(a[2], 6.0);            // (6 + 3 + 9) / 3
  EXPECT_DOUBLE_EQ(a[3], 6.0);            // (3 + 9) / 2: 5.5 ms is 2.5 ms away
  EXPECT_DOUBLE_EQ(a[4], 100.0);          // alone in its window
  EXPECT_EQ(moving_average(t, y, 0.0), y);    // window 0: unchanged
  // a window wider than the series is its mean everywhere
  for (double v : moving_average(t, y, 1.0)) EXPECT_DOUBLE_EQ(v, 118.0 / 5);
  // a constant stays constant, a straight line stays straight inside the series
  std::vector<double> tl(200), yl(200);
  for (int k = 0; k < 200; k++) tl[k] = 1e-5 * k, yl[k] = 3.0 + 2e4 * tl[k];
  const auto al = moving_average(tl, yl, 1.01e-4);    // 11 samples a window
  for (int k = 5; k < 195; k++) EXPECT_NEAR(al[k], yl[k], 1e-9) << k;
  EXPECT_NEAR(al[0], 3.0 + 2e4 * 2.5e-5, 1e-9);    // samples 0-5 at the start: the line at 2.5e-5 s
}
