// The resistance fit's library (tools/lib/resistance.h) on hand-made run
// folders (tests/fixtures/resistance, written by its make_fixtures.py from a
// known law: sigma = R + N rho v^2 with R = 100 MPa, N = 0.3, rho = 2400
// kg/m^3, calibre 0.1 m, mass 10 kg, driven at 100 / 200 / 300 m/s; free250
// a free-flight shot that slows down): the law recovered window by window and
// pooled, the windows' bounds and defaults, the rows a window takes, the CSV,
// the RESULT line, the plot, and every refusal by its message.
#include "input_error.h"
#include "resistance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace runwaydem::post;
namespace fs = std::filesystem;

namespace {

const double R = 100e6, N = 0.3, RHO = 2400.0, CAL = 0.1, MASS = 10.0;

std::string fx(const std::string &name)
{
  return std::string(FIXTURES) + "/resistance/" + name;
}

std::vector<DrivenRun> driven(std::initializer_list<const char *> names)
{
  std::vector<DrivenRun> out;
  for (const char *n : names) out.push_back(read_driven_run(fx(n)));
  return out;
}

ResistanceOptions density(double rho)
{
  ResistanceOptions o;
  o.density = rho;
  return o;
}

// a scratch copy of a fixture run folder, without some of its files
std::string scratch_copy(const std::string &run, const std::string &tag, std::initializer_list<const char *> drop = {})
{
  const fs::path dir = fs::path(testing::TempDir()) / ("resistance_" + tag);
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char *f : {"deceleration.txt", "log.lammps", "section.txt"}) fs::copy_file(fx(run) + "/" + f, dir / f);
  for (const char *f : drop) fs::remove(dir / f);
  return dir.string();
}

void write_file(const std::string &path, const std::string &text)
{
  std::ofstream(path) << text;
}

// a run in memory: rows at depths 0, 0.002, ... up to `deepest`, sigma(depth) [Pa]
template <class F> DrivenRun synthetic(const std::string &name, double v, double deepest, F sigma)
{
  DrivenRun r;
  r.name = name;
  r.velocity = v;
  r.mass = MASS;
  r.caliber = CAL;
  const double area = M_PI * CAL * CAL / 4.0;
  for (int k = 0; 0.002 * k <= deepest + 1e-12; k++) {
    const double x = std::round(0.002 * k * 1e6) / 1e6;    // as a file holds it: 0.3, not 0.30000000000000004
    r.depth.push_back(x);
    r.speed.push_back(v);
    r.decel_g.push_back(sigma(x) * area / (MASS * standard_gravity));
  }
  return r;
}

}    // namespace

TEST(Resistance, ReadsARunFolder)
{
  const DrivenRun r = read_driven_run(fx("v200") + "/");
  EXPECT_EQ(r.name, fx("v200"));
  EXPECT_EQ(r.target, "concrete");
  EXPECT_DOUBLE_EQ(r.velocity, 200.0);
  EXPECT_DOUBLE_EQ(r.mass, 10.0);
  EXPECT_DOUBLE_EQ(r.caliber, 0.1);
  ASSERT_EQ(r.depth.size(), 306u);
  EXPECT_DOUBLE_EQ(r.depth.front(), -0.01);
  EXPECT_DOUBLE_EQ(r.max_depth(), 0.6);
  // the options override the files
  const DrivenRun o = read_driven_run(fx("v200"), 0.2, 13.0);
  EXPECT_DOUBLE_EQ(o.caliber, 0.2);
  EXPECT_DOUBLE_EQ(o.mass, 13.0);
}

// the history's columns by the decks' names (fix projectile ... variables shot)
// as by the fix's numbers the fixtures carry: the same run either way
TEST(Resistance, ReadsBothColumnNamings)
{
  const std::string named = scratch_copy("v200", "named");
  std::ifstream in(fx("v200") + "/deceleration.txt");
  std::ostringstream text;
  std::string line;
  while (std::getline(in, line)) {
    if (line == "# TimeStep f_shot[1] f_shot[5] f_shot[6] f_shot[8]")
      line = "# TimeStep v_shot_time v_shot_tip_depth v_shot_velocity v_shot_decel_g";
    text << line << "\n";
  }
  ASSERT_NE(text.str().find("v_shot_decel_g"), std::string::npos);
  write_file(named + "/deceleration.txt", text.str());
  const DrivenRun a = read_driven_run(fx("v200")), b = read_driven_run(named);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_EQ(a.speed, b.speed);
  EXPECT_EQ(a.decel_g, b.decel_g);
  ASSERT_EQ(b.depth.size(), 306u);
}

// sigma = decel_G g m / A: the law back from the G column, at every window
TEST(Resistance, RecoversTheLaw)
{
  const ResistanceFit f = fit_resistance(driven({"v100", "v200", "v300"}), density(RHO));
  ASSERT_EQ(f.windows.size(), 3u);
  for (const auto &w : f.windows) {
    EXPECT_NEAR(w.fit.strength / R, 1.0, 1e-6) << w.window.from;
    EXPECT_NEAR(w.fit.nose_factor / N, 1.0, 1e-6) << w.window.from;
    EXPECT_EQ(w.fit.n, 3);
    ASSERT_EQ(w.sigma.size(), 3u);
    EXPECT_NEAR(w.sigma[0] / (R + N * RHO * 100.0 * 100.0), 1.0, 1e-9);    // 107.2 MPa
    EXPECT_NEAR(w.sigma[2] / (R + N * RHO * 300.0 * 300.0), 1.0, 1e-9);    // 164.8 MPa
  }
  EXPECT_EQ(f.pooled.n, 9);
  EXPECT_NEAR(f.pooled.strength / R, 1.0, 1e-6);
  EXPECT_NEAR(f.pooled.nose_factor / N, 1.0, 1e-6);
  EXPECT_LT(f.pooled.rms, 1e-6 * R);
  EXPECT_NEAR(f.rho_v2[1], RHO * 200.0 * 200.0, 1e-6);
  // the density enters N only: half of it, twice the nose factor, the same strength
  const ResistanceFit h = fit_resistance(driven({"v100", "v200", "v300"}), density(RHO / 2));
  EXPECT_NEAR(h.pooled.strength / R, 1.0, 1e-6);
  EXPECT_NEAR(h.pooled.nose_factor / (2 * N), 1.0, 1e-6);
  // two runs: an exact fit, no rms per window; the pooled one has 6 points
  const ResistanceFit two = fit_resistance(driven({"v300", "v100"}), density(RHO));
  EXPECT_NEAR(two.windows[0].fit.strength / R, 1.0, 1e-6);
  EXPECT_TRUE(std::isnan(two.windows[0].fit.rms));
  EXPECT_EQ(two.pooled.n, 6);
  EXPECT_FALSE(std::isnan(two.pooled.rms));
}

// the defaults: from two calibres (0.2), to the shallowest deepest depth
// less a calibre (0.6 - 0.1), windows of a calibre
TEST(Resistance, DefaultWindows)
{
  const ResistanceFit f = fit_resistance(driven({"v100", "v200", "v300"}), density(RHO));
  EXPECT_TRUE(f.from_default && f.to_default && f.window_default);
  EXPECT_DOUBLE_EQ(f.from, 0.2);
  EXPECT_DOUBLE_EQ(f.to, 0.5);
  EXPECT_DOUBLE_EQ(f.window, 0.1);
  const double bounds[][2] = {{0.2, 0.3}, {0.3, 0.4}, {0.4, 0.5}};
  for (int w = 0; w < 3; w++) {
    EXPECT_EQ(f.windows[w].window.from, bounds[w][0]);    // exactly: 0.2 + 0.1 is 0.3
    EXPECT_EQ(f.windows[w].window.to, bounds[w][1]);
  }
  // a calibre given: the defaults follow it (0.04 -> from 0.08, windows of 0.04, to 0.56)
  std::vector<DrivenRun> runs;
  for (const char *n : {"v100", "v200"}) runs.push_back(read_driven_run(fx(n), 0.04));
  const ResistanceFit c = fit_resistance(runs, density(RHO));
  EXPECT_DOUBLE_EQ(c.from, 0.08);
  EXPECT_DOUBLE_EQ(c.window, 0.04);
  EXPECT_DOUBLE_EQ(c.to, 0.56);
  EXPECT_EQ(c.windows.size(), 12u);
  // the stress scales as 1 / c^2 with the calibre's area, (0.1 / 0.04)^2, past
  // the fixture's nose entry (the law ramps in over the first 0.1 m: [0.08, 0.12) is below it)
  EXPECT_EQ(c.windows[1].window.from, 0.12);
  EXPECT_NEAR(c.windows[1].fit.strength / (R * 6.25), 1.0, 1e-6);
  EXPECT_NEAR(c.windows[1].fit.nose_factor / (N * 6.25), 1.0, 1e-6);
  EXPECT_LT(c.windows[0].fit.strength, 0.99 * R * 6.25);
}

TEST(Resistance, WindowBounds)
{
  auto w = depth_windows(0.2, 0.55, 0.1);    // the last one half a window: kept
  ASSERT_EQ(w.size(), 4u);
  EXPECT_EQ(w[3].from, 0.5);
  EXPECT_EQ(w[3].to, 0.55);
  w = depth_windows(0.2, 0.54, 0.1);    // 0.04 left: dropped
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[2].to, 0.5);
  w = depth_windows(0.2, 0.25, 0.1);    // one short window
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].to, 0.25);
  w = depth_windows(0.1, 0.7, 0.2);    // 0.1 + 3 * 0.2 is 0.7000000000000001
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[1].from, 0.3);
  EXPECT_EQ(w[2].to, 0.7);
  EXPECT_EQ(error_of([] { depth_windows(0.2, 0.24, 0.1); }),
            "the stretch from 0.2 to 0.24 m (0.04 m) is shorter than half a --window (0.1 m)");
  // a dropped rest: the fitted stretch ends at the last window, the summary says so
  ResistanceOptions o = density(RHO);
  o.to = 0.54;
  const ResistanceFit f = fit_resistance(driven({"v100", "v200"}), o);
  EXPECT_DOUBLE_EQ(f.to, 0.5);
  EXPECT_DOUBLE_EQ(f.to_asked, 0.54);
  EXPECT_NE(resistance_summary(f).find("(the last 0.04 m to 0.54, under half a window, dropped)"), std::string::npos);
}

// a window takes the rows with from <= depth < to: with sigma = 100 + 1000 x
// MPa, [0.2, 0.3) holds 0.200 ... 0.298, mean depth 0.249: 349 MPa; the
// row at 0.3 belongs to the next window (mean 0.349: 449 MPa)
TEST(Resistance, RowsOfAWindow)
{
  const auto law = [](double v) {
    return [v](double x) { return 100e6 + 1000e6 * x + 0.3 * RHO * v * v; };
  };
  const DrivenRun a = synthetic("a", 100, 0.6, law(100)), b = synthetic("b", 300, 0.6, law(300));
  EXPECT_NEAR(mean_axial_stress(a, 0.2, 0.3), 349e6 + 0.3 * RHO * 1e4, 1e-3);
  EXPECT_NEAR(mean_axial_stress(a, 0.3, 0.4), 449e6 + 0.3 * RHO * 1e4, 1e-3);
  EXPECT_TRUE(std::isnan(mean_axial_stress(a, 0.61, 0.7)));
  ResistanceOptions o = density(RHO);
  o.from = 0.2;
  o.to = 0.4;
  const ResistanceFit f = fit_resistance({a, b}, o);
  ASSERT_EQ(f.windows.size(), 2u);
  EXPECT_NEAR(f.windows[0].fit.strength, 349e6, 1.0);
  EXPECT_NEAR(f.windows[1].fit.strength, 449e6, 1.0);
  EXPECT_NEAR(f.windows[1].fit.nose_factor, 0.3, 1e-9);
  EXPECT_NEAR(f.pooled.strength, 399e6, 1.0);
}

TEST(Resistance, CsvAndResult)
{
  const ResistanceFit f = fit_resistance(driven({"v100", "v200", "v300"}), density(RHO));
  const std::string csv = resistance_fit_csv(f);
  std::istringstream in(csv);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 1u + 9u + 3u);
  EXPECT_EQ(lines[0], "from_m,to_m,run,velocity_m_s,rho_v2_MPa,sigma_MPa,fit_R_MPa,fit_N,fit_rms_MPa");
  EXPECT_EQ(lines[1].rfind("0.2,0.3," + fx("v100") + ",100,24,107.2,100,0.3,", 0), 0u) << lines[1];
  EXPECT_EQ(lines[9].rfind("0.4,0.5," + fx("v300") + ",300,216,164.8,100,0.3,", 0), 0u) << lines[9];
  EXPECT_EQ(lines[11].rfind("all,all," + fx("v200") + ",200,96,128.8,100,0.3,", 0), 0u) << lines[11];
  const std::string result = resistance_result_line(f);
  EXPECT_EQ(result.rfind("RESULT resistance R_MPa=100 N=0.3 rms_MPa=", 0), 0u) << result;
  EXPECT_NE(result.find(" velocities=100,200,300 windows=3 from_m=0.2 to_m=0.5\n"), std::string::npos) << result;
  const std::string summary = resistance_summary(f);
  EXPECT_NE(summary.find("3 runs at 100 / 200 / 300 m/s, rho 2400 kg/m^3, calibre 0.1 m; 3 window(s) of 0.1 m "
                         "from 0.2 to 0.5 m\n"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("107.2 / 128.8 / 164.8\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find(result), std::string::npos);
  // a run name with a comma is quoted
  std::vector<DrivenRun> runs = driven({"v100", "v200"});
  runs[0].name = "a,b";
  EXPECT_NE(resistance_fit_csv(fit_resistance(runs, density(RHO))).find("\n0.2,0.3,\"a,b\",100,"), std::string::npos);
}

TEST(Resistance, PlotScript)
{
  const ResistanceFit f = fit_resistance(driven({"v100", "v200", "v300"}), density(RHO));
  const std::string data = resistance_plot_data(f);
  EXPECT_EQ(data.rfind("# window 0.2-0.3 m: rho_v2_MPa sigma_MPa\n24 107.2\n96 128.8\n216 164.8\n\n\n", 0), 0u) << data;
  const std::string s = resistance_plot_script(f, "/tmp/x.dat");
  EXPECT_NE(s.find("pooled fit R = 100 MPa, N = 0.3 (3 windows, 3 runs)"), std::string::npos) << s;
  EXPECT_NE(s.find("'/tmp/x.dat' index 2 using 1:2 with points pt 7 ps 1.2 title '0.4-0.5 m'"), std::string::npos) << s;
  EXPECT_NE(s.find("100 + 0.3 * x with lines"), std::string::npos) << s;
  EXPECT_EQ(s.find("index 3"), std::string::npos);
}

// a free-flight shot given by mistake: its velocity falls from 216.67 m/s at
// 0.2 m to 167 m/s at 0.498 m (250 - 100 x / 0.6)
TEST(Resistance, NotDrivenRefused)
{
  const std::string e = error_of([] { fit_resistance(driven({"v100", "v200", "free250"}), density(RHO)); });
  EXPECT_EQ(e, fx("free250") + ": the axial velocity ranges from 167.00 to 216.67 m/s over the fitted stretch "
                               "0.2-0.5 m, more than 1% of its striking velocity 250 m/s: not a driven run "
                               "(fix projectile ... drive yes)");
  // the driven fixtures' 0.05% ripple passes; a history that is not the RESULT line's velocity does not
  const DrivenRun r = synthetic("mislabelled", 300, 0.6, [](double) { return 1e8; });
  DrivenRun wrong = r;
  wrong.speed.assign(wrong.speed.size(), 200.0);
  EXPECT_EQ(error_of([&] { check_driven(r, 0.2, 0.5); }), "");
  EXPECT_EQ(error_of([&] { check_driven(wrong, 0.2, 0.5); }),
            "mislabelled: the axial velocity over the fitted stretch 0.2-0.5 m is 200.00 m/s, its log's RESULT "
            "striking_velocity_m_s=300");
}

TEST(Resistance, RefusalsNamed)
{
  const auto fit = [](std::vector<DrivenRun> runs, ResistanceOptions o) {
    return error_of([&] { fit_resistance(runs, o); });
  };
  const auto three = driven({"v100", "v200", "v300"});
  EXPECT_EQ(fit(driven({"v100", "v100"}), density(RHO)),
            "need runs at two different velocities at least: the 2 run(s) given are all at 100 m/s");
  EXPECT_EQ(fit(three, density(0)), "--density 0 kg/m^3 must be positive");
  EXPECT_EQ(fit(three, density(-5)), "--density -5 kg/m^3 must be positive");
  ResistanceOptions o = density(RHO);
  o.window = -0.1;
  EXPECT_EQ(fit(three, o), "--window -0.1 m must be positive");
  o = density(RHO);
  o.from = 0;
  EXPECT_EQ(fit(three, o), "--from 0 m must be positive");
  o = density(RHO);
  o.to = -1;
  EXPECT_EQ(fit(three, o), "--to -1 m must be positive");
  o = density(RHO);
  o.from = 0.5;
  o.to = 0.3;
  EXPECT_EQ(fit(three, o), "--from 0.5 m must be less than --to 0.3 m");
  o = density(RHO);
  o.from = 0.55;    // above the default --to
  EXPECT_EQ(fit(three, o), "--from 0.55 m is not above the default --to 0.5 m (the shallowest run's deepest tip "
                           "depth, 0.6 m in " + fx("v100") + ", less one calibre)");
  o = density(RHO);
  o.to = 0.7;
  EXPECT_EQ(fit(three, o), "run " + fx("v100") + " never reaches depth 0.7 m (its deepest tip depth is 0.6 m)");
  o = density(RHO);
  o.window = 0.001;    // narrower than the rows' 0.002 m
  EXPECT_EQ(fit(three, o), "run " + fx("v100") + " has no history row with its tip depth in [0.201, 0.202) m "
                           "(widen --window)");
  // one projectile, one target
  auto mixed = three;
  mixed[1].caliber = 0.0762;
  EXPECT_EQ(fit(mixed, density(RHO)), "the runs differ in calibre: " + fx("v100") + " 0.1 m, " + fx("v200") +
                                          " 0.0762 m (one projectile; --caliber sets one for all)");
  mixed = three;
  mixed[2].target = "sand";
  EXPECT_EQ(fit(mixed, density(RHO)),
            "the runs differ in target: " + fx("v100") + " target=concrete, " + fx("v300") + " target=sand");
  EXPECT_EQ(fit({}, density(RHO)), "no run folder given");
  EXPECT_EQ(fit({DrivenRun{}, three[0]}, density(RHO)), ": no history rows");
  // a value given is checked, NaN included (it is no default)
  o = density(RHO);
  o.from = std::nan("");
  EXPECT_EQ(error_of([&] { check_options(o); }), "--from nan m must be positive");
  o = density(std::nan(""));
  EXPECT_EQ(error_of([&] { check_options(o); }), "--density nan kg/m^3 must be positive");
  EXPECT_EQ(error_of([] { read_driven_run(fx("v100"), -0.1); }), "--caliber -0.1 m must be positive");
  EXPECT_EQ(error_of([] { read_driven_run(fx("v100"), std::nullopt, 0.0); }), "--mass 0 kg must be positive");
}

// resistance.in's log: the validation deck's RESULT line (mass_kg), then
// its own 'RESULT resistance_run' (no mass_kg): each key from the last line with it
TEST(Resistance, TwoResultLines)
{
  const std::string two = scratch_copy("v100", "two_results");
  write_file(two + "/log.lammps",
             "RESULT validation target=concrete mass_kg=13 striking_velocity_m_s=150 dop_m=0.6\n"
             "RESULT resistance_run target=concrete striking_velocity_m_s=100 tip_depth_m=0.6 "
             "velocity_end_m_s=100 natoms=36000\n");
  const DrivenRun r = read_driven_run(two);
  EXPECT_DOUBLE_EQ(r.mass, 13.0);
  EXPECT_DOUBLE_EQ(r.velocity, 100.0);
  EXPECT_EQ(r.target, "concrete");
}

TEST(Resistance, BadFoldersNamed)
{
  EXPECT_EQ(error_of([] { read_driven_run(fx("no_such")); }), fx("no_such") + ": no such run folder");
  const std::string nohist = scratch_copy("v100", "nohist", {"deceleration.txt"});
  EXPECT_EQ(error_of([&] { read_driven_run(nohist); }), nohist + ": no deceleration.txt");
  const std::string nolog = scratch_copy("v100", "nolog", {"log.lammps"});
  EXPECT_EQ(error_of([&] { read_driven_run(nolog); }), nolog + ": no log.lammps");
  const std::string nosec = scratch_copy("v100", "nosec", {"section.txt"});
  EXPECT_EQ(error_of([&] { read_driven_run(nosec); }), nosec + ": no section.txt (give --caliber)");
  EXPECT_DOUBLE_EQ(read_driven_run(nosec, 0.1).caliber, 0.1);
  const std::string nocal = scratch_copy("v100", "nocal");
  write_file(nocal + "/section.txt", "deck resistance.in\nnose ogive 3.0\n");
  EXPECT_EQ(error_of([&] { read_driven_run(nocal); }), nocal + "/section.txt: no 'caliber' line (give --caliber)");
  write_file(nocal + "/section.txt", "caliber -0.1\n");
  EXPECT_EQ(error_of([&] { read_driven_run(nocal); }), nocal + "/section.txt: caliber '-0.1' is not a positive number");
  const std::string noresult = scratch_copy("v100", "noresult");
  write_file(noresult + "/log.lammps", "LAMMPS (4 Feb 2025)\n");
  EXPECT_EQ(error_of([&] { read_driven_run(noresult); }), noresult + "/log.lammps: no RESULT line");
  write_file(noresult + "/log.lammps", "RESULT validation target=concrete dop_m=0.6\n");
  EXPECT_EQ(error_of([&] { read_driven_run(noresult); }),
            noresult + "/log.lammps: no RESULT line with striking_velocity_m_s");
  write_file(noresult + "/log.lammps", "RESULT validation striking_velocity_m_s=fast mass_kg=10\n");
  EXPECT_EQ(error_of([&] { read_driven_run(noresult); }),
            noresult + "/log.lammps: RESULT striking_velocity_m_s=fast is not a positive number");
  write_file(noresult + "/log.lammps", "RESULT validation striking_velocity_m_s=100\n");
  EXPECT_EQ(error_of([&] { read_driven_run(noresult); }),
            noresult + "/log.lammps: no RESULT line with mass_kg (give --mass)");
  EXPECT_DOUBLE_EQ(read_driven_run(noresult, std::nullopt, 10.0).mass, 10.0);
  const std::string nocol = scratch_copy("v100", "nocol");
  write_file(nocol + "/deceleration.txt", "# fix ave/time\n# TimeStep f_shot[1] f_shot[5] f_shot[6]\n0 0 0.1 100\n");
  EXPECT_NE(error_of([&] { read_driven_run(nocol); }).find("deceleration.txt: no column 'v_shot_decel_g' or 'f_shot[8]'"),
            std::string::npos);
}

// the fit follows the data: one run's force 1% up moves R and N off the law
// (beyond the 1e-6 the tests hold them to) and leaves a residual
TEST(Resistance, APerturbedRunMovesTheFit)
{
  auto runs = driven({"v100", "v200", "v300"});
  for (double &g : runs[2].decel_g) g *= 1.01;
  const ResistanceFit f = fit_resistance(runs, density(RHO));
  EXPECT_GT(std::fabs(f.pooled.strength / R - 1.0), 1e-3);
  EXPECT_GT(std::fabs(f.pooled.nose_factor / N - 1.0), 1e-3);
  EXPECT_GT(f.pooled.rms, 1e-3 * R);
  EXPECT_GT(f.windows[0].fit.rms, 1e-3 * R);
  // the 1% on 164.8 MPa at 216 MPa: the least squares through (24, 107.2),
  // (96, 128.8), (216, 166.448) gives N = 0.309109 and R = 99.5291 MPa
  EXPECT_NEAR(f.pooled.nose_factor, 0.309109, 1e-6);
  EXPECT_NEAR(f.pooled.strength / 1e6, 99.5291, 1e-4);
}
