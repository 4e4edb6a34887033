// fix projectile against hand values: penalty force k * overlap, momentum
// conservation in a free collision, restitution from the damping ratio, and
// bad keywords.
#include "lammps_fixture.h"

#include "../pair_styles/mohr_contact_model.h"
#include "../src/projectile_spec.h"

#include "variable.h"

#include <algorithm>
#include <cmath>
#include <string>

class FixProjectileTest : public LAMMPSTest {
 protected:
  void box()
  {
    commands({"units si", "atom_style sphere", "atom_modify map array", "boundary f f f", "comm_modify vel yes",
              "region box block -0.5 0.5 -0.5 0.5 -0.5 0.5", "create_box 1 box",
              "pair_style mohr/contact", "pair_coeff * * micro 1e7 0 0.1"});
  }
  double *fix_vec(const char *name)
  {
    int dim = 0;
    return static_cast<double *>(lmp->modify->get_fix_by_id("p")->extract(name, dim));
  }
  double out(int i) { return lmp->modify->get_fix_by_id("p")->compute_vector(i); }
  // a fresh instance for init checks: one atom of atom_style at (0, 0, z) in
  // a 2 m box in SI units, pair_style zero
  void bare_atom(const std::string &atom_style, const std::string &boundary = "f f f", double z = 0.0)
  {
    commands({"clear", "units si", "atom_style " + atom_style, "boundary " + boundary,
              "region box block -1 1 -1 1 -1 1", "create_box 1 box",
              "create_atoms 1 single 0 0 " + fmtd(z), "pair_style zero 1.0", "pair_coeff * *"});
    if (atom_style == "atomic") command("mass 1 1");
  }
};

TEST_F(FixProjectileTest, PenaltyForceIsStiffnessTimesOverlap)
{
  // one sphere (R = 5 mm) on the axis below a flat nose moving down at constant speed
  // (a very heavy body); after n steps the overlap is V n dt - gap
  box();
  commands({"create_atoms 1 single 0 0 -0.01", "set atom 1 diameter 0.01", "set atom 1 density 2000",
            "fix p all projectile nose flat caliber 0.05 length 0.2 mass 1e12 tip 0 0 0 dir 0 0 -1 "
            "vel 10 kn 2e6",
            "timestep 1e-5"});
  // gap between the face (z = 0) and the sphere top (z = -0.005) is 5 mm; 60 steps move 6 mm
  command("run 60");
  const double overlap = 10.0 * 60 * 1e-5 - 0.005;
  EXPECT_NEAR(lmp->atom->f[local(1)][2], -2e6 * overlap, 1e-6 * 2e6 * overlap);
  EXPECT_NEAR(lmp->atom->f[local(1)][0], 0.0, 1e-9);
  EXPECT_NEAR(out(8), 2e6 * overlap, 1e-6 * 2e6 * overlap);    // axial contact force
  EXPECT_EQ(out(15), 1.0);                                       // contacts
  // depth of the tip below the surface (default surface: the initial tip)
  EXPECT_NEAR(out(4), 10.0 * 60 * 1e-5, 1e-12);
}

// without kn the fix takes each sphere's stiffness from pair mohr/contact's
// MohrContactModel (extract("contact_model"), sphere_stiffness: the law's
// normal stiffness at d = 2 R): a type-1 sphere (macro, Eq. 7 at d = 2 R)
// and a type-2 sphere (micro Kn) under a flat nose at constant speed feel
// k (V n dt - gap), and two spheres of the same type and radius pressed
// together by c feel the pair's k c with the same k
TEST_F(FixProjectileTest, DefaultStiffnessIsTheContactModels)
{
  const double r = 0.005, e = 30e9, nu = 0.15, kmicro = 4e6, c = 1e-5;
  commands({"units si", "atom_style sphere", "atom_modify map array", "boundary f f f", "comm_modify vel yes",
            "region box block -0.5 0.5 -0.5 0.5 -0.5 0.5", "create_box 2 box", "pair_style mohr/contact",
            "pair_coeff 1 1 macro " + fmtd(e) + " " + fmtd(nu) + " 0.5", "pair_coeff 1 2 micro 1e7 0 0.1",
            "pair_coeff 2 2 micro " + fmtd(kmicro) + " 0 0.1",
            // under the nose (face z = 0 at the start, radius 25 mm): the sphere tops 5 mm below it
            "create_atoms 1 single -0.012 0 -0.01", "create_atoms 2 single 0.012 0 -0.01",
            // far from the body: pairs of the same type and radius, overlapping by c
            "create_atoms 1 single 0.3 0 0", "create_atoms 1 single " + fmtd(0.3 + 2 * r - c) + " 0 0",
            "create_atoms 2 single -0.3 0 0", "create_atoms 2 single " + fmtd(-0.3 + 2 * r - c) + " 0 0",
            "set group all diameter " + fmtd(2 * r), "set group all density 2000",
            "fix p all projectile nose flat caliber 0.05 length 0.2 mass 1e12 tip 0 0 0 dir 0 0 -1 vel 10",
            "timestep 1e-5", "run 60"});
  int dim = 0;
  auto *model = static_cast<LAMMPS_NS::MohrContactModel *>(lmp->force->pair->extract("contact_model", dim));
  ASSERT_NE(model, nullptr);
  const double k1 = std::sqrt(2.0) * e * 2 * r / (4 * (1 - 2 * nu));
  EXPECT_NEAR(model->sphere_stiffness(1, r), k1, 1e-12 * k1);
  EXPECT_EQ(model->sphere_stiffness(2, r), kmicro);

  const double overlap = 10.0 * 60 * 1e-5 - 0.005;
  ASSERT_EQ(out(15), 2.0) << "both spheres under the nose";
  double **f = lmp->atom->f;
  const double kfix1 = -f[local(1)][2] / overlap, kfix2 = -f[local(2)][2] / overlap;
  const double kpair1 = -f[local(3)][0] / c, kpair2 = -f[local(5)][0] / c;
  EXPECT_NEAR(kfix1, model->sphere_stiffness(1, r), 1e-9 * k1) << "the fix asks the model (macro)";
  EXPECT_NEAR(kfix2, model->sphere_stiffness(2, r), 1e-9 * kmicro) << "the fix asks the model (micro)";
  EXPECT_NEAR(kfix1, kpair1, 1e-9 * k1) << "fix and pair: the same stiffness for the same pair";
  EXPECT_NEAR(kfix2, kpair2, 1e-9 * kmicro);
  EXPECT_NEAR(kpair1, model->stiffness(1, 1, 2 * r).kn, 1e-9 * k1);
}

TEST_F(FixProjectileTest, SymmetrySectorScalesAxialForceAndDropsLateral)
{
  // one sphere off the axis touches an ogive nose (a lateral and an axial
  // force component) of a very heavy body at constant speed; with symmetry
  // quarter (half) the body feels 4 (2) times the sector's axial force and no
  // lateral force, while the sphere feels the same force
  auto shot = [&](const std::string &sym, double fbody[3], double fsph[3], double &faxial) {
    commands({"clear"});
    box();
    commands({"create_atoms 1 single 0.006 0.002 -0.012", "set atom 1 diameter 0.01", "set atom 1 density 2000",
              "fix p all projectile nose ogive 3 caliber 0.03 length 0.2 mass 1e12 tip 0 0 0 dir 0 0 -1 "
              "vel 10 kn 2e6" + sym,
              "timestep 1e-5", "run 150"});    // the tip 3 mm below the sphere's centre
    const double *fc = fix_vec("fcontact");
    for (int k = 0; k < 3; k++) {
      fbody[k] = fc[k];
      fsph[k] = lmp->atom->f[local(1)][k];
    }
    faxial = out(8);
  };
  double f1[3], s1[3], a1, f4[3], s4[3], a4, f2[3], s2[3], a2;
  shot("", f1, s1, a1);
  ASSERT_GT(a1, 1.0) << "no contact";
  ASSERT_GT(std::fabs(f1[0]), 0.1 * a1) << "the contact has no lateral component";
  shot(" symmetry quarter", f4, s4, a4);
  shot(" symmetry half", f2, s2, a2);
  EXPECT_NEAR(a4, 4.0 * a1, 1e-12 * a1);
  EXPECT_NEAR(a2, 2.0 * a1, 1e-12 * a1);
  EXPECT_NEAR(f4[2], 4.0 * f1[2], 1e-12 * a1);
  EXPECT_EQ(f4[0], 0.0);
  EXPECT_EQ(f4[1], 0.0);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(s4[k], s1[k], 1e-12 * a1) << "sphere force " << k;
  // the resisting axial force is the contact force against the axis (dir 0 0 -1): up, + z
  EXPECT_NEAR(f4[2], a4, 1e-12 * a4);
  EXPECT_NEAR(out(7), a2 / 1e12 / 9.80665, 1e-12 * a2 / 1e12);
}

TEST_F(FixProjectileTest, MomentumConservedInFreeCollision)
{
  // an ogive of 1 kg at 20 m/s hits a free 0.5 kg sphere head-on (off-axis slightly,
  // so the contact is on the nose curve), all along z; total momentum is conserved
  box();
  commands({"create_atoms 1 single 0.003 0 -0.03", "set atom 1 diameter 0.02",
            "set atom 1 mass 0.5", "fix nve all nve/sphere",
            "fix p all projectile nose ogive 2.0 caliber 0.03 length 0.15 mass 1.0 tip 0 0 0 "
            "dir 0 0 -1 vel 20 kn 1e6 damp 0.2",
            "timestep 1e-6"});
  const double p0 = 1.0 * (-20.0);
  command("run 1000");
  EXPECT_EQ(out(15), 0.0) << "in contact before the collision";
  command("run 3000");
  EXPECT_GT(out(9), 0.02);
  // axial momentum (1 dof: the lateral reaction is taken by the axial constraint)
  const double pz = 0.5 * lmp->atom->v[local(1)][2] + 1.0 * fix_vec("vcm")[2];
  EXPECT_NEAR(pz, p0, 1e-10 * std::fabs(p0));
  // momentum was transferred: the sphere now moves down at several m/s
  EXPECT_LT(lmp->atom->v[local(1)][2], -5.0);
}

TEST_F(FixProjectileTest, ReboundRestitutionFromDamping)
{
  // flat face hits a fixed wall of 9 spheres at once: body M, N contacts of
  // stiffness k and dashpot 2 beta sqrt(k m): damping ratio zeta = beta sqrt(N m / M).
  // The contact ends when the force k x + c x' reaches zero (it never pulls), at
  // omega_d t* = pi - atan(2 zeta sqrt(1 - zeta^2) / (1 - 2 zeta^2)); the
  // restitution is the overlap rate there: e = exp(-zeta omega t*) |cos - zeta/sqrt(1-zeta^2) sin|
  // (above the textbook exp(-pi zeta / sqrt(1 - zeta^2)), which lets the dashpot pull)
  box();
  for (int ix = -1; ix <= 1; ix++)
    for (int iy = -1; iy <= 1; iy++)
      command("create_atoms 1 single " + fmtd(0.03 * ix) + " " + fmtd(0.03 * iy) + " -0.02");
  const double m = 0.2, M = 2.0, k = 1e6, beta = 0.3;
  commands({"set type 1 diameter 0.02", "set type 1 mass " + fmtd(m),
            "fix p all projectile nose flat caliber 0.12 length 0.1 mass " + fmtd(M) +
                " tip 0 0 -0.009 dir 0 0 -1 vel 1.0 kn " + fmtd(k) + " damp " + fmtd(beta),
            "timestep 1e-6"});
  command("run 20000");
  const double zeta = beta * std::sqrt(9 * m / M);
  const double sq = std::sqrt(1 - zeta * zeta);
  const double wdt = M_PI - std::atan(2 * zeta * sq / (1 - 2 * zeta * zeta));
  const double e = std::exp(-zeta * wdt / sq) * std::fabs(std::cos(wdt) - zeta / sq * std::sin(wdt));
  const double e_textbook = std::exp(-M_PI * zeta / sq);
  ASSERT_GT(e, e_textbook);
  ASSERT_EQ(out(15), 0.0) << "still in contact";
  const double vz = fix_vec("vcm")[2];
  EXPECT_GT(vz, 0.0) << "did not rebound";
  EXPECT_NEAR(vz / 1.0, e, 0.005 * e) << "zeta = " << zeta;
}

TEST_F(FixProjectileTest, DriveHoldsTheVelocityAndMeasuresTheForce)
{
  // the momentum test's collision with drive yes: a 1 kg ogive at 20 m/s
  // into a free 0.5 kg sphere keeps its 20 m/s (free flight loses some to the
  // sphere), the contact force is still reported, and the sphere is pushed
  // ahead; the tip advances V t exactly
  box();
  commands({"create_atoms 1 single 0.003 0 -0.03", "set atom 1 diameter 0.02",
            "set atom 1 mass 0.5", "fix nve all nve/sphere",
            "fix p all projectile nose ogive 2.0 caliber 0.03 length 0.15 mass 1.0 tip 0 0 0 "
            "dir 0 0 -1 vel 20 kn 1e6 damp 0.2 drive yes",
            "timestep 1e-6"});
  double fmax = 0.0;
  for (int k = 0; k < 40; ++k) {
    command("run 100");
    EXPECT_DOUBLE_EQ(out(5), 20.0) << "the held axial velocity after " << (k + 1) * 100 << " steps";
    fmax = std::max(fmax, out(8));
  }
  EXPECT_GT(fmax, 1.0) << "the driven body touched the sphere and measured its force";
  EXPECT_NEAR(out(4), 20.0 * 4000 * 1e-6, 1e-12);    // tip depth = V t
  EXPECT_LT(lmp->atom->v[local(1)][2], -5.0);          // the sphere is pushed ahead
  // refusals: drive needs dof 1 and a striking velocity
  const std::string base = "fix q all projectile caliber 0.076 length 0.48 tip 0 0 0 nose flat mass 1 ";
  TEST_FAILURE("drive yes needs dof 1", command(base + "vel 10 dof 6 drive yes"));
  TEST_FAILURE("drive yes needs vel > 0 \\(got 0\\)", command(base + "drive yes"));
  TEST_FAILURE("Expected boolean parameter instead of 'sometimes'", command(base + "vel 10 drive sometimes"));
}

TEST_F(FixProjectileTest, VariablesNameEveryOutput)
{
  // variables s: s_<name> is f_p[k] for every output, evaluated when read
  // (after a run, the state the run ended in)
  box();
  commands({"create_atoms 1 single 0.003 0 -0.03", "set atom 1 diameter 0.02", "set atom 1 mass 0.5",
            "fix nve all nve/sphere",
            "fix p all projectile nose ogive 2.0 caliber 0.03 length 0.15 mass 1.0 tip 0 0 0 "
            "dir 0 0 -1 vel 20 kn 1e6 variables s",
            "timestep 1e-6", "run 1500"});
  const auto &names = runwaydem::projectile_output_names();
  for (int k = 0; k < runwaydem::NOUTPUT; k++) {
    const double v = lmp->input->variable->compute_equal("v_s_" + names[k]);
    EXPECT_DOUBLE_EQ(v, out(k)) << "v_s_" << names[k] << " against f_p[" << k + 1 << "]";
  }
  EXPECT_DOUBLE_EQ(lmp->input->variable->compute_equal("v_s_mass"), 1.0);
  EXPECT_GT(lmp->input->variable->compute_equal("v_s_peak_g"), 0.0) << "the sphere was hit";
  // a second fix's prefix reads that fix
  command("fix p2 all projectile nose flat caliber 0.03 length 0.15 mass 2.0 tip 0 0 0.2 variables t");
  EXPECT_DOUBLE_EQ(lmp->input->variable->compute_equal("v_t_mass"), 2.0);
  EXPECT_DOUBLE_EQ(lmp->input->variable->compute_equal("v_s_mass"), 1.0);
}

TEST_F(FixProjectileTest, BadKeywords)
{
  box();
  const std::string base = "fix p all projectile caliber 0.076 length 0.48 tip 0 0 0 ";
  TEST_FAILURE("mass -1 must be > 0", command(base + "nose ogive 3 mass -1"));
  TEST_FAILURE("CRH 0.3 must be >= 0.5", command(base + "nose ogive 0.3 mass 10"));
  TEST_FAILURE("longer than the body length 0.05",
               command("fix p all projectile caliber 0.076 length 0.05 tip 0 0 0 nose ogive 3 mass 10"));
  TEST_FAILURE("dir has zero length", command(base + "nose ogive 3 mass 10 dir 0 0 0"));
  TEST_FAILURE("unknown nose 'round'", command(base + "nose round mass 10"));
  TEST_FAILURE("unknown keyword 'speed'", command(base + "nose flat mass 10 speed 3"));
  TEST_FAILURE("mass or density is required", command(base + "nose flat"));
  TEST_FAILURE("give mass or density, not both", command(base + "nose flat mass 1 density 7850"));
  TEST_FAILURE("caliber is required", command("fix p all projectile length 0.48 tip 0 0 0 nose flat mass 1"));
  TEST_FAILURE("tip x y z is required", command("fix p all projectile caliber 0.076 length 0.48 nose flat mass 1"));
  TEST_FAILURE("wall thickness 0.05 must be below the radius", command(base + "nose flat density 7850 wall 0.05"));
  TEST_FAILURE("dof 3 must be 1 or 6", command(base + "nose flat mass 1 dof 3"));
  TEST_FAILURE("veldir and omega need dof 6", command(base + "nose flat mass 1 veldir 1 0 -1"));
  TEST_FAILURE("damping ratio 1.5 must be in", command(base + "nose flat mass 1 damp 1.5"));
  TEST_FAILURE("half-angle 95", command(base + "nose cone angle 95 mass 1"));
  TEST_FAILURE("keyword tip needs 3 value", command("fix p all projectile nose flat caliber 0.1 length 0.2 mass 1 tip 0 0"));
  TEST_FAILURE("stop 'never' must be rest, rebound or depth", command(base + "nose flat mass 1 stop never"));
  TEST_FAILURE("plane reference 'nose' must be tip, com or tail", command(base + "nose flat mass 1 plane 0.3 nose"));
  TEST_FAILURE("missing keywords", command("fix p all projectile"));
  TEST_FAILURE("nose cone needs 'angle' or 'length', not 'width'", command(base + "nose cone width 20 mass 1"));
  TEST_FAILURE("density -7850 must be > 0", command(base + "nose flat density -7850"));
  TEST_FAILURE("wall thickness -0.01 must be > 0", command(base + "nose flat density 7850 wall -0.01"));
  TEST_FAILURE("kn -5 must be > 0", command(base + "nose flat mass 1 kn -5"));
  TEST_FAILURE("friction mu -0.2 must be >= 0", command(base + "nose flat mass 1 mu -0.2"));
  TEST_FAILURE("vslip 0 must be > 0", command(base + "nose flat mass 1 vslip 0"));
  TEST_FAILURE("stop rest speed -1 must be > 0", command(base + "nose flat mass 1 stop rest -1"));
  TEST_FAILURE("cone nose length -0.1.* must be > 0", command(base + "nose cone length -0.1 mass 1"));
  TEST_FAILURE("wall needs density \\(the mass follows from both\\)", command(base + "nose flat mass 1 wall 0.01"));
  TEST_FAILURE("nose is required", command("fix p all projectile caliber 0.076 length 0.48 tip 0 0 0 mass 1"));
  TEST_FAILURE("symmetry 'third' must be none, half or quarter", command(base + "nose flat mass 1 symmetry third"));
  TEST_FAILURE("symmetry quarter needs dof 1", command(base + "nose flat mass 1 symmetry quarter dof 6"));
  TEST_FAILURE("length is required", command("fix p all projectile caliber 0.076 tip 0 0 0 nose flat mass 1"));
}

TEST_F(FixProjectileTest, RespaOuterLevelMatchesVerlet)
{
  // the collision of MomentumConservedInFreeCollision under run_style respa with
  // one inner step per outer step: the body moves and pushes at the outer level,
  // so the result equals the Verlet run to round-off
  auto collide = [&](const std::string &run_style) {
    box();
    commands({"create_atoms 1 single 0.003 0 -0.03", "set atom 1 diameter 0.02", "set atom 1 mass 0.5",
              "fix nve all nve/sphere", run_style,
              "fix p all projectile nose ogive 2.0 caliber 0.03 length 0.15 mass 1.0 tip 0 0 0 "
              "dir 0 0 -1 vel 20 kn 1e6 damp 0.2",
              "timestep 1e-6", "run 4000"});
    const double v = out(5), vz = lmp->atom->v[local(1)][2];
    command("clear");
    return std::make_pair(v, vz);
  };
  const auto verlet = collide("run_style verlet");
  const auto respa = collide("run_style respa 2 1");
  EXPECT_LT(verlet.first, 20.0 - 1.0) << "no collision happened";
  EXPECT_NEAR(respa.first, verlet.first, 1e-9 * 20.0);
  EXPECT_NEAR(respa.second, verlet.second, 1e-9 * 20.0);
}

TEST_F(FixProjectileTest, InitChecks)
{
  commands({"units metal", "atom_style sphere", "boundary f f f", "region box block -1 1 -1 1 -1 1",
            "create_box 1 box", "create_atoms 1 single 0 0 -0.5", "pair_style zero 1.0", "pair_coeff * *",
            "fix p all projectile nose flat caliber 0.1 length 0.2 mass 1 tip 0 0 0 kn 1e5"});
  TEST_FAILURE("requires units si", command("run 0"));
  bare_atom("sphere", "f f f", -0.5);
  command("fix p all projectile nose flat caliber 0.1 length 0.2 mass 1 tip 0 0 0");
  TEST_FAILURE("no kn given and pair style zero", command("run 0"));
}

TEST_F(FixProjectileTest, SixDofFreeRotationAboutTransverseAxis)
{
  // no contacts: an axisymmetric body spinning about a transverse principal axis
  // keeps omega, and its axis turns by omega t
  box();
  commands({"create_atoms 1 single 0.4 0.4 0.4", "set atom 1 diameter 0.01", "set atom 1 density 2000",
            "fix p all projectile nose ogive 3 caliber 0.076 length 0.48 mass 10 tip 0 0 0 dir 0 0 -1 "
            "kn 1e6 dof 6 omega 0 50 0",
            "timestep 1e-5"});
  command("run 1000");    // t = 0.01 s, angle 0.5 rad about +y
  const double *ax = fix_vec("axis");
  // initial axis (0,0,-1) rotated by 0.5 rad about y: (-sin 0.5, 0, -cos 0.5)
  EXPECT_NEAR(ax[0], -std::sin(0.5), 1e-6);
  EXPECT_NEAR(ax[1], 0.0, 1e-12);
  EXPECT_NEAR(ax[2], -std::cos(0.5), 1e-6);
  EXPECT_NEAR(fix_vec("omega")[1], 50.0, 1e-9);
}

TEST_F(FixProjectileTest, SixDofObliqueCollisionConservesMomenta)
{
  // a yawed body (axis tilted, velocity straight down) hits a free sphere off-axis:
  // linear momentum and angular momentum about the origin are conserved
  box();
  commands({"create_atoms 1 single 0.012 0.004 -0.04", "set atom 1 diameter 0.02", "set atom 1 mass 0.3",
            "fix nve all nve/sphere",
            "fix p all projectile nose ogive 2 caliber 0.03 length 0.15 mass 1.0 tip 0 0 0 "
            "dir 0.2 0 -1 veldir 0 0 -1 vel 20 kn 1e6 dof 6",
            "timestep 1e-6"});
  double mass = 1.0, m = 0.3;
  auto momenta = [&](double p[3], double l[3]) {
    const double *x = fix_vec("xcm"), *v = fix_vec("vcm"), *L = fix_vec("angmom");
    const int i = local(1);
    const double *xs = lmp->atom->x[i], *vs = lmp->atom->v[i];
    for (int k = 0; k < 3; k++) p[k] = mass * v[k] + m * vs[k];
    // L = L_spin + M x x v + m xs x vs (the sphere gets no torque without friction)
    l[0] = L[0] + mass * (x[1] * v[2] - x[2] * v[1]) + m * (xs[1] * vs[2] - xs[2] * vs[1]);
    l[1] = L[1] + mass * (x[2] * v[0] - x[0] * v[2]) + m * (xs[2] * vs[0] - xs[0] * vs[2]);
    l[2] = L[2] + mass * (x[0] * v[1] - x[1] * v[0]) + m * (xs[0] * vs[1] - xs[1] * vs[0]);
  };
  command("run 0");
  double p0[3], l0[3], p1[3], l1[3];
  momenta(p0, l0);
  command("run 5000");
  momenta(p1, l1);
  ASSERT_GT(std::fabs(lmp->atom->v[local(1)][2]), 1.0) << "no collision";
  ASSERT_GT(std::fabs(fix_vec("angmom")[1]), 1e-4) << "no torque on the body";
  const double pscale = 20.0 * mass, lscale = std::fabs(l0[1]) + 1e-3;
  for (int k = 0; k < 3; k++) {
    EXPECT_NEAR(p1[k], p0[k], 1e-10 * pscale) << "linear momentum " << k;
    EXPECT_NEAR(l1[k], l0[k], 1e-9 * lscale) << "angular momentum " << k;
  }
}

TEST_F(FixProjectileTest, GravityPlaneCrossingAndStopDepth)
{
  // free flight under gravity: v = v0 + g t; the residual velocity is recorded when
  // the centre of mass crosses the plane at depth 0.1 m; the run stops past depth 0.2 m
  box();
  commands({"create_atoms 1 single 0.4 0.4 0.4", "set atom 1 diameter 0.01", "set atom 1 density 2000",
            "fix p all projectile nose cone angle 20 caliber 0.02 length 0.1 mass 1 tip 0 0 0.3 "
            "dir 0 0 -1 vel 10 kn 1e6 gravity 0 0 -9.81 surface 0 0 0.3 plane 0.1 com stop depth 0.2",
            "timestep 1e-5"});
  command("run 500");    // t = 5 ms
  EXPECT_NEAR(out(5), 10.0 + 9.81 * 0.005, 1e-9);
  EXPECT_NEAR(out(6), 9.81, 1e-9);    // acceleration along the axis
  EXPECT_EQ(out(11), 0.0);
  command("run 100000");
  // stopped shortly after the tip passed 0.2 m: t = (-10 + sqrt(100 + 2 g 0.2)) / g
  const double t_stop = (-10.0 + std::sqrt(100.0 + 2 * 9.81 * 0.2)) / 9.81;
  EXPECT_NEAR(lmp->update->ntimestep * 1e-5, t_stop, 2e-5);
  EXPECT_GT(out(4), 0.2);
  // the centre of mass (s_com behind the tip) crossed depth 0.1 when the tip was at 0.1 + s_com
  int dim = 0;
  const double s_com = *static_cast<double *>(lmp->modify->get_fix_by_id("p")->extract("s_com", dim));
  const double tcross = (-10.0 + std::sqrt(100.0 + 2 * 9.81 * (0.1 + s_com))) / 9.81;
  EXPECT_EQ(out(11), 1.0);
  EXPECT_NEAR(out(10), 10.0 + 9.81 * tcross, 9.81 * 2e-5);
  // a later run is not stopped
  const auto stopped_at = lmp->update->ntimestep;
  command("unfix p");
  command("run 10");
  EXPECT_EQ(lmp->update->ntimestep, stopped_at + 10);
}

// fix restart/forces: arguments, group, atom style, place among the fixes
TEST_F(FixProjectileTest, RestartForcesBadInput)
{
  box();
  command("create_atoms 1 single 0 0 0");
  TEST_FAILURE("expected 'fix ID group restart/forces', got 1 extra argument", command("fix k all restart/forces 5"));
  command("group one id 1");
  TEST_FAILURE("must use group all, not one", command("fix k one restart/forces"));
  commands({"fix k all restart/forces", "fix p all projectile nose flat caliber 0.1 length 0.2 mass 1 tip 0 0 0.5"});
  TEST_FAILURE("must be defined after fix p \\(style projectile\\), which adds forces", command("run 0"));
  bare_atom("atomic");
  command("fix k all restart/forces");
  TEST_FAILURE("needs per-atom torque", command("run 0"));
}

// fix wall/servo: every keyword's bad value and the init checks
TEST_F(FixProjectileTest, WallServoBadInput)
{
  box();
  command("create_atoms 1 single 0 0 0");
  const std::string f = "fix w all wall/servo ";
  TEST_FAILURE("kn -1 must be > 0", command(f + "kn -1 face zlo fixed"));
  TEST_FAILURE("pressure -5 must be >= 0", command(f + "kn 1e6 pressure -5 face zlo servo"));
  TEST_FAILURE("gain 1.5 must be in \\(0, 1\\]", command(f + "kn 1e6 pressure 1e5 gain 1.5 face zlo servo"));
  TEST_FAILURE("vmax 0 must be > 0", command(f + "kn 1e6 vmax 0 face zlo fixed"));
  TEST_FAILURE("unknown keyword 'stiffness'", command(f + "stiffness 1e6 face zlo fixed"));
  TEST_FAILURE("kn needs 1 value", command(f + "face zlo fixed kn"));
  TEST_FAILURE("kn is required", command(f + "face zlo fixed"));
  TEST_FAILURE("no face given", command(f + "kn 1e6 face zlo off"));
  TEST_FAILURE("servo faces need pressure", command(f + "kn 1e6 face zlo servo"));
  TEST_FAILURE("face needs a name and a mode", command(f + "kn 1e6 face zlo"));
  TEST_FAILURE("unknown face 'top' \\(xlo xhi ylo yhi zlo zhi\\)", command(f + "kn 1e6 face top fixed"));
  TEST_FAILURE("face zhi velocity needs a value", command(f + "kn 1e6 face zhi velocity"));
  TEST_FAILURE("face mode 'moving' must be servo, fixed, velocity or off", command(f + "kn 1e6 face zhi moving"));
  commands({"group none id 99", "fix w none wall/servo kn 1e6 face zlo fixed"});
  TEST_FAILURE("group none has no atoms", command("run 0"));
  bare_atom("atomic");
  command("fix w all wall/servo kn 1e6 face zlo fixed");
  TEST_FAILURE("requires per-atom radius", command("run 0"));
  bare_atom("sphere", "p f f");
  command("fix w all wall/servo kn 1e6 face xhi fixed");
  TEST_FAILURE("face xhi is on the periodic dimension x; make it off or the boundary non-periodic", command("run 0"));
}
