/* ----------------------------------------------------------------------
   runwaydem - bonded discrete elements for runway penetration, on LAMMPS
   pair_style mohr/contact (doc/pair_mohr_contact.md)

   For pairs that are not bonded (special_lj weight 0 marks a bond):
     normal     Fn = Kn Xn, Xn = r - (R_i + R_j) < 0 (compression only)
     shear      Fs = Ks Xs, Xs accumulated in the contact plane
     Coulomb    |Fs| <= -mu_p Fn                                      (6)
     macro      Kn, Ks, mu_p from Eqs. (7), (8), (11) with d = R_i + R_j
     rolling    optional rolling friction (constant directional torque, Ai et
                al. 2011, Powder Technol. 206, model A): on the relative
                rolling rate w_r = (w_i - w_j) - ((w_i - w_j).n) n,
                M_i = -M w_r/|w_r|, M_j = -M_i with
                M = min(mu_r R* |Fn|, I* |w_r| / dt),
                R* = R_i R_j / (R_i + R_j), I* = I_i I_j / (I_i + I_j):
                the cap stops the relative rolling in one step rather than
                reverse it (no chatter at rest)
     crushing   optional elastic-plastic normal law (grain crushing,
                doc/pair_mohr_contact.md): with the plastic overlap delta_p
                kept in the contact history and delta_L = lock min(R_i, R_j),
                  Fn = Kn max(0, delta - delta_p),  Fn <= F_y(delta_p),
                  F_y = F_c (1 + h delta_p / delta_L)       (linear hardening)
                  delta_p = min((Kn delta - F_c) / (Kn + h F_c / delta_L),
                                delta_L)                    (Kn (delta - delta_p) = F_y)
                when Kn (delta - delta_p) would exceed F_y(delta_p);
                F_c = sigma_c d^2 (macro, d = R_i + R_j, the d^2 scaling of
                Eq. 10) or sigma_c in N (micro); h = 0 (the default) is
                perfectly plastic; once delta_p reaches the lock the crushed
                pair is elastic again (no passing through)
------------------------------------------------------------------------- */

#include "pair_mohr_contact.h"

#include "material.h"
#include "mohr_common.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using MohrCommon::MACRO;
using MohrCommon::MICRO;

static constexpr double INERTIA = 0.4;    // solid sphere: I = 0.4 m R^2

/* ---------------------------------------------------------------------- */

PairMohrContact::PairMohrContact(LAMMPS *lmp) :
    PairGranHookeHistory(lmp), pmode(nullptr), pkn(nullptr), pks(nullptr), pmup(nullptr),
    pE(nullptr), pnu(nullptr), pmu(nullptr), pbn(nullptr), pbt(nullptr), pmur(nullptr),
    pcrush(nullptr), plock(nullptr), pharden(nullptr)
{
  // contact history: the shear spring (3) and the plastic overlap delta_p (1);
  // on a transfer to the partner the shear changes sign, delta_p does not
  size_history = NHISTORY;
  nondefault_history_transfer = 1;

  // single()'s extra values (compute pair/local p1..p5): the tangential
  // force on i (3), its magnitude, the plastic overlap
  delete[] svector;
  single_extra = NSINGLE;
  svector = new double[NSINGLE];

  // the base class' global law is unused; keep its members defined
  kn = kt = gamman = gammat = xmu = 0.0;
  dampflag = 0;
  limit_damping = 0;

  // The contact history lives in fix NEIGH_HISTORY_HH<instance_me>, and a
  // restart file hands it back only to a fix of the same ID. The base class
  // numbers instances by every Pair ever created in the process, so a deck
  // that defined another pair style first (pair_style zero for create_bonds,
  // a packing stage) wrote HH1 and its restart, which builds this pair first,
  // looked for HH0: the history was silently dropped. Number the instances of
  // this style within this LAMMPS instance instead (hybrid sub-styles count
  // up), far above the process counter.
  const std::string old_dummy = "NEIGH_HISTORY_HH_DUMMY" + std::to_string(instance_me);
  int nmine = 0;
  for (const auto &fix : modify->get_fix_list()) {
    const std::string id = fix->id;
    for (const std::string prefix : {"NEIGH_HISTORY_HH_DUMMY", "NEIGH_HISTORY_HH"}) {
      if (id.compare(0, prefix.size(), prefix) != 0) continue;
      const std::string num = id.substr(prefix.size());
      if (utils::is_integer(num) && std::stol(num) >= 9000000) nmine++;
      break;
    }
  }
  modify->delete_fix(old_dummy);
  instance_me = 9000000 + nmine;
  fix_dummy = dynamic_cast<FixDummy *>(
      modify->add_fix("NEIGH_HISTORY_HH_DUMMY" + std::to_string(instance_me) + " all DUMMY"));
}

/* ---------------------------------------------------------------------- */

PairMohrContact::~PairMohrContact()
{
  destroy_coeffs();
}

/* ---------------------------------------------------------------------- */

void PairMohrContact::allocate_coeffs()
{
  const int np1 = atom->ntypes + 1;
  memory->create(pmode, np1, np1, "pair:pmode");
  memory->create(pkn, np1, np1, "pair:pkn");
  memory->create(pks, np1, np1, "pair:pks");
  memory->create(pmup, np1, np1, "pair:pmup");
  memory->create(pE, np1, np1, "pair:pE");
  memory->create(pnu, np1, np1, "pair:pnu");
  memory->create(pmu, np1, np1, "pair:pmu");
  memory->create(pbn, np1, np1, "pair:pbn");
  memory->create(pbt, np1, np1, "pair:pbt");
  memory->create(pmur, np1, np1, "pair:pmur");
  memory->create(pcrush, np1, np1, "pair:pcrush");
  memory->create(plock, np1, np1, "pair:plock");
  memory->create(pharden, np1, np1, "pair:pharden");
  for (int i = 0; i < np1; i++)
    for (int j = 0; j < np1; j++) {
      pmode[i][j] = MICRO;
      pkn[i][j] = pks[i][j] = pmup[i][j] = 0.0;
      pE[i][j] = pnu[i][j] = pmu[i][j] = 0.0;
      pbn[i][j] = pbt[i][j] = pmur[i][j] = 0.0;
      pcrush[i][j] = plock[i][j] = pharden[i][j] = 0.0;
    }
}

void PairMohrContact::destroy_coeffs()
{
  memory->destroy(pmode);
  memory->destroy(pkn);
  memory->destroy(pks);
  memory->destroy(pmup);
  memory->destroy(pE);
  memory->destroy(pnu);
  memory->destroy(pmu);
  memory->destroy(pbn);
  memory->destroy(pbt);
  memory->destroy(pmur);
  memory->destroy(pcrush);
  memory->destroy(plock);
  memory->destroy(pharden);
}

/* ---------------------------------------------------------------------- */

void PairMohrContact::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  const int shearupdate = update->setupflag ? 0 : 1;

  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  double *special_lj = force->special_lj;

  const int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firstshear = fix_history->firstvalue;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double xtmp = x[i][0], ytmp = x[i][1], ztmp = x[i][2];
    const double radi = radius[i];
    int *touch = firsttouch[i];
    double *allshear = firstshear[i];
    int *jlist = firstneigh[i];
    const int jnum = numneigh[i];

    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj];
      const double factor_lj = special_lj[sbmask(j)];
      j &= NEIGHMASK;
      // bonded pair: the bond style acts
      if (factor_lj == 0.0) continue;

      const double delx = xtmp - x[j][0];
      const double dely = ytmp - x[j][1];
      const double delz = ztmp - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double radj = radius[j];
      const double radsum = radi + radj;
      double *shear = &allshear[NHISTORY * jj];

      if (rsq >= radsum * radsum) {
        touch[jj] = 0;
        shear[0] = shear[1] = shear[2] = shear[3] = 0.0;
        continue;
      }

      const int jtype = type[j];
      double kn_c, ks_c;
      contact_stiffness(itype, jtype, radsum, kn_c, ks_c);
      const double mup_c = pmup[itype][jtype];

      const double r = sqrt(rsq);
      const double rinv = 1.0 / r;
      const double nx = delx * rinv, ny = dely * rinv, nz = delz * rinv;
      const double overlap = radsum - r;    // = -Xn > 0
      double delastic;                        // the spring's part of the overlap
      // = -Fn, compressive magnitude (with crushing: header comment)
      const double fn_mag = normal_force(itype, jtype, radi, radj, kn_c, overlap, shear, shearupdate, delastic);

      // relative velocity at the contact point
      const double nv[3] = {nx, ny, nz};
      const double a1 = radi - 0.5 * overlap, a2 = radj - 0.5 * overlap;
      double vt[3];
      const double vn = MohrCommon::tangential_velocity(v[i], v[j], omega[i], omega[j], a1, a2, nv, vt);
      const double vtx = vt[0], vty = vt[1], vtz = vt[2];

      touch[jj] = 1;
      if (shearupdate) MohrCommon::update_shear(shear, nv, vt, update->dt);

      // Coulomb limit, Eq. (6): |Ks Xs| <= mu_p |Fn|; on sliding the spring
      // is reset to the limit (the slip is irreversible)
      double smag = sqrt(shear[0] * shear[0] + shear[1] * shear[1] + shear[2] * shear[2]);
      const double fslim = mup_c * fn_mag;
      if (ks_c * smag > fslim) {
        const double scale = (smag > 0.0) ? fslim / (ks_c * smag) : 0.0;
        if (shearupdate) {
          shear[0] *= scale;
          shear[1] *= scale;
          shear[2] *= scale;
        }
        smag *= scale;
      }
      double ftx = -ks_c * shear[0], fty = -ks_c * shear[1], ftz = -ks_c * shear[2];
      double fnorm = fn_mag;

      // optional viscous damping gamma = 2 beta sqrt(K m_eff)
      const double bn = pbn[itype][jtype], bt = pbt[itype][jtype];
      if (bn > 0.0 || bt > 0.0) {
        const double meff = pair_meff(i, j);
        fnorm -= 2.0 * bn * sqrt(kn_c * meff) * vn;
        if (fnorm < 0.0) fnorm = 0.0;    // a contact never pulls
        const double gt = 2.0 * bt * sqrt(ks_c * meff);
        ftx -= gt * vtx;
        fty -= gt * vty;
        ftz -= gt * vtz;
      }

      const double fx = fnorm * nx + ftx;
      const double fy = fnorm * ny + fty;
      const double fz = fnorm * nz + ftz;
      f[i][0] += fx;
      f[i][1] += fy;
      f[i][2] += fz;

      const double tx = ny * ftz - nz * fty;
      const double ty = nz * ftx - nx * ftz;
      const double tz = nx * fty - ny * ftx;
      torque[i][0] -= a1 * tx;
      torque[i][1] -= a1 * ty;
      torque[i][2] -= a1 * tz;

      if (newton_pair || j < nlocal) {
        f[j][0] -= fx;
        f[j][1] -= fy;
        f[j][2] -= fz;
        torque[j][0] -= a2 * tx;
        torque[j][1] -= a2 * ty;
        torque[j][2] -= a2 * tz;
      }

      // rolling friction (header comment): a torque pair, no force
      const double mur = pmur[itype][jtype];
      if (mur > 0.0) {
        double wr[3];
        for (int k = 0; k < 3; k++) wr[k] = omega[i][k] - omega[j][k];
        const double wn = wr[0] * nx + wr[1] * ny + wr[2] * nz;
        wr[0] -= wn * nx;
        wr[1] -= wn * ny;
        wr[2] -= wn * nz;
        const double wmag = sqrt(wr[0] * wr[0] + wr[1] * wr[1] + wr[2] * wr[2]);
        if (wmag > 0.0) {
          const double ii = INERTIA * rmass[i] * radi * radi, ij = INERTIA * rmass[j] * radj * radj;
          const double istar = ii * ij / (ii + ij);
          const double mroll = MIN(mur * radi * radj / radsum * fn_mag, istar * wmag / update->dt);
          const double s = mroll / wmag;
          torque[i][0] -= s * wr[0];
          torque[i][1] -= s * wr[1];
          torque[i][2] -= s * wr[2];
          if (newton_pair || j < nlocal) {
            torque[j][0] += s * wr[0];
            torque[j][1] += s * wr[1];
            torque[j][2] += s * wr[2];
          }
        }
      }

      if (evflag) {
        const double evdwl = 0.5 * kn_c * delastic * delastic + 0.5 * ks_c * smag * smag;
        ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, fx, fy, fz, delx, dely, delz);
      }
    }
  }

  if (vflag_fdotr) virial_fdotr_compute();
}

/* ---------------------------------------------------------------------- */

void PairMohrContact::settings(int narg, char **arg)
{
  if (narg > 0)
    error->all(FLERR, "Illegal pair_style mohr/contact command: unexpected argument '{}'", arg[0]);
}

/* ----------------------------------------------------------------------
   pair_coeff I J micro Kn Ks mu_p [damp beta_n beta_t] [friction mu_c] [rolling mu_r] [crush F_c lock [harden h]]
   pair_coeff I J macro E nu mu    [damp beta_n beta_t] [friction mu_c] [rolling mu_r] [crush sigma_c lock [harden h]]
   friction: the sliding friction of Eq. (6) set directly instead of mu_p
   (micro value or Eq. (11) of mu); rolling: the rolling friction coefficient;
   crush: the crushing force [N] (micro) or strength [Pa] (macro) and the lock;
   harden: the crushing's linear hardening (the yield force (1 + h) F_c at the lock)
------------------------------------------------------------------------- */

void PairMohrContact::coeff(int narg, char **arg)
{
  if (narg < 3)
    error->all(FLERR, "Incorrect args for pair_coeff mohr/contact: expected I J micro|macro and 3 values");
  if (!allocated) allocate();
  if (!pmode) allocate_coeffs();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  const auto c = MohrCommon::parse_coeff(lmp, "pair_coeff mohr/contact", 3, narg - 2, &arg[2], true);
  const int m = c.mode;
  const double *val = c.val;
  const double bn = c.beta_n, bt = c.beta_t;

  double k1, k2, k3;
  if (m == MICRO) {
    if (val[0] <= 0.0) error->all(FLERR, "Illegal pair_coeff mohr/contact micro: Kn = {} must be > 0", val[0]);
    if (val[1] < 0.0) error->all(FLERR, "Illegal pair_coeff mohr/contact micro: Ks = {} must be >= 0", val[1]);
    if (val[2] < 0.0) error->all(FLERR, "Illegal pair_coeff mohr/contact micro: mu_p = {} must be >= 0", val[2]);
    k1 = val[0];
    k2 = val[1];
    k3 = val[2];
  } else {
    runwaydem::MacroProperties p;
    p.E = val[0];
    p.nu = val[1];
    p.mu = val[2];
    const std::string msg = runwaydem::check_macro(p, runwaydem::MacroUse::Contact);
    if (!msg.empty()) error->all(FLERR, "Illegal pair_coeff mohr/contact macro: {}", msg);
    const auto s = runwaydem::micro_scaling(p, runwaydem::MacroUse::Contact);
    k1 = s.kn1;
    k2 = s.ks1;
    k3 = s.mu_p;
  }
  if (c.friction >= 0.0) k3 = c.friction;

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      for (auto ij : {std::make_pair(i, j), std::make_pair(j, i)}) {
        const int a = ij.first, b = ij.second;
        pmode[a][b] = m;
        pkn[a][b] = k1;
        pks[a][b] = k2;
        pmup[a][b] = k3;
        pE[a][b] = (m == MACRO) ? val[0] : 0.0;
        pnu[a][b] = (m == MACRO) ? val[1] : 0.0;
        pmu[a][b] = (m == MACRO) ? val[2] : 0.0;
        pbn[a][b] = bn;
        pbt[a][b] = bt;
        pmur[a][b] = c.rolling;
        pcrush[a][b] = c.crush;
        plock[a][b] = c.lock;
        pharden[a][b] = c.harden;
      }
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0) error->all(FLERR, "Incorrect type range for pair_coeff mohr/contact: {} {}", arg[0], arg[1]);
}

/* ---------------------------------------------------------------------- */

void PairMohrContact::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR,
               "Pair mohr/contact requires atom attributes radius, rmass, omega and torque "
               "(atom style sphere or bpm/sphere)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Pair mohr/contact requires ghost atoms store velocity: use comm_modify vel yes");
  PairGranHookeHistory::init_style();
}

/* ---------------------------------------------------------------------- */

double PairMohrContact::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "Pair mohr/contact: pair_coeff for atom types {} {} is not set", i, j);
  return PairGranHookeHistory::init_one(i, j);
}

/* ---------------------------------------------------------------------- */

void PairMohrContact::write_restart_settings(FILE *) {}

void PairMohrContact::read_restart_settings(FILE *) {}

void PairMohrContact::write_restart(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (!setflag[i][j]) continue;
      fwrite(&pmode[i][j], sizeof(int), 1, fp);
      for (double **a : {pkn, pks, pmup, pE, pnu, pmu, pbn, pbt, pmur, pcrush, plock, pharden})
        fwrite(&a[i][j], sizeof(double), 1, fp);
    }
}

void PairMohrContact::read_restart(FILE *fp)
{
  allocate();
  allocate_coeffs();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (!setflag[i][j]) continue;
      if (me == 0) utils::sfread(FLERR, &pmode[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&pmode[i][j], 1, MPI_INT, 0, world);
      pmode[j][i] = pmode[i][j];
      for (double **a : {pkn, pks, pmup, pE, pnu, pmu, pbn, pbt, pmur, pcrush, plock, pharden}) {
        if (me == 0) utils::sfread(FLERR, &a[i][j], sizeof(double), 1, fp, nullptr, error);
        MPI_Bcast(&a[i][j], 1, MPI_DOUBLE, 0, world);
        a[j][i] = a[i][j];
      }
    }
}

/* ----------------------------------------------------------------------
   history of pair i-j handed to j-i (newton off, ghost partners): the shear
   spring changes sign with the normal, the plastic overlap does not
------------------------------------------------------------------------- */

void PairMohrContact::transfer_history(double *source, double *target, int, int)
{
  target[0] = -source[0];
  target[1] = -source[1];
  target[2] = -source[2];
  target[3] = source[3];
}

/* ----------------------------------------------------------------------
   Kn, Ks of a contact; in macro mode Eqs. (7), (8) at the contact's mean
   diameter d = R_i + R_j
------------------------------------------------------------------------- */

void PairMohrContact::contact_stiffness(int itype, int jtype, double radsum, double &kn_c,
                                        double &ks_c) const
{
  kn_c = pkn[itype][jtype];
  ks_c = pks[itype][jtype];
  if (pmode[itype][jtype] == MACRO) {
    kn_c *= radsum;
    ks_c *= radsum;
  }
}

/* ----------------------------------------------------------------------
   effective mass of the damped pair; a frozen partner (fix freeze) counts
   as infinitely heavy
------------------------------------------------------------------------- */

double PairMohrContact::pair_meff(int i, int j) const
{
  const double mi = atom->rmass[i], mj = atom->rmass[j];
  if (atom->mask[j] & freeze_group_bit) return mi;    // j first: both frozen gives mi
  if (atom->mask[i] & freeze_group_bit) return mj;
  return mi * mj / (mi + mj);
}

/* ----------------------------------------------------------------------
   |Fn| = Kn (overlap - delta_p), delta_p = 0 without crushing; with it
   (header comment) elastic-plastic up to the lock: hist[3] holds delta_p
   and grows (when update is set) so that |Fn| <= F_y(delta_p), the yield
   force rising linearly from F_c to (1 + h) F_c at the lock
------------------------------------------------------------------------- */

double PairMohrContact::normal_force(int itype, int jtype, double radi, double radj, double kn_c,
                                     double overlap, double *hist, bool update, double &delastic) const
{
  const double radsum = radi + radj;
  delastic = overlap;
  const double crush = pcrush[itype][jtype];
  if (crush > 0.0) {
    const double fcrush = (pmode[itype][jtype] == MACRO) ? crush * radsum * radsum : crush;
    double dplastic = hist[3];
    // F_y >= F_c: below F_c (most contacts, most steps) nothing else to do
    if (kn_c * (overlap - dplastic) > fcrush) {
      const double dlock = plock[itype][jtype] * MIN(radi, radj);
      const double h = pharden[itype][jtype];
      const double slope = (h > 0.0) ? h * fcrush / dlock : 0.0;    // dF_y / d delta_p
      if (dplastic < dlock && kn_c * (overlap - dplastic) > fcrush + slope * dplastic) {
        // h = 0: delta - F_c / Kn, written so that the perfectly plastic law keeps its digits
        const double dyield = (h > 0.0) ? (kn_c * overlap - fcrush) / (kn_c + slope) : overlap - fcrush / kn_c;
        dplastic = MIN(dyield, dlock);
        if (update) hist[3] = dplastic;
      }
    }
    delastic = MAX(0.0, overlap - dplastic);
  }
  return kn_c * delastic;
}

/* ----------------------------------------------------------------------
   the contact history of pair i-j, oriented as seen from i, copied into
   out[NHISTORY]: looked up in i's neighbor list of this pair, else in j's
   (owned j) and handed over by transfer_history; nullptr when the pair has
   none (a new contact). The entries are masked with NEIGHMASK: a pair of
   special weight other than 0 or 1 carries special bits (BPM bond styles
   require lj 0 1 1 coul 1 1 1, so with them no contact does).
------------------------------------------------------------------------- */

double *PairMohrContact::find_history(int i, int j, double *out)
{
  if (!list || !fix_history) return nullptr;
  const int nlocal = atom->nlocal;
  for (int pass = 0; pass < 2; pass++) {
    const int a = pass ? j : i, b = pass ? i : j;
    if (a >= nlocal) continue;    // only owned atoms' lists are kept
    const int jnum = list->numneigh[a];
    const int *jlist = list->firstneigh[a];
    double *hist = fix_history->firstvalue[a];
    for (int jj = 0; jj < jnum; jj++) {
      if ((jlist[jj] & NEIGHMASK) != b) continue;
      double *src = &hist[NHISTORY * jj];
      if (pass == 0)
        for (int k = 0; k < NHISTORY; k++) out[k] = src[k];
      else
        transfer_history(src, out, j, i);
      return out;
    }
  }
  return nullptr;
}

/* ----------------------------------------------------------------------
   one pair's force and energy as compute() has them at the last step: the
   normal force with the plastic overlap of the contact history (crushing)
   and the normal damping, fforce * del = the normal force on i; the energy
   0.5 Kn (delta - delta_p)^2 + 0.5 Ks |Xs|^2 tallied by compute(); svector
   (NSINGLE): the tangential force on i from the shear spring and damping
   (x, y, z), its magnitude, delta_p
------------------------------------------------------------------------- */

double PairMohrContact::single(int i, int j, int itype, int jtype, double rsq, double,
                               double factor_lj, double &fforce)
{
  fforce = 0.0;
  for (int k = 0; k < NSINGLE; k++) svector[k] = 0.0;
  if (factor_lj == 0.0) return 0.0;
  const double radi = atom->radius[i], radj = atom->radius[j];
  const double radsum = radi + radj;
  if (rsq >= radsum * radsum) return 0.0;

  double kn_c, ks_c;
  contact_stiffness(itype, jtype, radsum, kn_c, ks_c);
  double hist[NHISTORY] = {0.0, 0.0, 0.0, 0.0};
  find_history(i, j, hist);

  double **x = atom->x;
  const double delx = x[i][0] - x[j][0], dely = x[i][1] - x[j][1], delz = x[i][2] - x[j][2];
  const double r = sqrt(rsq);
  const double nv[3] = {delx / r, dely / r, delz / r};
  const double overlap = radsum - r;
  double delastic;
  const double fn_mag = normal_force(itype, jtype, radi, radj, kn_c, overlap, hist, false, delastic);

  // the spring as compute() left it (already within Eq. 6's limit), the
  // same limit applied again in case the normal force has dropped since
  double ft[3] = {-ks_c * hist[0], -ks_c * hist[1], -ks_c * hist[2]};
  const double smag = sqrt(hist[0] * hist[0] + hist[1] * hist[1] + hist[2] * hist[2]);
  const double fslim = pmup[itype][jtype] * fn_mag;
  if (ks_c * smag > fslim) {
    const double scale = fslim / (ks_c * smag);
    for (double &c : ft) c *= scale;
  }

  double fnorm = fn_mag;
  const double bn = pbn[itype][jtype], bt = pbt[itype][jtype];
  if (bn > 0.0 || bt > 0.0) {
    const double a1 = radi - 0.5 * overlap, a2 = radj - 0.5 * overlap;
    double vt[3];
    const double vn =
        MohrCommon::tangential_velocity(atom->v[i], atom->v[j], atom->omega[i], atom->omega[j], a1, a2, nv, vt);
    const double meff = pair_meff(i, j);
    fnorm = MAX(0.0, fnorm - 2.0 * bn * sqrt(kn_c * meff) * vn);
    const double gt = 2.0 * bt * sqrt(ks_c * meff);
    for (int k = 0; k < 3; k++) ft[k] -= gt * vt[k];
  }

  fforce = fnorm / r;
  svector[0] = ft[0];
  svector[1] = ft[1];
  svector[2] = ft[2];
  svector[3] = sqrt(ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2]);
  svector[4] = hist[3];
  const double smag_c = MIN(smag, (ks_c > 0.0) ? fslim / ks_c : 0.0);
  return 0.5 * kn_c * delastic * delastic + 0.5 * ks_c * smag_c * smag_c;
}

/* ---------------------------------------------------------------------- */

void *PairMohrContact::extract(const char *str, int &dim)
{
  dim = 2;
  if (strcmp(str, "kn") == 0) return (void *) pkn;
  if (strcmp(str, "ks") == 0) return (void *) pks;
  if (strcmp(str, "mu_p") == 0) return (void *) pmup;
  if (strcmp(str, "mu_r") == 0) return (void *) pmur;
  if (strcmp(str, "crush") == 0) return (void *) pcrush;
  if (strcmp(str, "lock") == 0) return (void *) plock;
  if (strcmp(str, "harden") == 0) return (void *) pharden;
  if (strcmp(str, "mode") == 0) return (void *) pmode;    // MohrCommon::MICRO or MACRO
  dim = 0;
  return nullptr;
}
