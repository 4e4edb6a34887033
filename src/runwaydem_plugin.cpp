// Plugin entry point of runwaydem: registers the project's LAMMPS styles.
// Used by `plugin load runwaydemplugin.so`, by LAMMPS_PLUGIN_PATH auto-loading
// and by the project's own `lmp` (which puts this plugin on that path).

#include "lammpsplugin.h"

#include "version.h"

#include "bond_bpm_mohr.h"
#include "compute_bpm_mohr_broken.h"
#include "create_bonds_gap.h"
#include "pair_mohr_contact.h"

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
  lammpsplugin_t p;
  p.version = LAMMPS_VERSION;
  p.author = AUTHOR;
  p.handle = handle;

  p.style = "bond";
  p.name = "bpm/mohr";
  p.info = "runwaydem breakable normal+shear spring bond with Mohr-Coulomb strength";
  p.creator.v1 = (lammpsplugin_factory1 *) &create1<BondBPMMohr>;
  (*reg)(&p, lmp);

  p.style = "pair";
  p.name = "mohr/contact";
  p.info = "runwaydem compression-only spring contact with Coulomb friction";
  p.creator.v1 = (lammpsplugin_factory1 *) &create1<PairMohrContact>;
  (*reg)(&p, lmp);

  p.style = "compute";
  p.name = "bpm/mohr/broken";
  p.info = "runwaydem broken-bond counts by failure mode";
  p.creator.v2 = (lammpsplugin_factory2 *) &create2<ComputeBPMMohrBroken>;
  (*reg)(&p, lmp);

  p.style = "command";
  p.name = "create_bonds/gap";
  p.info = "runwaydem bonding by surface gap relative to the mean diameter";
  p.creator.v1 = (lammpsplugin_factory1 *) &create1<CreateBondsGap>;
  (*reg)(&p, lmp);
}
