// polyhedron_core/polygon.h -- the one sign-only polygon clipper and the one polygon-moment
// reduction shared by every polyhedral kernel (overlap.h, halfspace.h).
//
// r3d habits (STYLE.md): vertices are classified by the sign of n.p - d only (no epsilon); a vertex
// exactly on the plane is kept; an intersection point is interpolated from the inside vertex to the
// outside one, so the two faces sharing an edge produce bit-identical points.
#pragma once
#include "polyhedron_core/vec.h"

namespace pcore {

// Signed distance-like value of p to the plane n.x = d (positive = outside). The ONLY expression used
// for classification, so a vertex classified in a table and again in the clipper gets the same sign.
PCORE_FN double plane_dist(const Vec3& n, double d, const Vec3& p) { return n.x * p.x + n.y * p.y + n.z * p.z - d; }

// The point where edge (pa, pb) crosses the plane, from signed distances da, db of opposite signs.
// Interpolated from the inside vertex to the outside one, so both faces sharing the edge get the same
// bits whatever their loop direction (the clipper and overlap.h's first clip both use it).
PCORE_FN PCORE_KERNEL_INLINE Vec3 clip_edge_point(const Vec3& pa, double da, const Vec3& pb, double db) {
  const Vec3& pin = da < 0.0 ? pa : pb;
  const Vec3& pout = da < 0.0 ? pb : pa;
  const double din = da < 0.0 ? da : db;
  const double dout = da < 0.0 ? db : da;
  const double t = din / (din - dout);
  return pin + (pout - pin) * t;
}

// Sutherland-Hodgman against the half-space n.x <= d. Returns the output count (0 = empty), or -1
// when no vertex is strictly outside (nothing to clip; out is untouched). out must hold nin + 1 points.
// Forced inline: gcc's own choice flips with the size of its callers (overlap_core outlined it after a
// refactor of its steps 1-3, +3.6 % instructions per touching cube pair).
PCORE_FN PCORE_KERNEL_INLINE int clip_polygon(const Vec3* in, int nin, Vec3* out, const Vec3& n, double d) {
  double dist[kMaxPoly];
  // Largest and smallest distance instead of two flag ORs (maxsd/minsd: 2 instructions a point, not 6).
  // The ternaries keep a NaN distance out of both, as the flags did: any_out = (hi > 0), any_in = (lo <= 0).
  double hi = -INFINITY, lo = INFINITY;
  for (int i = 0; i < nin; ++i) {
    const double s = plane_dist(n, d, in[i]);
    dist[i] = s;
    hi = s > hi ? s : hi;
    lo = s < lo ? s : lo;
  }
  if (!(hi > 0.0)) return -1;
  if (!(lo <= 0.0)) return 0;
  int nout = 0;
  int ip = nin - 1;
  for (int i = 0; i < nin; ++i) {
    const double dp = dist[ip], dc = dist[i];
    if ((dp < 0.0 && dc > 0.0) || (dp > 0.0 && dc < 0.0)) {
      out[nout++] = clip_edge_point(in[ip], dp, in[i], dc);
    }
    if (dc <= 0.0) out[nout++] = in[i];
    ip = i;
  }
  return nout;
}

// First-order moments of a planar polygon p[0..np) with unit normal nrm, fan-triangulated from p0:
// area = sum a_t, q = sum a_t (e1 + e2), with e1 = p_i - p0, e2 = p_{i+1} - p0, a_t = nrm.(e1 x e2)/2.
// Everything else follows from (area, p0, q):
//   int_P x dS          = area p0 + q/3
//   V of cone(o, P)     = h area / 3,                     h = nrm.(p0 - o)
//   int_cone (x - o) dV = h/3 (3/4 area (p0 - o) + q/4)
struct PolyMoments {
  double area;
  Vec3 p0;
  Vec3 q;
};

template <bool kFirstMoment>
PCORE_FN PolyMoments polygon_moments(const Vec3* p, int np, const Vec3& nrm) {
  PolyMoments m;
  m.p0 = p[0];
  double a2 = 0.0;
  Vec3 q2 = {0.0, 0.0, 0.0};
  Vec3 e1 = p[1] - p[0];
  for (int i = 2; i < np; ++i) {
    const Vec3 e2 = p[i] - p[0];
    const double at = dot(nrm, cross(e1, e2));  // twice the triangle area
    a2 += at;
    if (kFirstMoment) q2 += (e1 + e2) * at;
    e1 = e2;
  }
  m.area = 0.5 * a2;
  m.q = q2 * 0.5;
  return m;
}

// Accumulates the volume and first moment of a closed surface made of polygons, as cones from a local
// origin o (a point of the body, fixed by the first polygon), which keeps the centroid accurate for
// tiny overlaps.
struct VolumeAcc {
  Vec3 o;
  int has_o;
  double v3;  // 3 V
  Vec3 m12;   // 12 int (x - o) dV
};

PCORE_FN void volume_acc_init(VolumeAcc& acc) {
  acc.o = {0.0, 0.0, 0.0};
  acc.has_o = 0;
  acc.v3 = 0.0;
  acc.m12 = {0.0, 0.0, 0.0};
}

template <bool kFirstMoment>
PCORE_FN void volume_acc_add(VolumeAcc& acc, const PolyMoments& pm, const Vec3& nrm) {
  if (!acc.has_o) {
    acc.o = pm.p0;
    acc.has_o = 1;
  }
  const Vec3 r = pm.p0 - acc.o;
  const double h = dot(nrm, r);
  acc.v3 += h * pm.area;
  if (kFirstMoment) acc.m12 += (r * (3.0 * pm.area) + pm.q) * h;
}

// int_P x dS (relative to the frame origin) of a polygon.
PCORE_FN Vec3 polygon_first_moment(const PolyMoments& pm) { return pm.p0 * pm.area + pm.q * (1.0 / 3.0); }

// Centroid o + M/V of an accumulated body, guarded so that a noise-level volume cannot send it far
// away (or to inf): if |M| > bound * V the local origin o (a point of the body) is returned.
PCORE_FN Vec3 volume_acc_centroid(const VolumeAcc& acc, double volume, double bound) {
  const Vec3 m = acc.m12 * (1.0 / 12.0);
  const double am = std::fabs(m.x) + std::fabs(m.y) + std::fabs(m.z);
  if (!(volume > 0.0) || !(am <= bound * volume)) return acc.o;
  return acc.o + m * (1.0 / volume);
}

}  // namespace pcore
