/* -*- c++ -*- ----------------------------------------------------------
   runwaydem - fix projectile: a rigid axisymmetric projectile (not made of
   atoms) with an analytic nose, penalty contact with the particles of the
   fix group, its own rigid-body motion and DOP / deceleration output
   (doc/fix_projectile.md)
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(projectile,FixProjectile);
// clang-format on
#else

#ifndef LMP_FIX_PROJECTILE_H
#define LMP_FIX_PROJECTILE_H

#include "fix.h"
#include "projectile_geometry.h"
#include "projectile_spec.h"

#include <vector>

namespace LAMMPS_NS {

class MohrContactModel;

class FixProjectile : public Fix {
 public:
  FixProjectile(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void post_force(int) override;
  void final_integrate() override;
  void initial_integrate_respa(int, int, int) override;
  void post_force_respa(int, int, int) override;
  void final_integrate_respa(int, int) override;
  void end_of_step() override;
  void post_run() override;
  void reset_dt() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  void *extract(const char *, int &) override;

 private:
  int ilevel_respa = 0;    // r-RESPA: the body moves and its contact forces act at the outermost level
  double fcontact_restart[3] = {0.0, 0.0, 0.0};    // contact force and torque read from a restart file
  double tcontact_restart[3] = {0.0, 0.0, 0.0};
  // the body's reference points: the spec's (plane ... tip|com|tail), one enumeration for both
  static constexpr int TIP = runwaydem::ProjectileSpec::TIP, COM = runwaydem::ProjectileSpec::COM,
                       TAIL = runwaydem::ProjectileSpec::TAIL;

  runwaydem::ProjectileShape shape;
  runwaydem::MassProperties mprops;
  double mass, inertia[3];      // principal moments: axial, transverse, transverse
  int dof;                      // 1 (axial translation) or 6 (rigid body)
  int drive = 0;                // 1: the axial velocity is held (resistance test), the contact force only measured
  int nsym;                     // symmetry: the group is 1/nsym of the target (1, 2 or 4; dof 1)

  // body state (identical on every rank)
  double xcm[3], vcm[3], quat[4], angmom[3], omega[3];
  double axis[3];               // unit vector from tail to tip (space frame)
  double axis0[3];              // initial axis: depth direction, 1-dof motion direction
  double fcontact[3], tcontact[3], faxial;
  int ncontact;

  // contact law
  double kn_user, beta, mu_fric, vslip;
  int gravity_flag;
  double gvec[3];

  // outputs
  double surface[3];            // a point on the target's top face
  double maxdepth, maxdecel;    // largest tip depth (DOP), largest deceleration [G]
  int plane_flag, plane_ref, crossed;
  double plane_depth, vresidual;
  int stop_rest, stop_rebound, stop_depth_flag, stopped, touched;
  double stop_vmin, stop_depth;

  double dtv, dtf;

  // cell search over the group's local atoms, rebuilt on reneighbor steps
  std::vector<int> cell_head, cell_next;
  double grid_lo[3], grid_inv;
  int grid_n[3], grid_nlocal;
  double rmax_local;
  bool grid_built;
  void build_grid();

  // contact law of pair mohr/contact: the stiffness when kn is not given
  const MohrContactModel *contact_model;

  double time_contact;    // wall time spent in post_force this run (this rank)

  void update_axis();
  void point(int which, double *p) const;
  double depth_of(const double *p) const;
  void contact_forces();
  void apply_spec(const runwaydem::ProjectileSpec &, const runwaydem::ProjectileBody &);
  void define_variables(const std::string &prefix);
};

}    // namespace LAMMPS_NS

#endif
#endif
