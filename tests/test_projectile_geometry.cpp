// Signed distance to the projectile solid against hand-computed points
// (tip, nose surface, shoulder, shank, rear face, rear edge, inside) for the
// ogive, cone, flat and hemispherical noses; mass properties of simple bodies.
#include "projectile_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

using runwaydem::ProjectileShape;

namespace {
constexpr double PI = 3.14159265358979323846;
constexpr double D = 0.0762, A = 0.0381, L = 0.53073;
constexpr double TOL = 1e-12;

void expect_point(const ProjectileShape &p, double s, double rho, double dist, double ns, double nr)
{
  const auto c = p.closest(s, rho);
  EXPECT_NEAR(c.dist, dist, TOL) << "at s=" << s << " rho=" << rho;
  EXPECT_NEAR(c.ns, ns, 1e-9) << "normal s at s=" << s << " rho=" << rho;
  EXPECT_NEAR(c.nrho, nr, 1e-9) << "normal rho at s=" << s << " rho=" << rho;
}
}    // namespace

TEST(ProjectileGeometry, OgiveCRH3)
{
  ProjectileShape p;
  ASSERT_EQ(p.set_ogive(D, L, 3.0), "");
  const double R = 3.0 * D;
  const double ln = std::sqrt(2 * R * A - A * A);    // 0.126363 m
  EXPECT_NEAR(p.nose_length(), 0.1263634, 1e-6);
  EXPECT_NEAR(ln, p.nose_length(), TOL);
  // profile: 0 at the tip, a at the shoulder, tangent ogive in between
  EXPECT_NEAR(p.profile(0.0), 0.0, TOL);
  EXPECT_NEAR(p.profile(ln), A, TOL);
  EXPECT_NEAR(p.profile(0.05), A - R + std::sqrt(R * R - (ln - 0.05) * (ln - 0.05)), TOL);
  // in front of the tip on the axis
  expect_point(p, -0.01, 0.0, 0.01, -1.0, 0.0);
  // off the nose surface along its normal at polar angle 100 deg of the arc centre (ln, a - R)
  const double th = 100.0 * PI / 180.0, h = 0.004;
  expect_point(p, ln + (R + h) * std::cos(th), (A - R) + (R + h) * std::sin(th), h, std::cos(th), std::sin(th));
  // just inside the nose surface at the same angle
  expect_point(p, ln + (R - h / 4) * std::cos(th), (A - R) + (R - h / 4) * std::sin(th), -h / 4,
               std::cos(th), std::sin(th));
  // above the shoulder and the shank
  expect_point(p, ln, A + 0.002, 0.002, 0.0, 1.0);
  expect_point(p, 0.3, 0.05, 0.05 - A, 0.0, 1.0);
  // behind the rear face, and off the rear edge (3-4-5 triangle)
  expect_point(p, L + 0.02, 0.01, 0.02, 1.0, 0.0);
  expect_point(p, L + 0.003, A + 0.004, 0.005, 0.6, 0.8);
  // inside on the axis: nearest is the shank at distance a
  expect_point(p, 0.3, 0.0, -A, 0.0, 1.0);
  // inside near the rear face
  expect_point(p, L - 0.005, 0.0, -0.005, 1.0, 0.0);
}

TEST(ProjectileGeometry, ConeByAngleAndLength)
{
  ProjectileShape p;
  ASSERT_EQ(p.set_cone(0.0145, 0.087, 30.0, 0.0), "");
  const double a = 0.00725, ln = a / std::tan(PI / 6);
  EXPECT_NEAR(p.nose_length(), ln, TOL);
  // normal to the cone surface (-sin 30, cos 30) at its midpoint
  const double h = 0.001, ms = 0.5 * ln, mr = 0.5 * a;
  expect_point(p, ms - h * 0.5, mr + h * std::sqrt(3.0) / 2, h, -0.5, std::sqrt(3.0) / 2);
  expect_point(p, -0.002, 0.0, 0.002, -1.0, 0.0);          // tip
  expect_point(p, 0.05, a + 0.001, 0.001, 0.0, 1.0);        // shank
  expect_point(p, 0.087 + 0.001, 0.0, 0.001, 1.0, 0.0);     // rear
  ProjectileShape q;
  ASSERT_EQ(q.set_cone(0.0145, 0.087, 0.0, 0.02), "");
  EXPECT_NEAR(q.nose_length(), 0.02, TOL);
}

TEST(ProjectileGeometry, FlatNose)
{
  ProjectileShape p;
  ASSERT_EQ(p.set_flat(D, L), "");
  expect_point(p, -0.01, 0.02, 0.01, -1.0, 0.0);           // front face
  expect_point(p, -0.003, A + 0.004, 0.005, -0.6, 0.8);    // front edge
  expect_point(p, 0.2, A + 0.01, 0.01, 0.0, 1.0);          // shank
  expect_point(p, 0.002, 0.0, -0.002, -1.0, 0.0);          // inside behind the face
}

TEST(ProjectileGeometry, Hemisphere)
{
  ProjectileShape p;
  ASSERT_EQ(p.set_hemisphere(D, L), "");
  EXPECT_NEAR(p.nose_length(), A, TOL);
  const double th = 135.0 * PI / 180.0, h = 0.003;
  expect_point(p, A + (A + h) * std::cos(th), (A + h) * std::sin(th), h, std::cos(th), std::sin(th));
  expect_point(p, -0.01, 0.0, 0.01, -1.0, 0.0);
  expect_point(p, A + 0.1, A + 0.002, 0.002, 0.0, 1.0);
}

TEST(ProjectileGeometry, MassPropertiesCylinderAndTube)
{
  ProjectileShape p;
  ASSERT_EQ(p.set_flat(D, L), "");
  const double rho = 7850.0;
  const auto m = p.mass_properties(rho);
  const double mass = rho * PI * A * A * L;
  EXPECT_NEAR(m.mass, mass, 1e-9 * mass);
  EXPECT_NEAR(m.s_com, 0.5 * L, 1e-9);
  EXPECT_NEAR(m.i_axial, 0.5 * mass * A * A, 1e-9 * m.i_axial);
  EXPECT_NEAR(m.i_transverse, mass * (3 * A * A + L * L) / 12.0, 1e-6 * m.i_transverse);
  const double t = 0.005;
  const auto h = p.mass_properties(rho, t);
  const double mt = rho * PI * (A * A * L - (A - t) * (A - t) * (L - 2 * t));
  EXPECT_NEAR(h.mass, mt, 2e-3 * mt);    // slice boundaries at s = t, L - t
}

TEST(ProjectileGeometry, OgiveMassBetweenConeAndCylinder)
{
  ProjectileShape og, co, fl;
  ASSERT_EQ(og.set_ogive(D, L, 3.0), "");
  ASSERT_EQ(co.set_cone(D, L, 0.0, og.nose_length()), "");
  ASSERT_EQ(fl.set_flat(D, L), "");
  const double m_og = og.mass_properties(7850).mass;
  EXPECT_GT(m_og, co.mass_properties(7850).mass);
  EXPECT_LT(m_og, fl.mass_properties(7850).mass);
}

TEST(ProjectileGeometry, BadInput)
{
  ProjectileShape p;
  EXPECT_NE(p.set_ogive(D, L, 0.4).find("CRH 0.4 must be >= 0.5"), std::string::npos);
  EXPECT_NE(p.set_ogive(-1, L, 3).find("caliber -1 must be > 0"), std::string::npos);
  EXPECT_NE(p.set_ogive(D, 0.1, 3).find("longer than the body length 0.1"), std::string::npos);
  EXPECT_NE(p.set_cone(D, L, 95, 0).find("half-angle 95"), std::string::npos);
  EXPECT_NE(p.set_cone(D, 0.05, 0, 0.1).find("longer than the body"), std::string::npos);
  EXPECT_NE(p.set_flat(D, -0.2).find("length -0.2 must be > 0"), std::string::npos);
}
