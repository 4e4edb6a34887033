/* ----------------------------------------------------------------------
   runwaydem - fix projectile (doc/fix_projectile.md)

   Rigid axisymmetric body (nose + shank + rear face) interacting with the
   spheres of the fix group by penalty contact:
     overlap    delta = R_i - d_i,  d_i = signed distance from the sphere's
                centre to the solid (exact, ProjectileShape::closest)
     normal     F_n = max(0, k delta - gamma v_n),  gamma = 2 beta sqrt(k m_i)
     friction   |F_t| = mu F_n (Coulomb sliding, regularised below vslip)
   The body moves along its axis (1 dof) or as a free rigid body (6 dof,
   Richardson quaternion update as in fix rigid); forces and torques are
   summed over ranks every step so every rank holds the same state.
------------------------------------------------------------------------- */

#include "fix_projectile.h"
#include "fix_restart_forces.h"

#include "projectile_spec.h"

#include "mohr_contact_model.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "math_const.h"
#include "math_extra.h"
#include "modify.h"
#include "neighbor.h"
#include "pair.h"
#include "platform.h"
#include "fix_respa_setup.h"
#include "timer.h"
#include "update.h"
#include "variable.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;
using MathConst::MY_PI;

static constexpr double G0 = 9.80665;    // standard gravity [m/s^2]
static constexpr int NVECTOR = runwaydem::NOUTPUT;
static constexpr int NRESTART = 25;    // a count, then the state (with the contact force and torque)

/* ---------------------------------------------------------------------- */

FixProjectile::FixProjectile(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), mass(0.0), dof(1), nsym(1), fcontact{0, 0, 0}, tcontact{0, 0, 0}, faxial(0.0),
    ncontact(0), kn_user(0.0), beta(0.0), mu_fric(0.0), vslip(1e-3), gravity_flag(0),
    gvec{0, 0, 0}, maxdepth(0.0), maxdecel(0.0), plane_flag(0), plane_ref(TIP), crossed(0), plane_depth(0.0),
    vresidual(0.0), stop_rest(0), stop_rebound(0), stop_depth_flag(0), stopped(0), touched(0),
    stop_vmin(0.0), stop_depth(0.0), grid_inv(0.0), grid_nlocal(-1), rmax_local(0.0),
    grid_built(false), contact_model(nullptr), time_contact(0.0)
{
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = NVECTOR;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  restart_global = 1;
  dynamic_group_allow = 0;
  nevery = 1;

  // the keywords, parsed and checked by the core (src/projectile_spec.h)
  runwaydem::ProjectileSpec spec;
  runwaydem::ProjectileBody body;
  try {
    spec = runwaydem::parse_projectile(std::vector<std::string>(arg + 3, arg + narg));
    body = runwaydem::make_projectile_body(spec);
  } catch (const runwaydem::SpecError &e) {
    error->all(FLERR, "Illegal fix projectile command: {}", e.what());
  }
  apply_spec(spec, body);
  if (!spec.variables.empty()) define_variables(spec.variables);
}

/* ----------------------------------------------------------------------
   variables PREFIX: the outputs by name, PREFIX_<name> = f_ID[k] (equal
   style, so they read the fix's current value whenever they are
   evaluated), so that an input says what it reads (v_shot_tip_depth, not
   f_shot[5]); the names: runwaydem::projectile_output_names()
------------------------------------------------------------------------- */

void FixProjectile::define_variables(const std::string &prefix)
{
  const auto &names = runwaydem::projectile_output_names();
  for (int k = 0; k < NVECTOR; k++)
    input->variable->set(fmt::format("{}_{} equal f_{}[{}]", prefix, names[k], id, k + 1));
  if (comm->me == 0)
    utils::logmesg(lmp, "Fix projectile {}: outputs as variables {}_{} ... {}_{}\n", id, prefix, names.front(), prefix,
                   names.back());
}

/* ----------------------------------------------------------------------
   the fix's state from its checked specification: shape, mass and
   inertia, contact law, outputs and stops, the body's initial position,
   velocity and spin
------------------------------------------------------------------------- */

void FixProjectile::apply_spec(const runwaydem::ProjectileSpec &spec, const runwaydem::ProjectileBody &body)
{
  shape = body.shape;
  mprops = body.mass;
  mass = mprops.mass;
  inertia[0] = mprops.i_axial;
  inertia[1] = inertia[2] = mprops.i_transverse;
  dof = spec.dof;
  drive = spec.drive ? 1 : 0;
  nsym = spec.nsym;

  kn_user = spec.kn;
  beta = spec.damp;
  mu_fric = spec.mu;
  vslip = spec.vslip;
  gravity_flag = spec.gravity ? 1 : 0;
  plane_flag = spec.plane ? 1 : 0;
  plane_depth = spec.plane_depth;
  plane_ref = spec.plane_ref;
  stop_rest = spec.stop_rest ? 1 : 0;
  stop_vmin = spec.stop_vmin;
  stop_rebound = spec.stop_rebound ? 1 : 0;
  stop_depth_flag = spec.stop_depth ? 1 : 0;
  stop_depth = spec.stop_depth_value;

  for (int k = 0; k < 3; k++) {
    gvec[k] = spec.gvec[k];
    surface[k] = spec.surface[k];
    axis0[k] = axis[k] = body.axis[k];
    xcm[k] = spec.tip[k] - mprops.s_com * axis0[k];
    vcm[k] = spec.speed * body.veldir[k];
    omega[k] = spec.omega[k];
  }

  // body frame: x along the axis; quaternion from the space-frame axes
  double ey[3], ez[3], trial[3] = {1.0, 0.0, 0.0};
  if (fabs(axis0[0]) > 0.9) trial[0] = 0.0, trial[1] = 1.0;
  MathExtra::cross3(axis0, trial, ey);
  MathExtra::norm3(ey);
  MathExtra::cross3(axis0, ey, ez);
  MathExtra::exyz_to_q(axis0, ey, ez, quat);
  // angular momentum from omega: L = R I R^T omega
  double wbody[3], rot[3][3];
  MathExtra::quat_to_mat(quat, rot);
  MathExtra::transpose_matvec(rot, omega, wbody);
  for (int k = 0; k < 3; k++) wbody[k] *= inertia[k];
  MathExtra::matvec(rot, wbody, angmom);
}

/* ---------------------------------------------------------------------- */

int FixProjectile::setmask()
{
  return INITIAL_INTEGRATE | POST_FORCE | FINAL_INTEGRATE | END_OF_STEP | INITIAL_INTEGRATE_RESPA |
      POST_FORCE_RESPA | FINAL_INTEGRATE_RESPA;
}

/* ---------------------------------------------------------------------- */

void FixProjectile::init()
{
  if (strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, "Fix projectile requires units si (outputs are in m, m/s, m/s^2, G, N), not {}",
               update->unit_style);
  if (!atom->radius_flag) error->all(FLERR, "Fix projectile requires per-atom radius (atom style sphere or bpm/sphere)");
  // r-RESPA: the body is integrated with the outer time step and its contact
  // forces enter the outermost level (particles see them with that step)
  ilevel_respa = runwaydem::outer_respa_level(update);
  dtv = update->dt;
  dtf = 0.5 * update->dt;

  // without kn, the stiffness of each sphere's contact is pair mohr/contact's
  // (doc/fix_projectile.md): its MohrContactModel, through extract()
  contact_model = nullptr;
  if (kn_user <= 0.0) {
    int dim = 0;
    if (force->pair && utils::strmatch(force->pair_style, "^mohr/contact"))
      contact_model = static_cast<const MohrContactModel *>(force->pair->extract("contact_model", dim));
    if (!contact_model)
      error->all(FLERR,
                 "Fix projectile: no kn given and pair style {} provides no contact stiffness; give "
                 "kn or use pair_style mohr/contact",
                 force->pair ? force->pair_style : "none");
  }
}

/* ---------------------------------------------------------------------- */

void FixProjectile::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt;
}

/* ---------------------------------------------------------------------- */

void FixProjectile::setup(int vflag)
{
  // after a restart with fix restart/forces, the body keeps the contact force
  // and torque of the step the file was written (computed with half-step
  // velocities), as the particles keep theirs
  bool keep = false;
  if (restart_reset)
    for (auto *f : modify->get_fix_by_style("^restart/forces"))
      if (dynamic_cast<FixRestartForces *>(f)->restoring()) keep = true;
  grid_built = false;
  runwaydem::setup_post_force(this, update, vflag, ilevel_respa);
  if (keep) {
    for (int k = 0; k < 3; k++) {
      fcontact[k] = fcontact_restart[k];
      tcontact[k] = tcontact_restart[k];
    }
    // the axial force the deceleration output reports: that of the kept force
    faxial = -MathExtra::dot3(fcontact, axis0);
    restart_reset = 0;
  }
  if (dof == 6) MathExtra::mq_to_omega(angmom, quat, inertia, omega);
}

/* ---------------------------------------------------------------------- */

void FixProjectile::update_axis()
{
  double ey[3], ez[3];
  MathExtra::q_to_exyz(quat, axis, ey, ez);
}

/* ----------------------------------------------------------------------
   tip, centre of mass or tail centre of the body in space
------------------------------------------------------------------------- */

void FixProjectile::point(int which, double *p) const
{
  const double off = (which == TIP) ? mprops.s_com : (which == COM) ? 0.0 : mprops.s_com - shape.length();
  for (int k = 0; k < 3; k++) p[k] = xcm[k] + off * axis[k];
}

double FixProjectile::depth_of(const double *p) const
{
  return (p[0] - surface[0]) * axis0[0] + (p[1] - surface[1]) * axis0[1] + (p[2] - surface[2]) * axis0[2];
}

/* ---------------------------------------------------------------------- */

void FixProjectile::initial_integrate(int /*vflag*/)
{
  double ftot[3];
  for (int k = 0; k < 3; k++) ftot[k] = fcontact[k] + (gravity_flag ? mass * gvec[k] : 0.0);
  if (dof == 1) {
    // motion along the fixed axis only; driven: at the held velocity, the force only measured
    double vax = MathExtra::dot3(vcm, axis0) + (drive ? 0.0 : dtf * MathExtra::dot3(ftot, axis0) / mass);
    for (int k = 0; k < 3; k++) {
      vcm[k] = vax * axis0[k];
      xcm[k] += dtv * vcm[k];
    }
  } else {
    for (int k = 0; k < 3; k++) {
      vcm[k] += dtf * ftot[k] / mass;
      xcm[k] += dtv * vcm[k];
      angmom[k] += dtf * tcontact[k];
    }
    MathExtra::richardson(quat, angmom, omega, inertia, 0.5 * dtv);
    update_axis();
  }
}

/* ---------------------------------------------------------------------- */

void FixProjectile::initial_integrate_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == ilevel_respa) initial_integrate(vflag);
}

void FixProjectile::post_force_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == ilevel_respa) post_force(vflag);
}

void FixProjectile::final_integrate_respa(int ilevel, int /*iloop*/)
{
  if (ilevel == ilevel_respa) final_integrate();
}

/* ---------------------------------------------------------------------- */

void FixProjectile::final_integrate()
{
  double ftot[3];
  for (int k = 0; k < 3; k++) ftot[k] = fcontact[k] + (gravity_flag ? mass * gvec[k] : 0.0);
  if (dof == 1) {
    const double vax = MathExtra::dot3(vcm, axis0) + (drive ? 0.0 : dtf * MathExtra::dot3(ftot, axis0) / mass);
    for (int k = 0; k < 3; k++) vcm[k] = vax * axis0[k];
  } else {
    for (int k = 0; k < 3; k++) {
      vcm[k] += dtf * ftot[k] / mass;
      angmom[k] += dtf * tcontact[k];
    }
    MathExtra::mq_to_omega(angmom, quat, inertia, omega);
  }
}

/* ----------------------------------------------------------------------
   bin the group's local atoms on a coarse grid (on reneighbor steps: atoms
   then move less than half the skin until the next rebuild)
------------------------------------------------------------------------- */

void FixProjectile::build_grid()
{
  double **x = atom->x;
  double *radius = atom->radius;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  int count = 0;
  rmax_local = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    count++;
    rmax_local = MAX(rmax_local, radius[i]);
    for (int k = 0; k < 3; k++) {
      lo[k] = MIN(lo[k], x[i][k]);
      hi[k] = MAX(hi[k], x[i][k]);
    }
  }
  grid_nlocal = nlocal;
  grid_built = true;
  cell_next.assign(nlocal, -1);
  if (count == 0) {
    grid_n[0] = grid_n[1] = grid_n[2] = 0;
    cell_head.clear();
    return;
  }
  double h = MAX(2.0 * rmax_local + neighbor->skin, 0.5 * shape.radius());
  const double maxcells = MAX(64.0, 2.0 * count);
  while (true) {
    double ncell = 1.0;
    for (int k = 0; k < 3; k++) ncell *= floor((hi[k] - lo[k]) / h) + 1.0;
    if (ncell <= maxcells) break;
    h *= 1.26;
  }
  grid_inv = 1.0 / h;
  int ncell = 1;
  for (int k = 0; k < 3; k++) {
    grid_lo[k] = lo[k];
    grid_n[k] = static_cast<int>((hi[k] - lo[k]) * grid_inv) + 1;
    ncell *= grid_n[k];
  }
  cell_head.assign(ncell, -1);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    int c[3];
    for (int k = 0; k < 3; k++) {
      c[k] = static_cast<int>((x[i][k] - grid_lo[k]) * grid_inv);
      c[k] = MAX(0, MIN(grid_n[k] - 1, c[k]));
    }
    const int idx = (c[2] * grid_n[1] + c[1]) * grid_n[0] + c[0];
    cell_next[i] = cell_head[idx];
    cell_head[idx] = i;
  }
}

/* ---------------------------------------------------------------------- */

void FixProjectile::post_force(int /*vflag*/)
{
  const double t0 = platform::walltime();
  if (!grid_built || neighbor->ago == 0 || atom->nlocal != grid_nlocal) build_grid();
  contact_forces();
  time_contact += platform::walltime() - t0;
}

/* ----------------------------------------------------------------------
   penalty contact of the body with the group's local atoms near it
------------------------------------------------------------------------- */

void FixProjectile::contact_forces()
{
  double local[8] = {0, 0, 0, 0, 0, 0, 0, 0};    // F[3], T[3], axial force, contacts

  if (grid_n[0] > 0) {
    double **x = atom->x;
    double **v = atom->v;
    double **f = atom->f;
    double **omg = atom->omega;
    double **torque = atom->torque;
    double *radius = atom->radius;
    double *rmass = atom->rmass;
    double *amass = atom->mass;
    int *type = atom->type;
    const bool spin = atom->omega_flag && atom->torque_flag;

    double tip[3], tail[3];
    point(TIP, tip);
    point(TAIL, tail);
    const double margin = shape.radius() + rmax_local + neighbor->skin;
    int clo[3], chi[3];
    for (int k = 0; k < 3; k++) {
      const double blo = MIN(tip[k], tail[k]) - margin, bhi = MAX(tip[k], tail[k]) + margin;
      clo[k] = MAX(0, MIN(grid_n[k] - 1, static_cast<int>(floor((blo - grid_lo[k]) * grid_inv))));
      chi[k] = MAX(0, MIN(grid_n[k] - 1, static_cast<int>(floor((bhi - grid_lo[k]) * grid_inv))));
    }

    for (int cz = clo[2]; cz <= chi[2]; cz++)
      for (int cy = clo[1]; cy <= chi[1]; cy++)
        for (int cx = clo[0]; cx <= chi[0]; cx++)
          for (int i = cell_head[(cz * grid_n[1] + cy) * grid_n[0] + cx]; i >= 0; i = cell_next[i]) {
            // meridian coordinates of the centre: s behind the tip, rho off the axis
            double w[3] = {x[i][0] - tip[0], x[i][1] - tip[1], x[i][2] - tip[2]};
            const double s = -MathExtra::dot3(w, axis);
            double er[3] = {w[0] + s * axis[0], w[1] + s * axis[1], w[2] + s * axis[2]};
            const double rho = sqrt(MathExtra::dot3(er, er));
            const double ri = radius[i];
            if (s < -ri || s > shape.length() + ri || rho > shape.radius() + ri) continue;
            if (rho > 0.0) {
              MathExtra::scale3(1.0 / rho, er);
            } else {
              // on the axis: any radial direction
              double trial[3] = {1.0, 0.0, 0.0};
              if (fabs(axis[0]) > 0.9) trial[0] = 0.0, trial[1] = 1.0;
              MathExtra::cross3(axis, trial, er);
              MathExtra::norm3(er);
            }
            const auto cp = shape.closest(s, rho);
            const double overlap = ri - cp.dist;
            if (overlap <= 0.0) continue;

            double n[3], xc[3], r[3];
            for (int k = 0; k < 3; k++) {
              n[k] = -cp.ns * axis[k] + cp.nrho * er[k];               // outward body normal
              xc[k] = tip[k] - cp.s * axis[k] + cp.rho * er[k];         // contact point on the body
              r[k] = xc[k] - xcm[k];
            }
            // relative velocity of the sphere's surface point w.r.t. the body at the contact
            double vb[3], vrel[3];
            MathExtra::cross3(omega, r, vb);
            for (int k = 0; k < 3; k++) vrel[k] = v[i][k] - vcm[k] - vb[k];
            if (spin) {
              double wr[3], arm[3] = {-ri * n[0], -ri * n[1], -ri * n[2]};
              MathExtra::cross3(omg[i], arm, wr);
              for (int k = 0; k < 3; k++) vrel[k] += wr[k];
            }
            const double vn = MathExtra::dot3(vrel, n);

            const double mi = rmass ? rmass[i] : amass[type[i]];
            const double k_n = (kn_user > 0.0) ? kn_user : contact_model->sphere_stiffness(type[i], ri);
            double fn = k_n * overlap;
            if (beta > 0.0) fn -= 2.0 * beta * sqrt(k_n * mi) * vn;
            if (fn <= 0.0) continue;

            double fp[3];
            for (int k = 0; k < 3; k++) fp[k] = fn * n[k];
            double ft[3] = {0.0, 0.0, 0.0};
            if (mu_fric > 0.0) {
              double vt[3];
              for (int k = 0; k < 3; k++) vt[k] = vrel[k] - vn * n[k];
              const double vtm = sqrt(MathExtra::dot3(vt, vt));
              if (vtm > 0.0) {
                const double fmag = mu_fric * fn * MIN(1.0, vtm / vslip);
                for (int k = 0; k < 3; k++) {
                  ft[k] = -fmag * vt[k] / vtm;
                  fp[k] += ft[k];
                }
              }
            }
            for (int k = 0; k < 3; k++) f[i][k] += fp[k];
            if (spin && mu_fric > 0.0) {
              double tq[3], arm[3] = {-ri * n[0], -ri * n[1], -ri * n[2]};
              MathExtra::cross3(arm, ft, tq);
              for (int k = 0; k < 3; k++) torque[i][k] += tq[k];
            }
            // equal and opposite on the body
            double tb[3], fb[3] = {-fp[0], -fp[1], -fp[2]};
            MathExtra::cross3(r, fb, tb);
            for (int k = 0; k < 3; k++) {
              local[k] += fb[k];
              local[3 + k] += tb[k];
            }
            local[6] -= MathExtra::dot3(fb, axis0);
            local[7] += 1.0;
          }
  }

  double all[8];
  MPI_Allreduce(local, all, 8, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < 3; k++) {
    fcontact[k] = all[k];
    tcontact[k] = all[3 + k];
  }
  faxial = all[6];
  // symmetry: the group is one of nsym mirror-image sectors about planes
  // through the axis; the whole target's force is nsym times the sector's
  // axial force, its lateral force and torque cancel between the mirror images
  if (nsym > 1) {
    const double fa = nsym * MathExtra::dot3(fcontact, axis0);
    for (int k = 0; k < 3; k++) {
      fcontact[k] = fa * axis0[k];
      tcontact[k] = 0.0;
    }
    faxial *= nsym;
  }
  ncontact = static_cast<int>(all[7]);
  if (ncontact > 0) touched = 1;
}

/* ----------------------------------------------------------------------
   DOP, residual velocity at the plane, stopping criteria
------------------------------------------------------------------------- */

void FixProjectile::end_of_step()
{
  double p[3];
  point(TIP, p);
  maxdepth = MAX(maxdepth, depth_of(p));
  maxdecel = MAX(maxdecel, faxial / mass / G0);
  const double vax = MathExtra::dot3(vcm, axis0);

  if (plane_flag && !crossed) {
    point(plane_ref, p);
    if (depth_of(p) >= plane_depth) {
      crossed = 1;
      vresidual = vax;
    }
  }

  if (stopped) return;
  std::string why;
  point(TIP, p);
  const double speed = sqrt(MathExtra::dot3(vcm, vcm));
  if (stop_rest && touched && speed < stop_vmin)
    why = fmt::format("projectile at rest (speed {:.6g} < {:.6g} m/s)", speed, stop_vmin);
  else if (stop_rebound && touched && vax < 0.0)
    why = fmt::format("projectile rebounds (axial velocity {:.6g} m/s)", vax);
  else if (stop_depth_flag && depth_of(p) > stop_depth)
    why = fmt::format("projectile tip passed depth {:.6g} m", stop_depth);
  if (!why.empty()) {
    stopped = 1;
    if (comm->me == 0)
      utils::logmesg(lmp, "Fix projectile {}: {} on step {}; ending the run\n", id, why, update->ntimestep);
    timer->force_timeout();
  }
}

/* ---------------------------------------------------------------------- */

void FixProjectile::post_run()
{
  // cost of this fix (grid, contact search, forces, the reduction), slowest rank
  double tmax = 0.0;
  MPI_Allreduce(&time_contact, &tmax, 1, MPI_DOUBLE, MPI_MAX, world);
  if (comm->me == 0)
    utils::logmesg(lmp, "Fix projectile {}: {:.6g} s in grid, contact search and forces this run (slowest rank)\n",
                   id, tmax);
  time_contact = 0.0;

  // the stop ends this run only; later runs continue normally
  if (stopped) {
    timer->reset_timeout();
    stopped = 0;
  }
}

/* ----------------------------------------------------------------------
   kinetic energy of the body (translation + rotation) [J]
------------------------------------------------------------------------- */

double FixProjectile::compute_scalar()
{
  return 0.5 * mass * MathExtra::dot3(vcm, vcm) + 0.5 * MathExtra::dot3(angmom, omega);
}

/* ---------------------------------------------------------------------- */

double FixProjectile::compute_vector(int n)
{
  using namespace runwaydem;
  double p[3];
  switch (n) {
    case OUT_TIME: return update->atime + (update->ntimestep - update->atimestep) * update->dt;
    case OUT_TIP_X: case OUT_TIP_Y: case OUT_TIP_Z: point(TIP, p); return p[n - OUT_TIP_X];
    case OUT_TIP_DEPTH: point(TIP, p); return depth_of(p);
    case OUT_VELOCITY: return MathExtra::dot3(vcm, axis0);
    case OUT_ACCEL: {
      double a = MathExtra::dot3(fcontact, axis0) / mass;
      if (gravity_flag) a += MathExtra::dot3(gvec, axis0);
      return a;
    }
    case OUT_DECEL_G: return faxial / mass / G0;
    case OUT_FORCE: return faxial;
    case OUT_DOP: return maxdepth;
    case OUT_VRES: return vresidual;
    case OUT_PERFORATED: return crossed;
    case OUT_COM_DEPTH: point(COM, p); return depth_of(p);
    case OUT_TAIL_DEPTH: point(TAIL, p); return depth_of(p);
    case OUT_SPEED: return sqrt(MathExtra::dot3(vcm, vcm));
    case OUT_CONTACTS: return ncontact;
    case OUT_YAW_DEG: {
      const double sp = sqrt(MathExtra::dot3(vcm, vcm));
      if (sp == 0.0) return 0.0;
      double c = MathExtra::dot3(vcm, axis) / sp;
      c = MAX(-1.0, MIN(1.0, c));
      return acos(c) * 180.0 / MY_PI;
    }
    case OUT_PEAK_G: return maxdecel;
    case OUT_MASS: return mass;
  }
  return 0.0;
}

/* ---------------------------------------------------------------------- */

void FixProjectile::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  double list[NRESTART];
  int n = 0;
  list[n++] = NRESTART;
  for (int k = 0; k < 3; k++) list[n++] = xcm[k];
  for (int k = 0; k < 3; k++) list[n++] = vcm[k];
  for (int k = 0; k < 4; k++) list[n++] = quat[k];
  for (int k = 0; k < 3; k++) list[n++] = angmom[k];
  list[n++] = maxdepth;
  list[n++] = crossed;
  list[n++] = vresidual;
  list[n++] = touched;
  list[n++] = maxdecel;
  for (int k = 0; k < 3; k++) list[n++] = fcontact[k];
  for (int k = 0; k < 3; k++) list[n++] = tcontact[k];
  int size = n * sizeof(double);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), n, fp);
}

/* ---------------------------------------------------------------------- */

void FixProjectile::restart(char *buf)
{
  auto *list = reinterpret_cast<double *>(buf);
  if (static_cast<int>(list[0]) != NRESTART)
    error->all(FLERR, "Fix projectile: the restart file holds another layout of its state (written by an older "
                      "runwaydem); rerun from the start");
  int n = 1;
  for (int k = 0; k < 3; k++) xcm[k] = list[n++];
  for (int k = 0; k < 3; k++) vcm[k] = list[n++];
  for (int k = 0; k < 4; k++) quat[k] = list[n++];
  for (int k = 0; k < 3; k++) angmom[k] = list[n++];
  maxdepth = list[n++];
  crossed = static_cast<int>(list[n++]);
  vresidual = list[n++];
  touched = static_cast<int>(list[n++]);
  maxdecel = list[n++];
  for (int k = 0; k < 3; k++) fcontact_restart[k] = list[n++];
  for (int k = 0; k < 3; k++) tcontact_restart[k] = list[n++];
  if (dof == 6) {
    update_axis();
    MathExtra::mq_to_omega(angmom, quat, inertia, omega);
  }
}

/* ---------------------------------------------------------------------- */

void *FixProjectile::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "mass") == 0) return &mass;
  if (strcmp(str, "s_com") == 0) return &mprops.s_com;
  dim = 1;
  if (strcmp(str, "xcm") == 0) return xcm;
  if (strcmp(str, "vcm") == 0) return vcm;
  if (strcmp(str, "inertia") == 0) return inertia;
  if (strcmp(str, "fcontact") == 0) return fcontact;
  if (strcmp(str, "angmom") == 0) return angmom;
  if (strcmp(str, "omega") == 0) return omega;
  if (strcmp(str, "axis") == 0) return axis;
  return nullptr;
}
