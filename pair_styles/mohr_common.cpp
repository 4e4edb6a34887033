/* ----------------------------------------------------------------------
   runwaydem - coefficient syntax shared by bpm/mohr and mohr/contact
------------------------------------------------------------------------- */

#include "mohr_common.h"

#include "error.h"
#include "force.h"
#include "lammps.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;

namespace {

using MohrCommon::CoeffArgs;

// one optional keyword of the coefficient syntax: its values' names, where
// it is allowed, and the reader that checks and stores them
enum class Scope { BOTH, PAIR, BOND };
struct Keyword {
  const char *name;
  int nvalues;
  const char *values;    // named in the "needs ... values" message
  Scope scope;           // PAIR: allow_friction, BOND: allow_rate
  void (*read)(LAMMPS *lmp, const char *cmd, char **v, CoeffArgs &c);
};

double number(LAMMPS *lmp, const char *s)
{
  return utils::numeric(FLERR, s, false, lmp);
}

const Keyword KEYWORDS[] = {
    {"damp", 2, "beta_n beta_t", Scope::BOTH,
     [](LAMMPS *lmp, const char *cmd, char **v, CoeffArgs &c) {
       c.beta_n = number(lmp, v[0]);
       c.beta_t = number(lmp, v[1]);
       if (c.beta_n < 0.0) lmp->error->all(FLERR, "Illegal {}: damping ratio beta_n = {} < 0", cmd, c.beta_n);
       if (c.beta_t < 0.0) lmp->error->all(FLERR, "Illegal {}: damping ratio beta_t = {} < 0", cmd, c.beta_t);
     }},
    {"friction", 1, "mu_c", Scope::PAIR,
     [](LAMMPS *lmp, const char *cmd, char **v, CoeffArgs &c) {
       c.friction = number(lmp, v[0]);
       if (c.friction < 0.0)
         lmp->error->all(FLERR, "Illegal {}: sliding friction mu_c = {} must be >= 0", cmd, c.friction);
     }},
    {"rolling", 1, "mu_r", Scope::PAIR,
     [](LAMMPS *lmp, const char *cmd, char **v, CoeffArgs &c) {
       c.rolling = number(lmp, v[0]);
       c.rolling_keywords++;
       if (!(c.rolling >= 0.0) || !std::isfinite(c.rolling))
         lmp->error->all(FLERR, "Illegal {}: rolling friction mu_r = {} must be >= 0", cmd, c.rolling);
     }},
    {"rollspring", 2, "mu_r eta_r", Scope::PAIR,
     [](LAMMPS *lmp, const char *cmd, char **v, CoeffArgs &c) {
       c.rolling = number(lmp, v[0]);
       c.roll_eta = number(lmp, v[1]);
       c.rolling_keywords++;
       if (!(c.rolling > 0.0) || !std::isfinite(c.rolling))
         lmp->error->all(FLERR, "Illegal {}: rollspring mu_r = {} must be > 0", cmd, c.rolling);
       if (!(c.roll_eta >= 0.0 && c.roll_eta <= 1.0))
         lmp->error->all(FLERR, "Illegal {}: rollspring damping ratio eta_r = {} must lie in [0, 1]", cmd, c.roll_eta);
     }},
    {"crush", 2, "sigma_c lock", Scope::PAIR,
     [](LAMMPS *lmp, const char *cmd, char **v, CoeffArgs &c) {
       c.crush = number(lmp, v[0]);
       c.lock = number(lmp, v[1]);
       if (!(c.crush > 0.0) || !std::isfinite(c.crush))
         lmp->error->all(FLERR, "Illegal {}: crush strength sigma_c = {} must be > 0", cmd, c.crush);
       if (!(c.lock > 0.0 && c.lock <= 1.0))
         lmp->error->all(FLERR, "Illegal {}: crush lock = {} must lie in (0, 1] (a fraction of the smaller radius)",
                         cmd, c.lock);
     }},
    {"harden", 1, "h", Scope::PAIR,
     [](LAMMPS *lmp, const char *cmd, char **v, CoeffArgs &c) {
       c.harden = number(lmp, v[0]);
       if (!(c.harden >= 0.0) || !std::isfinite(c.harden))
         lmp->error->all(FLERR, "Illegal {}: crush hardening h = {} must be >= 0", cmd, c.harden);
     }},
    {"confine", 1, "k", Scope::PAIR,
     [](LAMMPS *lmp, const char *cmd, char **v, CoeffArgs &c) {
       c.confine = number(lmp, v[0]);
       if (!(c.confine >= 0.0) || !std::isfinite(c.confine))
         lmp->error->all(FLERR, "Illegal {}: crush confinement k = {} must be >= 0", cmd, c.confine);
     }},
    {"crushsize", 2, "d0 m", Scope::PAIR,
     [](LAMMPS *lmp, const char *cmd, char **v, CoeffArgs &c) {
       c.crush_d0 = number(lmp, v[0]);
       c.crush_m = number(lmp, v[1]);
       if (!(c.crush_d0 > 0.0) || !std::isfinite(c.crush_d0))
         lmp->error->all(FLERR, "Illegal {}: crushsize reference diameter d0 = {} m must be > 0", cmd, c.crush_d0);
       // m = 3 / m_W for a Weibull modulus m_W (McDowell & Bolton 1998): m_W > 1
       if (!(c.crush_m >= 0.0 && c.crush_m < 3.0))
         lmp->error->all(FLERR, "Illegal {}: crushsize exponent m = {} must lie in [0, 3) (3 / the Weibull modulus)",
                         cmd, c.crush_m);
     }},
    {"rate", 2, "tau gmax", Scope::BOND,
     [](LAMMPS *lmp, const char *cmd, char **v, CoeffArgs &c) {
       c.tau = number(lmp, v[0]);
       c.gmax = number(lmp, v[1]);
       if (c.tau < 0.0) lmp->error->all(FLERR, "Illegal {}: rate tau = {} s must be >= 0", cmd, c.tau);
       if (c.gmax != 0.0 && c.gmax <= 1.0)
         lmp->error->all(FLERR, "Illegal {}: rate gmax = {} must be > 1 (or 0: no cap)", cmd, c.gmax);
     }},
    {"shearcap", 1, "gs", Scope::BOND,
     [](LAMMPS *lmp, const char *cmd, char **v, CoeffArgs &c) {
       c.gmax_shear = number(lmp, v[0]);
       if (!(c.gmax_shear > 1.0) || !std::isfinite(c.gmax_shear))
         lmp->error->all(FLERR, "Illegal {}: shearcap gs = {} must be > 1", cmd, c.gmax_shear);
     }},
    {"soften", 1, "Gf", Scope::BOND,
     [](LAMMPS *lmp, const char *cmd, char **v, CoeffArgs &c) {
       c.gf = number(lmp, v[0]);
       if (!(c.gf > 0.0) || !std::isfinite(c.gf))
         lmp->error->all(FLERR, "Illegal {}: soften Gf = {} J/m^2 must be > 0", cmd, c.gf);
     }},
};

// the keyword of this name allowed here, or nullptr
const Keyword *find_keyword(const char *name, bool allow_friction, bool allow_rate)
{
  for (const Keyword &k : KEYWORDS) {
    const bool allowed = k.scope == Scope::BOTH || (k.scope == Scope::PAIR && allow_friction) ||
        (k.scope == Scope::BOND && allow_rate);
    if (allowed && strcmp(name, k.name) == 0) return &k;
  }
  return nullptr;
}

}    // namespace

MohrCommon::CoeffArgs MohrCommon::parse_coeff(LAMMPS *lmp, const char *cmd, int nvalues, int narg,
                                              char **arg, bool allow_friction, bool allow_rate)
{
  Error *error = lmp->error;
  CoeffArgs c;
  if (narg < 1) error->all(FLERR, "Illegal {}: expected micro or macro and {} values", cmd, nvalues);
  const std::string kind = arg[0];
  if (kind == "micro")
    c.mode = MICRO;
  else if (kind == "macro")
    c.mode = MACRO;
  else
    error->all(FLERR, "Illegal {}: unknown parameter form '{}' (use micro or macro)", cmd, kind);
  if (narg < 1 + nvalues)
    error->all(FLERR, "Illegal {} {}: expected {} values, got {}", cmd, kind, nvalues, narg - 1);
  for (int k = 0; k < nvalues; k++) c.val[k] = utils::numeric(FLERR, arg[1 + k], false, lmp);

  int iarg = 1 + nvalues;
  while (iarg < narg) {
    const Keyword *k = find_keyword(arg[iarg], allow_friction, allow_rate);
    if (!k) error->all(FLERR, "Illegal {}: unknown keyword '{}'", cmd, arg[iarg]);
    if (iarg + 1 + k->nvalues > narg)
      error->all(FLERR, "Illegal {}: {} needs {} ({})", cmd, k->name, k->nvalues == 1 ? "one value" : "two values",
                 k->values);
    k->read(lmp, cmd, &arg[iarg + 1], c);
    iarg += 1 + k->nvalues;
  }
  if (c.rolling_keywords > 1)
    error->all(FLERR, "Illegal {}: rolling and rollspring are two laws of one rolling resistance: give one of them",
               cmd);
  if (c.gmax_shear > 0.0 && !(c.tau > 0.0))
    error->all(FLERR, "Illegal {}: shearcap {} needs rate tau gmax with tau > 0 (it caps the rate law's shear overstress)",
               cmd, c.gmax_shear);
  if (c.harden > 0.0 && c.crush == 0.0)
    error->all(FLERR, "Illegal {}: harden {} needs crush sigma_c lock (it hardens the crushing)", cmd, c.harden);
  if (c.crush_d0 > 0.0 && c.crush == 0.0)
    error->all(FLERR, "Illegal {}: crushsize {} {} needs crush sigma_c lock (it scales the crushing strength)", cmd,
               c.crush_d0, c.crush_m);
  if (c.confine > 0.0 && c.crush == 0.0)
    error->all(FLERR, "Illegal {}: confine {} needs crush sigma_c lock (it raises the crushing strength)", cmd,
               c.confine);
  return c;
}

/* ---------------------------------------------------------------------- */

Pair *MohrCommon::contact_pair(Force *force)
{
  Pair *p = force->pair_match("mohr/contact", 1, 0);
  return p ? p : force->pair_match("mohr/contact/omp", 1, 0);
}

Bond *MohrCommon::mohr_bond(Force *force)
{
  if (!force->bond) return nullptr;
  Bond *b = force->bond_match("bpm/mohr");
  return b ? b : force->bond_match("bpm/mohr/omp");
}
