// fix projectile's keywords parsed and checked without LAMMPS
// (src/projectile_spec.h): the values kept, the body made from them, and
// each refusal's message naming the bad value.

#include "projectile_spec.h"

#include <gtest/gtest.h>

#include <sstream>

using runwaydem::ProjectileSpec;
using runwaydem::SpecError;

namespace {

std::vector<std::string> words(const std::string &line)
{
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

const std::string BASE = "nose ogive 3 caliber 0.0762 length 0.53073 tip 0 0 0.02 ";

// the message of the SpecError the line raises ("" when it raises none)
std::string refusal(const std::string &line)
{
  try {
    runwaydem::make_projectile_body(runwaydem::parse_projectile(words(line)));
  } catch (const SpecError &e) {
    return e.what();
  }
  return "";
}

}    // namespace

TEST(ProjectileSpec, KeepsEveryValue)
{
  const ProjectileSpec s = runwaydem::parse_projectile(
      words(BASE + "mass 13 dir 0 0 -2 vel 250 damp 0.1 mu 0.2 vslip 0.01 kn 1e9 surface 0 0 0.5 "
                   "plane 0.3 com stop rest 1.5 stop depth 2 gravity 0 0 -9.8 symmetry quarter drive no"));
  EXPECT_EQ(s.nose, ProjectileSpec::OGIVE);
  EXPECT_DOUBLE_EQ(s.crh, 3.0);
  EXPECT_DOUBLE_EQ(s.caliber, 0.0762);
  EXPECT_DOUBLE_EQ(s.mass, 13.0);
  EXPECT_DOUBLE_EQ(s.tip[2], 0.02);
  EXPECT_DOUBLE_EQ(s.speed, 250.0);
  EXPECT_DOUBLE_EQ(s.damp, 0.1);
  EXPECT_DOUBLE_EQ(s.mu, 0.2);
  EXPECT_DOUBLE_EQ(s.vslip, 0.01);
  EXPECT_DOUBLE_EQ(s.kn, 1e9);
  EXPECT_DOUBLE_EQ(s.surface[2], 0.5);
  EXPECT_TRUE(s.plane);
  EXPECT_EQ(s.plane_ref, ProjectileSpec::COM);
  EXPECT_TRUE(s.stop_rest && s.stop_depth && !s.stop_rebound);
  EXPECT_DOUBLE_EQ(s.stop_vmin, 1.5);
  EXPECT_DOUBLE_EQ(s.stop_depth_value, 2.0);
  EXPECT_TRUE(s.gravity);
  EXPECT_DOUBLE_EQ(s.gvec[2], -9.8);
  EXPECT_EQ(s.nsym, 4);
  EXPECT_FALSE(s.drive);
  // the body: the given mass, the axis and velocity direction normalised
  const auto body = runwaydem::make_projectile_body(s);
  EXPECT_DOUBLE_EQ(body.mass.mass, 13.0);
  EXPECT_DOUBLE_EQ(body.axis[2], -1.0);
  EXPECT_DOUBLE_EQ(body.veldir[2], -1.0);
  EXPECT_NEAR(body.shape.caliber(), 0.0762, 1e-15);
}

TEST(ProjectileSpec, DefaultsAndDerivedValues)
{
  const ProjectileSpec s = runwaydem::parse_projectile(words(BASE + "mass 2"));
  EXPECT_EQ(s.dof, 1);
  EXPECT_EQ(s.nsym, 1);
  EXPECT_DOUBLE_EQ(s.vslip, 1e-3);
  EXPECT_DOUBLE_EQ(s.dir[2], -1.0);
  // the surface point defaults to the tip
  EXPECT_DOUBLE_EQ(s.surface[2], 0.02);
  // the inertia of a uniform body scaled to the given mass: twice the mass, twice the moments
  const auto one = runwaydem::make_projectile_body(runwaydem::parse_projectile(words(BASE + "mass 1")));
  const auto two = runwaydem::make_projectile_body(s);
  EXPECT_NEAR(two.mass.i_axial, 2.0 * one.mass.i_axial, 1e-15);
  EXPECT_NEAR(two.mass.i_transverse, 2.0 * one.mass.i_transverse, 1e-15);
  EXPECT_DOUBLE_EQ(two.mass.s_com, one.mass.s_com);
  // from a density: the shape's volume times it
  const auto dense = runwaydem::make_projectile_body(runwaydem::parse_projectile(words(BASE + "density 7850")));
  const double volume = dense.shape.mass_properties(1.0).mass;
  EXPECT_NEAR(dense.mass.mass, 7850.0 * volume, 1e-12 * dense.mass.mass);
  EXPECT_GT(volume, 0.0);
  // dof 6 with a velocity direction of its own, normalised
  const auto six =
      runwaydem::make_projectile_body(runwaydem::parse_projectile(words(BASE + "mass 1 dof 6 veldir 3 0 -4")));
  EXPECT_DOUBLE_EQ(six.veldir[0], 0.6);
  EXPECT_DOUBLE_EQ(six.veldir[2], -0.8);
}

TEST(ProjectileSpec, RefusalsNameTheBadValue)
{
  EXPECT_EQ(refusal(BASE + "mass 13"), "");
  EXPECT_EQ(refusal(""), "missing keywords");
  EXPECT_EQ(refusal(BASE + "mass 13 speed 3"), "unknown keyword 'speed'");
  EXPECT_EQ(refusal(BASE + "mass 13 tip 0 0"), "keyword tip needs 3 value(s)");
  EXPECT_EQ(refusal(BASE + "mass abc"), "Expected floating point parameter instead of 'abc' in input script or data file");
  EXPECT_EQ(refusal(BASE + "mass 1e5x"), "Expected floating point parameter instead of '1e5x' in input script or data file");
  EXPECT_EQ(refusal(BASE + "mass 13 dof 1.5"), "Expected integer parameter instead of '1.5' in input script or data file");
  EXPECT_EQ(refusal(BASE + "mass 13 vel 10 drive sometimes"),
            "Expected boolean parameter instead of 'sometimes' in input script or data file");
  EXPECT_EQ(refusal(BASE + "mass -1"), "mass -1 must be > 0");
  EXPECT_EQ(refusal(BASE + "density -7850"), "density -7850 must be > 0");
  EXPECT_EQ(refusal(BASE + "mass 13 mu -0.5"), "friction mu -0.5 must be >= 0");
  EXPECT_EQ(refusal(BASE + "mass 13 damp 1.5"), "damping ratio 1.5 must be in [0, 1)");
  EXPECT_EQ(refusal(BASE + "mass 13 dof 3"), "dof 3 must be 1 or 6");
  EXPECT_EQ(refusal(BASE + "mass 13 symmetry third"), "symmetry 'third' must be none, half or quarter");
  EXPECT_EQ(refusal(BASE + "mass 13 variables shot-1"),
            "variables prefix 'shot-1' may hold only letters, digits and underscores");
  EXPECT_EQ(refusal(BASE + "mass 13 variables"), "keyword variables needs 1 value(s)");
  EXPECT_EQ(refusal(BASE + "mass 13 plane 0.3 middle"), "plane reference 'middle' must be tip, com or tail");
  EXPECT_EQ(refusal(BASE + "mass 13 stop never"), "stop 'never' must be rest, rebound or depth");
  EXPECT_EQ(refusal(BASE + "mass 13 stop rest 0"), "stop rest speed 0 must be > 0");
  EXPECT_EQ(refusal("caliber 0.1 length 0.2 tip 0 0 0 nose round mass 1"),
            "unknown nose 'round' (ogive, cone, flat, hemisphere)");
  EXPECT_EQ(refusal("caliber 0.1 length 0.2 tip 0 0 0 nose cone steep 30 mass 1"),
            "nose cone needs 'angle' or 'length', not 'steep'");
  EXPECT_EQ(refusal("caliber 0.1 length 0.2 tip 0 0 0 nose cone length 0 mass 1"), "cone nose length 0 must be > 0");
  EXPECT_EQ(refusal("length 0.2 tip 0 0 0 nose flat mass 1"), "caliber is required");
  EXPECT_EQ(refusal("caliber 0.1 tip 0 0 0 nose flat mass 1"), "length is required");
  EXPECT_EQ(refusal("caliber 0.1 length 0.2 tip 0 0 0 mass 1"), "nose is required");
  EXPECT_EQ(refusal("caliber 0.1 length 0.2 nose flat mass 1"), "tip x y z is required");
  EXPECT_EQ(refusal(BASE), "mass or density is required");
  EXPECT_EQ(refusal(BASE + "mass 1 density 7850"), "give mass or density, not both");
  EXPECT_EQ(refusal(BASE + "mass 1 wall 0.01"), "wall needs density (the mass follows from both)");
  EXPECT_EQ(refusal(BASE + "density 7850 wall 0.05"), "wall thickness 0.05 must be below the radius 0.0381");
  EXPECT_EQ(refusal(BASE + "mass 1 dir 0 0 0"), "dir has zero length");
  EXPECT_EQ(refusal(BASE + "mass 1 dof 6 veldir 0 0 0"), "veldir has zero length");
  EXPECT_EQ(refusal(BASE + "mass 1 veldir 1 0 -1"), "veldir and omega need dof 6");
  EXPECT_EQ(refusal(BASE + "mass 1 dof 6 vel 10 drive yes"), "drive yes needs dof 1 (the velocity is held along the axis)");
  EXPECT_EQ(refusal(BASE + "mass 1 drive yes"), "drive yes needs vel > 0 (got 0)");
  EXPECT_EQ(refusal(BASE + "mass 1 dof 6 symmetry half"),
            "symmetry half needs dof 1 (a sector of the target cannot balance lateral forces or torques)");
  // the shape's own checks come through
  EXPECT_NE(refusal("nose ogive 0.3 caliber 0.1 length 0.5 tip 0 0 0 mass 1").find("CRH 0.3 must be >= 0.5"),
            std::string::npos);
}

TEST(ProjectileSpec, NumbersAsFmtWritesThem)
{
  EXPECT_EQ(runwaydem::format_number(-7850.0), "-7850");
  EXPECT_EQ(runwaydem::format_number(0.1), "0.1");
  EXPECT_EQ(runwaydem::format_number(0.0381), "0.0381");
  EXPECT_EQ(runwaydem::format_number(0.0001), "0.0001");
  EXPECT_EQ(runwaydem::format_number(1e-5), "1e-05");
  EXPECT_EQ(runwaydem::format_number(2.5e-7), "2.5e-07");
  EXPECT_EQ(runwaydem::format_number(1e16), "1e+16");
  EXPECT_EQ(runwaydem::format_number(0.0), "0");
  EXPECT_EQ(runwaydem::format_number(123456.789), "123456.789");
}

TEST(ProjectileSpec, OutputNamesOneForEachOutput)
{
  // variables PREFIX: one name per output, in the fix's order, none repeated
  const auto &names = runwaydem::projectile_output_names();
  ASSERT_EQ(names.size(), static_cast<size_t>(runwaydem::NOUTPUT));
  EXPECT_EQ(names[runwaydem::OUT_TIME], "time");
  EXPECT_EQ(names[runwaydem::OUT_TIP_DEPTH], "tip_depth");
  EXPECT_EQ(names[runwaydem::OUT_DECEL_G], "decel_g");
  EXPECT_EQ(names[runwaydem::OUT_PEAK_G], "peak_g");
  EXPECT_EQ(names[runwaydem::OUT_MASS], "mass");
  for (size_t a = 0; a < names.size(); a++)
    for (size_t b = a + 1; b < names.size(); b++) EXPECT_NE(names[a], names[b]);
  std::vector<std::string> args;
  for (const char *w : {"nose", "flat", "caliber", "0.076", "length", "0.48", "tip", "0", "0", "0", "mass", "1",
                        "variables", "shot_2"})
    args.emplace_back(w);
  EXPECT_EQ(runwaydem::parse_projectile(args).variables, "shot_2");
}
