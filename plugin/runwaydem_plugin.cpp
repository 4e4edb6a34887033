// Plugin entry point of runwaydem: registers the project's LAMMPS styles.
// Used by `plugin load runwaydemplugin.so`, by LAMMPS_PLUGIN_PATH auto-loading
// and by the project's own `lmp` (which puts this plugin on that path).

#include "lammpsplugin.h"

#include "version.h"

#include "bond_bpm_mohr.h"
#include "bond_bpm_mohr_omp.h"
#include "compute_bpm_mohr_broken.h"
#include "create_bonds_gap.h"
#include "fix_projectile.h"
#include "fix_restart_forces.h"
#include "fix_wall_servo.h"
#include "pair_mohr_contact.h"
#include "pair_mohr_contact_omp.h"

using namespace LAMMPS_NS;

namespace {
template <class T> void *create1(void *lmp)
{
  return new T(static_cast<LAMMPS *>(lmp));
}
template <class T> void *create2(void *lmp, int narg, char **arg)
{
  return new T(static_cast<LAMMPS *>(lmp), narg, arg);
}

constexpr const char *AUTHOR = "runwaydem developers";
}    // namespace

extern "C" __attribute__((visibility("default"))) void lammpsplugin_init(void *lmp, void *handle,
                                                                         void *regfunc)
{
  auto reg = (lammpsplugin_regfunc) regfunc;
  auto add = [&](const char *style, const char *name, const char *info, void *creator) {
    lammpsplugin_t p;
    p.version = LAMMPS_VERSION;
    p.style = style;
    p.name = name;
    p.info = info;
    p.author = AUTHOR;
    p.creator.v1 = (lammpsplugin_factory1 *) creator;    // v1/v2 share the union slot
    p.handle = handle;
    (*reg)(&p, lmp);
  };
  add("bond", "bpm/mohr", "runwaydem breakable normal+shear spring bond with Mohr-Coulomb strength",
      (void *) &create1<BondBPMMohr>);
  add("pair", "mohr/contact", "runwaydem compression-only spring contact with Coulomb friction",
      (void *) &create1<PairMohrContact>);
  add("bond", "bpm/mohr/omp", "runwaydem bond bpm/mohr, threaded (package omp)",
      (void *) &create1<BondBPMMohrOMP>);
  add("pair", "mohr/contact/omp", "runwaydem pair mohr/contact, threaded (package omp)",
      (void *) &create1<PairMohrContactOMP>);
  add("compute", "bpm/mohr/broken", "runwaydem broken-bond counts by failure mode",
      (void *) &create2<ComputeBPMMohrBroken>);
  add("fix", "projectile", "runwaydem rigid analytic-nose projectile with penalty contact",
      (void *) &create2<FixProjectile>);
  add("fix", "restart/forces", "runwaydem forces and torques kept in restart files for an exact continuation",
      (void *) &create2<FixRestartForces>);
  add("fix", "wall/servo", "runwaydem planar walls: fixed, moving or servo-controlled to a stress",
      (void *) &create2<FixWallServo>);
  add("command", "create_bonds/gap", "runwaydem bonding by surface gap relative to the mean diameter",
      (void *) &create1<CreateBondsGap>);
}
