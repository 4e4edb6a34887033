// The section picture's library (tools/lib/section.h) on a hand-made run
// folder (tests/fixtures/section): the geometry file, the projectile's
// outline against its shape by hand, the data blocks by material with
// depths from the surface, the tip depth looked up in a history, the
// caption from a RESULT line, and the bad inputs named.
#include "input_error.h"
#include "section.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace runwaydem::post;

namespace {
std::string fx(const char *name)
{
  return std::string(FIXTURES) + "/section/" + name;
}
}    // namespace

TEST(Section, ReadsTheGeometry)
{
  const SectionInfo s = read_section_info(fx("section.txt"));
  EXPECT_EQ(s.nose, "ogive 3.0");
  EXPECT_DOUBLE_EQ(s.caliber, 0.1);
  EXPECT_DOUBLE_EQ(s.surface_z - s.interface_z, 0.3);
  EXPECT_DOUBLE_EQ(s.tip_depth, 0.4);
  EXPECT_EQ(s.step, 2000);
}

TEST(Section, BadGeometryNamed)
{
  EXPECT_EQ(error_of([] { read_section_info(fx("bad_section.txt")); }),
            fx("bad_section.txt") + ": tip_depth = 'deep' is not a number");
  EXPECT_NE(error_of([] { read_section_info(fx("section.dump")); }).find("expected 'key value'"), std::string::npos);
  // a key left out, and the levels out of order, in a scratch copy
  auto variant = [](const std::string &from, const std::string &to) {
    std::ifstream in(fx("section.txt"));
    std::stringstream all;
    all << in.rdbuf();
    std::string text = all.str();
    text.replace(text.find(from), from.size(), to);
    const std::string path = testing::TempDir() + "section_variant.txt";
    std::ofstream(path) << text;
    return path;
  };
  const std::string nocal = variant("caliber 0.1\n", "");
  EXPECT_EQ(error_of([&] { read_section_info(nocal); }), nocal + ": no 'caliber' line");
  const std::string upside = variant("bottom_z 0.0", "bottom_z 0.8");
  EXPECT_EQ(error_of([&] { read_section_info(upside); }), upside + ": expected bottom_z <= interface_z <= surface_z");
}

// tangent ogive, CRH 3, calibre 0.1: nose length sqrt(R^2 - (R - a)^2) with
// R = 0.3, a = 0.05: sqrt(0.09 - 0.0625) = 0.16583 m; the outline starts at
// the tip on the axis, is the calibre wide behind the nose, and ends at the
// rear face, length 0.5 above the tip
TEST(Section, OutlineOfAnOgive)
{
  SectionInfo s = read_section_info(fx("section.txt"));
  const auto poly = projectile_outline(s, 0.4, 60);
  ASSERT_GT(poly.size(), 100u);
  EXPECT_NEAR(poly.front()[0], 0.5, 1e-12);
  EXPECT_NEAR(poly.front()[1], 0.4, 1e-12);
  double xmin = 1, xmax = 0, dmin = 1;
  for (const auto &p : poly) {
    xmin = std::min(xmin, p[0]);
    xmax = std::max(xmax, p[0]);
    dmin = std::min(dmin, p[1]);
  }
  EXPECT_NEAR(xmax - xmin, 0.1, 1e-12);
  EXPECT_NEAR(dmin, 0.4 - 0.5, 1e-12);
  // the shoulder: full calibre at s = nose length
  const double ln = std::sqrt(0.09 - 0.0625);
  bool shoulder = false;
  for (const auto &p : poly)
    if (std::fabs(p[1] - (0.4 - ln)) < 1e-9 && std::fabs(p[0] - 0.55) < 1e-9) shoulder = true;
  EXPECT_TRUE(shoulder);
  s.nose = "ogive 0.2";
  EXPECT_NE(error_of([&] { projectile_outline(s, 0.4); }).find("section: ogive CRH 0.2 must be >= 0.5"), std::string::npos);
  s.nose = "cone sideways 3";
  EXPECT_NE(error_of([&] { projectile_outline(s, 0.4); }).find("unknown nose 'cone sideways 3'"), std::string::npos);
}

TEST(Section, DataBlocksByMaterial)
{
  const SectionInfo s = read_section_info(fx("section.txt"));
  const auto frames = read_dump(fx("section.dump"));
  const std::string data = testing::TempDir() + "section_test.dat";
  SectionPicture pic;
  write_section_data(frames.back(), s, "section.dump", data, pic);
  std::ifstream in(data);
  std::stringstream all;
  all << in.rdbuf();
  // concrete first (depth = 1 - z), then sand, as two gnuplot index blocks
  EXPECT_EQ(all.str(), "# type 1: x depth radius damage\n0.4 0.05 0.02 0.5\n0.6 0.2 0.02 0\n\n\n"
                       "# type 2: x depth radius damage\n0.45 0.5 0.02 0\n0.55 0.8 0.03 0\n\n\n");
  // the x range: the spheres at or below the surface, with their radii (sphere 1, at z 0.95, is below it)
  EXPECT_DOUBLE_EQ(pic.xmin, 0.38);
  EXPECT_DOUBLE_EQ(pic.xmax, 0.62);
  DumpFrame bare = frames.back();
  bare.columns[6] = "c_other";
  EXPECT_NE(error_of([&] { write_section_data(bare, s, "bare.dump", data, pic); }).find("v_damage"), std::string::npos);
}

TEST(Section, TipDepthFromTheHistory)
{
  Table h;
  h.header = {"TimeStep", "f_shot[1]", "f_shot[5]"};
  h.rows = {{0, 0, -0.01}, {10, 1e-6, 0.002}, {20, 2e-6, 0.004}};
  EXPECT_DOUBLE_EQ(tip_depth_at(h, 10, "h"), 0.002);
  EXPECT_DOUBLE_EQ(tip_depth_at(h, 15, "h"), 0.002);
  EXPECT_DOUBLE_EQ(tip_depth_at(h, 500, "h"), 0.004);
  EXPECT_DOUBLE_EQ(time_at(h, 15, "h"), 1e-6);
  // the decks' names (fix projectile ... variables shot), the columns found by
  // name: the same values, in another order too
  Table n = h;
  n.header = {"TimeStep", "v_shot_time", "v_shot_tip_depth"};
  EXPECT_DOUBLE_EQ(tip_depth_at(n, 15, "n"), 0.002);
  EXPECT_DOUBLE_EQ(time_at(n, 15, "n"), 1e-6);
  n.header = {"TimeStep", "v_shot_tip_depth", "v_shot_time"};
  EXPECT_DOUBLE_EQ(tip_depth_at(n, 15, "n"), 1e-6);
  EXPECT_DOUBLE_EQ(time_at(n, 15, "n"), 0.002);
  n.header = {"TimeStep", "v_shot_time", "v_other"};
  const std::string none = error_of([&] { tip_depth_at(n, 10, "n"); });
  EXPECT_NE(none.find("TimeStep, time, tip depth"), std::string::npos) << none;
  EXPECT_NE(none.find("has TimeStep v_shot_time v_other"), std::string::npos) << none;
  h.header.resize(2);
  EXPECT_NE(error_of([&] { tip_depth_at(h, 10, "h"); }).find("TimeStep, time, tip depth"), std::string::npos);
}

TEST(Section, CaptionFromTheResult)
{
  const SectionInfo s = read_section_info(fx("section.txt"));
  const SectionPicture p = caption_from({{"crater", "bulge"}, {"dop_m", "0.4"}, {"mass_kg", "13"},
                                         {"striking_velocity_m_s", "200"}, {"perforated", "0"}}, s);
  EXPECT_EQ(p.caption, "runway.in: crater bulge, DOP 0.4 m");
  EXPECT_EQ(p.subcaption, "nose ogive 3.0, calibre 0.1 m, 13 kg at 200 m/s; step 2000");
  const std::string script = section_script(s, 0.4, "d.dat", p);
  EXPECT_NE(script.find("set title \"runway.in: crater bulge, DOP 0.4 m\\n"), std::string::npos);
  EXPECT_NE(script.find("set arrow from graph 0, first 0.3 to graph 1, first 0.3"), std::string::npos);
}
