/* -*- c++ -*- ----------------------------------------------------------
   runwaydem - fix wall/servo: up to six planar walls around a specimen,
   each held fixed, moved at a given velocity, or servo-controlled to a
   target normal stress (doc/fix_wall_servo.md)
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(wall/servo,FixWallServo);
// clang-format on
#else

#ifndef LMP_FIX_WALL_SERVO_H
#define LMP_FIX_WALL_SERVO_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS {

class FixWallServo : public Fix {
 public:
  enum Face { XLO = 0, XHI, YLO, YHI, ZLO, ZHI, NFACE };
  enum Mode { OFF = 0, FIXED, VELOCITY, SERVO };

  FixWallServo(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void post_force_respa(int, int, int) override;
  void end_of_step() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int modify_param(int, char **) override;

 private:
  int ilevel_respa = 0;    // r-RESPA: wall forces act at the outermost level
  int mode[NFACE];
  double vel[NFACE];      // VELOCITY: wall velocity along the axis [m/s]
  double pos[NFACE];      // wall positions
  int pos_set;            // positions initialised (from the group bounds or restart)
  double kn, target, gain, vmax;
  std::string pvar;       // pressure v_name: equal-style variable, evaluated every step
  int ivar = -1;
  double force[NFACE];    // compressive normal force on each wall [N]
  double stress[NFACE];   // force / current face area [Pa]
  double ncontact[NFACE];

  void init_positions();
  void update_target();
  int parse_face(int narg, char **arg, int iarg);
  double area(int face) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
