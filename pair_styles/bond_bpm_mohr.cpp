/* ----------------------------------------------------------------------
   runwaydem - bonded discrete elements for runway penetration, on LAMMPS
   bond_style bpm/mohr (doc/bond_bpm_mohr.md)

   Equation numbers refer to the reference study (doc/material.md):
     normal spring       Fn = Kn Xn, Xn = r - r0 (tension > 0), break Xn > Xb
     shear spring        Fs = Ks Xs, Xs accumulated in the contact plane
     shear strength      Fs_max = Fs0 - mu_p Fn                        (5)
     rate (extension)    dD/dt = (g - 1)/tau, g = max(Xn/Xb, |Fs|/Fs_max) (R1)
     soften (extension)  force (1 - w) F_elastic, kappa = max over time of g,
                         1 - w = (gc - kappa) / ((gc - 1) kappa), break at kappa >= gc,
                         gc = Gf d^2 / (2 Kn Xb^2)                    (S1)-(S3)
     macro -> micro      Eqs. (7)-(11) with d = r_i + r_j of each bond

   compute() runs each bond through kinematics(), the failure law of its
   type (mohr_bond_failure.h, chosen at bond_coeff), bond_force() (elastic
   springs and damping) and apply_force()
------------------------------------------------------------------------- */

#include "bond_bpm_mohr.h"

#include "material.h"
#include "mohr_common.h"
#include "pair_mohr_contact.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_bond_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "output.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using MohrCommon::MACRO;
using MohrCommon::MICRO;

static constexpr double EPSILON = 1e-10;
static constexpr double BIG = 1e300;
static constexpr double DT_FRACTION = 0.2;    // recommended dt = 0.2 sqrt(m_eff / Kn)_min
// restart layout: -2 adds shearcap's gs to the coefficients
static constexpr int RESTART_LAYOUT = -2;

/* ---------------------------------------------------------------------- */

BondBPMMohr::BondBPMMohr(LAMMPS *_lmp) :
    BondBPM(_lmp), mode(nullptr), kn(nullptr), ks(nullptr), xb(nullptr), fs0(nullptr),
    mup(nullptr), E(nullptr), nu(nullptr), ft(nullptr), fc(nullptr), mu(nullptr),
    betan(nullptr), betat(nullptr), tau(nullptr), gmax(nullptr), gmaxs(nullptr), gf(nullptr)
{
  partial_flag = 1;
  writedata = 1;
  rot_flag = 0;
  restart_written = false;

  // history: [0] reference length r0, [1..3] shear displacement vector Xs,
  // [4] overstress damage D (rate keyword, Eq. R1) or the largest overstress
  // ratio kappa reached (soften keyword, Eq. S2)
  nhistory = 5;
  update_flag = 1;
  id_fix_bond_history = utils::strdup("HISTORY_BPM_MOHR");

  single_extra = 3;
  svector = new double[3];

  for (int k = 0; k < 3; k++) nbroken_local[k] = nbroken_global[k] = 0.0;
  omega2_max = 0.0;
  pair_confine = nullptr;
  break_mode = break_fn = break_fs = 0.0;
}

/* ---------------------------------------------------------------------- */

BondBPMMohr::~BondBPMMohr()
{
  delete[] svector;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(mode);
    memory->destroy(kn);
    memory->destroy(ks);
    memory->destroy(xb);
    memory->destroy(fs0);
    memory->destroy(mup);
    memory->destroy(E);
    memory->destroy(nu);
    memory->destroy(ft);
    memory->destroy(fc);
    memory->destroy(mu);
    memory->destroy(betan);
    memory->destroy(betat);
    memory->destroy(tau);
    memory->destroy(gmax);
    memory->destroy(gmaxs);
    memory->destroy(gf);
  }
}

/* ----------------------------------------------------------------------
   micro parameters of one bond of type t between atoms i and j
   MACRO: Eqs. (7)-(10) scale with the bond's mean diameter d = r_i + r_j
------------------------------------------------------------------------- */

inline void BondBPMMohr::bond_params(int t, int i, int j, double &kn_b, double &ks_b,
                                     double &xb_b, double &fs0_b, double &mup_b) const
{
  if (mode[t] == MACRO) {
    const double d = atom->radius[i] + atom->radius[j];
    kn_b = kn[t] * d;
    ks_b = ks[t] * d;
    xb_b = xb[t] * d;
    fs0_b = fs0[t] * d * d;
  } else {
    kn_b = kn[t];
    ks_b = ks[t];
    xb_b = xb[t];
    fs0_b = fs0[t];
  }
  mup_b = mup[t];
}

/* ---------------------------------------------------------------------- */

inline double BondBPMMohr::reduced_mass(int i, int j) const
{
  double mi, mj;
  if (atom->rmass) {
    mi = atom->rmass[i];
    mj = atom->rmass[j];
  } else {
    mi = atom->mass[atom->type[i]];
    mj = atom->mass[atom->type[j]];
  }
  return mi * mj / (mi + mj);
}

/* ----------------------------------------------------------------------
   store reference length of a bond created after the first run, zero Xs
------------------------------------------------------------------------- */

double BondBPMMohr::store_bond(int n, int i, int j)
{
  double **x = atom->x;
  double **bondstore = fix_bond_history->bondstore;
  tagint *tag = atom->tag;

  double delx = x[i][0] - x[j][0];
  double dely = x[i][1] - x[j][1];
  double delz = x[i][2] - x[j][2];
  const double r = sqrt(delx * delx + dely * dely + delz * delz);
  bondstore[n][0] = r;
  for (int k = 1; k < nhistory; k++) bondstore[n][k] = 0.0;

  if (i < atom->nlocal) {
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_atom[i][m] == tag[j]) {
        fix_bond_history->update_atom_value(i, m, 0, r);
        for (int k = 1; k < nhistory; k++) fix_bond_history->update_atom_value(i, m, k, 0.0);
      }
    }
  }
  if (j < atom->nlocal) {
    for (int m = 0; m < atom->num_bond[j]; m++) {
      if (atom->bond_atom[j][m] == tag[i]) {
        fix_bond_history->update_atom_value(j, m, 0, r);
        for (int k = 1; k < nhistory; k++) fix_bond_history->update_atom_value(j, m, k, 0.0);
      }
    }
  }
  return r;
}

/* ----------------------------------------------------------------------
   store reference lengths of all bonds, called once at the first run
------------------------------------------------------------------------- */

void BondBPMMohr::store_data()
{
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++) {
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] < 0) continue;
      const int j = atom->map(atom->bond_atom[i][m]);
      if (j == -1) error->one(FLERR, "Atom {} of a bpm/mohr bond is missing", atom->bond_atom[i][m]);
      double delx = x[i][0] - x[j][0];
      double dely = x[i][1] - x[j][1];
      double delz = x[i][2] - x[j][2];
      domain->minimum_image(delx, dely, delz);
      const double r = sqrt(delx * delx + dely * dely + delz * delz);
      fix_bond_history->update_atom_value(i, m, 0, r);
      for (int k = 1; k < nhistory; k++) fix_bond_history->update_atom_value(i, m, k, 0.0);
    }
  }
  fix_bond_history->post_neighbor();
}

/* ----------------------------------------------------------------------
   the geometry and motion of bond i1-i2: its vector and unit normal (from
   i2 to i1), the lever arms from each centre to the contact point (split in
   proportion to the radii), and the contact point's relative velocity split
   into its normal and tangential parts
------------------------------------------------------------------------- */

inline void BondBPMMohr::kinematics(int i1, int i2, BondKinematics &k) const
{
  double **x = atom->x;
  k.del[0] = x[i1][0] - x[i2][0];
  k.del[1] = x[i1][1] - x[i2][1];
  k.del[2] = x[i1][2] - x[i2][2];
  k.r = sqrt(k.del[0] * k.del[0] + k.del[1] * k.del[1] + k.del[2] * k.del[2]);
  const double rinv = 1.0 / k.r;
  for (int m = 0; m < 3; m++) k.n[m] = k.del[m] * rinv;

  k.a1 = k.a2 = 0.5 * k.r;
  if (atom->radius) {
    const double *radius = atom->radius;
    const double rfrac = k.r / (radius[i1] + radius[i2]);
    k.a1 = rfrac * radius[i1];
    k.a2 = rfrac * radius[i2];
  }
  double **omega = atom->omega;
  k.vn = MohrCommon::tangential_velocity(atom->v[i1], atom->v[i2], rot_flag ? omega[i1] : nullptr,
                                         rot_flag ? omega[i2] : nullptr, k.a1, k.a2, k.n, k.vt);
}

/* ----------------------------------------------------------------------
   the force on i1 of an intact bond: normal spring along n and shear
   spring, each with optional damping gamma = 2 beta sqrt(K m_eff). A
   softened bond (keep < 1) carries keep x the tension, the shear and the
   damping; compression is not softened (a closed crack bears load)   (S3)
   f: the whole force, ft: its tangential part
------------------------------------------------------------------------- */

inline void BondBPMMohr::bond_force(int type, int i1, int i2, const BondKinematics &k,
                                    const MohrBond::BondLoad &load, double kn_b, const double sv[3],
                                    double keep, double f[3], double ft[3]) const
{
  const double keep_n = load.xn > 0.0 ? keep : 1.0;
  double fnorm = -keep_n * load.fn;
  for (int m = 0; m < 3; m++) ft[m] = -keep * load.ks * sv[m];
  if (betan[type] > 0.0 || betat[type] > 0.0) {
    const double meff = reduced_mass(i1, i2);
    fnorm -= keep * 2.0 * betan[type] * sqrt(kn_b * meff) * k.vn;
    const double gt = keep * 2.0 * betat[type] * sqrt(load.ks * meff);
    for (int m = 0; m < 3; m++) ft[m] -= gt * k.vt[m];
  }
  for (int m = 0; m < 3; m++) f[m] = fnorm * k.n[m] + ft[m];
}

/* ----------------------------------------------------------------------
   the bond's force on i1 and -force on i2 (where this rank owns them or
   newton bond is on), and the torque of its tangential part about each
   centre: T = (contact - centre) x F, into fa and torque (the atoms' or a
   thread's)
------------------------------------------------------------------------- */

void BondBPMMohr::apply_force(int i1, int i2, int nlocal, int newton_bond, const BondKinematics &k,
                              const double f[3], const double ft[3], double **fa, double **torque) const
{
  const double *n = k.n;
  const double t[3] = {n[1] * ft[2] - n[2] * ft[1], n[2] * ft[0] - n[0] * ft[2],
                       n[0] * ft[1] - n[1] * ft[0]};
  if (newton_bond || i1 < nlocal) {
    for (int m = 0; m < 3; m++) fa[i1][m] += f[m];
    if (rot_flag)
      for (int m = 0; m < 3; m++) torque[i1][m] -= k.a1 * t[m];
  }
  if (newton_bond || i2 < nlocal) {
    for (int m = 0; m < 3; m++) fa[i2][m] -= f[m];
    if (rot_flag)
      for (int m = 0; m < 3; m++) torque[i2][m] -= k.a2 * t[m];
  }
}

/* ----------------------------------------------------------------------
   the bond's part of the spheres' confinement (pair_coeff mohr/contact ...
   confine k, pair_mohr_contact.cpp): a Fn about each centre, Fn = f.n the
   normal force (compression positive), for owned spheres (newton bond is
   off: each rank computes the bonds of its atoms); atomic where threads
   share the spheres
------------------------------------------------------------------------- */

void BondBPMMohr::add_confinement(double *csum, int i1, int i2, int nlocal, const BondKinematics &k,
                                  const double f[3], bool atomic) const
{
  const double fn = f[0] * k.n[0] + f[1] * k.n[1] + f[2] * k.n[2];
  if (i1 < nlocal) MohrCommon::add_shared(csum[i1], k.a1 * fn, atomic);
  if (i2 < nlocal) MohrCommon::add_shared(csum[i2], k.a2 * fn, atomic);
}

/* ----------------------------------------------------------------------
   a bond fails: its state for store/local (mode, Fn, |Fs|) and the counts
   (on one rank only: the owner of i1, or every rank with newton bond on)
------------------------------------------------------------------------- */

inline void BondBPMMohr::record_break(int failure, const MohrBond::BondLoad &load, bool count)
{
  break_mode = failure;
  break_fn = load.fn;
  break_fs = load.ks * sqrt(load.s2);
  if (count) {
    nbroken_local[0] += 1.0;
    nbroken_local[failure] += 1.0;
  }
}

/* ----------------------------------------------------------------------
   bond n of the bond list through one step: its atoms ordered by tag (so
   both ranks of a split bond, newton off, compute identical numbers), its
   kinematics, the shear spring rotated into the current contact plane and
   advanced, the elastic state of Eq. (5), the failure law of its type and,
   unless it fails (st.failure), its force; false for a bond already off.
   A bond made after the first run gets its reference length here (one
   thread at a time: the atoms' history arrays are shared).
------------------------------------------------------------------------- */

bool BondBPMMohr::bond_step(int n, int shearupdate, bool advice, double &w2max, BondStep &st)
{
  int **bondlist = neighbor->bondlist;
  const int type = bondlist[n][2];
  if (type <= 0) return false;
  st.i1 = bondlist[n][0];
  st.i2 = bondlist[n][1];
  if (atom->tag[st.i2] < atom->tag[st.i1]) std::swap(st.i1, st.i2);
  const int i1 = st.i1, i2 = st.i2;

  double *hist = fix_bond_history->bondstore[n];
  double r0 = hist[0];
  if (r0 < EPSILON || std::isnan(r0)) {
#if defined(_OPENMP)
#pragma omp critical(bpm_mohr_atoms)
#endif
    r0 = store_bond(n, i1, i2);
  }

  double xb_b, fs0_b, mup_b;
  bond_params(type, i1, i2, st.kn, st.ks, xb_b, fs0_b, mup_b);
  if (advice) w2max = MAX(w2max, st.kn / reduced_mass(i1, i2));
  kinematics(i1, i2, st.k);

  double sv[3] = {hist[1], hist[2], hist[3]};
  const double dt = update->dt;
  if (shearupdate) MohrCommon::update_shear(sv, st.k.n, st.k.vt, dt);

  // the elastic state: normal spring Xn = r - r0 (> 0 stretched), Fn = Kn Xn
  // (tension positive), the shear spring and the strength of Eq. (5)
  MohrBond::BondLoad &load = st.load;
  load.xn = st.k.r - r0;
  load.xb = xb_b;
  load.fn = st.kn * load.xn;
  load.ks = st.ks;
  load.s2 = sv[0] * sv[0] + sv[1] * sv[1] + sv[2] * sv[2];
  load.fsmax = fs0_b - mup_b * load.fn;

  st.keep = 1.0;
  st.failure = 0;
  if (break_flag) {
    const MohrBond::FailureLaw &law = laws[type];
    const double gc = law.kind() == MohrBond::FailureLaw::SOFTEN
        ? law.ductility(atom->radius[i1] + atom->radius[i2], st.kn, xb_b) : 0.0;
    const MohrBond::Outcome o = law.step(load, gc, hist[4], shearupdate, dt);
    if (o.failure) {
      st.failure = o.failure;
      return true;
    }
    st.keep = o.keep;
  }
  if (shearupdate)
    for (int m = 0; m < 3; m++) hist[1 + m] = sv[m];
  bond_force(type, i1, i2, st.k, load, st.kn, sv, st.keep, st.f, st.ft);
  return true;
}

/* ----------------------------------------------------------------------
   bond n fails in this step: its state for store/local, the counts, and
   its removal from the bond list and the atoms (BondBPM::process_broken);
   one thread at a time in bond_style bpm/mohr/omp
------------------------------------------------------------------------- */

void BondBPMMohr::break_bond(int n, const BondStep &st)
{
  record_break(st.failure, st.load, st.i1 < atom->nlocal || force->newton_bond);
  neighbor->bondlist[n][2] = 0;
  process_broken(st.i1, st.i2);
}

// the elastic energy of an intact bond (a softened one keeps keep x its
// tension and shear parts, compression in full)
double BondBPMMohr::bond_energy(const BondStep &st) const
{
  const double keep_n = st.load.xn > 0.0 ? st.keep : 1.0;
  return 0.5 * keep_n * st.kn * st.load.xn * st.load.xn + 0.5 * st.keep * st.ks * st.load.s2;
}

/* ---------------------------------------------------------------------- */

void BondBPMMohr::compute(int eflag, int vflag)
{
  double *csum = compute_begin(eflag, vflag);
  const int nlocal = atom->nlocal, newton_bond = force->newton_bond;
  const double w2max =
      bond_loop(0, neighbor->nbondlist, csum, false, atom->f, atom->torque, [&](const BondStep &st) {
        ev_tally_xyz(st.i1, st.i2, nlocal, newton_bond, bond_energy(st), st.f[0], st.f[1], st.f[2], st.k.del[0],
                     st.k.del[1], st.k.del[2]);
      });
  compute_end(w2max);
}

/* ----------------------------------------------------------------------
   compute()'s work before its bond loop: the reference lengths at the
   first run, the history after a restart file, ev_init; returns the
   pair's confinement sums of this step (open with pair_coeff ... confine
   k, else nullptr)
------------------------------------------------------------------------- */

double *BondBPMMohr::compute_begin(int eflag, int vflag)
{
  if (!fix_bond_history->stored_flag) {
    fix_bond_history->stored_flag = true;
    store_data();
  }

  // LAMMPS's fix BOND_HISTORY copies the bonds' history to the atoms when a
  // restart file is written (its write_restart runs pre_exchange) and marks
  // it copied; at the next reneighbouring it then copies nothing and its
  // post_neighbor brings back the values of the restart file's step: every
  // history update (shear displacement, rate damage) between a periodic
  // restart file and the next reneighbouring was lost, and a run writing
  // restart files parted from one that did not (a DOP 6% shorter on a small
  // concrete target). The step after such a file marks the history updated
  // again: post_neighbor copies the atoms' values (those of the bonds, as
  // nothing has changed them since) and sets the mark.
  if (restart_written) {
    fix_bond_history->post_neighbor();
    restart_written = false;
  }

  if (hybrid_flag) fix_bond_history->compress_history();

  ev_init(eflag, vflag);
  return pair_confine ? pair_confine->confinement_sums() : nullptr;
}

/* ----------------------------------------------------------------------
   compute()'s work after its bond loop: the history back to the hybrid's
   layout, the confinement sums closed, the time step advice at a setup
   (w2max: the largest Kn/m_eff of this rank's bonds), the counts summed
   before a restart file
------------------------------------------------------------------------- */

void BondBPMMohr::compute_end(double w2max)
{
  if (hybrid_flag) fix_bond_history->uncompress_history();
  if (pair_confine) pair_confine->confinement_close();

  if (update->setupflag) {
    MPI_Allreduce(&w2max, &omega2_max, 1, MPI_DOUBLE, MPI_MAX, world);
    timestep_advice();
  }

  // restart files are written by rank 0 alone: sum the counts beforehand
  if (output->restart_flag && update->ntimestep == output->next_restart) {
    sync_counts();
    restart_written = true;
  }
}

/* ----------------------------------------------------------------------
   collective: sum the broken-bond counts over ranks for restart files
   (called from init_style, which write_restart runs, and on restart steps)
------------------------------------------------------------------------- */

void BondBPMMohr::sync_counts()
{
  MPI_Allreduce(nbroken_local, nbroken_global, 3, MPI_DOUBLE, MPI_SUM, world);
}

/* ----------------------------------------------------------------------
   rank 0 prints the critical time step of the stiffest bond once per run
------------------------------------------------------------------------- */

void BondBPMMohr::timestep_advice()
{
  if (omega2_max <= 0.0 || comm->me != 0) return;
  const double tcrit = 1.0 / sqrt(omega2_max);
  const double dt = update->dt;
  utils::logmesg(lmp,
                 "Bond bpm/mohr: min sqrt(m_eff/Kn) = {:.6g}; recommended timestep <= {:.6g} "
                 "(current {:.6g}{})\n",
                 tcrit, DT_FRACTION * tcrit, dt, dt > DT_FRACTION * tcrit ? ", TOO LARGE" : "");
  if (dt > 2.0 * tcrit)
    error->warning(FLERR, "Bond bpm/mohr: timestep {} exceeds the stability limit {} of the stiffest bond",
                   dt, 2.0 * tcrit);
}

/* ---------------------------------------------------------------------- */

void BondBPMMohr::allocate()
{
  allocated = 1;
  const int np1 = atom->nbondtypes + 1;
  memory->create(setflag, np1, "bond:setflag");
  memory->create(mode, np1, "bond:mode");
  memory->create(kn, np1, "bond:kn");
  memory->create(ks, np1, "bond:ks");
  memory->create(xb, np1, "bond:xb");
  memory->create(fs0, np1, "bond:fs0");
  memory->create(mup, np1, "bond:mup");
  memory->create(E, np1, "bond:E");
  memory->create(nu, np1, "bond:nu");
  memory->create(ft, np1, "bond:ft");
  memory->create(fc, np1, "bond:fc");
  memory->create(mu, np1, "bond:mu");
  memory->create(betan, np1, "bond:betan");
  memory->create(betat, np1, "bond:betat");
  memory->create(tau, np1, "bond:tau");
  memory->create(gmax, np1, "bond:gmax");
  memory->create(gmaxs, np1, "bond:gmaxs");
  memory->create(gf, np1, "bond:gf");
  for (int i = 1; i < np1; i++) {
    setflag[i] = 0;
    mode[i] = MICRO;
    kn[i] = ks[i] = xb[i] = fs0[i] = mup[i] = 0.0;
    E[i] = nu[i] = ft[i] = fc[i] = mu[i] = 0.0;
    betan[i] = betat[i] = 0.0;
    tau[i] = gmax[i] = gmaxs[i] = gf[i] = 0.0;
  }
}

/* ----------------------------------------------------------------------
   bond_coeff N micro Kn Ks Xb Fs0 mu_p [damp beta_n beta_t] [rate tau gmax [shearcap gs] | soften Gf]
   bond_coeff N macro E nu ft fc mu     [damp beta_n beta_t] [rate tau gmax [shearcap gs] | soften Gf]
------------------------------------------------------------------------- */

void BondBPMMohr::coeff(int narg, char **arg)
{
  if (narg < 1) error->all(FLERR, "Incorrect args for bond_coeff bpm/mohr: expected N micro|macro and 5 values");
  if (!allocated) allocate();

  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);

  const auto c = MohrCommon::parse_coeff(lmp, "bond_coeff bpm/mohr", 5, narg - 1, &arg[1], false, true);
  const int m = c.mode;
  const double *val = c.val;
  const double bn = c.beta_n, bt = c.beta_t;
  if (c.tau > 0.0 && c.gf > 0.0)
    error->all(FLERR, "Illegal bond_coeff bpm/mohr: rate and soften cannot be combined (both use the "
               "bond's damage history)");

  runwaydem::MicroScaling s;
  if (m == MICRO) {
    // Kn, Xb, Fs0 must be > 0; Ks, mu_p >= 0
    static const char *names[5] = {"Kn", "Ks", "Xb", "Fs0", "mu_p"};
    static const bool zero_ok[5] = {false, true, false, false, true};
    for (int k = 0; k < 5; k++)
      if (val[k] < 0.0 || (val[k] == 0.0 && !zero_ok[k]))
        error->all(FLERR, "Illegal bond_coeff bpm/mohr micro: {} = {} must be {} 0", names[k],
                   val[k], zero_ok[k] ? ">=" : ">");
    s.kn1 = val[0];
    s.ks1 = val[1];
    s.xb1 = val[2];
    s.fs01 = val[3];
    s.mu_p = val[4];
  } else {
    runwaydem::MacroProperties p;
    p.E = val[0];
    p.nu = val[1];
    p.ft = val[2];
    p.fc = val[3];
    p.mu = val[4];
    const std::string msg = runwaydem::check_macro(p);
    if (!msg.empty()) error->all(FLERR, "Illegal bond_coeff bpm/mohr macro: {}", msg);
    s = runwaydem::micro_scaling(p);
  }

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    mode[i] = m;
    kn[i] = s.kn1;
    ks[i] = s.ks1;
    xb[i] = s.xb1;
    fs0[i] = s.fs01;
    mup[i] = s.mu_p;
    if (m == MACRO) {
      E[i] = val[0];
      nu[i] = val[1];
      ft[i] = val[2];
      fc[i] = val[3];
      mu[i] = val[4];
    }
    betan[i] = bn;
    betat[i] = bt;
    tau[i] = c.tau;
    gmax[i] = c.gmax;
    gmaxs[i] = c.gmax_shear;
    gf[i] = c.gf;
    setflag[i] = 1;
    count++;
  }
  if (count == 0) error->all(FLERR, "Incorrect bond type range '{}' for bond_coeff bpm/mohr", arg[0]);
}

/* ----------------------------------------------------------------------
   check prerequisites; set the largest stretch the bonds allow
------------------------------------------------------------------------- */

void BondBPMMohr::init_style()
{
  BondBPM::init_style();

  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Bond bpm/mohr requires ghost atoms store velocity: use comm_modify vel yes");

  bool need_radius = false;
  for (int i = 1; i <= atom->nbondtypes; i++)
    if (setflag[i] && (mode[i] == MACRO || gf[i] > 0.0)) need_radius = true;
  if (need_radius && !atom->radius_flag)
    error->all(FLERR,
               "Bond bpm/mohr macro coefficients and soften need per-atom radius (atom style "
               "sphere or bpm/sphere)");

  rot_flag = (atom->omega_flag && atom->torque_flag) ? 1 : 0;
  pair_confine = dynamic_cast<PairMohrContact *>(MohrCommon::contact_pair(force));
  sync_counts();
  laws.assign(atom->nbondtypes + 1, MohrBond::FailureLaw());
  for (int i = 1; i <= atom->nbondtypes; i++)
    if (setflag[i]) laws[i] = MohrBond::FailureLaw::from_keywords(tau[i], gmax[i], gf[i], gmaxs[i]);

  // room in the exchange buffers for one migrating atom. Comm and Irregular
  // keep only BUFEXTRA (1024 doubles) plus the fixes' maxexchange beyond
  // their buffers' fill mark, and neither the atom style (its bonds and
  // specials) nor the history's fix property/atom (every one of its
  // bond_per_atom x nhistory columns) declares its size: with a large
  // extra/bond/per/atom (a graded packing, decks/common/target.in) one atom
  // outgrew the slack and its packing wrote past the send buffer (heap
  // corruption, "realloc(): invalid next size", under MPI only).
  // Declared on the history fix: x, v, tag, type, mask, image and the count
  // (11), bpm/sphere's molecule, num_bond, nspecial[3], radius, rmass,
  // omega[3], quat[4] (14), bond_type and bond_atom, special, the history.
  if (fix_bond_history) {
    const int need = 25 + (2 + nhistory) * atom->bond_per_atom + atom->maxspecial;
    fix_bond_history->maxexchange = MAX(fix_bond_history->maxexchange, need);
  }
  if (atom->radius_flag == 0 && rot_flag)
    error->all(FLERR, "Bond bpm/mohr with rotating particles needs per-atom radius");

  // communication cutoff: a bond can stretch by at most Xb before it breaks;
  // the relative stretch Xb/r0 is largest for the smallest bonds, which in
  // macro mode equals xb1 (Xb = xb1 d, r0 >= about d/2 for a dense packing)
  // (soften: up to gc Xb, gc of Eq. (S1) largest for the smallest bond d)
  double rmin_local = BIG, rmin = BIG;
  if (atom->radius_flag)
    for (int i = 0; i < atom->nlocal; i++) rmin_local = MIN(rmin_local, atom->radius[i]);
  MPI_Allreduce(&rmin_local, &rmin, 1, MPI_DOUBLE, MPI_MIN, world);
  for (int i = 1; i <= atom->nbondtypes; i++) {
    if (!setflag[i]) continue;
    double stretch = (mode[i] == MACRO) ? 1.0 + 2.0 * xb[i] : 1.0;
    if (mode[i] == MACRO && gf[i] > 0.0 && rmin < BIG) {
      const double d = 2.0 * rmin;
      const double gc = gf[i] / (2.0 * kn[i] * xb[i] * xb[i] * d);    // (S1), Kn = kn d, Xb = xb d
      stretch = 1.0 + 2.0 * xb[i] * MAX(1.0, gc);
    }
    if (stretch > max_stretch) max_stretch = stretch;
  }
}

/* ---------------------------------------------------------------------- */

void BondBPMMohr::settings(int narg, char **arg)
{
  // The failure-record values 'mode', 'fn' and 'fs' extend the store/local
  // list of BondBPM: parse them here as placeholders and patch the packers.
  std::vector<std::string> args(arg, arg + narg);
  style_args = args;
  std::vector<std::pair<int, FnPtrPack>> extra;
  bool in_store = false;
  int nval = 0, skip = 0;
  for (auto &a : args) {
    if (skip) {
      skip--;
      continue;
    }
    if (a == "store/local") {
      in_store = true;
      nval = 0;
      skip = 2;
      continue;
    }
    if (!in_store) continue;
    if (a == "mode" || a == "fn" || a == "fs") {
      FnPtrPack fp = (a == "mode") ? static_cast<FnPtrPack>(&BondBPMMohr::pack_mode)
          : (a == "fn")            ? static_cast<FnPtrPack>(&BondBPMMohr::pack_fn)
                                   : static_cast<FnPtrPack>(&BondBPMMohr::pack_fs);
      extra.emplace_back(nval, fp);
      a = "id1";
      nval++;
    } else if (a == "id1" || a == "id2" || a == "time" || a == "x" || a == "y" || a == "z" ||
               a == "x/ref" || a == "y/ref" || a == "z/ref") {
      nval++;
    } else {
      in_store = false;
    }
  }
  // store/local ID N value...: check the count and N here; LAMMPS's BondBPM
  // reads them unchecked (past the end of the arguments when they are
  // missing) and keeps the ID of a fix it never created when N is bad, which
  // its destructor then fails to delete (a crash when the instance is closed)
  for (int i = 0; i < narg; i++) {
    if (args[i] != "store/local") continue;
    if (i + 3 >= narg)
      error->all(FLERR, "Illegal bond_style bpm/mohr command: store/local needs a fix ID, N and at least one value");
    const int n = utils::inumeric(FLERR, arg[i + 2], false, lmp);
    if (n <= 0) error->all(FLERR, "Illegal bond_style bpm/mohr command: store/local N = {} must be > 0", n);
  }
  std::vector<char *> argv2;
  for (auto &a : args) argv2.push_back(&a[0]);

  try {
    BondBPM::settings(narg, argv2.data());
  } catch (...) {
    if (id_fix_store_local && !modify->get_fix_by_id(id_fix_store_local)) {
      delete[] id_fix_store_local;
      id_fix_store_local = nullptr;
    }
    throw;
  }
  for (auto &e : extra) pack_choice[e.first] = e.second;

  for (int iarg : leftover_iarg)
    error->all(FLERR, "Illegal bond_style bpm/mohr command: unknown keyword '{}'", arg[iarg]);
}

/* ---------------------------------------------------------------------- */

void BondBPMMohr::pack_mode(int n, int, int)
{
  output_data[n] = break_mode;
}

void BondBPMMohr::pack_fn(int n, int, int)
{
  output_data[n] = break_fn;
}

void BondBPMMohr::pack_fs(int n, int, int)
{
  output_data[n] = break_fs;
}

/* ----------------------------------------------------------------------
   rank 0 writes coefficients and broken-bond counts to the restart file
------------------------------------------------------------------------- */

void BondBPMMohr::write_restart(FILE *fp)
{
  BondBPM::write_restart(fp);
  // the layout of what follows (RESTART_LAYOUT, negative: the files of an
  // older layout hold break_flag, 0 or 1, in its place)
  fwrite(&RESTART_LAYOUT, sizeof(int), 1, fp);
  // BondBPM keeps only overlay/pair; without break_flag a restarted 'break no'
  // bond would break again (and refuse newton bond on)
  fwrite(&break_flag, sizeof(int), 1, fp);
  const int nt = atom->nbondtypes;
  fwrite(&mode[1], sizeof(int), nt, fp);
  for (double *a : {kn, ks, xb, fs0, mup, E, nu, ft, fc, mu, betan, betat, tau, gmax, gmaxs, gf})
    fwrite(&a[1], sizeof(double), nt, fp);
  fwrite(nbroken_global, sizeof(double), 3, fp);
  // the style's arguments (store/local and its values among them), each as
  // its length and characters, so read_restart sets the style up again
  const int nargs = style_args.size();
  fwrite(&nargs, sizeof(int), 1, fp);
  for (const auto &a : style_args) {
    const int len = a.size();
    fwrite(&len, sizeof(int), 1, fp);
    fwrite(a.data(), sizeof(char), len, fp);
  }
}

/* ---------------------------------------------------------------------- */

void BondBPMMohr::read_restart(FILE *fp)
{
  BondBPM::read_restart(fp);
  allocate();
  const int nt = atom->nbondtypes;
  int layout = 0;
  if (comm->me == 0) utils::sfread(FLERR, &layout, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&layout, 1, MPI_INT, 0, world);
  if (layout != RESTART_LAYOUT)
    error->all(FLERR, "Bond bpm/mohr: the restart file holds another layout of its coefficients (written by an "
               "older runwaydem); rerun from the start");
  if (comm->me == 0) {
    utils::sfread(FLERR, &break_flag, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &mode[1], sizeof(int), nt, fp, nullptr, error);
    for (double *a : {kn, ks, xb, fs0, mup, E, nu, ft, fc, mu, betan, betat, tau, gmax, gmaxs, gf})
      utils::sfread(FLERR, &a[1], sizeof(double), nt, fp, nullptr, error);
    utils::sfread(FLERR, nbroken_local, sizeof(double), 3, fp, nullptr, error);
  } else {
    nbroken_local[0] = nbroken_local[1] = nbroken_local[2] = 0.0;
  }
  MPI_Bcast(&break_flag, 1, MPI_INT, 0, world);
  MPI_Bcast(&mode[1], nt, MPI_INT, 0, world);
  for (double *a : {kn, ks, xb, fs0, mup, E, nu, ft, fc, mu, betan, betat, tau, gmax, gmaxs, gf})
    MPI_Bcast(&a[1], nt, MPI_DOUBLE, 0, world);
  for (int i = 1; i <= nt; i++) setflag[i] = 1;

  // the bond_style arguments of the run that wrote the file: applied again,
  // they recreate the store/local output (fix ID, interval, values)
  int nargs = 0;
  std::vector<std::string> args;
  if (comm->me == 0) {
    utils::sfread(FLERR, &nargs, sizeof(int), 1, fp, nullptr, error);
    for (int i = 0; i < nargs; i++) {
      int len = 0;
      utils::sfread(FLERR, &len, sizeof(int), 1, fp, nullptr, error);
      std::string a(len, ' ');
      if (len > 0) utils::sfread(FLERR, &a[0], sizeof(char), len, fp, nullptr, error);
      args.push_back(a);
    }
  }
  MPI_Bcast(&nargs, 1, MPI_INT, 0, world);
  args.resize(nargs);
  for (auto &a : args) {
    int len = a.size();
    MPI_Bcast(&len, 1, MPI_INT, 0, world);
    a.resize(len);
    if (len > 0) MPI_Bcast(&a[0], len, MPI_CHAR, 0, world);
  }
  if (nargs > 0) {
    std::vector<char *> argv;
    for (auto &a : args) argv.push_back(&a[0]);
    // BondBPM::settings also makes the bond history fix where none exists;
    // made here, before read_restart reads the fixes' saved state, it would
    // start empty (the bonds' r0 and shear history lost). A placeholder
    // keeps it from doing so (settings does not use the fix) and init_style
    // makes it at the first run, as without a restart.
    fix_bond_history = reinterpret_cast<FixBondHistory *>(this);
    settings(nargs, argv.data());
    fix_bond_history = nullptr;
  }
}

/* ---------------------------------------------------------------------- */

void BondBPMMohr::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nbondtypes; i++) {
    if (mode[i] == MACRO)
      fprintf(fp, "%d macro %.15g %.15g %.15g %.15g %.15g damp %.15g %.15g", i, E[i], nu[i], ft[i],
              fc[i], mu[i], betan[i], betat[i]);
    else
      fprintf(fp, "%d micro %.15g %.15g %.15g %.15g %.15g damp %.15g %.15g", i, kn[i], ks[i], xb[i],
              fs0[i], mup[i], betan[i], betat[i]);
    if (tau[i] > 0.0) fprintf(fp, " rate %.15g %.15g", tau[i], gmax[i]);
    if (tau[i] > 0.0 && gmaxs[i] > 0.0) fprintf(fp, " shearcap %.15g", gmaxs[i]);
    if (gf[i] > 0.0) fprintf(fp, " soften %.15g", gf[i]);
    fprintf(fp, "\n");
  }
}

/* ----------------------------------------------------------------------
   energy and normal force of one bond (the shear spring is in svector)
------------------------------------------------------------------------- */

double BondBPMMohr::single(int type, double rsq, int i, int j, double &fforce)
{
  fforce = 0.0;
  if (type <= 0) return 0.0;

  double r0 = 0.0, sx = 0.0, sy = 0.0, sz = 0.0, kappa = 0.0;
  for (int m = 0; m < atom->num_bond[i]; m++) {
    if (atom->bond_atom[i][m] == atom->tag[j]) {
      r0 = fix_bond_history->get_atom_value(i, m, 0);
      sx = fix_bond_history->get_atom_value(i, m, 1);
      sy = fix_bond_history->get_atom_value(i, m, 2);
      sz = fix_bond_history->get_atom_value(i, m, 3);
      kappa = fix_bond_history->get_atom_value(i, m, 4);
    }
  }
  double kn_b, ks_b, xb_b, fs0_b, mup_b;
  bond_params(type, i, j, kn_b, ks_b, xb_b, fs0_b, mup_b);

  const double r = sqrt(rsq);
  const double xn = r - r0;
  // soften: the stored damage of Eq. (S2) (the force between steps, as compute())
  double keep = 1.0;
  if (break_flag && laws[type].kind() == MohrBond::FailureLaw::SOFTEN)
    keep = MohrBond::FailureLaw::kept(laws[type].ductility(atom->radius[i] + atom->radius[j], kn_b, xb_b), kappa);
  const double keep_n = xn > 0.0 ? keep : 1.0;
  fforce = -keep_n * kn_b * xn / r;
  const double s2 = sx * sx + sy * sy + sz * sz;

  svector[0] = r0;
  svector[1] = keep * ks_b * sqrt(s2);             // |Fs|
  svector[2] = fs0_b - mup_b * kn_b * xn;          // Fs_max, Eq. (5)
  return 0.5 * keep_n * kn_b * xn * xn + 0.5 * keep * ks_b * s2;
}

/* ---------------------------------------------------------------------- */

void *BondBPMMohr::extract(const char *str, int &dim)
{
  dim = 1;
  if (strcmp(str, "kn") == 0) return (void *) kn;
  if (strcmp(str, "ks") == 0) return (void *) ks;
  if (strcmp(str, "xb") == 0) return (void *) xb;
  if (strcmp(str, "fs0") == 0) return (void *) fs0;
  if (strcmp(str, "mu_p") == 0) return (void *) mup;
  if (strcmp(str, "mode") == 0) return (void *) mode;
  if (strcmp(str, "tau") == 0) return (void *) tau;
  if (strcmp(str, "gmax") == 0) return (void *) gmax;
  if (strcmp(str, "gmaxs") == 0) return (void *) gmaxs;
  if (strcmp(str, "gf") == 0) return (void *) gf;
  dim = 0;
  if (strcmp(str, "nbroken_local") == 0) return (void *) nbroken_local;
  if (strcmp(str, "omega2_max") == 0) return (void *) &omega2_max;
  return nullptr;
}
