// bond_style bpm/mohr and pair_style mohr/contact on two particles, against
// forces and breaking steps computed by hand.
#include "lammps_fixture.h"

#include "../pair_styles/mohr_contact_model.h"

#include "domain.h"
#include "fix_neigh_history.h"
#include "modify.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unistd.h>
#include <string>

namespace {
// concrete-like micro parameters for d = 10 mm (the hand values of Eqs. 7-11)
constexpr double KN = 1.515e8, KS = 3.294e7, XB = 6.17e-7, FS0 = 112.3, MUP = 0.12;
constexpr double D = 0.01;

}    // namespace

class BondMohrTest : public LAMMPSTest {
 protected:
  // two spheres of diameter D touching along x, bonded, held by fix move
  void two_particles(const std::string &bond_coeff = "", double dt = 1e-6,
                     const std::string &bond_style = "bond_style bpm/mohr")
  {
    commands({"units si", "atom_style bpm/sphere", "boundary f f f", "newton on off",
              "comm_modify vel yes", "region box block -0.1 0.1 -0.1 0.1 -0.1 0.1",
              "create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 4",
              "create_atoms 1 single 0 0 0", "create_atoms 1 single " + fmtd(D) + " 0 0",
              "set type 1 diameter " + fmtd(D), "set type 1 density 2380",
              "special_bonds lj 0 1 1 coul 1 1 1", "pair_style mohr/contact",
              "pair_coeff * * micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(MUP),
              bond_style,
              bond_coeff.empty() ? "bond_coeff 1 micro " + fmtd(KN) + " " + fmtd(KS) + " " +
                      fmtd(XB) + " " + fmtd(FS0) + " " + fmtd(MUP)
                                 : bond_coeff,
              "create_bonds/gap all all 1 0.01", "compute nb all bpm/mohr/broken",
              "timestep " + fmtd(dt), "thermo_style custom step ebond epair c_nb[1]"});
  }
  // two unbonded spheres of diameter D touching along x, pair_coeff micro
  // with more keywords (crushing), group two = atom 2; overlap_to(c) moves
  // atom 2 by hand to overlap c and runs one step (no integrator)
  void two_unbonded(const std::string &keywords)
  {
    commands({"units si", "atom_style bpm/sphere", "boundary f f f", "newton on off",
              "comm_modify vel yes", "region box block -0.1 0.1 -0.1 0.1 -0.1 0.1", "create_box 1 box",
              "create_atoms 1 single 0 0 0", "create_atoms 1 single " + fmtd(D) + " 0 0",
              "set type 1 diameter " + fmtd(D), "set type 1 density 2380", "pair_style mohr/contact",
              "pair_coeff * * micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(MUP) + " " + keywords,
              "group two id 2", "timestep 1e-7"});
    at = 0.0;
  }
  double at = 0.0;    // atom 2's overlap now
  void overlap_to(double c)
  {
    command("displace_atoms two move " + fmtd(at - c) + " 0 0 units box");
    at = c;
    command("run 1 post no");
  }
  double fx(int tag) { return lmp->atom->f[local(tag)][0]; }
  double fy(int tag) { return lmp->atom->f[local(tag)][1]; }
  double broken(int k) { return compute_vector("nb", k); }
  int dim = 0;
  // the pair's per-type-pair coefficient of this name for types 1 1 (extract)
  double coeff(const char *name)
  {
    auto *a = static_cast<double **>(lmp->force->pair->extract(name, dim));
    EXPECT_NE(a, nullptr) << name;
    return a ? a[1][1] : -1.0;
  }

  // break the bond in tension, push the pair back into compression by c,
  // then slide: the tangential force saturates at mu |Fn| = mu Kn c (Eq. 6)
  void slide_after_break(double mu)
  {
    commands({"group one id 1", "group two id 2", "fix hold one move linear 0 0 0",
              "fix pull two move linear 1.0 0 0"});
    command("run 1");    // Xn = 1e-6 > Xb
    ASSERT_EQ(broken(0), 1.0);
    command("unfix pull");
    const double c = 1e-6;
    command("displace_atoms two move " + fmtd(-1e-6 - c) + " 0 0 units box");
    command("fix slide two move linear 0 0.5 0");
    command("run 200");    // slide 1e-4 m: far beyond the elastic limit mu Kn c / Ks
    const double r = std::sqrt((D - c) * (D - c) + 1e-4 * 1e-4);
    const double fn = KN * (D - r);
    // normal force along the line of centres, tangential capped at mu Fn
    const double fy_normal = -fn * 1e-4 / r;    // repulsion on atom 1 points away from atom 2
    const double ft = lmp->atom->f[local(1)][1] - fy_normal;
    EXPECT_NEAR(std::fabs(ft), mu * fn, 1e-3 * mu * fn);
  }
};

TEST_F(BondMohrTest, BondsCreatedByGap)
{
  two_particles();
  EXPECT_EQ(lmp->atom->nbonds, 1);
}

TEST_F(BondMohrTest, TensileForceAtGivenStretch)
{
  two_particles();
  command("run 0");    // stores the reference length r0 = D
  const double xn = 3e-7;
  command("displace_atoms all move 0 0 0 units box");
  command("group two id 2");
  command("displace_atoms two move " + fmtd(xn) + " 0 0 units box");
  command("run 0");
  // Fn = Kn Xn pulls atom 1 towards atom 2 (+x) and atom 2 back (-x)
  EXPECT_NEAR(fx(1), KN * xn, 1e-9 * KN * xn);
  EXPECT_NEAR(fx(2), -KN * xn, 1e-9 * KN * xn);
  EXPECT_NEAR(fy(1), 0.0, 1e-12);
  // stored energy 0.5 Kn Xn^2
  EXPECT_NEAR(lmp->force->bond->energy, 0.5 * KN * xn * xn, 1e-9 * KN * xn * xn);
  // single(): the same force (fforce * del on atom 1, del = x1 - x2 = -(D + xn)),
  // energy and Mohr-Coulomb strength Fs_max = Fs0 - mu_p Kn Xn (Eq. 5) in svector.
  // (LAMMPS's tester cannot check single() of BPM bonds: bond-bpm_mohr.yaml.)
  {
    const int i = local(1), j = local(2);
    const double r = D + xn;
    double fforce = 0.0;
    const double e = lmp->force->bond->single(1, r * r, i, j, fforce);
    EXPECT_NEAR(fforce * -r, fx(1), 1e-9 * KN * xn);
    EXPECT_NEAR(e, 0.5 * KN * xn * xn, 1e-9 * KN * xn * xn);
    EXPECT_NEAR(lmp->force->bond->svector[0], D, 1e-15);
    EXPECT_NEAR(lmp->force->bond->svector[2], FS0 - MUP * KN * xn, 1e-9 * FS0);
  }
  // compression by the same spring
  command("displace_atoms two move " + fmtd(-2 * xn) + " 0 0 units box");
  command("run 0");
  EXPECT_NEAR(fx(1), -KN * xn, 1e-9 * KN * xn);
  EXPECT_EQ(broken(0), 0.0);
}

TEST_F(BondMohrTest, BreaksOnFirstStepBeyondXb)
{
  // atom 2 moves away at v; Xn(step k) = v dt k; Xb = 6.17e-7 lies between k = 6 and 7
  two_particles("", 1e-6, "bond_style bpm/mohr store/local brk 1 id1 id2 time mode fn fs");
  commands({"group one id 1", "group two id 2", "fix hold one move linear 0 0 0",
            "fix pull two move linear 0.1 0 0"});
  command("run 6");
  EXPECT_EQ(broken(0), 0.0) << "broke before Xn exceeded Xb";
  EXPECT_NEAR(fx(1), KN * 6e-7, 1e-6 * KN * 6e-7);
  command("run 1");
  EXPECT_EQ(broken(0), 1.0) << "did not break on the first step with Xn > Xb";
  EXPECT_EQ(broken(1), 1.0);    // tension
  EXPECT_EQ(broken(2), 0.0);
  // the failure record: ids, step, mode 1 (tension), Fn = Kn Xn at failure (Xn = 7e-7)
  auto *rec = lmp->modify->get_fix_by_id("brk");
  ASSERT_NE(rec, nullptr);
  ASSERT_EQ(rec->size_local_rows, 1);
  double **row = rec->array_local;
  EXPECT_EQ(row[0][0], 1.0);
  EXPECT_EQ(row[0][1], 2.0);
  EXPECT_EQ(row[0][2], 7.0);
  EXPECT_EQ(row[0][3], 1.0);
  EXPECT_NEAR(row[0][4], KN * 7e-7, 1e-6 * KN * 7e-7);
  EXPECT_NEAR(row[0][5], 0.0, 1e-9);
  // after breaking, tension gives zero force (pair is compression-only)
  EXPECT_EQ(fx(1), 0.0);
  command("run 5");
  EXPECT_EQ(fx(1), 0.0);
}

TEST_F(BondMohrTest, RateDelaysBreakUntilOverstressDamageReachesOne)
{
  // rate tau gmax, Eq. (R1): beyond Xb the bond survives while
  // D = sum over steps of (Xn/Xb - 1) dt / tau stays below 1; Xn(k) = v dt k
  const double dt = 1e-6, v = 0.1, tau = 1e-6;
  int kbreak = 0;
  double dmg = 0.0;
  for (int k = 1; k < 100 && kbreak == 0; k++) {
    const double g = v * dt * k / XB;
    if (g > 1.0) dmg += (g - 1.0) * dt / tau;
    if (dmg >= 1.0) kbreak = k;
  }
  ASSERT_GT(kbreak, 7) << "the hand sum should outlast the static break at step 7";
  const std::string micro = "bond_coeff 1 micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(XB) +
      " " + fmtd(FS0) + " " + fmtd(MUP);
  two_particles(micro + " rate " + fmtd(tau) + " 0", dt);
  commands({"group one id 1", "group two id 2", "fix hold one move linear 0 0 0",
            "fix pull two move linear " + fmtd(v) + " 0 0"});
  command("run " + std::to_string(kbreak - 1));
  EXPECT_EQ(broken(0), 0.0) << "broke before the overstress damage reached 1";
  // still bonded beyond Xb: the spring carries Kn Xn above the static strength
  EXPECT_NEAR(fx(1), KN * v * dt * (kbreak - 1), 1e-6 * KN * v * dt * kbreak);
  command("run 1");
  EXPECT_EQ(broken(0), 1.0) << "did not break on step " << kbreak;
  EXPECT_EQ(broken(1), 1.0);    // tension
}

TEST_F(BondMohrTest, RateCapBreaksAtGmax)
{
  // tau so long that D never reaches 1: the bond breaks on the first step with
  // Xn / Xb > gmax = 1.3, i.e. Xn > 8.02e-7: step 9 at 1e-7 per step
  const std::string micro = "bond_coeff 1 micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(XB) +
      " " + fmtd(FS0) + " " + fmtd(MUP);
  two_particles(micro + " rate 1.0 1.3", 1e-6);
  commands({"group one id 1", "group two id 2", "fix hold one move linear 0 0 0",
            "fix pull two move linear 0.1 0 0"});
  command("run 8");
  EXPECT_EQ(broken(0), 0.0);
  command("run 1");
  EXPECT_EQ(broken(0), 1.0);
  // the coefficients are kept per bond type
  auto *tau = static_cast<double *>(lmp->force->bond->extract("tau", dim));
  auto *gmax = static_cast<double *>(lmp->force->bond->extract("gmax", dim));
  ASSERT_NE(tau, nullptr);
  EXPECT_EQ(tau[1], 1.0);
  EXPECT_EQ(gmax[1], 1.3);
}

TEST_F(BondMohrTest, ShearCapBreaksShearOverstressAtGs)
{
  // rate 1.0 10 shearcap 1.3, sheared at 1e-7 m a step: |Fs| = Ks s passes
  // 1.3 Fs_max (Fs_max = Fs0 - mu_p Kn Xn, Xn = s^2 / 2D: 1.6e-4 of Fs0 at
  // the break) between steps 44 and 45; without the shearcap the cap is
  // gmax = 10 and the bond holds
  const std::string micro = "bond_coeff 1 micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(XB) +
      " " + fmtd(FS0) + " " + fmtd(MUP);
  for (const bool capped : {true, false}) {
    two_particles(micro + " rate 1.0 10" + (capped ? " shearcap 1.3" : ""), 1e-6);
    commands({"group one id 1", "group two id 2", "fix hold one move linear 0 0 0",
              "fix shear two move linear 0 0.1 0"});
    command("run 44");
    EXPECT_EQ(broken(0), 0.0) << (capped ? "capped" : "uncapped") << ": broke below 1.3 Fs_max";
    command("run 1");
    EXPECT_EQ(broken(0), capped ? 1.0 : 0.0) << (capped ? "capped" : "uncapped") << " at step 45";
    if (capped) EXPECT_EQ(broken(2), 1.0);    // shear
    command("clear");
  }
  // the shearcap survives a restart file
  two_particles(micro + " rate 1.0 10 shearcap 1.3", 1e-6);
  const std::string rfile = "shearcap_" + std::to_string(::getpid()) + ".restart";
  commands({"write_restart " + rfile, "clear", "read_restart " + rfile});
  std::remove(rfile.c_str());
  auto *gs = static_cast<double *>(lmp->force->bond->extract("gmaxs", dim));
  ASSERT_NE(gs, nullptr);
  EXPECT_EQ(gs[1], 1.3);
}

TEST_F(BondMohrTest, SoftenFollowsLinearEnvelopeAndBreaksAtGc)
{
  // soften Gf, Eqs. (S1)-(S3): gc = Gf d^2 / (2 Kn Xb^2) = 3 for d = D; pulled at
  // 1e-7 per step the bond is on the softening branch from step 7 and breaks on
  // the first step with Xn >= 3 Xb = 1.851e-6 (step 19)
  const double gc = 3.0;
  const double gf = gc * 2.0 * KN * XB * XB / (D * D);
  const std::string micro = "bond_coeff 1 micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(XB) +
      " " + fmtd(FS0) + " " + fmtd(MUP);
  two_particles(micro + " soften " + fmtd(gf), 1e-6);
  commands({"group one id 1", "group two id 2", "fix hold one move linear 0 0 0",
            "fix pull two move linear 0.1 0 0"});
  // the envelope by hand: Kn Xn up to Xb, then Kn Xb (gc - g) / (gc - 1), g = Xn / Xb
  auto envelope = [&](double xn) {
    const double g = xn / XB;
    return g <= 1.0 ? KN * xn : KN * XB * (gc - g) / (gc - 1.0);
  };
  for (int k : {5, 12, 18}) {
    command("run " + std::to_string(k == 5 ? 5 : k == 12 ? 7 : 6));
    EXPECT_EQ(broken(0), 0.0) << "broke before Xn reached gc Xb (step " << k << ")";
    EXPECT_NEAR(fx(1), envelope(1e-7 * k), 1e-6 * KN * XB) << "step " << k;
  }
  // unload to Xn = 0.6e-6 (kappa = 1.8e-6 / Xb): secant, F = F_env(kappa) Xn / (kappa Xb)
  command("unfix pull");
  command("displace_atoms two move " + fmtd(-1.2e-6) + " 0 0 units box");
  command("run 0");
  EXPECT_NEAR(fx(1), envelope(1.8e-6) * 0.6e-6 / 1.8e-6, 1e-6 * KN * XB);
  EXPECT_NEAR(lmp->force->bond->energy, 0.5 * envelope(1.8e-6) * 0.6e-6 * 0.6e-6 / 1.8e-6,
              1e-6 * KN * XB * XB);
  // single() reports the same softened force: fforce * del on atom 1, del = -(D + xn)
  {
    const double r = D + 0.6e-6;
    double fforce = 0.0;
    lmp->force->bond->single(1, r * r, local(1), local(2), fforce);
    EXPECT_NEAR(fforce * -r, fx(1), 1e-6 * KN * XB);
  }
  // a closed crack bears compression at the full stiffness (S3)
  command("displace_atoms two move " + fmtd(-0.9e-6) + " 0 0 units box");
  command("run 0");
  EXPECT_NEAR(fx(1), -KN * 0.3e-6, 1e-6 * KN * XB);
  // reload: the bond follows the secant back to kappa, then the envelope, and breaks at gc Xb
  command("displace_atoms two move " + fmtd(0.3e-6 + 1.8e-6) + " 0 0 units box");
  command("fix pull two move linear 0.1 0 0");
  command("run 1");    // Xn = 1.9e-6 >= 1.851e-6
  EXPECT_EQ(broken(0), 1.0) << "did not break at Xn >= gc Xb";
  EXPECT_EQ(broken(1), 1.0);    // tension
  auto *gfs = static_cast<double *>(lmp->force->bond->extract("gf", dim));
  ASSERT_NE(gfs, nullptr);
  EXPECT_EQ(gfs[1], gf);
}

TEST_F(BondMohrTest, SoftenBelowTheBrittleEnergyBreaksAtTheStrength)
{
  // Gf giving gc = 0.5 < 1: no softening branch, the bond breaks on step 7 as without soften
  const double gf = 0.5 * 2.0 * KN * XB * XB / (D * D);
  const std::string micro = "bond_coeff 1 micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(XB) +
      " " + fmtd(FS0) + " " + fmtd(MUP);
  two_particles(micro + " soften " + fmtd(gf), 1e-6);
  commands({"group one id 1", "group two id 2", "fix hold one move linear 0 0 0",
            "fix pull two move linear 0.1 0 0"});
  command("run 6");
  EXPECT_EQ(broken(0), 0.0);
  EXPECT_NEAR(fx(1), KN * 6e-7, 1e-6 * KN * 6e-7);
  command("run 1");
  EXPECT_EQ(broken(0), 1.0);
}

TEST_F(BondMohrTest, ShearBreaksAtMohrCoulombStrength)
{
  // compress by c (Fn = -Kn c), then slide atom 2 along y at v:
  // |Fs| = Ks v dt k; break at the first k with Ks v dt k > Fs0 - mu_p Fn
  const double c = 2e-7, v = 0.2, dt = 1e-6;
  two_particles("", dt);
  command("run 0");
  commands({"group one id 1", "group two id 2", "displace_atoms two move " + fmtd(-c) + " 0 0 units box",
            "fix hold one move linear 0 0 0", "fix slide two move linear 0 " + fmtd(v) + " 0"});
  const double fn = -KN * c;
  const double fsmax = FS0 - MUP * fn;    // Eq. (5)
  const int kbreak = static_cast<int>(std::floor(fsmax / (KS * v * dt))) + 1;
  ASSERT_GT(kbreak, 5);
  // keep the hand value clear of a step boundary
  const double frac = fsmax / (KS * v * dt) - (kbreak - 1);
  ASSERT_GT(frac, 0.01);
  ASSERT_LT(frac, 0.99);
  command("run " + std::to_string(kbreak - 1));
  EXPECT_EQ(broken(0), 0.0) << "broke before |Fs| exceeded Fs0 - mu_p Fn";
  // tangential part of the force on atom 1 is the shear spring Ks |Xs|
  {
    double **x = lmp->atom->x, **f = lmp->atom->f;
    const int i = local(1), j = local(2);
    double n[3], fn1 = 0.0, r = 0.0;
    for (int k = 0; k < 3; k++) r += (x[i][k] - x[j][k]) * (x[i][k] - x[j][k]);
    r = std::sqrt(r);
    for (int k = 0; k < 3; k++) n[k] = (x[i][k] - x[j][k]) / r;
    for (int k = 0; k < 3; k++) fn1 += f[i][k] * n[k];
    double ft2 = 0.0;
    for (int k = 0; k < 3; k++) ft2 += (f[i][k] - fn1 * n[k]) * (f[i][k] - fn1 * n[k]);
    EXPECT_NEAR(std::sqrt(ft2), KS * v * dt * (kbreak - 1), 1e-5 * fsmax);
    EXPECT_NEAR(fn1, KN * (D - r), 1e-6 * KN * c);    // compression pushes atom 1 away
  }
  command("run 1");
  EXPECT_EQ(broken(0), 1.0);
  EXPECT_EQ(broken(2), 1.0) << "failure mode should be shear";
}

TEST_F(BondMohrTest, SlidingFrictionAfterBreak)
{
  two_particles("", 1e-6);
  slide_after_break(MUP);
}

TEST_F(BondMohrTest, SlidingFrictionKeywordOverridesMuP)
{
  // pair_coeff ... friction mu_c replaces Eq. (11)'s mu_p in Eq. (6); the
  // bond's own Mohr-Coulomb mu_p is untouched
  two_particles("", 1e-6);
  command("pair_coeff * * macro 30e9 0.15 0.5 friction 0.45");
  auto *mup = static_cast<double **>(lmp->force->pair->extract("mu_p", dim));
  ASSERT_NE(mup, nullptr);
  EXPECT_DOUBLE_EQ(mup[1][1], 0.45);
  command("pair_coeff * * micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(MUP) + " friction 0.45");
  slide_after_break(0.45);
}

// pair_coeff ... rolling mu_r: two unbonded spheres of diameter D overlapping
// by c along x, atom 1 spinning with w about an axis (no bond, zero shear
// history): the torque pair M = min(mu_r R* Kn c, I* |w_r| / dt) against
// the relative rolling rate w_r = (w_1 - w_2) minus its part along n
// (pair_mohr_contact.cpp header); no force beyond the normal spring
TEST_F(BondMohrTest, RollingFrictionTorqueByHand)
{
  const double c = 1e-6, dt = 1e-6, mur = 0.3, rho = 2380;
  commands({"units si", "atom_style bpm/sphere", "boundary f f f", "newton on off",
            "comm_modify vel yes", "region box block -0.1 0.1 -0.1 0.1 -0.1 0.1", "create_box 1 box",
            "create_atoms 1 single 0 0 0", "create_atoms 1 single " + fmtd(D - c) + " 0 0",
            "set type 1 diameter " + fmtd(D), "set type 1 density " + fmtd(rho), "pair_style mohr/contact",
            "pair_coeff * * micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(MUP) + " rolling " + fmtd(mur),
            "timestep " + fmtd(dt)});
  auto *mr = static_cast<double **>(lmp->force->pair->extract("mu_r", dim));
  ASSERT_NE(mr, nullptr);
  EXPECT_DOUBLE_EQ(mr[1][1], mur);
  const double r = D / 2, m = rho * M_PI / 6 * D * D * D;
  const double istar = 0.5 * 0.4 * m * r * r;    // I* = I / 2 for equal spheres
  const double mcap = mur * (r / 2) * KN * c;     // mu_r R* Kn c, R* = R / 2
  const double wlim = mcap * dt / istar;          // below this rate the cap acts
  auto torque_z = [&](int tag) { return lmp->atom->torque[local(tag)][2]; };
  // rolling faster than wlim: the full rolling friction
  command("set atom 1 omega 0 0 " + fmtd(10 * wlim));
  command("run 0 post no");
  EXPECT_NEAR(torque_z(1), -mcap, 1e-9 * mcap);
  EXPECT_NEAR(torque_z(2), mcap, 1e-9 * mcap);
  EXPECT_NEAR(lmp->atom->f[local(1)][0], -KN * c, 1e-9 * KN * c);    // pushed away from atom 2
  EXPECT_NEAR(lmp->atom->f[local(1)][1], 0.0, 1e-12 * KN * c);
  // slower: the torque that stops the relative rolling in one step
  command("set atom 1 omega 0 0 " + fmtd(0.25 * wlim));
  command("run 0 post no");
  EXPECT_NEAR(torque_z(1), -istar * 0.25 * wlim / dt, 1e-9 * mcap);
  EXPECT_NEAR(torque_z(2), istar * 0.25 * wlim / dt, 1e-9 * mcap);
  // both spinning alike: no relative rolling, no torque
  command("set atom 2 omega 0 0 " + fmtd(0.25 * wlim));
  command("run 0 post no");
  EXPECT_NEAR(torque_z(1), 0.0, 1e-12 * mcap);
  // twisting about the normal is not rolling
  command("set atom 2 omega 0 0 0");
  command("set atom 1 omega " + fmtd(10 * wlim) + " 0 0");
  command("run 0 post no");
  EXPECT_NEAR(torque_z(1), 0.0, 1e-12 * mcap);
  EXPECT_NEAR(lmp->atom->torque[local(1)][0], 0.0, 1e-12 * mcap);
  // mu_r survives a restart file
  const std::string rfile = "rolling_" + std::to_string(::getpid()) + ".restart";
  commands({"write_restart " + rfile, "clear", "read_restart " + rfile});
  std::remove(rfile.c_str());
  mr = static_cast<double **>(lmp->force->pair->extract("mu_r", dim));
  ASSERT_NE(mr, nullptr);
  EXPECT_DOUBLE_EQ(mr[1][1], mur);
  command("set atom 1 omega 0 0 " + fmtd(10 * wlim));
  command("set atom 2 omega 0 0 0");
  command("run 0 post no");
  EXPECT_NEAR(torque_z(1), -mcap, 1e-9 * mcap) << "after read_restart";
  // mu_r = 0 (the default): no rolling torque
  command("pair_coeff * * micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(MUP));
  command("set atom 1 omega 0 0 " + fmtd(10 * wlim));
  command("run 0 post no");
  EXPECT_NEAR(torque_z(1), 0.0, 1e-12 * mcap);
}

// rolling friction stops a sphere rolling on a held one: it comes to rest
// (its relative rolling rate decays to zero, no chatter), where without it
// the spin is kept
TEST_F(BondMohrTest, RollingFrictionBringsSpinToRest)
{
  const double c = 1e-6, dt = 1e-7;
  for (double mur : {0.0, 0.3}) {
    commands({"clear", "units si", "atom_style bpm/sphere", "boundary f f f", "newton on off",
              "comm_modify vel yes", "region box block -0.1 0.1 -0.1 0.1 -0.1 0.1", "create_box 1 box",
              "create_atoms 1 single 0 0 0", "create_atoms 1 single " + fmtd(D - c) + " 0 0",
              "set type 1 diameter " + fmtd(D), "set type 1 density 2380", "pair_style mohr/contact",
              "pair_coeff * * micro " + fmtd(KN) + " 0 " + fmtd(MUP) + " rolling " + fmtd(mur),
              "group one id 1", "group two id 2", "fix hold one setforce 0 0 0", "fix keep two setforce 0 0 0",
              "fix integ all nve/sphere", "velocity all set 0 0 0", "set atom 2 omega 0 0 50",
              "timestep " + fmtd(dt), "run 2000 post no"});
    const double w2 = lmp->atom->omega[local(2)][2], w1 = lmp->atom->omega[local(1)][2];
    if (mur == 0.0) {
      EXPECT_NEAR(w2, 50.0, 1e-9) << "no rolling friction: the spin is kept (Ks = 0, no shear force)";
    } else {
      EXPECT_NEAR(w2 - w1, 0.0, 1e-9) << "rolling friction: the relative rolling stops";
      EXPECT_NEAR(w1 + w2, 50.0, 1e-6) << "the torque pair keeps the total spin (equal spheres)";
    }
  }
}

// pair_coeff ... rollspring mu_r eta_r (Ai et al. 2011, model C): two equal
// unbonded spheres of diameter D overlapping by c along x, no shear spring
// (Ks 0), atom 1 spinning at w about z, one-step runs without an integrator
// (each advances the history once). By hand, R* = D / 4, k_r = 2.25 Kn mu_r^2
// R*^2, I_r = 1.4 m R^2 / 2, the dashpot eta_r 2 sqrt(I_r k_r): after n steps
// the spring torque on 1 is M_k = -n k_r w dt, the torque on 1 M_k - C_r w,
// on 2 its opposite; at rest the spring keeps its moment (model A has none);
// it stops at mu_r R* Kn c without the dashpot; energy 0.5 Kn c^2 + M_k^2 / 2 k_r
TEST_F(BondMohrTest, RollingSpringTorqueByHand)
{
  const double c = 1e-6, dt = 1e-6, mur = 0.3, eta = 0.2, rho = 2380;
  commands({"units si", "atom_style bpm/sphere", "boundary f f f", "newton on off",
            "comm_modify vel yes", "region box block -0.1 0.1 -0.1 0.1 -0.1 0.1", "create_box 1 box",
            "create_atoms 1 single 0 0 0", "create_atoms 1 single " + fmtd(D - c) + " 0 0",
            "set type 1 diameter " + fmtd(D), "set type 1 density " + fmtd(rho), "pair_style mohr/contact",
            "pair_coeff * * micro " + fmtd(KN) + " 0 " + fmtd(MUP) + " rollspring " + fmtd(mur) + " " +
                fmtd(eta),
            "timestep " + fmtd(dt)});
  const double r = D / 2, rstar = r / 2, m = rho * M_PI / 6 * D * D * D;
  const double kr = 2.25 * KN * mur * mur * rstar * rstar, ir = 0.5 * 1.4 * m * r * r;
  const double cr = eta * 2.0 * std::sqrt(ir * kr), mcap = mur * rstar * KN * c;
  const double w = 0.1 * mcap / (kr * dt);    // a tenth of the limit a step
  auto torque_z = [&](int tag) { return lmp->atom->torque[local(tag)][2]; };
  command("set atom 1 omega 0 0 " + fmtd(w));
  command("run 1 post no");
  EXPECT_NEAR(torque_z(1), -kr * w * dt - cr * w, 1e-9 * mcap);
  EXPECT_NEAR(torque_z(2), kr * w * dt + cr * w, 1e-9 * mcap);
  command("run 1 post no");
  EXPECT_NEAR(torque_z(1), -2 * kr * w * dt - cr * w, 1e-9 * mcap) << "the spring accumulates";
  command("set atom 1 omega 0 0 0");
  command("run 1 post no");
  const double mk = -2 * kr * w * dt;
  EXPECT_NEAR(torque_z(1), mk, 1e-9 * mcap) << "at rest the spring holds its moment";
  EXPECT_NEAR(torque_z(2), -mk, 1e-9 * mcap);
  EXPECT_NEAR(lmp->force->pair->eng_vdwl, 0.5 * KN * c * c + 0.5 * mk * mk / kr, 1e-9 * KN * c * c);
  // ten times the limit's rate: held at mu_r R* Kn c, no dashpot
  command("set atom 1 omega 0 0 " + fmtd(100 * w));
  command("run 1 post no");
  EXPECT_NEAR(torque_z(1), -mcap, 1e-9 * mcap);
  command("set atom 1 omega 0 0 0");
  // the history (the spring's moment) and eta_r survive a restart file
  const std::string rfile = "rollspring_" + std::to_string(::getpid()) + ".restart";
  commands({"write_restart " + rfile, "clear", "read_restart " + rfile});
  std::remove(rfile.c_str());
  auto *pe = static_cast<double **>(lmp->force->pair->extract("roll_eta", dim));
  ASSERT_NE(pe, nullptr);
  EXPECT_DOUBLE_EQ(pe[1][1], eta);
  command("run 0 post no");
  EXPECT_NEAR(torque_z(1), -mcap, 1e-9 * mcap) << "after read_restart";
  // the partner's copy: the shear and the spring's moment change sign, delta_p not
  double src[7] = {1, 2, 3, 4, 5, 6, 7}, dst[7] = {0, 0, 0, 0, 0, 0, 0};
  lmp->force->pair->transfer_history(src, dst, 1, 1);
  const double want[7] = {-1, -2, -3, 4, -5, -6, -7};
  for (int k = 0; k < 7; k++) EXPECT_DOUBLE_EQ(dst[k], want[k]) << k;
  // the history's size is fixed at the first run: C to A keeps it (model A,
  // no moment at rest), A to C afterwards is refused
  command("pair_coeff * * micro " + fmtd(KN) + " 0 " + fmtd(MUP) + " rolling " + fmtd(mur));
  command("run 0 post no");
  EXPECT_NEAR(torque_z(1), 0.0, 1e-12 * mcap) << "model A: no moment at rest";
  commands({"clear", "units si", "atom_style bpm/sphere", "region box block -0.1 0.1 -0.1 0.1 -0.1 0.1",
            "create_box 1 box", "comm_modify vel yes", "create_atoms 1 single 0 0 0",
            "set type 1 diameter " + fmtd(D), "pair_style mohr/contact",
            "pair_coeff * * micro " + fmtd(KN) + " 0 " + fmtd(MUP) + " rolling " + fmtd(mur), "run 0 post no",
            "pair_coeff * * micro " + fmtd(KN) + " 0 " + fmtd(MUP) + " rollspring " + fmtd(mur) + " 0.1"});
  TEST_FAILURE("holds 4 values a contact and pair_coeff now asks for 7", command("run 0 post no"));
}

// a fast-spinning sphere touching a free one: the rolling spring slips at
// its limit (k_r 192 N m/rad reaches it in one step at 5000 rad/s), then the
// relative rolling rings (period 2 pi sqrt(I / 2 k_r), 36 us) and the
// dashpot takes it out; the torque pair keeps the total
// spin (equal spheres) and the spring ends unloaded (no torque left)
TEST_F(BondMohrTest, RollingSpringBringsSpinToRest)
{
  const double c = 1e-6, dt = 1e-7, mur = 0.3;
  commands({"units si", "atom_style bpm/sphere", "boundary f f f", "newton on off", "comm_modify vel yes",
            "region box block -0.1 0.1 -0.1 0.1 -0.1 0.1", "create_box 1 box", "create_atoms 1 single 0 0 0",
            "create_atoms 1 single " + fmtd(D - c) + " 0 0", "set type 1 diameter " + fmtd(D),
            "set type 1 density 2380", "pair_style mohr/contact",
            "pair_coeff * * micro " + fmtd(KN) + " 0 " + fmtd(MUP) + " rollspring " + fmtd(mur) + " 0.3",
            "fix hold all setforce 0 0 0", "fix integ all nve/sphere", "velocity all set 0 0 0",
            "set atom 2 omega 0 0 5000", "timestep " + fmtd(dt), "run 20 post no"});
  const double mcap = mur * (D / 4) * KN * c;
  EXPECT_NEAR(std::fabs(lmp->atom->torque[local(2)][2]), mcap, 1e-9 * mcap) << "slipping at the limit";
  command("run 100000 post no");
  const double w2 = lmp->atom->omega[local(2)][2], w1 = lmp->atom->omega[local(1)][2];
  EXPECT_NEAR(w2 - w1, 0.0, 1e-6) << "the relative rolling stops";
  EXPECT_NEAR(w1 + w2, 5000.0, 1e-8) << "the torque pair keeps the total spin";
  EXPECT_NEAR(lmp->atom->torque[local(2)][2], 0.0, 1e-3 * mcap);
}

// pair_coeff ... crush F_c lock: two unbonded spheres of diameter D along x,
// atom 2 displaced by hand between one-step runs (no integrator): the
// elastic-perfectly plastic normal law of pair_mohr_contact.cpp's header,
// F = Kn (c - delta_p) <= F_c, delta_p <= lock D/2, computed by hand
TEST_F(BondMohrTest, CrushCapsContactForceAndKeepsPlasticOverlap)
{
  const double fc = 50.0, lock = 0.01;    // F_c = 50 N: Kn c reaches it at c = 3.3e-7 m
  const double dlock = lock * D / 2;       // 5e-5 m of plastic overlap at most
  two_unbonded("crush " + fmtd(fc) + " " + fmtd(lock));
  auto *pc = static_cast<double **>(lmp->force->pair->extract("crush", dim));
  auto *pl = static_cast<double **>(lmp->force->pair->extract("lock", dim));
  ASSERT_NE(pc, nullptr);
  ASSERT_NE(pl, nullptr);
  EXPECT_DOUBLE_EQ(pc[1][1], fc);
  EXPECT_DOUBLE_EQ(pl[1][1], lock);
  // elastic below the cap
  const double c1 = 2e-7;
  overlap_to(c1);
  EXPECT_NEAR(fx(1), -KN * c1, 1e-9 * KN * c1);
  EXPECT_NEAR(fx(2), KN * c1, 1e-9 * KN * c1);
  // beyond it: the force stays at F_c, the excess becomes plastic
  const double c2 = 2e-6, dp = c2 - fc / KN;
  overlap_to(c2);
  EXPECT_NEAR(fx(1), -fc, 1e-9 * fc);
  // unloading is elastic from delta_p
  const double c3 = c2 - 1e-7;
  overlap_to(c3);
  EXPECT_NEAR(fx(1), -KN * (c3 - dp), 1e-6 * fc);
  // below delta_p the pair touches without force
  overlap_to(0.5 * dp);
  EXPECT_NEAR(fx(1), 0.0, 1e-9 * fc);
  // reloading is elastic again, up to F_c at the old overlap
  overlap_to(c3);
  EXPECT_NEAR(fx(1), -KN * (c3 - dp), 1e-6 * fc) << "delta_p kept while the spheres overlap";
  // the plastic overlap survives a restart file (fix NEIGH_HISTORY's 4th value)
  const std::string rfile = "crush_" + std::to_string(::getpid()) + ".restart";
  commands({"write_restart " + rfile, "clear", "read_restart " + rfile, "group two id 2"});
  std::remove(rfile.c_str());
  pc = static_cast<double **>(lmp->force->pair->extract("crush", dim));
  ASSERT_NE(pc, nullptr);
  EXPECT_DOUBLE_EQ(pc[1][1], fc);
  command("run 1 post no");
  EXPECT_NEAR(fx(1), -KN * (c3 - dp), 1e-6 * fc) << "after read_restart";
  // past the lock the crushed pair is elastic again: F = Kn (c - lock R)
  const double c5 = dlock + 10 * fc / KN;
  overlap_to(c5);
  EXPECT_NEAR(fx(1), -KN * (c5 - dlock), 1e-6 * KN * (c5 - dlock));
  EXPECT_GT(std::fabs(fx(1)), 9 * fc);
  // apart, then back: a new contact, elastic from zero
  overlap_to(-1e-4);
  EXPECT_NEAR(fx(1), 0.0, 1e-12);
  overlap_to(c1);
  EXPECT_NEAR(fx(1), -KN * c1, 1e-9 * KN * c1) << "the history is reset when the spheres part";
  // macro: F_c = sigma_c d^2 with d = R_1 + R_2 = D
  const double sigma = 4e5;
  command("pair_coeff * * macro 30e9 0.15 0.5 crush " + fmtd(sigma) + " 0.5");
  overlap_to(1e-5);
  EXPECT_NEAR(fx(1), -sigma * D * D, 1e-9 * sigma * D * D);
  // without crush (the default) the contact is elastic
  command("pair_coeff * * micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(MUP));
  overlap_to(c2);
  EXPECT_NEAR(fx(1), -KN * c2, 1e-9 * KN * c2);
}

// pair_coeff ... crush F_c lock harden h: the yield force rises linearly
// from F_c to (1 + h) F_c at the lock (pair_mohr_contact.cpp's header):
// loading to c, Kn (c - delta_p) = F_c (1 + h delta_p / delta_L) gives
// delta_p = (Kn c - F_c) / (Kn + h F_c / delta_L), computed here by hand
TEST_F(BondMohrTest, CrushHardensLinearlyToTheLock)
{
  const double fc = 50.0, lock = 0.01, h = 3.0;
  const double dlock = lock * D / 2;      // 5e-5 m
  const double slope = h * fc / dlock;    // dF_y / d delta_p = 3e6 N/m
  two_unbonded("crush " + fmtd(fc) + " " + fmtd(lock) + " harden " + fmtd(h));
  auto *ph = static_cast<double **>(lmp->force->pair->extract("harden", dim));
  ASSERT_NE(ph, nullptr);
  EXPECT_DOUBLE_EQ(ph[1][1], h);
  // elastic below F_c, as without hardening
  overlap_to(2e-7);
  EXPECT_NEAR(fx(1), -KN * 2e-7, 1e-9 * KN * 2e-7);
  // crushing: the force is the hardened yield force of the plastic overlap
  const double c2 = 2e-5, dp2 = (KN * c2 - fc) / (KN + slope);
  ASSERT_LT(dp2, dlock);
  overlap_to(c2);
  EXPECT_NEAR(fx(1), -(fc + slope * dp2), 1e-9 * fc);
  EXPECT_NEAR(fx(1), -KN * (c2 - dp2), 1e-9 * fc) << "on the elastic line from delta_p";
  EXPECT_GT(std::fabs(fx(1)), 1.5 * fc) << "above the perfectly plastic cap";
  // unloading is elastic from delta_p, reloading meets the yield force where it left it
  const double c3 = c2 - 3e-7;    // the elastic part of c2 is (F_c + slope dp2) / Kn = 7.1e-7 m
  ASSERT_GT(c3, dp2);
  overlap_to(c3);
  EXPECT_NEAR(fx(1), -KN * (c3 - dp2), 1e-6 * fc);
  overlap_to(c2);
  EXPECT_NEAR(fx(1), -(fc + slope * dp2), 1e-6 * fc);
  // the hardening survives a restart file (the coefficient and delta_p)
  const std::string rfile = "harden_" + std::to_string(::getpid()) + ".restart";
  commands({"write_restart " + rfile, "clear", "read_restart " + rfile, "group two id 2"});
  std::remove(rfile.c_str());
  ph = static_cast<double **>(lmp->force->pair->extract("harden", dim));
  ASSERT_NE(ph, nullptr);
  EXPECT_DOUBLE_EQ(ph[1][1], h);
  command("run 1 post no");
  EXPECT_NEAR(fx(1), -(fc + slope * dp2), 1e-6 * fc) << "after read_restart";
  // further loading hardens further, and at the lock the yield force is (1 + h) F_c
  const double c4 = 4e-5, dp4 = (KN * c4 - fc) / (KN + slope);
  overlap_to(c4);
  EXPECT_NEAR(fx(1), -(fc + slope * dp4), 1e-9 * fc);
  const double cl = dlock + (1 + h) * fc / KN;    // delta_p reaches the lock exactly here
  overlap_to(cl);
  EXPECT_NEAR(fx(1), -(1 + h) * fc, 1e-6 * fc);
  // past the lock the pair is elastic again: F = Kn (c - delta_L)
  const double c5 = cl + 1e-5;
  overlap_to(c5);
  EXPECT_NEAR(fx(1), -KN * (c5 - dlock), 1e-6 * KN * (c5 - dlock));
}

// pair_coeff ... crush sigma_c lock crushsize d0 m: the crushing force of a
// pair of diameter d = R_1 + R_2 is sigma_c (d / d0)^-m d^2 (macro; micro:
// F_c (d / d0)^-m), by hand for two sizes; the coefficients survive a
// restart file; m = 0 is the plain crushing
TEST_F(BondMohrTest, CrushSizeMakesSmallerGrainsStronger)
{
  const double sigma = 4e5, d0 = 2 * D, m = 1.5;
  two_unbonded("");
  command("pair_coeff * * macro 30e9 0.15 0.5 crush " + fmtd(sigma) + " 0.5 crushsize " + fmtd(d0) + " " + fmtd(m));
  auto *pd = static_cast<double **>(lmp->force->pair->extract("crush_d0", dim));
  auto *pm = static_cast<double **>(lmp->force->pair->extract("crush_m", dim));
  ASSERT_NE(pd, nullptr);
  ASSERT_NE(pm, nullptr);
  EXPECT_DOUBLE_EQ(pd[1][1], d0);
  EXPECT_DOUBLE_EQ(pm[1][1], m);
  // d = D = d0 / 2: the strength is 2^1.5 = 2.83 times sigma_c
  const double fc = sigma * std::pow(0.5, -m) * D * D;
  overlap_to(1e-5);
  EXPECT_NEAR(fx(1), -fc, 1e-9 * fc);
  EXPECT_GT(std::fabs(fx(1)), 2.8 * sigma * D * D) << "stronger than the unscaled sigma_c d^2";
  // it survives a restart file
  const std::string rfile = "crushsize_" + std::to_string(::getpid()) + ".restart";
  commands({"write_restart " + rfile, "clear", "read_restart " + rfile, "group two id 2"});
  std::remove(rfile.c_str());
  pd = static_cast<double **>(lmp->force->pair->extract("crush_d0", dim));
  pm = static_cast<double **>(lmp->force->pair->extract("crush_m", dim));
  EXPECT_DOUBLE_EQ(pd[1][1], d0);
  EXPECT_DOUBLE_EQ(pm[1][1], m);
  command("run 1 post no");
  EXPECT_NEAR(fx(1), -fc, 1e-9 * fc) << "after read_restart";
  // micro: the force F_c itself scales, here at d = d0 / 2 with m = 1
  command("pair_coeff * * micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(MUP) + " crush 50 0.5 crushsize " +
          fmtd(d0) + " 1");
  overlap_to(at + 2e-5);
  EXPECT_NEAR(fx(1), -100.0, 1e-9 * 100.0);
  // m = 0: no size effect
  command("pair_coeff * * micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(MUP) + " crush 50 0.5 crushsize " +
          fmtd(d0) + " 0");
  overlap_to(at + 2e-5);
  EXPECT_NEAR(fx(1), -50.0, 1e-9 * 50.0);
}

// a restart file of layout -2 (confine, no crushsize; written by
// tests/fixtures/restart/make_layout2.in): read without the size effect,
// the other coefficients as written
TEST_F(BondMohrTest, Layout2RestartReadsWithoutCrushSize)
{
  command(std::string("read_restart ") + FIXTURES + "/restart/mohr_contact_layout2.restart");
  EXPECT_DOUBLE_EQ(coeff("crush"), 50.0);
  EXPECT_DOUBLE_EQ(coeff("harden"), 3.0);
  EXPECT_DOUBLE_EQ(coeff("confine"), 0.5);
  EXPECT_DOUBLE_EQ(coeff("crush_d0"), 0.0);
  EXPECT_DOUBLE_EQ(coeff("crush_m"), 0.0);
}

// a restart file of layout -3 (crushsize, no rollspring; written by
// tests/fixtures/restart/make_layout3.in after one step of two touching
// spheres): read with model A's rolling friction, no rolling spring, and
// the contact history of 4 values a contact it was written with
TEST_F(BondMohrTest, Layout3RestartReadsWithoutRollSpring)
{
  command(std::string("read_restart ") + FIXTURES + "/restart/mohr_contact_layout3.restart");
  EXPECT_DOUBLE_EQ(coeff("mu_r"), 0.3);
  EXPECT_DOUBLE_EQ(coeff("crush_d0"), 0.01);
  EXPECT_DOUBLE_EQ(coeff("crush_m"), 0.5);
  EXPECT_DOUBLE_EQ(coeff("roll_eta"), 0.0);
  commands({"comm_modify vel yes", "run 1 post no"});
  auto fixes = lmp->modify->get_fix_by_style("^NEIGH_HISTORY$");
  ASSERT_EQ(fixes.size(), 1u);
  EXPECT_EQ(static_cast<LAMMPS_NS::FixNeighHistory *>(fixes[0])->get_dnum(), 4);
  EXPECT_NEAR(lmp->atom->f[local(1)][0], -50.0, 1e-9 * 50.0) << "the overlap 1e-5 m crushes at F_c = 50 N (d = d0)";
}

// pair_coeff ... crush F_c lock confine k: the yield force rises with the
// pair's confinement, F_0 = F_c + k p d^2, p the mean of the two spheres'
// particle stresses p_i = a Fn / (4 pi R^3) (lever arm a = R - c / 2) of the
// step before (mohr_contact_model.h). Two unbonded spheres, atom 2 displaced
// by hand between one-step runs: each `run 1` is a setup (forces with the
// confinement in use, no history change) and one step (the confinement of
// the setup's forces, then delta_p grows), so with g(c) = k D^2 a(c) / (4 pi R^3)
//   elastic at c1:  F1 = Kn c1 < F_c,     p = a(c1) F1 / (4 pi R^3)
//   crushing at c2: setup F_s = F_c + g(c1) F1, step F_2 = F_c + g(c2) F_s
TEST_F(BondMohrTest, ConfinementRaisesCrushingStrength)
{
  const double fc = 50.0, lock = 0.5, k = 2.0, R = 0.5 * D;
  const double FOUR_PI_R3 = 4.0 * M_PI * R * R * R;
  auto g = [&](double c) { return k * D * D * (R - 0.5 * c) / FOUR_PI_R3; };
  two_unbonded("crush " + fmtd(fc) + " " + fmtd(lock) + " confine " + fmtd(k));
  auto *pk = static_cast<double **>(lmp->force->pair->extract("confine", dim));
  ASSERT_NE(pk, nullptr);
  EXPECT_DOUBLE_EQ(pk[1][1], k);
  auto confinement = [&](const char *name, int tag) {
    int flag = 0, cols = 0;
    const int index = lmp->atom->find_custom(name, flag, cols);
    EXPECT_GE(index, 0) << name;
    return (index < 0) ? -1.0 : lmp->atom->dvector[index][local(tag)];
  };
  const double c1 = 2e-7, f1 = KN * c1;
  ASSERT_LT(f1, fc);
  overlap_to(c1);
  EXPECT_NEAR(fx(1), -f1, 1e-9 * f1);
  const double p1 = (R - 0.5 * c1) * f1 / FOUR_PI_R3;
  EXPECT_NEAR(confinement("mohr_confine", 1), p1, 1e-9 * p1);
  EXPECT_NEAR(confinement("mohr_confine", 2), p1, 1e-9 * p1);
  // crushing: the yield force of the confined pair, above the bare F_c
  const double c2 = 2e-5;
  const double fs = fc + g(c1) * f1, f2 = fc + g(c2) * fs;
  ASSERT_LT(f2, KN * c2);
  overlap_to(c2);
  EXPECT_NEAR(fx(1), -f2, 1e-9 * f2);
  EXPECT_GT(std::fabs(fx(1)), 1.1 * fc) << "confinement raises the crushing force";
  const double pused = (R - 0.5 * c2) * fs / FOUR_PI_R3, pnext = (R - 0.5 * c2) * f2 / FOUR_PI_R3;
  EXPECT_NEAR(confinement("mohr_confine_used", 2), pused, 1e-9 * pused);
  EXPECT_NEAR(confinement("mohr_confine", 2), pnext, 1e-9 * pnext);
  // a restart file keeps both: the setup after read_restart recomputes the
  // step's force with the confinement it had (without it, p = 0 would crush to F_c)
  const std::string rfile = "confine_" + std::to_string(::getpid()) + ".restart";
  commands({"write_restart " + rfile, "clear", "read_restart " + rfile, "group two id 2", "run 0 post no"});
  std::remove(rfile.c_str());
  EXPECT_NEAR(confinement("mohr_confine_used", 2), pused, 1e-9 * pused) << "after read_restart";
  EXPECT_NEAR(fx(1), -f2, 1e-9 * f2) << "after read_restart";
  pk = static_cast<double **>(lmp->force->pair->extract("confine", dim));
  ASSERT_NE(pk, nullptr);
  EXPECT_DOUBLE_EQ(pk[1][1], k);
  // macro form: F_0 = (sigma_c + k p) d^2 at d = D; k 0 is the bare crushing
  const double sigma = 4e5;
  command("pair_coeff * * macro 30e9 0.15 0.5 crush " + fmtd(sigma) + " 0.5 confine 0");
  overlap_to(c2 + 1e-5);
  EXPECT_NEAR(fx(1), -sigma * D * D, 1e-9 * sigma * D * D);
}

// a fix of the confinement's ID that holds other vectors is refused by name
// at the run's init (the pair looks its two vectors up once there)
TEST_F(BondMohrTest, ConfinementFixOfOtherVectorsIsRefused)
{
  two_unbonded("crush 50 0.5 confine 1");
  command("fix MOHR_CONFINE all property/atom d_other");
  TEST_FAILURE("fix MOHR_CONFINE does not hold the confinement's per-atom vectors d_mohr_confine",
               command("run 0 post no"));
}

// the confinement counts bonds too: two bonded spheres (bpm/mohr, micro
// Kn) pushed together by c carry Fn = Kn c through the bond alone (the
// bonded pair is no contact), and each sphere's particle stress is
// a Fn / (4 pi R^3) with the bond's lever arm a = r R / (R + R) = (D - c) / 2;
// a stretched bond gives a negative one (tension)
TEST_F(BondMohrTest, ConfinementCountsBondForces)
{
  two_particles();
  commands({"pair_coeff * * micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(MUP) + " crush 50 0.5 confine 1",
            "group two id 2", "run 0 post no"});
  const double R = 0.5 * D, FOUR_PI_R3 = 4.0 * M_PI * R * R * R;
  auto confinement = [&](int tag) {
    int flag = 0, cols = 0;
    const int index = lmp->atom->find_custom("mohr_confine", flag, cols);
    EXPECT_GE(index, 0);
    return (index < 0) ? 0.0 : lmp->atom->dvector[index][local(tag)];
  };
  for (double c : {2e-7, -2e-7}) {
    command("displace_atoms two move " + fmtd(-c) + " 0 0 units box");
    command("run 1 post no");
    ASSERT_EQ(broken(0), 0.0);
    const double fn = KN * c, p = 0.5 * (D - c) * fn / FOUR_PI_R3;
    EXPECT_NEAR(fx(2), fn, 1e-6 * std::fabs(fn)) << "the bond's force";
    EXPECT_NEAR(confinement(1), p, 1e-6 * std::fabs(p)) << "c = " << c;
    EXPECT_NEAR(confinement(2), p, 1e-6 * std::fabs(p)) << "c = " << c;
    command("displace_atoms two move " + fmtd(c) + " 0 0 units box");
  }
}

// a restart file of the layout before confine (no marker; written by
// tests/fixtures/restart/make_layout1.in): read with confine 0, the other
// coefficients and the contact as written (crush 50 N, lock 0.5, harden 3,
// overlap 1e-5 m: F = F_c + h F_c / delta_L delta_p by hand)
TEST_F(BondMohrTest, OldRestartLayoutReadsWithoutConfine)
{
  command(std::string("read_restart ") + FIXTURES + "/restart/mohr_contact_layout1.restart");
  for (const char *name : {"crush", "lock", "harden", "confine"})
    ASSERT_NE(lmp->force->pair->extract(name, dim), nullptr) << name;
  auto coeff = [&](const char *name) { return static_cast<double **>(lmp->force->pair->extract(name, dim))[1][1]; };
  EXPECT_DOUBLE_EQ(coeff("crush"), 50.0);
  EXPECT_DOUBLE_EQ(coeff("lock"), 0.5);
  EXPECT_DOUBLE_EQ(coeff("harden"), 3.0);
  EXPECT_DOUBLE_EQ(coeff("confine"), 0.0);
  command("run 1 post no");
  const double fc = 50.0, c = 1e-5, dlock = 0.5 * D / 2, slope = 3.0 * fc / dlock;
  const double dp = (KN * c - fc) / (KN + slope);
  EXPECT_NEAR(std::fabs(fx(1)), fc + slope * dp, 1e-6 * fc);
}

// a restart file whose pair record carries a layout marker this build does
// not know is refused by name: the file written here, its marker (-3, the
// first int after the style name) rewritten to -7
TEST_F(BondMohrTest, UnknownRestartLayoutIsRefused)
{
  commands({"units si", "atom_style bpm/sphere", "boundary f f f", "newton on off", "comm_modify vel yes",
            "region box block -0.1 0.1 -0.1 0.1 -0.1 0.1", "create_box 1 box", "create_atoms 1 single 0 0 0",
            "set type 1 diameter " + fmtd(D), "set type 1 density 2380", "pair_style mohr/contact",
            "pair_coeff * * micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(MUP)});
  const std::string rfile = "layout_" + std::to_string(::getpid()) + ".restart";
  command("write_restart " + rfile);
  std::string bytes;
  {
    FILE *fp = std::fopen(rfile.c_str(), "rb");
    ASSERT_NE(fp, nullptr);
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof(buf), fp)) > 0) bytes.append(buf, n);
    std::fclose(fp);
  }
  const size_t style = bytes.rfind("mohr/contact");
  ASSERT_NE(style, std::string::npos);
  const int marker = -4, other = -7;
  const size_t at = bytes.find(std::string(reinterpret_cast<const char *>(&marker), sizeof(int)), style);
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, sizeof(int), std::string(reinterpret_cast<const char *>(&other), sizeof(int)));
  FILE *fp = std::fopen(rfile.c_str(), "wb");
  ASSERT_NE(fp, nullptr);
  std::fwrite(bytes.data(), 1, bytes.size(), fp);
  std::fclose(fp);
  command("clear");
  TEST_FAILURE("restart file of an unknown layout -7 \\(this build writes -4\\)", command("read_restart " + rfile));
  std::remove(rfile.c_str());
}

// single() (compute pair/local) reads the contact history as compute()
// does: after crushing to c2 and unloading to c3, then sliding one step in
// y, it gives the force compute() put on atom 1 (normal fforce * del plus
// the tangential svector[0..2]), delta_p = c2 - F_c / Kn in svector[4], the
// pair energy 0.5 Kn (c3 - delta_p)^2 + 0.5 Ks s^2, and the same pair seen
// from atom 2; compute pair/local reports the same numbers
TEST_F(BondMohrTest, SingleSeesPlasticOverlapAndShearSpring)
{
  const double fc = 50.0, c2 = 2e-6, c3 = c2 - 1e-7, dp = c2 - fc / KN, vy = 0.01, dt = 1e-7;
  commands({"units si", "atom_style bpm/sphere", "boundary f f f", "newton on off",
            "comm_modify vel yes", "region box block -0.1 0.1 -0.1 0.1 -0.1 0.1", "create_box 1 box",
            "create_atoms 1 single 0 0 0", "create_atoms 1 single " + fmtd(D - c2) + " 0 0",
            "set type 1 diameter " + fmtd(D), "set type 1 density 2380", "pair_style mohr/contact",
            "pair_coeff * * micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(MUP) + " crush " + fmtd(fc) + " 0.5",
            "group two id 2", "timestep " + fmtd(dt), "thermo_style custom step epair", "run 1 post no",
            "displace_atoms two move " + fmtd(c2 - c3) + " 0 0 units box", "fix slide two move linear 0 " + fmtd(vy) + " 0",
            "run 1 post no"});
  auto *pair = lmp->force->pair;
  ASSERT_EQ(pair->single_extra, 5);
  const int i1 = local(1), i2 = local(2);
  double **x = lmp->atom->x;
  const double del[3] = {x[i1][0] - x[i2][0], x[i1][1] - x[i2][1], x[i1][2] - x[i2][2]};
  const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
  double fforce = 0.0;
  const double e = pair->single(i1, i2, 1, 1, rsq, 1.0, 1.0, fforce);
  const double fn = KN * (c3 - dp), s = vy * dt;    // the shear spring after one step
  EXPECT_NEAR(fforce * std::sqrt(rsq), fn, 1e-6 * fn) << "single() takes delta_p from the history";
  EXPECT_NEAR(pair->svector[4], dp, 1e-12 * dp);
  const double dp1 = pair->svector[4];
  EXPECT_NEAR(pair->svector[1], KS * s, 1e-6 * KS * s) << "the tangential force on 1 (2 slides +y)";
  EXPECT_NEAR(pair->svector[3], KS * s, 1e-6 * KS * s);
  EXPECT_NEAR(fforce * del[0] + pair->svector[0], fx(1), 1e-9 * fn);
  EXPECT_NEAR(fforce * del[1] + pair->svector[1], fy(1), 1e-9 * fn);
  EXPECT_NEAR(e, 0.5 * KN * (c3 - dp) * (c3 - dp) + 0.5 * KS * s * s, 1e-6 * e);
  EXPECT_NEAR(e, pair->eng_vdwl, 1e-9 * e) << "the energy compute() tallied";
  // the same pair from atom 2: its history is found through atom 1's list
  double fforce2 = 0.0;
  const double e2 = pair->single(i2, i1, 1, 1, rsq, 1.0, 1.0, fforce2);
  EXPECT_DOUBLE_EQ(fforce2, fforce);
  EXPECT_NEAR(pair->svector[1], -KS * s, 1e-6 * KS * s);
  EXPECT_DOUBLE_EQ(pair->svector[4], dp1) << "the same history, not a copy of its own";
  EXPECT_DOUBLE_EQ(e2, e);
  // compute pair/local: force = fforce r, p5 = delta_p (run 0 leaves the history)
  commands({"unfix slide", "compute pl all pair/local force p5 p2", "run 0 post no"});
  auto *pl = lmp->modify->get_compute_by_id("pl");
  ASSERT_NE(pl, nullptr);
  pl->compute_local();
  ASSERT_EQ(pl->size_local_rows, 1);
  EXPECT_NEAR(pl->array_local[0][0], fn, 1e-6 * fn);
  EXPECT_NEAR(pl->array_local[0][1], dp, 1e-12 * dp);
  EXPECT_NEAR(std::fabs(pl->array_local[0][2]), KS * s, 1e-6 * KS * s);
  // five extra values, not the ten of gran/hooke/history
  commands({"uncompute pl", "compute bad all pair/local p6"});
  TEST_FAILURE("does not have extra field", command("run 0 post no"));
}

// fix NEIGH_HISTORY hands the history of pair i-j to j-i (newton on, or a
// pair whose order flips at a reneighboring) through the pair's
// transfer_history when nondefault_history_transfer is set: the shear
// spring changes sign with the normal, the plastic overlap must not, or the
// partner's copy of an unloaded crushed pair would push harder
TEST_F(BondMohrTest, CrushPlasticOverlapKeepsItsSignAcrossPartners)
{
  two_particles();
  command("pair_coeff * * micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(MUP) + " crush 50 0.5");
  auto *pair = lmp->force->pair;
  EXPECT_EQ(pair->nondefault_history_transfer, 1);
  double src[4] = {1e-7, -2e-7, 3e-7, 4e-6}, dst[4] = {0, 0, 0, 0};
  pair->transfer_history(src, dst, 1, 1);
  EXPECT_DOUBLE_EQ(dst[0], -1e-7);
  EXPECT_DOUBLE_EQ(dst[1], 2e-7);
  EXPECT_DOUBLE_EQ(dst[2], -3e-7);
  EXPECT_DOUBLE_EQ(dst[3], 4e-6) << "the plastic overlap is the pair's, not signed by its order";
}

// pair mohr/contact's law is MohrContactModel's (pair_styles/mohr_contact_model.h),
// handed out by extract("contact_model"). Two unbonded spheres of radii
// R1 = 5 mm, R2 = 4 mm overlapping by c along x (n = +x from 2 to 1), atom 1
// moving off at vn along n, sliding at vy and spinning at wz about z, atom
// 2 at rest, a fresh contact (zero history): by hand
//   Fn = Kn c - 2 beta_n sqrt(Kn m*) vn,                  m* = m1 m2 / (m1 + m2)
//   v_t = vy - a1 wz along y,  a1 = R1 - c/2              (contact point's slip)
//   Ft = -Ks v_t dt - 2 beta_t sqrt(Ks m*) v_t            (within Eq. 6: |Ks v_t dt| < mu_p Kn c)
//   torques -a_i n x Ft; rolling M = min(mu_r R* Kn c, I* wz / dt) against wz
//   energy 0.5 Kn c^2 + 0.5 Ks (v_t dt)^2
// The model's answer for a hand-made MohrContact is that, and it is what
// the pair puts on the atoms after one step from rest of the history.
TEST_F(BondMohrTest, ContactModelForceByHand)
{
  const double r1 = 0.005, r2 = 0.004, c = 2e-6, dt = 1e-7, rho = 2380;
  const double vn = 0.02, vy = 0.05, wz = 4.0;
  const double bn = 0.2, bt = 0.1, mur = 0.3;
  commands({"units si", "atom_style bpm/sphere", "boundary f f f", "newton on off",
            "comm_modify vel yes", "region box block -0.1 0.1 -0.1 0.1 -0.1 0.1", "create_box 1 box",
            "create_atoms 1 single " + fmtd(r1 + r2 - c) + " 0 0", "create_atoms 1 single 0 0 0",
            "set atom 1 diameter " + fmtd(2 * r1), "set atom 2 diameter " + fmtd(2 * r2),
            "set type 1 density " + fmtd(rho), "set atom 1 vx " + fmtd(vn) + " vy " + fmtd(vy),
            "set atom 1 omega 0 0 " + fmtd(wz), "pair_style mohr/contact",
            "pair_coeff * * micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(MUP) + " damp " + fmtd(bn) +
                " " + fmtd(bt) + " rolling " + fmtd(mur),
            "timestep " + fmtd(dt)});
  auto *model = static_cast<LAMMPS_NS::MohrContactModel *>(lmp->force->pair->extract("contact_model", dim));
  ASSERT_NE(model, nullptr);
  EXPECT_EQ(dim, -1) << "an object, not a number: fix adapt refuses it";

  const double m1 = lmp->atom->rmass[local(1)], m2 = lmp->atom->rmass[local(2)];
  EXPECT_NEAR(m1, rho * 4.0 / 3.0 * M_PI * r1 * r1 * r1, 1e-12 * m1);
  const double v1[3] = {vn, vy, 0.0}, v2[3] = {0.0, 0.0, 0.0}, w1[3] = {0.0, 0.0, wz}, w2[3] = {0.0, 0.0, 0.0};
  double hist[LAMMPS_NS::MohrContactModel::NHISTORY] = {0.0, 0.0, 0.0, 0.0};
  LAMMPS_NS::MohrContact ct;
  ct.itype = ct.jtype = 1;
  ct.radi = r1;
  ct.radj = r2;
  ct.r = r1 + r2 - c;
  ct.n[0] = 1.0;
  ct.vi = v1;
  ct.vj = v2;
  ct.wi = w1;
  ct.wj = w2;
  ct.mi = m1;
  ct.mj = m2;
  ct.hist = hist;
  ct.update = true;
  ct.dt = dt;
  LAMMPS_NS::MohrContactForce out;
  model->contact_force(ct, out);

  const double meff = m1 * m2 / (m1 + m2), a1 = r1 - 0.5 * c, a2 = r2 - 0.5 * c;
  const double fn = KN * c - 2 * bn * std::sqrt(KN * meff) * vn;
  const double vt = vy - a1 * wz;
  const double ft = -KS * vt * dt - 2 * bt * std::sqrt(KS * meff) * vt;
  ASSERT_LT(KS * std::fabs(vt) * dt, MUP * KN * c) << "the case is meant within the Coulomb limit";
  ASSERT_GT(fn, 0.0);
  EXPECT_NEAR(out.fn, fn, 1e-12 * KN * c);
  EXPECT_NEAR(out.f[0], fn, 1e-12 * KN * c);
  EXPECT_NEAR(out.f[1], ft, 1e-12 * std::fabs(ft));
  EXPECT_NEAR(out.f[2], 0.0, 1e-12 * std::fabs(ft));
  EXPECT_NEAR(hist[1], vt * dt, 1e-15 * std::fabs(vt * dt)) << "the shear spring advanced";
  // n x Ft = Ft ez (n = ex, Ft along ey): torques -a_i Ft about z
  EXPECT_NEAR(out.tq_i[2], -a1 * ft, 1e-12 * a1 * std::fabs(ft));
  EXPECT_NEAR(out.tq_j[2], -a2 * ft, 1e-12 * a2 * std::fabs(ft));
  const double i1 = 0.4 * m1 * r1 * r1, i2 = 0.4 * m2 * r2 * r2, istar = i1 * i2 / (i1 + i2);
  const double mroll = std::min(mur * r1 * r2 / (r1 + r2) * KN * c, istar * wz / dt);
  ASSERT_TRUE(out.rolling);
  EXPECT_NEAR(out.roll[2], mroll, 1e-12 * mroll);
  EXPECT_NEAR(out.roll[0], 0.0, 1e-12 * mroll);
  const double e = 0.5 * KN * c * c + 0.5 * KS * vt * dt * vt * dt;
  EXPECT_NEAR(out.energy, e, 1e-12 * e);

  // the pair's compute() is the model's: one step (no integrator) from a
  // fresh history puts the same force and torques on the atoms
  command("run 1 post no");
  const int i = local(1), j = local(2);
  for (int k = 0; k < 3; k++) {
    EXPECT_DOUBLE_EQ(lmp->atom->f[i][k], out.f[k]) << k;
    EXPECT_DOUBLE_EQ(lmp->atom->f[j][k], -out.f[k]) << k;
    EXPECT_DOUBLE_EQ(lmp->atom->torque[i][k], out.tq_i[k] - out.roll[k]) << k;
    EXPECT_DOUBLE_EQ(lmp->atom->torque[j][k], out.tq_j[k] + out.roll[k]) << k;
  }
  EXPECT_NEAR(lmp->force->pair->eng_vdwl, out.energy, 1e-12 * e);

  // beyond the Coulomb limit the spring is reset to mu_p Kn c (Eq. 6)
  hist[0] = hist[2] = hist[3] = 0.0;
  hist[1] = 10 * MUP * KN * c / KS;
  ct.vi = v2;
  ct.wi = w2;
  model->contact_force(ct, out);
  EXPECT_NEAR(out.f[1], -MUP * KN * c, 1e-12 * MUP * KN * c);
  EXPECT_NEAR(hist[1], MUP * KN * c / KS, 1e-12 * MUP * KN * c / KS);
  EXPECT_FALSE(out.rolling) << "no relative rolling";
}

// the size scaling of the macro form in one place: Kn = kn1 d, Ks = ks1 d
// (Eqs. 7, 8), F_c = sigma_c d^2, d = R_i + R_j; a sphere's stiffness
// against a rigid body (fix projectile) is the law's at d = 2 R; micro
// values do not scale
TEST_F(BondMohrTest, ContactModelSizeScaling)
{
  two_particles();
  command("pair_coeff * * macro 30e9 0.15 0.5 crush 4e5 0.5");
  auto *model = static_cast<LAMMPS_NS::MohrContactModel *>(lmp->force->pair->extract("contact_model", dim));
  ASSERT_NE(model, nullptr);
  const double d = 0.013;
  const double kn1 = std::sqrt(2.0) * 30e9 / (4 * (1 - 2 * 0.15)), ks1 = kn1 * (1 - 5 * 0.15) / (1 + 0.15);
  const LAMMPS_NS::MohrStiffness k = model->stiffness(1, 1, d);
  EXPECT_NEAR(k.kn, kn1 * d, 1e-12 * kn1 * d);
  EXPECT_NEAR(k.ks, ks1 * d, 1e-12 * ks1 * d);
  EXPECT_NEAR(model->crush_force(1, 1, d), 4e5 * d * d, 1e-12 * 4e5 * d * d);
  EXPECT_EQ(model->sphere_stiffness(1, 0.5 * d), k.kn);
  command("pair_coeff * * micro " + fmtd(KN) + " " + fmtd(KS) + " " + fmtd(MUP) + " crush 50 0.5");
  EXPECT_EQ(model->stiffness(1, 1, d).kn, KN);
  EXPECT_EQ(model->stiffness(1, 1, d).ks, KS);
  EXPECT_EQ(model->sphere_stiffness(1, 0.5 * d), KN);
  EXPECT_EQ(model->crush_force(1, 1, d), 50.0);
}

TEST_F(BondMohrTest, MacroScalesWithBondDiameter)
{
  // macro mode: Kn = sqrt2 E d / (4 (1 - 2 nu)) with d = R1 + R2 of the bond
  two_particles("bond_coeff 1 macro 30e9 0.15 3e6 23e6 0.5");
  command("run 0");
  command("group two id 2");
  const double xn = 1e-7;
  command("displace_atoms two move " + fmtd(xn) + " 0 0 units box");
  command("run 0");
  const double kn = std::sqrt(2.0) * 30e9 * D / (4 * 0.7);
  EXPECT_NEAR(fx(1), kn * xn, 1e-9 * kn * xn);
}

TEST_F(BondMohrTest, BadInput)
{
  commands({"units si", "atom_style bpm/sphere", "newton on off", "comm_modify vel yes",
            "region box block -0.1 0.1 -0.1 0.1 -0.1 0.1",
            "create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 4",
            "special_bonds lj 0 1 1 coul 1 1 1"});
  command("bond_style bpm/mohr");
  TEST_FAILURE("unknown parameter form 'mikro'", command("bond_coeff 1 mikro 1 1 1 1 0.1"));
  TEST_FAILURE("expected 5 values, got 4", command("bond_coeff 1 micro 1 1 1 1"));
  TEST_FAILURE("Kn = -1 must be > 0", command("bond_coeff 1 micro -1 1 1 1 0.1"));
  TEST_FAILURE("Xb = 0 must be > 0", command("bond_coeff 1 micro 1 1 0 1 0.1"));
  TEST_FAILURE("mu_p = -0.1 must be >= 0", command("bond_coeff 1 micro 1 1 1 1 -0.1"));
  TEST_FAILURE("nu = 0.283.*0.2", command("bond_coeff 1 macro 30e9 0.283 3e6 23e6 0.5"));
  TEST_FAILURE("mu = 0.75.*Fs0 <= 0", command("bond_coeff 1 macro 30e9 0.15 3e6 23e6 0.75"));
  TEST_FAILURE("E = 0 must be > 0", command("bond_coeff 1 macro 0 0.15 3e6 23e6 0.5"));
  TEST_FAILURE("beta_n = -1 < 0", command("bond_coeff 1 micro 1 1 1 1 0.1 damp -1 0"));
  TEST_FAILURE("unknown keyword 'dump'", command("bond_coeff 1 micro 1 1 1 1 0.1 dump 1 0"));
  TEST_FAILURE("Expected floating point", command("bond_coeff 1 micro abc 1 1 1 0.1"));
  TEST_FAILURE("unknown keyword 'smooth'", command("bond_style bpm/mohr smooth no"));
  TEST_FAILURE("store/local needs a fix ID, N and at least one value", command("bond_style bpm/mohr store/local brk 10"));
  TEST_FAILURE("store/local N = 0 must be > 0", command("bond_style bpm/mohr store/local brk 0 time"));

  command("pair_style mohr/contact");
  TEST_FAILURE("unexpected argument 'x'", command("pair_style mohr/contact x"));
  TEST_FAILURE("unknown parameter form 'none'", command("pair_coeff * * none 1 1 1"));
  TEST_FAILURE("expected 3 values, got 2", command("pair_coeff * * micro 1 1"));
  TEST_FAILURE("Ks = -2 must be >= 0", command("pair_coeff * * micro 1 -2 0.1"));
  TEST_FAILURE("nu = 0.3", command("pair_coeff * * macro 30e9 0.3 0.5"));
  TEST_FAILURE("sliding friction mu_c = -0.2 must be >= 0", command("pair_coeff * * macro 30e9 0.15 0.5 friction -0.2"));
  TEST_FAILURE("friction needs one value \\(mu_c\\)", command("pair_coeff * * micro 1 1 0.1 friction"));
  TEST_FAILURE("rolling friction mu_r = -0.1 must be >= 0", command("pair_coeff * * micro 1 1 0.1 rolling -0.1"));
  TEST_FAILURE("rolling needs one value \\(mu_r\\)", command("pair_coeff * * micro 1 1 0.1 rolling"));
  TEST_FAILURE("rollspring mu_r = 0 must be > 0", command("pair_coeff * * micro 1 1 0.1 rollspring 0 0.1"));
  TEST_FAILURE("rollspring damping ratio eta_r = 1.5 must lie in \\[0, 1\\]",
               command("pair_coeff * * micro 1 1 0.1 rollspring 0.2 1.5"));
  TEST_FAILURE("rolling and rollspring are two laws of one rolling resistance",
               command("pair_coeff * * micro 1 1 0.1 rolling 0.1 rollspring 0.2 0.1"));
  TEST_FAILURE("unknown keyword 'rolling'", command("bond_coeff 1 micro 1 1 1 1 0.1 rolling 0.1"));
  TEST_FAILURE("crush strength sigma_c = 0 must be > 0", command("pair_coeff * * micro 1 1 0.1 crush 0 0.2"));
  TEST_FAILURE("crush lock = 1.5 must lie in \\(0, 1\\]", command("pair_coeff * * macro 30e9 0.15 0.5 crush 1e6 1.5"));
  TEST_FAILURE("crush lock = 0 must lie in", command("pair_coeff * * micro 1 1 0.1 crush 1e6 0"));
  TEST_FAILURE("crush needs two values \\(sigma_c lock\\)", command("pair_coeff * * micro 1 1 0.1 crush 1e6"));
  TEST_FAILURE("unknown keyword 'crush'", command("bond_coeff 1 micro 1 1 1 1 0.1 crush 1e6 0.2"));
  TEST_FAILURE("crush hardening h = -1 must be >= 0", command("pair_coeff * * micro 1 1 0.1 crush 1e6 0.2 harden -1"));
  TEST_FAILURE("harden needs one value \\(h\\)", command("pair_coeff * * micro 1 1 0.1 crush 1e6 0.2 harden"));
  TEST_FAILURE("harden 2 needs crush sigma_c lock", command("pair_coeff * * micro 1 1 0.1 harden 2"));
  TEST_FAILURE("unknown keyword 'harden'", command("bond_coeff 1 micro 1 1 1 1 0.1 harden 2"));
  TEST_FAILURE("crush confinement k = -1 must be >= 0", command("pair_coeff * * micro 1 1 0.1 crush 1e6 0.2 confine -1"));
  TEST_FAILURE("confine needs one value \\(k\\)", command("pair_coeff * * micro 1 1 0.1 crush 1e6 0.2 confine"));
  TEST_FAILURE("confine 2 needs crush sigma_c lock", command("pair_coeff * * micro 1 1 0.1 confine 2"));
  TEST_FAILURE("unknown keyword 'confine'", command("bond_coeff 1 micro 1 1 1 1 0.1 confine 2"));
  TEST_FAILURE("crushsize reference diameter d0 = 0 m must be > 0",
               command("pair_coeff * * micro 1 1 0.1 crush 1e6 0.2 crushsize 0 1"));
  TEST_FAILURE("crushsize exponent m = 3 must lie in \\[0, 3\\)",
               command("pair_coeff * * micro 1 1 0.1 crush 1e6 0.2 crushsize 0.01 3"));
  TEST_FAILURE("crushsize exponent m = -0.5 must lie in",
               command("pair_coeff * * micro 1 1 0.1 crush 1e6 0.2 crushsize 0.01 -0.5"));
  TEST_FAILURE("crushsize needs two values \\(d0 m\\)", command("pair_coeff * * micro 1 1 0.1 crush 1e6 0.2 crushsize 0.01"));
  TEST_FAILURE("crushsize 0.01 1 needs crush sigma_c lock", command("pair_coeff * * micro 1 1 0.1 crushsize 0.01 1"));
  TEST_FAILURE("unknown keyword 'crushsize'", command("bond_coeff 1 micro 1 1 1 1 0.1 crushsize 0.01 1"));
  TEST_FAILURE("unknown keyword 'friction'", command("bond_coeff 1 micro 1 1 1 1 0.1 friction 0.5"));
  TEST_FAILURE("rate tau = -1 s must be >= 0", command("bond_coeff 1 micro 1 1 1 1 0.1 rate -1 0"));
  TEST_FAILURE("rate gmax = 0.5 must be > 1 \\(or 0: no cap\\)", command("bond_coeff 1 micro 1 1 1 1 0.1 rate 1e-6 0.5"));
  TEST_FAILURE("rate needs two values \\(tau gmax\\)", command("bond_coeff 1 micro 1 1 1 1 0.1 rate 1e-6"));
  TEST_FAILURE("shearcap gs = 1 must be > 1", command("bond_coeff 1 micro 1 1 1 1 0.1 rate 1e-6 10 shearcap 1"));
  TEST_FAILURE("shearcap needs one value \\(gs\\)", command("bond_coeff 1 micro 1 1 1 1 0.1 rate 1e-6 10 shearcap"));
  TEST_FAILURE("shearcap 1.5 needs rate tau gmax with tau > 0", command("bond_coeff 1 micro 1 1 1 1 0.1 shearcap 1.5"));
  TEST_FAILURE("unknown keyword 'shearcap'", command("pair_coeff * * micro 1 1 0.1 shearcap 1.5"));
  TEST_FAILURE("unknown keyword 'rate'", command("pair_coeff * * micro 1 1 0.1 rate 1e-6 0"));
  TEST_FAILURE("soften Gf = -1 J/m\\^2 must be > 0", command("bond_coeff 1 micro 1 1 1 1 0.1 soften -1"));
  TEST_FAILURE("soften needs one value \\(Gf\\)", command("bond_coeff 1 micro 1 1 1 1 0.1 soften"));
  TEST_FAILURE("rate and soften cannot be combined", command("bond_coeff 1 micro 1 1 1 1 0.1 rate 1e-6 0 soften 100"));
  TEST_FAILURE("unknown keyword 'soften'", command("pair_coeff * * micro 1 1 0.1 soften 100"));

  TEST_FAILURE("cannot find group ID 'nogroup'", command("create_bonds/gap all nogroup 1 0.01"));
  TEST_FAILURE("bond type 2 is out of range", command("create_bonds/gap all all 2 0.01"));
  TEST_FAILURE("gap fraction -0.5 must be in", command("create_bonds/gap all all 1 -0.5"));
  TEST_FAILURE("unknown keyword 'foo'", command("create_bonds/gap all all 1 0.01 foo"));
  TEST_FAILURE("map atom type 3 is out of range", command("create_bonds/gap all all 1 0.01 map 1 3 1"));
  TEST_FAILURE("expected group1 group2 btype gap", command("create_bonds/gap all all 1"));
  TEST_FAILURE("map needs itype jtype btype", command("create_bonds/gap all all 1 0.01 map 1 1"));
  TEST_FAILURE("special needs yes or no", command("create_bonds/gap all all 1 0.01 special"));
  TEST_FAILURE("unlock needs yes or no", command("create_bonds/gap all all 1 0.01 unlock"));
  TEST_FAILURE("beta_t = -1 < 0", command("bond_coeff 1 micro 1 1 1 1 0.1 damp 0 -1"));
  TEST_FAILURE("damp needs two values \\(beta_n beta_t\\)", command("bond_coeff 1 micro 1 1 1 1 0.1 damp 0"));
  TEST_FAILURE("Numeric index 5 is out of bounds", command("bond_coeff 5 micro 1 1 1 1 0.1"));
  TEST_FAILURE("bond_coeff bpm/mohr: expected micro or macro and 5 values", command("bond_coeff 1"));
}

// create_bonds/gap: the bonds-per-atom limit and a bonding distance beyond a periodic box
TEST_F(BondMohrTest, CreateBondsLimits)
{
  commands({"units si", "atom_style bpm/sphere", "newton on off", "comm_modify vel yes", "boundary f f f",
            "region box block -0.1 0.1 -0.1 0.1 -0.1 0.1",
            "create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 8",
            "special_bonds lj 0 1 1 coul 1 1 1", "create_atoms 1 single 0 0 0", "create_atoms 1 single 0.01 0 0",
            "create_atoms 1 single -0.01 0 0", "create_atoms 1 single 0 0.01 0", "set type 1 diameter 0.01",
            "pair_style mohr/contact", "pair_coeff * * micro 1e8 1e7 0.1"});
  TEST_FAILURE("exceeded the bonds-per-atom limit of 2; raise extra/bond/per/atom",
               command("create_bonds/gap all all 1 0.05"));
  command("clear");
  commands({"units si", "atom_style bpm/sphere", "newton on off", "comm_modify vel yes", "boundary p p p",
            "region box block -0.005 0.005 -0.005 0.005 -0.005 0.005",
            "create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 8",
            "special_bonds lj 0 1 1 coul 1 1 1", "create_atoms 1 single 0 0 0", "set type 1 diameter 0.015",
            "pair_style mohr/contact", "pair_coeff * * micro 1e8 1e7 0.1"});
  TEST_FAILURE("bonding distance 0.01575.*exceeds a periodic box length", command("create_bonds/gap all all 1 0.05"));
  // regression (tests/mutate case: comm_modify cutoff 1e308 segfaulted in LAMMPS's binning)
  command("change_box all boundary f f f");
  command("comm_modify cutoff 1e308");
  TEST_FAILURE("comm_modify cutoff 1e\\+308 is more than 1e6 times the box size", command("create_bonds/gap all all 1 0.05"));
}

TEST_F(BondMohrTest, InitChecks)
{
  commands({"units si", "atom_style bpm/sphere", "newton on off", "boundary f f f",
            "region box block -0.1 0.1 -0.1 0.1 -0.1 0.1",
            "create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 4",
            "create_atoms 1 single 0 0 0", "create_atoms 1 single 0.01 0 0",
            "set type 1 diameter 0.01", "special_bonds lj 0 1 1 coul 1 1 1", "pair_style mohr/contact",
            "pair_coeff * * micro 1e8 1e7 0.1", "bond_style bpm/mohr",
            "bond_coeff 1 micro 1e8 1e7 1e-6 100 0.1", "comm_modify vel yes",
            "create_bonds/gap all all 1 0.01", "comm_modify vel no"});
  TEST_FAILURE("comm_modify vel yes", command("run 0"));
  command("comm_modify vel yes");
  command("special_bonds lj 1 1 1 coul 1 1 1");
  TEST_FAILURE("special LJ weights = 0,1,1", command("run 0"));
}

TEST_F(BondMohrTest, RequiresNewtonBondOff)
{
  commands({"units si", "atom_style bpm/sphere", "newton on on", "boundary f f f", "comm_modify vel yes",
            "region box block -0.1 0.1 -0.1 0.1 -0.1 0.1",
            "create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 4",
            "create_atoms 1 single 0 0 0", "create_atoms 1 single 0.01 0 0",
            "set type 1 diameter 0.01", "special_bonds lj 0 1 1 coul 1 1 1", "pair_style mohr/contact",
            "pair_coeff * * micro 1e8 1e7 0.1", "bond_style bpm/mohr",
            "bond_coeff 1 micro 1e8 1e7 1e-6 100 0.1"});
  TEST_FAILURE("Newton bond off", command("create_bonds/gap all all 1 0.01"));
}

TEST_F(BondMohrTest, GapBondingScalesWithDiameterAndMapsInterfaceTypes)
{
  // a row of spheres of diameters 10, 20, 10 mm with surface gaps of 0.5 mm and 1.5 mm:
  // gap fraction 0.05 of the mean diameter (15 mm -> 0.75 mm) bonds only the first pair
  commands({"units si", "atom_style bpm/sphere", "boundary f f f", "newton on off", "comm_modify vel yes",
            "region box block -0.1 0.1 -0.1 0.1 -0.1 0.1",
            "create_box 2 box bond/types 2 extra/bond/per/atom 4 extra/special/per/atom 4",
            "create_atoms 1 single 0 0 0", "create_atoms 2 single 0.0155 0 0",
            "create_atoms 1 single 0.0320 0 0", "set atom 1 diameter 0.01", "set atom 2 diameter 0.02",
            "set atom 3 diameter 0.01", "set type * density 2380", "special_bonds lj 0 1 1 coul 1 1 1",
            "pair_style mohr/contact", "pair_coeff * * micro 1e8 1e7 0.1", "bond_style bpm/mohr",
            "bond_coeff * micro 1e8 1e7 1e-6 100 0.1", "create_bonds/gap all all 1 0.05 map 1 2 2"});
  EXPECT_EQ(lmp->atom->nbonds, 1);
  // the 1-2 bond is an interface bond: type 2 from the map
  const int i = local(1);
  ASSERT_EQ(lmp->atom->num_bond[i], 1);
  EXPECT_EQ(lmp->atom->bond_type[i][0], 2);
  EXPECT_EQ(lmp->atom->bond_atom[i][0], 2);
  // 1.5 mm gap < 0.15 x 15 mm: a larger fraction bonds the second pair too (type 2 again);
  // the first pair is already bonded and is not bonded twice
  command("create_bonds/gap all all 1 0.15 map 1 2 2");
  EXPECT_EQ(lmp->atom->nbonds, 2);
}

TEST_F(BondMohrTest, GapUnlockRemovesEveryOverlap)
{
  // spheres 1-2-3 of diameter 10 mm along x, overlapping by 0.1 mm (1-2) and 0.3 mm (2-3),
  // sphere 4 (outside the group) overlapping sphere 1 by 0.05 mm along y; unlock shrinks
  // each group sphere by half its largest overlap with a group sphere, by all of it
  // against a sphere outside the group: 1 by max(0.05, 0.05) mm, 2 and 3 by 0.15 mm
  commands({"units si", "atom_style bpm/sphere", "boundary f f f", "newton on off", "comm_modify vel yes",
            "region box block -0.1 0.1 -0.1 0.1 -0.1 0.1",
            "create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 4",
            "create_atoms 1 single 0 0 0", "create_atoms 1 single 0.0099 0 0",
            "create_atoms 1 single 0.0196 0 0", "create_atoms 1 single 0 0.00995 0",
            "set type 1 diameter 0.01", "set type 1 density 2380", "group row id 1 2 3",
            "special_bonds lj 0 1 1 coul 1 1 1", "pair_style mohr/contact", "pair_coeff * * micro 1e8 1e7 0.1",
            "bond_style bpm/mohr", "bond_coeff * micro 1e8 1e7 1e-6 100 0.1"});
  const double m1 = lmp->atom->rmass[local(1)];
  command("create_bonds/gap row row 1 0.05 unlock yes");
  EXPECT_EQ(lmp->atom->nbonds, 2);    // the bonds are those of the radii before the shrink
  EXPECT_NEAR(lmp->atom->radius[local(1)], 0.005 - 0.00005, 1e-12);
  EXPECT_NEAR(lmp->atom->radius[local(2)], 0.005 - 0.00015, 1e-12);
  EXPECT_NEAR(lmp->atom->radius[local(3)], 0.005 - 0.00015, 1e-12);
  EXPECT_NEAR(lmp->atom->radius[local(4)], 0.005, 1e-15);    // outside the groups: unchanged
  EXPECT_DOUBLE_EQ(lmp->atom->rmass[local(1)], m1);          // masses kept
  // no pair overlaps any more: with the bonds broken no contact would push
  auto gap = [&](int a, int b) {
    double **x = lmp->atom->x;
    const int i = local(a), j = local(b);
    const double r = std::sqrt(std::pow(x[i][0] - x[j][0], 2) + std::pow(x[i][1] - x[j][1], 2));
    return r - lmp->atom->radius[i] - lmp->atom->radius[j];
  };
  EXPECT_GE(gap(1, 2), -1e-12);
  EXPECT_GE(gap(2, 3), -1e-12);
  EXPECT_GE(gap(1, 4), -1e-12);
  EXPECT_NEAR(gap(2, 3), 0.0, 1e-12);    // the deepest overlap is closed exactly
  // without the keyword nothing shrinks
  command("create_bonds/gap all all 1 0.05");
  EXPECT_NEAR(lmp->atom->radius[local(4)], 0.005, 1e-15);
  // a sphere on top of another is not a packing: refused, not shrunk to nothing
  command("create_atoms 1 single 0.05 0.05 0.05");
  command("create_atoms 1 single 0.05 0.05 0.05");
  command("set atom 5*6 diameter 0.01");
  TEST_FAILURE("atom 5 would shrink by 0.005 m, its whole radius 0.005 m", command("create_bonds/gap all all 1 0.05 unlock yes"));
}

TEST_F(BondMohrTest, ComputeBrokenBadInput)
{
  commands({"units si", "atom_style bpm/sphere", "region box block -0.1 0.1 -0.1 0.1 -0.1 0.1",
            "create_box 1 box bond/types 1 extra/bond/per/atom 4"});
  TEST_FAILURE("takes no arguments", command("compute nb all bpm/mohr/broken extra"));
  command("bond_style zero");
  command("bond_coeff *");
  command("compute nb all bpm/mohr/broken");
  TEST_FAILURE("requires bond_style bpm/mohr or bpm/mohr/omp, not zero", command("run 0"));
}
