/* ----------------------------------------------------------------------
   runwaydem - fix restart/forces (doc/fix_restart_forces.md)

   Velocity Verlet computes the forces of step n with the half-step
   velocities v(n - 1/2); a run continued from a restart file recomputes them
   in its setup with the full-step v(n). Damping and friction forces, which
   depend on the velocity, then differ on that one step and the continued run
   drifts from the uninterrupted one (1e-5 of the depth of penetration in
   tests/test_penetration.sh). This fix stores f and torque of every atom in
   the restart file (an internal fix STORE/ATOM with restart data, written on
   the steps a restart file is written and at the end of each run) and, on the
   first setup after a restart, writes them back over what the setup
   computed. It must come after every fix that adds forces in its setup.
------------------------------------------------------------------------- */

#include "fix_restart_forces.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_store_atom.h"
#include "modify.h"
#include "output.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixRestartForces::FixRestartForces(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  if (narg != 3)
    error->all(FLERR, "Illegal fix restart/forces command: expected 'fix ID group restart/forces', got {} extra argument(s)",
               narg - 3);
  if (igroup != 0) error->all(FLERR, "Fix restart/forces must use group all, not {}", arg[1]);
  nevery = 1;
  id_store = std::string(id) + "_STORE";
}

/* ----------------------------------------------------------------------
   the internal store: 6 values per atom, no ghosts, kept in restart files;
   created with an ID derived from this fix's, so the same fix command after
   read_restart gets the stored values back (STORE/ATOM starts them at zero)
------------------------------------------------------------------------- */

void FixRestartForces::post_constructor()
{
  store = dynamic_cast<FixStoreAtom *>(modify->add_fix(id_store + " all STORE/ATOM 6 0 0 1"));
  if (!store) error->all(FLERR, "Fix restart/forces could not create its store");
}

FixRestartForces::~FixRestartForces()
{
  if (modify->get_fix_by_id(id_store)) modify->delete_fix(id_store);
}

/* ---------------------------------------------------------------------- */

int FixRestartForces::setmask()
{
  return END_OF_STEP;
}

void FixRestartForces::init()
{
  if (!atom->torque_flag) error->all(FLERR, "Fix restart/forces needs per-atom torque (atom style sphere or bpm/sphere)");
  // last among the fixes that may add forces in their setup
  bool after = false;
  for (const auto &f : modify->get_fix_list()) {
    if (f == this) {
      after = true;
      continue;
    }
    if (after && (f->setmask() & (POST_FORCE | PRE_FORCE)) && f->id != id_store)
      error->all(FLERR, "Fix restart/forces must be defined after fix {} (style {}), which adds forces", f->id, f->style);
  }
}

// the store's restart_reset: set by read_restart's data, cleared once restored
bool FixRestartForces::restoring() const
{
  return store && store->restart_reset;
}

// copy f and torque of the local atoms to (save) or from the store
void FixRestartForces::transfer(bool to_store)
{
  double **f = atom->f;
  double **torque = atom->torque;
  double **s = store->astore;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 3; k++) {
      double &fs = s[i][k], &ts = s[i][3 + k];
      if (to_store) {
        fs = f[i][k];
        ts = torque[i][k];
      } else {
        f[i][k] = fs;
        torque[i][k] = ts;
      }
    }
}

/* ----------------------------------------------------------------------
   first setup after a restart: the forces of the step the file was written
------------------------------------------------------------------------- */

void FixRestartForces::setup(int /*vflag*/)
{
  if (!restoring()) return;
  transfer(false);
  store->restart_reset = 0;
  if (comm->me == 0)
    utils::logmesg(lmp, "fix restart/forces: forces and torques of step {} restored from the restart file\n",
                   update->ntimestep);
}

/* ---------------------------------------------------------------------- */

// a periodic restart file is written after end_of_step on its step
void FixRestartForces::end_of_step()
{
  if (output->restart_flag && output->next_restart == update->ntimestep) transfer(true);
}

// a write_restart command after the run
void FixRestartForces::post_run()
{
  transfer(true);
}
