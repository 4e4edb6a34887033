/* ----------------------------------------------------------------------
   runwaydem - bonded discrete elements for runway penetration, on LAMMPS
   pair_style mohr/contact (doc/pair_mohr_contact.md)

   For pairs that are not bonded (special_lj weight 0 marks a bond), the
   contact law of MohrContactModel (mohr_contact_model.h: normal spring,
   crushing, shear spring within the Coulomb limit of Eq. 6, damping,
   rolling friction; Eqs. 7, 8, 11 in macro form) on each touching pair of
   the neighbor list, with its history in fix NEIGH_HISTORY: this file
   holds the neighbor loop, the coefficients' commands and restart, and
   single().
------------------------------------------------------------------------- */

#include "pair_mohr_contact.h"

#include "mohr_common.h"
#include "mohr_contact_model.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

PairMohrContact::PairMohrContact(LAMMPS *lmp) :
    PairGranHookeHistory(lmp), model(new MohrContactModel(lmp)), pacc(nullptr),
    pnext(nullptr), pused_vec(nullptr), nmax_acc(0), inext(-1), iused(-1), summing(false), bond_closes(false)
{
  // contact history: the shear spring (3) and the plastic overlap delta_p (1),
  // and the rolling spring's torque (3) where pair_coeff sets one (init_style);
  // on a transfer to the partner the shear changes sign, delta_p does not
  size_history = MohrContactModel::NHISTORY;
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
  delete model;
  memory->destroy(pacc);
}

/* ---------------------------------------------------------------------- */

void PairMohrContact::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  // confinement (pair_coeff ... confine k): the spheres' particle stress of
  // the last step in use, this step's summed into pacc
  const bool confined = model->confined();
  double *pused = nullptr;
  if (confined) pused = confinement_begin();

  const int nlocal = atom->nlocal, newton_pair = force->newton_pair;
  contact_loop(0, list->inum, pused, false, atom->f, atom->torque,
               [&](int i, int j, const MohrContactForce &out, const double *del) {
                 ev_tally_xyz(i, j, nlocal, newton_pair, out.energy, 0.0, out.f[0], out.f[1], out.f[2], del[0],
                              del[1], del[2]);
               });

  if (confined && !bond_closes) confinement_close();
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   one neighbour pair i-j of compute(): when the spheres touch, the contact
   law's force on i (out) with the contact's geometry and history in c and
   del = x_i - x_j; when they do not, false, and the history cleared
------------------------------------------------------------------------- */

bool PairMohrContact::contact_pair(int i, int j, int &touch, double *shear, const double *pused, MohrContact &c,
                                   MohrContactForce &out, double del[3]) const
{
  double **x = atom->x;
  const double *radius = atom->radius;
  del[0] = x[i][0] - x[j][0];
  del[1] = x[i][1] - x[j][1];
  del[2] = x[i][2] - x[j][2];
  const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
  const double radsum = radius[i] + radius[j];
  if (rsq >= radsum * radsum) {
    touch = 0;
    for (int k = 0; k < size_history; k++) shear[k] = 0.0;
    return false;
  }
  fill_contact(i, j, c);
  c.r = sqrt(rsq);
  const double rinv = 1.0 / c.r;
  for (int k = 0; k < 3; k++) c.n[k] = del[k] * rinv;
  c.hist = shear;
  if (pused) c.pconf = MAX(0.0, 0.5 * (pused[i] + pused[j]));    // tension does not weaken
  touch = 1;
  model->contact_force(c, out);
  return true;
}

/* ----------------------------------------------------------------------
   the contact's force and torques on i and, where jtoo (newton pair on or
   j owned), the opposite force, its own sliding torque and the opposite
   rolling torque on j, into f and torque (the atoms' or a thread's)
------------------------------------------------------------------------- */

void PairMohrContact::add_contact(int i, int j, bool jtoo, const MohrContactForce &out, double **f,
                                  double **torque)
{
  for (int k = 0; k < 3; k++) {
    f[i][k] += out.f[k];
    torque[i][k] += out.tq_i[k];
    if (jtoo) {
      f[j][k] -= out.f[k];
      torque[j][k] += out.tq_j[k];
    }
  }
  if (out.rolling)
    for (int k = 0; k < 3; k++) {
      torque[i][k] -= out.roll[k];
      if (jtoo) torque[j][k] += out.roll[k];
    }
}

/* ----------------------------------------------------------------------
   the contact's lever arms a = R - delta / 2 times its normal force fn into
   the confinement sums of i and (jtoo) j; atomic where threads share them
------------------------------------------------------------------------- */

void PairMohrContact::add_confinement(int i, int j, bool jtoo, double r, double fn, bool atomic)
{
  const double *radius = atom->radius;
  const double half_overlap = 0.5 * (radius[i] + radius[j] - r);
  MohrCommon::add_shared(pacc[i], (radius[i] - half_overlap) * fn, atomic);
  if (jtoo) MohrCommon::add_shared(pacc[j], (radius[j] - half_overlap) * fn, atomic);
}

/* ----------------------------------------------------------------------
   the spheres' confinement for pair_coeff ... confine k, lagged one step:
   p_next[i] = sum_c a_c Fn_c / (4 pi R_i^3), the mean stress in sphere i
   from the normal forces of its contacts and, with bond_style bpm/mohr,
   its bonds (the particle stress (1/V) sum_c x_c (x) f_c, Christoffersen
   et al. 1981; tangential forces add nothing to its trace on a sphere;
   compression positive), and p_used[i] the value this step's contacts
   see. The bond style runs after the pair in a step: it adds its bonds
   to the open sums and closes them (confinement_close). Both are per-atom
   vectors of a fix property/atom (they migrate with the atoms and are
   kept in restart files), found once by init_style. A step copies p_next into
   p_used first; the setup of a run does not, so that it recomputes the
   forces of the step it starts from with the confinement they had.
------------------------------------------------------------------------- */

void PairMohrContact::confinement_fix()
{
  const std::string id = confine_fix_id(), name = confine_name();
  if (!modify->get_fix_by_id(id)) modify->add_fix(fmt::format("{} all property/atom d_{} d_{}_used", id, name, name));
  int flag, cols;
  inext = atom->find_custom(name.c_str(), flag, cols);
  iused = atom->find_custom((name + "_used").c_str(), flag, cols);
  if (inext < 0 || iused < 0)
    error->all(FLERR, "Pair mohr/contact: fix {} does not hold the confinement's per-atom vectors d_{} and d_{}_used",
               id, name, name);
}

std::string PairMohrContact::confine_fix_id() const
{
  return "MOHR_CONFINE" + confine_suffix();
}

std::string PairMohrContact::confine_name() const
{
  return "mohr_confine" + confine_suffix();
}

// the first instance of this style has no suffix (its per-atom names are
// what a user dumps: d_mohr_confine); more instances (hybrid) are numbered
std::string PairMohrContact::confine_suffix() const
{
  const int n = instance_me - 9000000;
  return (n > 0) ? std::to_string(n) : std::string();
}

double *PairMohrContact::confinement_begin()
{
  pnext = atom->dvector[inext];
  pused_vec = atom->dvector[iused];
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  if (summing)
    error->all(FLERR, "Pair mohr/contact: the confinement sums of the last force computation were not "
                      "closed (bond style {} did not run after the pair)", force->bond_style);
  if (!update->setupflag)
    for (int i = 0; i < nlocal; i++) pused_vec[i] = pnext[i];
  comm->forward_comm(this);
  if (atom->nmax > nmax_acc) {
    memory->destroy(pacc);
    nmax_acc = atom->nmax;
    memory->create(pacc, nmax_acc, "pair:mohr_confine_acc");
  }
  for (int i = 0; i < nall; i++) pacc[i] = 0.0;
  summing = true;
  return pused_vec;
}

void PairMohrContact::confinement_close()
{
  if (!summing) return;
  summing = false;
  if (force->newton_pair) comm->reverse_comm(this);
  const double *radius = atom->radius;
  for (int i = 0; i < atom->nlocal; i++) {
    const double r = radius[i];
    pnext[i] = (r > 0.0) ? pacc[i] / (MathConst::MY_4PI * r * r * r) : 0.0;
  }
}

// single()'s pair confinement: the mean of p_used of i and j (0 without confine)
double PairMohrContact::confinement_used(int i, int j) const
{
  if (!model->confined() || iused < 0) return 0.0;
  const double *p = atom->dvector[iused];
  return MAX(0.0, 0.5 * (p[i] + p[j]));
}

// forward: p_used to the ghosts (and gran/hooke/history's pack of the rigid
// bodies' masses is not used: this style's compute ignores fix rigid)
int PairMohrContact::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  for (int k = 0; k < n; k++) buf[k] = pused_vec[list[k]];
  return n;
}

void PairMohrContact::unpack_forward_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) pused_vec[first + k] = buf[k];
}

// reverse: the ghosts' sums of a Fn back to their owners (newton pair on)
int PairMohrContact::pack_reverse_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) buf[k] = pacc[first + k];
  return n;
}

void PairMohrContact::unpack_reverse_comm(int n, int *list, double *buf)
{
  for (int k = 0; k < n; k++) pacc[list[k]] += buf[k];
}

/* ----------------------------------------------------------------------
   atoms i and j as the contact law sees them; fix freeze's atoms count as
   infinitely heavy for the damping
------------------------------------------------------------------------- */

void PairMohrContact::fill_contact(int i, int j, MohrContact &c) const
{
  c.itype = atom->type[i];
  c.jtype = atom->type[j];
  c.radi = atom->radius[i];
  c.radj = atom->radius[j];
  c.vi = atom->v[i];
  c.vj = atom->v[j];
  c.wi = atom->omega[i];
  c.wj = atom->omega[j];
  c.mi = atom->rmass[i];
  c.mj = atom->rmass[j];
  c.frozen_i = (atom->mask[i] & freeze_group_bit) != 0;
  c.frozen_j = (atom->mask[j] & freeze_group_bit) != 0;
}

/* ---------------------------------------------------------------------- */

void PairMohrContact::settings(int narg, char **arg)
{
  if (narg > 0)
    error->all(FLERR, "Illegal pair_style mohr/contact command: unexpected argument '{}'", arg[0]);
}

/* ----------------------------------------------------------------------
   pair_coeff I J micro Kn Ks mu_p [damp beta_n beta_t] [friction mu_c] [rolling mu_r]
                                   [crush F_c lock [harden h] [confine k] [crushsize d0 m]]
   pair_coeff I J macro E nu mu    [damp beta_n beta_t] [friction mu_c] [rolling mu_r]
                                   [crush sigma_c lock [harden h] [confine k] [crushsize d0 m]]
   friction: the sliding friction of Eq. (6) set directly instead of mu_p
   (micro value or Eq. (11) of mu); rolling: the rolling friction coefficient;
   crush: the crushing force [N] (micro) or strength [Pa] (macro) and the lock;
   harden: the crushing's linear hardening (the yield force (1 + h) F_c at the lock);
   confine: the yield force's rise with the spheres' mean stress; crushsize:
   F_c x (d / d0)^-m, the strength of smaller grains higher
------------------------------------------------------------------------- */

void PairMohrContact::coeff(int narg, char **arg)
{
  if (narg < 3)
    error->all(FLERR, "Incorrect args for pair_coeff mohr/contact: expected I J micro|macro and 3 values");
  if (!allocated) allocate();
  if (!model->allocated()) model->allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  const auto c = MohrCommon::parse_coeff(lmp, "pair_coeff mohr/contact", 3, narg - 2, &arg[2], true);
  const MohrContactCoeffs k = model->convert(c);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      model->set_coeff(i, j, k);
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
  // the contact history in the plain fix NEIGH_HISTORY, also under `suffix
  // omp` (the base class would ask for its suffixed variant): LAMMPS's
  // FixNeighHistoryOMP ignores nondefault_history_transfer and would hand
  // the partner a negated plastic overlap
  // the history's size is fixed when its fix is made (the first run): a
  // rolling spring set later finds no room for its moment
  const int nhist = model->nhistory();
  if (fix_history && fix_history->get_dnum() < nhist)
    error->all(FLERR,
               "Pair mohr/contact: the contact history holds {} values a contact and pair_coeff now asks for {}: "
               "set rollspring before the first run (or after clear)",
               fix_history->get_dnum(), nhist);
  size_history = fix_history ? fix_history->get_dnum() : nhist;
  if (history && !fix_history) {
    const auto cmd = fmt::format("NEIGH_HISTORY_HH{} all NEIGH_HISTORY {}", instance_me, size_history);
    fix_history = dynamic_cast<FixNeighHistory *>(
        modify->replace_fix("NEIGH_HISTORY_HH_DUMMY" + std::to_string(instance_me), cmd, 0));
    fix_history->pair = this;
  }
  PairGranHookeHistory::init_style();
  // one value each way per step: p_used forward, the sums of a Fn reverse
  comm_forward = 1;
  comm_reverse = 1;
  inext = iused = -1;
  if (model->confined()) confinement_fix();
  // the bond style finds this pair as MohrCommon::contact_pair (one instance)
  bond_closes = model->confined() && MohrCommon::mohr_bond(force) && MohrCommon::contact_pair(force) == this;
  summing = false;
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

// the restart record starts with a layout marker (negative: a setflag is
// 0 or 1), then per type pair its setflag and the model's record: -4 this
// build's, -3 without the rolling spring, -2 without the crush size effect
// either (read as none), and a file without the marker holds records
// without confine either (read as 0)
static constexpr int RESTART_LAYOUT = -4;

void PairMohrContact::write_restart(FILE *fp)
{
  fwrite(&RESTART_LAYOUT, sizeof(int), 1, fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) model->write_restart(fp, i, j);
    }
}

void PairMohrContact::read_restart(FILE *fp)
{
  allocate();
  model->allocate();
  int first = 0;
  if (comm->me == 0) utils::sfread(FLERR, &first, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&first, 1, MPI_INT, 0, world);
  if (first < 0 && first != RESTART_LAYOUT && first != -3 && first != -2)
    error->all(FLERR, "Pair mohr/contact: restart file of an unknown layout {} (this build writes {})", first,
               RESTART_LAYOUT);
  const int layout = (first < 0) ? -first : 1;    // 1: no marker, the record before confine
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (i == 1 && j == 1 && layout == 1)
        setflag[i][j] = first;
      else {
        if (comm->me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
        MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      }
      if (setflag[i][j]) model->read_restart(fp, i, j, layout);
    }
}

/* ----------------------------------------------------------------------
   history of pair i-j handed to j-i (newton off, ghost partners): the
   model's layout, the shear spring changes sign, the plastic overlap not
------------------------------------------------------------------------- */

void PairMohrContact::transfer_history(double *source, double *target, int, int)
{
  MohrContactModel::transfer_history(source, target, size_history);
}

/* ----------------------------------------------------------------------
   the contact history of pair i-j, oriented as seen from i, copied into
   out[size_history]: looked up in i's neighbor list of this
   pair, else in j's (owned j) and handed over by transfer_history; nullptr
   when the pair has none (a new contact). The entries are masked with NEIGHMASK: a pair of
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
      double *src = &hist[size_history * jj];
      if (pass == 0)
        for (int k = 0; k < size_history; k++) out[k] = src[k];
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
  const double radsum = atom->radius[i] + atom->radius[j];
  if (rsq >= radsum * radsum) return 0.0;

  double hist[MohrContactModel::MAXHISTORY] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  find_history(i, j, hist);
  MohrContact c;
  fill_contact(i, j, c);
  c.itype = itype;
  c.jtype = jtype;
  double **x = atom->x;
  const double delx = x[i][0] - x[j][0], dely = x[i][1] - x[j][1], delz = x[i][2] - x[j][2];
  c.r = sqrt(rsq);
  c.n[0] = delx / c.r;
  c.n[1] = dely / c.r;
  c.n[2] = delz / c.r;
  c.hist = hist;
  c.pconf = confinement_used(i, j);
  MohrContactForce out;
  model->stored_force(c, out);

  fforce = out.fn / c.r;
  svector[0] = out.ft[0];
  svector[1] = out.ft[1];
  svector[2] = out.ft[2];
  svector[3] = sqrt(out.ft[0] * out.ft[0] + out.ft[1] * out.ft[1] + out.ft[2] * out.ft[2]);
  svector[4] = hist[3];
  return out.energy;
}

/* ----------------------------------------------------------------------
   "contact_model": the MohrContactModel (an object, not a number: dim -1,
   so fix adapt refuses it), for styles that use the law without this
   header (fix projectile); else the model's per-type-pair arrays ("kn",
   "ks", "mu_p", "mu_r", "crush", "lock", "harden", "confine", "crush_d0",
   "crush_m", "mode": dim 2)
------------------------------------------------------------------------- */

void *PairMohrContact::extract(const char *str, int &dim)
{
  if (strcmp(str, "contact_model") == 0) {
    dim = -1;
    return (void *) model;
  }
  return model->extract(str, dim);
}
