/* ----------------------------------------------------------------------
   runwaydem - the contact law of unbonded pairs: its coefficients per type
   pair (pair_coeff's micro or macro form, doc/pair_mohr_contact.md), their
   restart records and extract(); the law itself is in mohr_contact_model.h
------------------------------------------------------------------------- */

#include "mohr_contact_model.h"

#include "material.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "utils.h"

#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using MohrCommon::MACRO;
using MohrCommon::MICRO;

/* ---------------------------------------------------------------------- */

MohrContactModel::MohrContactModel(LAMMPS *lmp) :
    Pointers(lmp), pmode(nullptr), pkn(nullptr), pks(nullptr), pmup(nullptr), pE(nullptr),
    pnu(nullptr), pmu(nullptr), pbn(nullptr), pbt(nullptr), pmur(nullptr), pcrush(nullptr),
    plock(nullptr), pharden(nullptr), pconfine(nullptr), pcrushd0(nullptr), pcrushm(nullptr), prollspring(nullptr),
    prolleta(nullptr), any_confine(false), any_rollspring(false)
{
}

MohrContactModel::~MohrContactModel()
{
  destroy();
}

/* ----------------------------------------------------------------------
   the per-type-pair double arrays, in the restart record's order: their
   addresses (allocate, destroy) and the arrays themselves (the record)
------------------------------------------------------------------------- */

std::array<double ***, MohrContactModel::NARRAYS> MohrContactModel::arrays()
{
  return {&pkn, &pks, &pmup, &pE, &pnu, &pmu, &pbn, &pbt, &pmur, &pcrush, &plock, &pharden, &pconfine, &pcrushd0, &pcrushm,
          &prollspring, &prolleta};
}

std::array<double **, MohrContactModel::NARRAYS> MohrContactModel::record() const
{
  return {pkn, pks, pmup, pE, pnu, pmu, pbn, pbt, pmur, pcrush, plock, pharden, pconfine, pcrushd0, pcrushm, prollspring, prolleta};
}

void MohrContactModel::allocate()
{
  destroy();
  const int np1 = atom->ntypes + 1;
  memory->create(pmode, np1, np1, "pair:pmode");
  for (double ***a : arrays())
    memory->create(*a, np1, np1, "pair:mohr_contact_coeff");
  for (int i = 0; i < np1; i++)
    for (int j = 0; j < np1; j++) {
      pmode[i][j] = MICRO;
      for (double ***a : arrays()) (*a)[i][j] = 0.0;
    }
  any_confine = any_rollspring = false;
}

void MohrContactModel::destroy()
{
  memory->destroy(pmode);
  for (double ***a : arrays())
    memory->destroy(*a);
}

/* ----------------------------------------------------------------------
   pair_coeff's values checked and converted: micro Kn Ks mu_p as given,
   macro E nu mu to per-unit-d Kn, Ks (Eqs. 7, 8) and mu_p (Eq. 11);
   `friction mu_c` replaces mu_p
------------------------------------------------------------------------- */

MohrContactCoeffs MohrContactModel::convert(const MohrCommon::CoeffArgs &c) const
{
  MohrContactCoeffs k;
  const double *val = c.val;
  k.mode = c.mode;
  if (c.mode == MICRO) {
    if (val[0] <= 0.0) error->all(FLERR, "Illegal pair_coeff mohr/contact micro: Kn = {} must be > 0", val[0]);
    if (val[1] < 0.0) error->all(FLERR, "Illegal pair_coeff mohr/contact micro: Ks = {} must be >= 0", val[1]);
    if (val[2] < 0.0) error->all(FLERR, "Illegal pair_coeff mohr/contact micro: mu_p = {} must be >= 0", val[2]);
    k.kn = val[0];
    k.ks = val[1];
    k.mup = val[2];
  } else {
    runwaydem::MacroProperties p;
    p.E = val[0];
    p.nu = val[1];
    p.mu = val[2];
    const std::string msg = runwaydem::check_macro(p, runwaydem::MacroUse::Contact);
    if (!msg.empty()) error->all(FLERR, "Illegal pair_coeff mohr/contact macro: {}", msg);
    const auto s = runwaydem::micro_scaling(p, runwaydem::MacroUse::Contact);
    k.kn = s.kn1;
    k.ks = s.ks1;
    k.mup = s.mu_p;
    k.E = val[0];
    k.nu = val[1];
    k.mu = val[2];
  }
  if (c.friction >= 0.0) k.mup = c.friction;
  k.beta_n = c.beta_n;
  k.beta_t = c.beta_t;
  k.mu_r = c.rolling;
  k.roll_eta = c.roll_eta;
  k.crush = c.crush;
  k.lock = c.lock;
  k.harden = c.harden;
  k.confine = c.confine;
  k.crush_d0 = c.crush_d0;
  k.crush_m = c.crush_m;
  return k;
}

void MohrContactModel::set_coeff(int i, int j, const MohrContactCoeffs &k)
{
  for (int pass = 0; pass < 2; pass++) {
    const int a = pass ? j : i, b = pass ? i : j;
    pmode[a][b] = k.mode;
    pkn[a][b] = k.kn;
    pks[a][b] = k.ks;
    pmup[a][b] = k.mup;
    pE[a][b] = k.E;
    pnu[a][b] = k.nu;
    pmu[a][b] = k.mu;
    pbn[a][b] = k.beta_n;
    pbt[a][b] = k.beta_t;
    pmur[a][b] = k.mu_r;
    pcrush[a][b] = k.crush;
    plock[a][b] = k.lock;
    pharden[a][b] = k.harden;
    pconfine[a][b] = k.confine;
    pcrushd0[a][b] = k.crush_d0;
    pcrushm[a][b] = k.crush_m;
    prollspring[a][b] = (k.roll_eta >= 0.0 && k.mu_r > 0.0) ? 1.0 : 0.0;
    prolleta[a][b] = MAX(0.0, k.roll_eta);
  }
  find_switches();
}

// the laws some type pair uses: confinement (the pair keeps the spheres'
// p), a rolling spring (the contact keeps MAXHISTORY values)
void MohrContactModel::find_switches()
{
  any_confine = any_rollspring = false;
  for (int a = 1; a <= atom->ntypes; a++)
    for (int b = 1; b <= atom->ntypes; b++) {
      if (pconfine[a][b] > 0.0) any_confine = true;
      if (prollspring[a][b] > 0.0) any_rollspring = true;
    }
}

/* ----------------------------------------------------------------------
   restart record of type pair i-j (after the pair's setflag): the mode,
   then Kn, Ks, mu_p, E, nu, mu, beta_n, beta_t, mu_r, crush, lock, harden,
   confine, crush_d0, crush_m, the rolling spring's switch and eta_r; the
   pair's restart marker tells the layout: 1 (before confine) has neither
   confine nor what follows it, 2 (before crushsize) no size effect, 3
   (before rollspring) no rolling spring, each read as 0 (none)
------------------------------------------------------------------------- */

void MohrContactModel::write_restart(FILE *fp, int i, int j) const
{
  fwrite(&pmode[i][j], sizeof(int), 1, fp);
  for (double **a : record()) fwrite(&a[i][j], sizeof(double), 1, fp);
}

void MohrContactModel::read_restart(FILE *fp, int i, int j, int layout)
{
  const int me = comm->me;
  if (me == 0) utils::sfread(FLERR, &pmode[i][j], sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&pmode[i][j], 1, MPI_INT, 0, world);
  pmode[j][i] = pmode[i][j];
  for (double **a : record()) {
    const bool absent = (a == pconfine && layout < 2) || ((a == pcrushd0 || a == pcrushm) && layout < 3) ||
        ((a == prollspring || a == prolleta) && layout < 4);
    if (absent) {
      a[i][j] = a[j][i] = 0.0;
      continue;
    }
    if (me == 0) utils::sfread(FLERR, &a[i][j], sizeof(double), 1, fp, nullptr, error);
    MPI_Bcast(&a[i][j], 1, MPI_DOUBLE, 0, world);
    a[j][i] = a[i][j];
  }
  if (pconfine[i][j] > 0.0) any_confine = true;
  if (prollspring[i][j] > 0.0) any_rollspring = true;
}

/* ----------------------------------------------------------------------
   the per-type-pair arrays by name (dim 2; fix adapt, tests); nullptr and
   dim 0 for an unknown name
------------------------------------------------------------------------- */

void *MohrContactModel::extract(const char *name, int &dim) const
{
  dim = 2;
  if (strcmp(name, "kn") == 0) return (void *) pkn;
  if (strcmp(name, "ks") == 0) return (void *) pks;
  if (strcmp(name, "mu_p") == 0) return (void *) pmup;
  if (strcmp(name, "mu_r") == 0) return (void *) pmur;
  if (strcmp(name, "roll_eta") == 0) return (void *) prolleta;
  if (strcmp(name, "crush") == 0) return (void *) pcrush;
  if (strcmp(name, "lock") == 0) return (void *) plock;
  if (strcmp(name, "harden") == 0) return (void *) pharden;
  if (strcmp(name, "confine") == 0) return (void *) pconfine;
  if (strcmp(name, "crush_d0") == 0) return (void *) pcrushd0;
  if (strcmp(name, "crush_m") == 0) return (void *) pcrushm;
  if (strcmp(name, "mode") == 0) return (void *) pmode;    // MohrCommon::MICRO or MACRO
  dim = 0;
  return nullptr;
}
