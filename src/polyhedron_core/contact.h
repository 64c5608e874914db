// polyhedron_core/contact.h -- result of a narrow-phase kernel.
#pragma once
#include "polyhedron_core/vec.h"

namespace pcore {

// Conventions (SPEC §5): S_X = integral of n_X dS over the part of dX strictly inside the other body;
// a face of A coplanar with a same-oriented face of B counts in V once and in neither S_A nor S_B.
// S = (S_A - S_B)/2. In contact iff volume > 0. Nothing is NaN: empty results are all zero.
struct Contact {
  int overlap;        // 1 iff volume > 0
  double volume;      // V of the intersection
  Vec3 centroid;      // c - x_A (world axes; A's body axes for *_rel kernels)
  Vec3 area_vector;   // S = (S_A - S_B)/2
  double contact_area;  // |S|
  Vec3 normal;        // S/|S| (A -> B), (0,0,0) when |S| = 0
  Vec3 moment_a;      // M_A = int over dA∩B of (x - x_A) x n_A dS
  double surface_area;  // scalar area of dA∩B
};

PCORE_FN Contact contact_zero() {
  Contact c;
  c.overlap = 0;
  c.volume = 0.0;
  c.centroid = {0.0, 0.0, 0.0};
  c.area_vector = {0.0, 0.0, 0.0};
  c.contact_area = 0.0;
  c.normal = {0.0, 0.0, 0.0};
  c.moment_a = {0.0, 0.0, 0.0};
  c.surface_area = 0.0;
  return c;
}

// A contact as kContactDoubles doubles (handed between kernels): V, centroid, S, A_c, normal, M_A,
// scalar area; overlap is not stored (it is V > 0).
constexpr int kContactDoubles = 15;
PCORE_FN void contact_store(const Contact& c, double* o) {
  const double v[kContactDoubles] = {c.volume,       c.centroid.x,  c.centroid.y,   c.centroid.z,
                                     c.area_vector.x, c.area_vector.y, c.area_vector.z, c.contact_area,
                                     c.normal.x,     c.normal.y,    c.normal.z,     c.moment_a.x,
                                     c.moment_a.y,   c.moment_a.z,  c.surface_area};
  for (int k = 0; k < kContactDoubles; ++k) o[k] = v[k];
}
PCORE_FN Contact contact_load(const double* o) {
  Contact c;
  c.overlap = o[0] > 0.0 ? 1 : 0;
  c.volume = o[0];
  c.centroid = {o[1], o[2], o[3]};
  c.area_vector = {o[4], o[5], o[6]};
  c.contact_area = o[7];
  c.normal = {o[8], o[9], o[10]};
  c.moment_a = {o[11], o[12], o[13]};
  c.surface_area = o[14];
  return c;
}

// Sets contact_area and normal from area_vector (no NaN for a zero vector).
PCORE_FN void contact_finish_area(Contact& c) {
  const double a2 = dot(c.area_vector, c.area_vector);
  if (a2 > 0.0) {
    const double a = std::sqrt(a2);
    c.contact_area = a;
    c.normal = c.area_vector * (1.0 / a);
  } else {
    c.contact_area = 0.0;
    c.normal = {0.0, 0.0, 0.0};
  }
}

// Rotates every vector of a contact computed in a body frame into world axes.
PCORE_FN Contact contact_rotate(const Contact& in, const Mat3& r) {
  Contact c = in;
  c.centroid = mat_mul(r, in.centroid);
  c.area_vector = mat_mul(r, in.area_vector);
  c.normal = mat_mul(r, in.normal);
  c.moment_a = mat_mul(r, in.moment_a);
  return c;
}

// Contact angle of SPEC §5 "Statistics": the angle in degrees, in [0, 90], between the axis `up`
// (unit) and d = c - x (overlap centroid relative to one particle's centroid):
// arccos(|up.d| / |d|). 0 when d = 0 (nothing is NaN).
PCORE_FN double contact_angle_deg(const Vec3& d, const Vec3& up) {
  const double len = std::sqrt(dot(d, d));
  if (!(len > 0.0)) return 0.0;
  double c = std::fabs(dot(d, up)) / len;
  if (c > 1.0) c = 1.0;
  return std::acos(c) * (180.0 / 3.14159265358979323846);
}

}  // namespace pcore
