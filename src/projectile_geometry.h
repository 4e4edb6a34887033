// Geometry of an axisymmetric rigid projectile: nose (tangent ogive, cone,
// flat, hemisphere) + cylindrical shank + flat rear face; exact signed
// distance to that solid of revolution and its mass properties.
//
// Meridian coordinates: s = distance behind the nose tip along the axis
// (0 at the tip, L at the rear face), rho = distance from the axis (>= 0).
// The profile radius r(s) is the nose curve for 0 <= s <= Ln and the calibre
// radius a = D/2 for Ln <= s <= L.  See doc/fix_projectile.md.
#ifndef RUNWAYDEM_PROJECTILE_GEOMETRY_H
#define RUNWAYDEM_PROJECTILE_GEOMETRY_H

#include <string>

namespace runwaydem {

enum class Nose { Ogive, Cone, Flat, Hemisphere };

struct ClosestPoint {
  double dist = 0.0;               // signed distance: > 0 outside, < 0 inside
  double s = 0.0, rho = 0.0;       // closest surface point (meridian coordinates)
  double ns = 0.0, nrho = 0.0;     // outward unit normal at that point (meridian)
};

struct MassProperties {
  double mass = 0.0;        // kg
  double s_com = 0.0;       // centre of mass behind the tip [m]
  double i_axial = 0.0;     // moment of inertia about the axis [kg m^2]
  double i_transverse = 0.0;// about a transverse axis through the centre of mass
};

class ProjectileShape {
 public:
  // Check and build; an empty string on success, else the message naming the
  // bad value.  crh: ogive radius / calibre (>= 0.5); cone: half-angle in
  // degrees (0, 90) or nose length (> 0) when half_angle_deg <= 0.
  std::string set_ogive(double caliber, double length, double crh);
  std::string set_cone(double caliber, double length, double half_angle_deg, double nose_length);
  std::string set_flat(double caliber, double length);
  std::string set_hemisphere(double caliber, double length);

  Nose nose() const { return nose_; }
  double caliber() const { return 2.0 * a_; }
  double radius() const { return a_; }
  double length() const { return length_; }
  double nose_length() const { return ln_; }
  double ogive_radius() const { return big_r_; }

  // profile radius r(s), 0 outside [0, L]
  double profile(double s) const;
  // exact signed distance from the meridian point (s, rho >= 0) to the solid
  ClosestPoint closest(double s, double rho) const;
  // mass properties for a uniform density; wall > 0 makes a hollow body whose
  // cavity has radius r(s) - wall between s = wall and s = L - wall (nose tip
  // and rear plate solid); numerical integration over n slices
  MassProperties mass_properties(double density, double wall = 0.0, int n = 4000) const;

 private:
  Nose nose_ = Nose::Flat;
  double a_ = 0.0, length_ = 0.0, ln_ = 0.0;
  double big_r_ = 0.0;           // ogive / hemisphere arc radius
  double cs_ = 0.0, crho_ = 0.0; // arc centre (meridian)
  double theta_tip_ = 0.0;       // arc polar angle of the tip (the shoulder is at pi/2)
  std::string check_common(double caliber, double length) const;
};

}    // namespace runwaydem

#endif
