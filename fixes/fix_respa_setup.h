/* ----------------------------------------------------------------------
   runwaydem - the setup-time force call of a fix that adds forces, under
   Verlet or r-RESPA (its forces at the outermost level, as LAMMPS's own
   force-adding fixes do)
------------------------------------------------------------------------- */

#ifndef RUNWAYDEM_FIX_RESPA_SETUP_H
#define RUNWAYDEM_FIX_RESPA_SETUP_H

#include "fix.h"
#include "respa.h"
#include "update.h"
#include "utils.h"

namespace runwaydem {

// the outermost r-RESPA level, or 0 under Verlet
inline int outer_respa_level(LAMMPS_NS::Update *update)
{
  if (!LAMMPS_NS::utils::strmatch(update->integrate_style, "^respa")) return 0;
  return dynamic_cast<LAMMPS_NS::Respa *>(update->integrate)->nlevels - 1;
}

inline void setup_post_force(LAMMPS_NS::Fix *fix, LAMMPS_NS::Update *update, int vflag, int ilevel)
{
  if (LAMMPS_NS::utils::strmatch(update->integrate_style, "^verlet")) {
    fix->post_force(vflag);
    return;
  }
  auto *respa = dynamic_cast<LAMMPS_NS::Respa *>(update->integrate);
  respa->copy_flevel_f(ilevel);
  fix->post_force_respa(vflag, ilevel, 0);
  respa->copy_f_flevel(ilevel);
}

}    // namespace runwaydem

#endif
