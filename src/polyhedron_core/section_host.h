// polyhedron_core/section_host.h -- host helper: the largest plane section area of a shape, for the
// time-step checks (SPEC §5: k_max = k_v times the largest section area). SAMPLED, not exact: the
// section area is evaluated (overlap_halfspace, summed over pieces) for a set of directions -- a
// Fibonacci sphere, every face normal and every normalised sum of two face normals (which contains
// the diagonal planes of boxes) -- and, per direction, on a grid of offsets refined by a golden-section
// search around the best grid point (exact for convex bodies, where the square root of the section
// area is concave in the offset). The result is a lower bound of the true maximum, typically within
// 1e-3 relative; the cube gives sqrt(2) a^2 exactly (direction (1,1,0)/sqrt 2 is sampled).
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "polyhedron_core/halfspace.h"
#include "polyhedron_core/shape.h"

namespace pcore {

// Section area of the shape (body frame, identity pose) with the plane m.x = h (m unit).
inline double section_area(const Shape& s, const Vec3& m, double h) {
  if (s.kind == SHAPE_SPHERE) {
    const double r2 = s.sphere_radius * s.sphere_radius - h * h;
    return r2 > 0.0 ? 3.14159265358979323846 * r2 : 0.0;
  }
  const Pose p{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0, 0.0}};
  double a = 0.0;
  for (int k = 0; k < s.npieces; ++k) a += overlap_halfspace(s.piece[k], p, m, h).contact_area;
  return a;
}

inline double max_section_area(const Shape& s) {
  if (s.kind == SHAPE_SPHERE) return 3.14159265358979323846 * s.sphere_radius * s.sphere_radius;
  std::vector<Vec3> dirs;
  const int nfib = 256;
  const double ga = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < nfib; ++i) {  // half sphere is enough: m and -m give the same sections
    const double z = 1.0 - (i + 0.5) / nfib;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    dirs.push_back(Vec3{r * std::cos(ga * i), r * std::sin(ga * i), z});
  }
  std::vector<Vec3> normals;
  for (int k = 0; k < s.npieces; ++k)
    for (int f = 0; f < s.piece[k].nf; ++f) normals.push_back(s.piece[k].n[f]);
  for (size_t a = 0; a < normals.size(); ++a) {
    dirs.push_back(normals[a]);
    for (size_t b = a + 1; b < normals.size(); ++b) {
      const Vec3 m = normals[a] + normals[b];
      const double l = norm(m);
      if (l > 1e-6) dirs.push_back(m * (1.0 / l));
    }
  }
  double best = 0.0;
  const int ngrid = 24;
  for (const Vec3& m : dirs) {
    double lo = 1e300, hi = -1e300;
    for (int k = 0; k < s.npieces; ++k)
      for (int v = 0; v < s.piece[k].nv; ++v) {
        const double h = dot(m, s.piece[k].v[v]);
        lo = std::min(lo, h);
        hi = std::max(hi, h);
      }
    if (!(hi > lo)) continue;
    const double step = (hi - lo) / ngrid;
    int ib = 1;
    double ab = -1.0;
    for (int g = 1; g < ngrid; ++g) {
      const double a = section_area(s, m, lo + g * step);
      if (a > ab) ab = a, ib = g;
    }
    // golden-section refinement on the bracket around the best grid offset
    double x0 = lo + (ib - 1) * step, x3 = lo + (ib + 1) * step;
    const double gr = 0.6180339887498949;
    double x1 = x3 - gr * (x3 - x0), x2 = x0 + gr * (x3 - x0);
    double a1 = section_area(s, m, x1), a2 = section_area(s, m, x2);
    for (int it = 0; it < 40; ++it) {
      if (a1 < a2) { x0 = x1; x1 = x2; a1 = a2; x2 = x0 + gr * (x3 - x0); a2 = section_area(s, m, x2); }
      else { x3 = x2; x2 = x1; a2 = a1; x1 = x3 - gr * (x3 - x0); a1 = section_area(s, m, x1); }
    }
    best = std::max(best, std::max(ab, std::max(a1, a2)));
  }
  return best;
}

}  // namespace pcore
