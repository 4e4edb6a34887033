/* ----------------------------------------------------------------------
   runwaydem - fix wall/servo (doc/fix_wall_servo.md)

   Planar walls normal to x, y, z on both sides of the group's spheres.
   Contact: F = kn * overlap, overlap = R_i - distance(centre, wall) > 0.
   Stress of a face = its total force / its current area (the extent of the
   specimen across it: between the walls where both are on, else the group's
   bounds). Servo (the PFC scheme): each step a servo face moves inward by
       dx = gain * (target - stress) * A / (kn * max(N_contacts, 1)),
   limited to vmax * dt, i.e. gain x the displacement that would cancel the
   stress error through its contacts. The target may be an equal-style
   variable (a ramp keeps all servo faces at the same stress while it rises).
------------------------------------------------------------------------- */

#include "fix_wall_servo.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "input.h"
#include "modify.h"
#include "variable.h"
#include "fix_respa_setup.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

static const char *face_names[FixWallServo::NFACE] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};

/* ---------------------------------------------------------------------- */

FixWallServo::FixWallServo(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), pos_set(0), kn(-1.0), target(0.0), gain(0.5), vmax(1.0)
{
  vector_flag = 1;
  size_vector = 3 * NFACE + 1;
  global_freq = 1;
  extvector = 0;
  restart_global = 1;
  nevery = 1;
  for (int f = 0; f < NFACE; f++) {
    mode[f] = OFF;
    vel[f] = pos[f] = force[f] = stress[f] = ncontact[f] = 0.0;
  }
  bool have_target = false;
  int iarg = 3;
  auto need = [&](int n, const char *kw) {
    if (iarg + n >= narg) error->all(FLERR, "Illegal fix wall/servo command: {} needs {} value(s)", kw, n);
  };
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    if (kw == "kn") {
      need(1, "kn");
      kn = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (kn <= 0.0) error->all(FLERR, "Illegal fix wall/servo command: kn {} must be > 0", kn);
      iarg += 2;
    } else if (kw == "pressure") {
      need(1, "pressure");
      if (utils::strmatch(arg[iarg + 1], "^v_")) {
        pvar = arg[iarg + 1] + 2;
      } else {
        target = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        if (target < 0.0) error->all(FLERR, "Illegal fix wall/servo command: pressure {} must be >= 0", target);
      }
      have_target = true;
      iarg += 2;
    } else if (kw == "gain") {
      need(1, "gain");
      gain = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (gain <= 0.0 || gain > 1.0) error->all(FLERR, "Illegal fix wall/servo command: gain {} must be in (0, 1]", gain);
      iarg += 2;
    } else if (kw == "vmax") {
      need(1, "vmax");
      vmax = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (vmax <= 0.0) error->all(FLERR, "Illegal fix wall/servo command: vmax {} must be > 0", vmax);
      iarg += 2;
    } else if (kw == "face") {
      iarg = parse_face(narg, arg, iarg);
    } else
      error->all(FLERR, "Illegal fix wall/servo command: unknown keyword '{}'", kw);
  }
  if (kn < 0.0) error->all(FLERR, "Illegal fix wall/servo command: kn is required");
  int nservo = 0, non = 0;
  for (int f = 0; f < NFACE; f++) {
    if (mode[f] == SERVO) nservo++;
    if (mode[f] != OFF) non++;
  }
  if (non == 0) error->all(FLERR, "Illegal fix wall/servo command: no face given");
  if (nservo && !have_target) error->all(FLERR, "Illegal fix wall/servo command: servo faces need pressure");
}

/* ----------------------------------------------------------------------
   face NAME servo|fixed|velocity V; returns the index after it
------------------------------------------------------------------------- */

int FixWallServo::parse_face(int narg, char **arg, int iarg)
{
  if (iarg + 2 >= narg) error->all(FLERR, "Illegal fix wall/servo command: face needs a name and a mode");
  int f = -1;
  for (int k = 0; k < NFACE; k++)
    if (strcmp(arg[iarg + 1], face_names[k]) == 0) f = k;
  if (f < 0) error->all(FLERR, "Illegal fix wall/servo command: unknown face '{}' (xlo xhi ylo yhi zlo zhi)", arg[iarg + 1]);
  const std::string m = arg[iarg + 2];
  if (m == "servo") {
    mode[f] = SERVO;
    return iarg + 3;
  }
  if (m == "fixed") {
    mode[f] = FIXED;
    return iarg + 3;
  }
  if (m == "off") {
    mode[f] = OFF;
    return iarg + 3;
  }
  if (m == "velocity") {
    if (iarg + 3 >= narg) error->all(FLERR, "Illegal fix wall/servo command: face {} velocity needs a value", arg[iarg + 1]);
    mode[f] = VELOCITY;
    vel[f] = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
    return iarg + 4;
  }
  error->all(FLERR, "Illegal fix wall/servo command: face mode '{}' must be servo, fixed, velocity or off", m);
  return iarg;
}

/* ----------------------------------------------------------------------
   fix_modify ID face NAME MODE [V] ... : change modes, walls stay where they are
------------------------------------------------------------------------- */

int FixWallServo::modify_param(int narg, char **arg)
{
  if (strcmp(arg[0], "face") != 0) return 0;
  int iarg = 0;
  while (iarg < narg && strcmp(arg[iarg], "face") == 0) iarg = parse_face(narg, arg, iarg);
  return iarg;
}

/* ---------------------------------------------------------------------- */

int FixWallServo::setmask()
{
  return POST_FORCE | POST_FORCE_RESPA | END_OF_STEP;
}

void FixWallServo::init()
{
  if (!atom->radius_flag) error->all(FLERR, "Fix wall/servo requires per-atom radius (atom style sphere or bpm/sphere)");
  for (int k = 0; k < NFACE; k++)
    if (mode[k] != OFF && domain->periodicity[k / 2])
      error->all(FLERR, "Fix wall/servo: face {} is on the periodic dimension {}; make it off or the boundary non-periodic",
                 face_names[k], "xyz"[k / 2]);
  if (!pvar.empty()) {
    ivar = input->variable->find(pvar.c_str());
    if (ivar < 0) error->all(FLERR, "Fix wall/servo: pressure variable {} does not exist", pvar);
    if (!input->variable->equalstyle(ivar))
      error->all(FLERR, "Fix wall/servo: pressure variable {} is not equal-style", pvar);
    update_target();
  }
  // r-RESPA: wall forces enter the outermost level
  ilevel_respa = runwaydem::outer_respa_level(update);
}

void FixWallServo::post_force_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == ilevel_respa) post_force(vflag);
}

/* ----------------------------------------------------------------------
   walls start touching the outermost spheres of the group
------------------------------------------------------------------------- */

void FixWallServo::init_positions()
{
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  double **x = atom->x;
  double *radius = atom->radius;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    for (int d = 0; d < 3; d++) {
      lo[d] = MIN(lo[d], x[i][d] - radius[i]);
      hi[d] = MAX(hi[d], x[i][d] + radius[i]);
    }
  }
  double glo[3], ghi[3];
  MPI_Allreduce(lo, glo, 3, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(hi, ghi, 3, MPI_DOUBLE, MPI_MAX, world);
  if (glo[0] > ghi[0]) error->all(FLERR, "Fix wall/servo: group {} has no atoms", group->names[igroup]);
  for (int d = 0; d < 3; d++) {
    pos[2 * d] = domain->periodicity[d] ? domain->boxlo[d] : glo[d];
    pos[2 * d + 1] = domain->periodicity[d] ? domain->boxhi[d] : ghi[d];
  }
  pos_set = 1;
}

void FixWallServo::setup(int vflag)
{
  if (!pos_set) init_positions();
  runwaydem::setup_post_force(this, update, vflag, ilevel_respa);
}

/* ----------------------------------------------------------------------
   current area of a face: the specimen's extent across it
------------------------------------------------------------------------- */

double FixWallServo::area(int face) const
{
  const int axis = face / 2;
  double len[3];
  for (int d = 0; d < 3; d++) len[d] = pos[2 * d + 1] - pos[2 * d];
  double a = 1.0;
  for (int d = 0; d < 3; d++)
    if (d != axis) a *= len[d];
  return a;
}

/* ---------------------------------------------------------------------- */

void FixWallServo::post_force(int /*vflag*/)
{
  double **x = atom->x;
  double **f = atom->f;
  double *radius = atom->radius;
  int *mask = atom->mask;
  double local[2 * NFACE] = {0.0};
  double ext_local[6] = {-1e300, -1e300, -1e300, -1e300, -1e300, -1e300};

  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double r = radius[i];
    for (int d = 0; d < 3; d++) {
      ext_local[2 * d] = MAX(ext_local[2 * d], -(x[i][d] - r));
      ext_local[2 * d + 1] = MAX(ext_local[2 * d + 1], x[i][d] + r);
      if (mode[2 * d] != OFF) {
        const double ov = pos[2 * d] - (x[i][d] - r);    // lower wall pushes towards +d
        if (ov > 0.0) {
          f[i][d] += kn * ov;
          local[2 * d] += kn * ov;
          local[NFACE + 2 * d] += 1.0;
        }
      }
      if (mode[2 * d + 1] != OFF) {
        const double ov = (x[i][d] + r) - pos[2 * d + 1];
        if (ov > 0.0) {
          f[i][d] -= kn * ov;
          local[2 * d + 1] += kn * ov;
          local[NFACE + 2 * d + 1] += 1.0;
        }
      }
    }
  }
  double all[2 * NFACE], ext[6];
  MPI_Allreduce(local, all, 2 * NFACE, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(ext_local, ext, 6, MPI_DOUBLE, MPI_MAX, world);
  // faces that are off follow the group's bounds, so areas use the real extent;
  // across a periodic dimension the specimen spans the box
  for (int d = 0; d < 3; d++) {
    if (domain->periodicity[d]) {
      pos[2 * d] = domain->boxlo[d];
      pos[2 * d + 1] = domain->boxhi[d];
      continue;
    }
    if (mode[2 * d] == OFF) pos[2 * d] = -ext[2 * d];
    if (mode[2 * d + 1] == OFF) pos[2 * d + 1] = ext[2 * d + 1];
  }
  for (int k = 0; k < NFACE; k++) {
    force[k] = all[k];
    ncontact[k] = all[NFACE + k];
    stress[k] = mode[k] == OFF ? 0.0 : force[k] / area(k);
  }
}

/* ----------------------------------------------------------------------
   move the walls: velocity faces by v dt, servo faces towards the target
------------------------------------------------------------------------- */

void FixWallServo::update_target()
{
  modify->clearstep_compute();
  target = input->variable->compute_equal(ivar);
  modify->addstep_compute(update->ntimestep + 1);
  if (!(target >= 0.0))
    error->all(FLERR, "Fix wall/servo: pressure variable {} gave {} (must be >= 0)", pvar, target);
}

void FixWallServo::end_of_step()
{
  if (ivar >= 0) update_target();
  const double dt = update->dt;
  for (int k = 0; k < NFACE; k++) {
    const double inward = (k % 2 == 0) ? 1.0 : -1.0;
    if (mode[k] == VELOCITY) {
      pos[k] += vel[k] * dt;
    } else if (mode[k] == SERVO) {
      double dx = gain * (target - stress[k]) * area(k) / (kn * MAX(ncontact[k], 1.0));
      const double lim = vmax * dt;
      dx = MAX(-lim, MIN(lim, dx));
      pos[k] += inward * dx;
    }
  }
}

/* ----------------------------------------------------------------------
   [1-6] stress on xlo..zhi, [7-12] wall positions, [13] mean stress of the
   servo faces, [14-19] number of spheres touching each wall
------------------------------------------------------------------------- */

double FixWallServo::compute_vector(int n)
{
  if (n < NFACE) return stress[n];
  if (n < 2 * NFACE) return pos[n - NFACE];
  if (n > 2 * NFACE) return ncontact[n - 2 * NFACE - 1];
  double s = 0.0;
  int c = 0;
  for (int k = 0; k < NFACE; k++)
    if (mode[k] == SERVO) {
      s += stress[k];
      c++;
    }
  return c ? s / c : 0.0;
}

/* ---------------------------------------------------------------------- */

void FixWallServo::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  double list[NFACE + 1];
  list[0] = pos_set;
  for (int k = 0; k < NFACE; k++) list[1 + k] = pos[k];
  int size = (NFACE + 1) * sizeof(double);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), NFACE + 1, fp);
}

void FixWallServo::restart(char *buf)
{
  auto *list = reinterpret_cast<double *>(buf);
  pos_set = static_cast<int>(list[0]);
  for (int k = 0; k < NFACE; k++) pos[k] = list[1 + k];
}
