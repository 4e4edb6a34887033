// The arguments of `fix ID group projectile keyword values ...` as a
// specification: parsed and checked without LAMMPS (doc/fix_projectile.md,
// Syntax), then turned into the body's shape, mass properties and initial
// motion. fix projectile reports a SpecError's message as
// "Illegal fix projectile command: <message>"; tests/test_projectile_spec.cpp
// runs the parser on its own.
#ifndef RUNWAYDEM_PROJECTILE_SPEC_H
#define RUNWAYDEM_PROJECTILE_SPEC_H

#include "projectile_geometry.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace runwaydem {

// a bad keyword or value; what() names it
class SpecError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct ProjectileSpec {
  enum NoseKind { NONE, OGIVE, CONE_ANGLE, CONE_LENGTH, FLAT, HEMI };
  enum RefPoint { TIP = 0, COM = 1, TAIL = 2 };

  // shape and mass
  NoseKind nose = NONE;
  double crh = 0.0, cone = 0.0;              // ogive CRH; cone half-angle [deg] or nose length [m]
  double caliber = -1.0, length = -1.0;      // required
  double mass = -1.0, density = -1.0;        // one of them
  double wall = 0.0;                         // hollow body's wall (with density)
  // initial state
  bool tip_set = false, veldir_set = false, omega_set = false, surface_set = false;
  double tip[3] = {0.0, 0.0, 0.0};
  double dir[3] = {0.0, 0.0, -1.0};
  double veldir[3] = {0.0, 0.0, 0.0};
  double omega[3] = {0.0, 0.0, 0.0};
  double speed = 0.0;
  bool drive = false;                        // the axial velocity held (resistance test)
  int dof = 1;                               // 1 or 6
  int nsym = 1;                              // symmetry none / half / quarter: 1, 2, 4
  // contact
  double kn = 0.0;                           // 0: the pair's contact model
  double damp = 0.0, mu = 0.0, vslip = 1e-3;
  bool gravity = false;
  double gvec[3] = {0.0, 0.0, 0.0};
  // outputs and stops
  double surface[3] = {0.0, 0.0, 0.0};
  bool plane = false;
  double plane_depth = 0.0;
  int plane_ref = TIP;
  bool stop_rest = false, stop_rebound = false, stop_depth = false;
  double stop_vmin = 0.0, stop_depth_value = 0.0;
  // variables PREFIX: equal-style variables PREFIX_<output name> (empty: none)
  std::string variables;
};

// the fix's global vector, in order: output k is f_ID[k+1], and with
// `variables PREFIX` the variable PREFIX_<name> (doc/fix_projectile.md, Output)
enum ProjectileOutput {
  OUT_TIME, OUT_TIP_X, OUT_TIP_Y, OUT_TIP_Z, OUT_TIP_DEPTH, OUT_VELOCITY, OUT_ACCEL, OUT_DECEL_G,
  OUT_FORCE, OUT_DOP, OUT_VRES, OUT_PERFORATED, OUT_COM_DEPTH, OUT_TAIL_DEPTH, OUT_SPEED, OUT_CONTACTS,
  OUT_YAW_DEG, OUT_PEAK_G, OUT_MASS, NOUTPUT
};
// the name of each output (time, tip_x, ..., mass)
const std::vector<std::string> &projectile_output_names();

// the keyword/value list after `fix ID group projectile`; throws SpecError
// on an unknown keyword, a missing or bad value
ProjectileSpec parse_projectile(const std::vector<std::string> &args);

// what the spec makes: the checked shape, the mass properties (the given
// mass with the inertia of a uniform body of that shape scaled to it, or
// those of the density and wall), the unit axis and velocity direction
struct ProjectileBody {
  ProjectileShape shape;
  MassProperties mass;
  double axis[3] = {0.0, 0.0, -1.0};
  double veldir[3] = {0.0, 0.0, -1.0};
};

// the checks across keywords (required ones, mass or density, drive and
// symmetry with dof 1, ...) and the body; throws SpecError
ProjectileBody make_projectile_body(const ProjectileSpec &spec);

// a number as fmt's {} writes it (the shortest form that reads back the same)
std::string format_number(double value);

}    // namespace runwaydem

#endif
