// polyhedron_core/mass_host.h -- host-only: mass properties, principal frame, building Convex/Shape.
//
// Mass properties of a closed oriented polyhedron by the divergence theorem: each face is fanned into
// triangles and each triangle forms a tetrahedron with a local origin (the vertex mean), so that
// volume, first and second moments are sums of exact tetrahedron formulas on small coordinates.
// Faces are given as polygons (coplanar faces are NOT merged); every defect throws std::runtime_error
// naming it (over capacity, degenerate face, non-planar face, open/non-manifold, zero/negative volume).
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "polyhedron_core/shape.h"

namespace pcore {

using FaceList = std::vector<std::vector<int>>;

struct MassProps {
  double volume = 0.0;
  Vec3 centroid = {0.0, 0.0, 0.0};
  double second[3][3] = {{0.0}};  // int (x-c)_i (x-c)_j dV about the centroid
  double area = 0.0;
};

inline Vec3 vertex_mean(const std::vector<Vec3>& v) {
  Vec3 o = {0.0, 0.0, 0.0};
  for (const Vec3& p : v) o += p;
  return v.empty() ? o : o * (1.0 / double(v.size()));
}

// Volume, centroid, second moments about the centroid and surface area. No validity checks.
inline MassProps mass_properties(const std::vector<Vec3>& v, const FaceList& faces) {
  MassProps mp;
  const Vec3 o = vertex_mean(v);
  double vol = 0.0;
  Vec3 m1 = {0.0, 0.0, 0.0};
  double c[3][3] = {{0.0}};
  for (const auto& f : faces) {
    if (f.size() < 3) continue;
    const Vec3 a = v[f[0]] - o;
    Vec3 area2 = {0.0, 0.0, 0.0};
    for (size_t k = 1; k + 1 < f.size(); ++k) {
      const Vec3 b = v[f[k]] - o, cc = v[f[k + 1]] - o;
      const double tv = dot(a, cross(b, cc)) / 6.0;
      vol += tv;
      m1 += (a + b + cc) * (tv / 4.0);
      const Vec3 s = a + b + cc;
      const double pa[3] = {a.x, a.y, a.z}, pb[3] = {b.x, b.y, b.z}, pc[3] = {cc.x, cc.y, cc.z};
      const double ps[3] = {s.x, s.y, s.z};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) c[i][j] += tv / 20.0 * (pa[i] * pa[j] + pb[i] * pb[j] + pc[i] * pc[j] + ps[i] * ps[j]);
      area2 += cross(b - a, cc - a);
    }
    mp.area += 0.5 * norm(area2);
  }
  mp.volume = vol;
  const Vec3 co = vol != 0.0 ? m1 * (1.0 / vol) : Vec3{0.0, 0.0, 0.0};
  mp.centroid = o + co;
  const double pc[3] = {co.x, co.y, co.z};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) mp.second[i][j] = c[i][j] - vol * pc[i] * pc[j];
  return mp;
}

// Inertia tensor per unit density from second moments.
inline void inertia_from_second(const double s[3][3], double I[3][3]) {
  const double tr = s[0][0] + s[1][1] + s[2][2];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) I[i][j] = (i == j ? tr : 0.0) - s[i][j];
}

// Symmetric 3x3 eigen-decomposition by cyclic Jacobi rotations. Columns of vec are eigenvectors,
// sorted by ascending eigenvalue, right-handed. A tensor that is already diagonal to 1e-12 of its
// trace keeps the identity frame (canonical orientation of isotropic/symmetric built-ins).
inline void jacobi_eigen(const double a_in[3][3], double val[3], double vec[3][3]) {
  double a[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      a[i][j] = a_in[i][j];
      vec[i][j] = i == j ? 1.0 : 0.0;
    }
  const double scale = std::fabs(a[0][0]) + std::fabs(a[1][1]) + std::fabs(a[2][2]);
  const double off0 = std::fabs(a[0][1]) + std::fabs(a[0][2]) + std::fabs(a[1][2]);
  if (off0 <= 1e-12 * scale) {
    for (int i = 0; i < 3; ++i) val[i] = a[i][i];
    return;  // keep the canonical orientation (no sorting either)
  }
  for (int sweep = 0; sweep < 64; ++sweep) {
    const double off = std::fabs(a[0][1]) + std::fabs(a[0][2]) + std::fabs(a[1][2]);
    if (off <= 1e-300 || off <= 1e-17 * scale) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k) {  // A <- A J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {  // A <- J^T A
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const double vkp = vec[k][p], vkq = vec[k][q];
          vec[k][p] = c * vkp - s * vkq;
          vec[k][q] = s * vkp + c * vkq;
        }
      }
  }
  int idx[3] = {0, 1, 2};
  std::sort(idx, idx + 3, [&](int i, int j) { return a[i][i] < a[j][j]; });
  double v2[3][3];
  for (int c = 0; c < 3; ++c) {
    val[c] = a[idx[c]][idx[c]];
    for (int r = 0; r < 3; ++r) v2[r][c] = vec[r][idx[c]];
  }
  // right-handed: third column = first x second
  const Vec3 e0 = {v2[0][0], v2[1][0], v2[2][0]}, e1 = {v2[0][1], v2[1][1], v2[2][1]};
  const Vec3 e2 = cross(e0, e1);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 2; ++c) vec[r][c] = v2[r][c];
  vec[0][2] = e2.x;
  vec[1][2] = e2.y;
  vec[2][2] = e2.z;
}

namespace detail {
inline double point_set_size(const std::vector<Vec3>& v) {
  Vec3 lo = v[0], hi = v[0];
  for (const Vec3& p : v) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  return norm(hi - lo);
}
}  // namespace detail

// Checks a closed oriented polyhedron given as vertices + face loops; throws naming the defect.
// Tolerance for planarity: 1e-9 of the piece size.
inline void validate_polyhedron(const std::vector<Vec3>& v, const FaceList& faces, const std::string& what = "piece") {
  if (v.size() < 4) throw std::runtime_error(what + ": fewer than 4 vertices");
  if (v.size() > size_t(kMaxVerts))
    throw std::runtime_error(what + ": over capacity: " + std::to_string(v.size()) + " vertices > kMaxVerts = " +
                             std::to_string(kMaxVerts));
  if (faces.size() < 4) throw std::runtime_error(what + ": fewer than 4 faces");
  if (faces.size() > size_t(kMaxFaces))
    throw std::runtime_error(what + ": over capacity: " + std::to_string(faces.size()) + " faces > kMaxFaces = " +
                             std::to_string(kMaxFaces));
  size_t nloop = 0;
  for (const auto& f : faces) nloop += f.size();
  if (nloop > size_t(kMaxLoop))
    throw std::runtime_error(what + ": over capacity: " + std::to_string(nloop) + " face-loop indices > kMaxLoop = " +
                             std::to_string(kMaxLoop));
  for (const Vec3& p : v)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw std::runtime_error(what + ": non-finite vertex coordinate");
  const double size = detail::point_set_size(v);
  if (!(size > 0.0)) throw std::runtime_error(what + ": zero volume (all vertices coincide)");
  std::map<std::pair<int, int>, int> edges;
  for (size_t fi = 0; fi < faces.size(); ++fi) {
    const auto& f = faces[fi];
    const std::string fname = what + ": face " + std::to_string(fi);
    if (f.size() < 3) throw std::runtime_error(fname + " has fewer than 3 vertices");
    for (size_t k = 0; k < f.size(); ++k) {
      if (f[k] < 0 || f[k] >= int(v.size()))
        throw std::runtime_error(fname + ": vertex index " + std::to_string(f[k]) + " out of range");
      for (size_t l = k + 1; l < f.size(); ++l)
        if (f[k] == f[l]) throw std::runtime_error(fname + ": repeats vertex " + std::to_string(f[k]));
    }
    // Newell normal and planarity
    Vec3 nw = {0.0, 0.0, 0.0};
    for (size_t k = 0; k < f.size(); ++k) nw += cross(v[f[k]], v[f[(k + 1) % f.size()]]);
    const double a = norm(nw);
    if (!(a > 1e-18 * size * size)) throw std::runtime_error(fname + ": degenerate (zero area)");
    const Vec3 n = nw * (1.0 / a);
    double dmin = 1e300, dmax = -1e300;
    for (int iv : f) {
      const double d = dot(n, v[iv]);
      dmin = std::min(dmin, d);
      dmax = std::max(dmax, d);
    }
    if (dmax - dmin > 1e-9 * size) throw std::runtime_error(fname + ": non-planar (deviation " +
                                                            std::to_string((dmax - dmin) / size) + " of the size)");
    for (size_t k = 0; k < f.size(); ++k) {
      const std::pair<int, int> e(f[k], f[(k + 1) % f.size()]);
      if (++edges[e] > 1)
        throw std::runtime_error(what + ": non-manifold or inconsistently oriented: directed edge " +
                                 std::to_string(e.first) + "->" + std::to_string(e.second) + " used twice");
    }
  }
  for (const auto& e : edges)
    if (!edges.count({e.first.second, e.first.first}))
      throw std::runtime_error(what + ": open mesh: edge " + std::to_string(e.first.first) + "-" +
                               std::to_string(e.first.second) + " has only one face");
  const MassProps mp = mass_properties(v, faces);
  const double vs = size * size * size;
  if (!(mp.volume > 1e-12 * vs))
    throw std::runtime_error(what + (mp.volume < 0.0 ? ": negative volume (faces oriented inwards)" : ": zero volume"));
}

// Builds a Convex from vertices + face loops already in the final frame (no checks; see build_shape).
inline Convex make_convex_raw(const std::vector<Vec3>& v, const FaceList& faces) {
  Convex c{};
  c.nv = int(v.size());
  c.nf = int(faces.size());
  for (int i = 0; i < c.nv; ++i) c.v[i] = v[i];
  int k = 0;
  for (int f = 0; f < c.nf; ++f) {
    c.loop_start[f] = k;
    Vec3 nw = {0.0, 0.0, 0.0};
    Vec3 cen = {0.0, 0.0, 0.0};
    const auto& fl = faces[f];
    for (size_t j = 0; j < fl.size(); ++j) {
      c.loop[k++] = fl[j];
      cen += v[fl[j]];
    }
    cen = cen * (1.0 / double(fl.size()));
    for (size_t j = 0; j < fl.size(); ++j) nw += cross(v[fl[j]] - cen, v[fl[(j + 1) % fl.size()]] - cen);
    c.n[f] = nw * (1.0 / norm(nw));
    double d = 0.0;
    for (int iv : fl) d += dot(c.n[f], v[iv]);
    c.d[f] = d / double(fl.size());
  }
  c.loop_start[c.nf] = k;
  convex_build_edges(c);
  convex_build_box(c);
  const MassProps mp = mass_properties(v, faces);
  c.volume = mp.volume;
  c.centroid = mp.centroid;
  double r = 0.0;
  for (const Vec3& p : v) r = std::max(r, norm(p));
  c.radius = r;
  return c;
}

struct PieceInput {
  std::vector<Vec3> v;
  FaceList faces;
};

inline int count_edges(const FaceList& faces) {
  size_t n = 0;
  for (const auto& f : faces) n += f.size();
  return int(n / 2);
}

// Builds a Shape from convex pieces given in any common frame: validates every piece (throws),
// computes the mass properties of the union (pieces must be disjoint), moves everything to the
// principal frame about the centroid (Jacobi; canonical frame kept where the tensor is already
// diagonal). nv/ne/nf/area of the body's boundary: those of the piece for a convex body; for a compound
// pass them (the union's boundary is not the sum of the pieces'), or -1 for the sums.
inline Shape build_shape(const std::vector<PieceInput>& pieces, int nv = -1, int ne = -1, int nf = -1,
                         double surface_area = -1.0, const std::string& what = "shape") {
  if (pieces.empty()) throw std::runtime_error(what + ": no pieces");
  if (pieces.size() > size_t(kMaxPieces))
    throw std::runtime_error(what + ": over capacity: " + std::to_string(pieces.size()) + " pieces > kMaxPieces = " +
                             std::to_string(kMaxPieces));
  double vol = 0.0, area = 0.0;
  Vec3 m1 = {0.0, 0.0, 0.0};
  std::vector<MassProps> mps;
  for (size_t k = 0; k < pieces.size(); ++k) {
    validate_polyhedron(pieces[k].v, pieces[k].faces, pieces.size() > 1 ? what + ": piece " + std::to_string(k) : what);
    mps.push_back(mass_properties(pieces[k].v, pieces[k].faces));
    vol += mps.back().volume;
    area += mps.back().area;
  }
  const Vec3 ref = mps[0].centroid;
  for (const auto& mp : mps) m1 += (mp.centroid - ref) * mp.volume;
  const Vec3 c = ref + m1 * (1.0 / vol);
  double s[3][3] = {{0.0}};
  for (const auto& mp : mps) {
    const Vec3 dc = mp.centroid - c;
    const double p[3] = {dc.x, dc.y, dc.z};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) s[i][j] += mp.second[i][j] + mp.volume * p[i] * p[j];
  }
  double I[3][3], val[3], R[3][3];
  inertia_from_second(s, I);
  jacobi_eigen(I, val, R);
  Shape sh{};
  sh.kind = pieces.size() == 1 ? SHAPE_CONVEX : SHAPE_COMPOUND;
  sh.npieces = int(pieces.size());
  sh.volume = vol;
  sh.inertia = {val[0], val[1], val[2]};
  sh.sphere_radius = 0.0;
  double rad = 0.0;
  for (size_t k = 0; k < pieces.size(); ++k) {
    std::vector<Vec3> w;
    for (const Vec3& p : pieces[k].v) {
      const Vec3 q = p - c;  // body = R^T (p - c)
      w.push_back({R[0][0] * q.x + R[1][0] * q.y + R[2][0] * q.z, R[0][1] * q.x + R[1][1] * q.y + R[2][1] * q.z,
                   R[0][2] * q.x + R[1][2] * q.y + R[2][2] * q.z});
    }
    sh.piece[k] = make_convex_raw(w, pieces[k].faces);
    if (pieces.size() == 1) sh.piece[k].centroid = {0.0, 0.0, 0.0};
    rad = std::max(rad, sh.piece[k].radius);
  }
  sh.radius = rad;
  if (pieces.size() == 1) {
    sh.nv = int(pieces[0].v.size());
    sh.nf = int(pieces[0].faces.size());
    sh.ne = count_edges(pieces[0].faces);
    sh.surface_area = area;
  } else {
    int sv = 0, se = 0, sf = 0;
    for (const auto& p : pieces) {
      sv += int(p.v.size());
      sf += int(p.faces.size());
      se += count_edges(p.faces);
    }
    sh.nv = nv >= 0 ? nv : sv;
    sh.ne = ne >= 0 ? ne : se;
    sh.nf = nf >= 0 ? nf : sf;
    sh.surface_area = surface_area >= 0.0 ? surface_area : area;
  }
  return sh;
}

inline Shape build_convex_shape(const std::vector<Vec3>& v, const FaceList& faces, const std::string& what = "shape") {
  return build_shape({PieceInput{v, faces}}, -1, -1, -1, -1.0, what);
}

inline Shape make_sphere_shape(double r) {
  Shape sh{};
  sh.kind = SHAPE_SPHERE;
  sh.npieces = 0;
  sh.sphere_radius = r;
  const double pi = 3.14159265358979323846;
  sh.volume = 4.0 / 3.0 * pi * r * r * r;
  const double I = 0.4 * sh.volume * r * r;
  sh.inertia = {I, I, I};
  sh.radius = r;
  sh.surface_area = 4.0 * pi * r * r;
  sh.nv = sh.ne = sh.nf = 0;
  return sh;
}

// Uniform scaling about the body origin to the given volume (volumes s^3, inertia s^5).
inline void scale_to_volume(Shape& sh, double volume) {
  if (!(volume > 0.0) || !std::isfinite(volume))
    throw std::runtime_error("scale_to_volume: volume must be positive and finite, got " + std::to_string(volume));
  const double r = volume / sh.volume;
  double s = std::cbrt(r);  // pick the neighbour whose cube is closest to r (cbrt(0.125) -> 0.5 exactly)
  for (double c : {std::nextafter(s, 0.0), std::nextafter(s, 2.0 * s + 1.0)})
    if (std::fabs(c * c * c - r) < std::fabs(s * s * s - r)) s = c;
  const double s2 = s * s, s3 = s2 * s, s5 = s3 * s2;
  for (int k = 0; k < sh.npieces; ++k) {
    Convex& c = sh.piece[k];
    for (int i = 0; i < c.nv; ++i) c.v[i] = c.v[i] * s;
    for (int f = 0; f < c.nf; ++f) c.d[f] *= s;
    c.volume *= s3;
    c.centroid = c.centroid * s;
    c.radius *= s;
    convex_build_box(c);
  }
  sh.sphere_radius *= s;
  sh.volume = volume;
  sh.inertia = sh.inertia * s5;
  sh.radius *= s;
  sh.surface_area *= s2;
}

// Convex hull faces of a small point set (host, brute force O(n^4), n <= kMaxVerts): every point must
// be a hull vertex. Coplanar points are merged into one polygon, ordered counter-clockwise from outside.
inline FaceList convex_hull_faces(const std::vector<Vec3>& v, double rel_tol = 1e-9) {
  const int n = int(v.size());
  const double size = detail::point_set_size(v);
  const double tol = rel_tol * size;
  FaceList faces;
  std::vector<std::vector<char>> seen;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        Vec3 nn = cross(v[j] - v[i], v[k] - v[i]);
        const double a = norm(nn);
        if (a <= 1e-12 * size * size) continue;
        nn = nn * (1.0 / a);
        int pos = 0, neg = 0;
        std::vector<char> on(n, 0);
        for (int l = 0; l < n; ++l) {
          const double s = dot(nn, v[l] - v[i]);
          if (s > tol) ++pos;
          else if (s < -tol) ++neg;
          else on[l] = 1;
        }
        if (pos && neg) continue;
        if (pos) nn = -nn;
        if (std::find(seen.begin(), seen.end(), on) != seen.end()) continue;
        seen.push_back(on);
        std::vector<int> idx;
        Vec3 cen = {0.0, 0.0, 0.0};
        for (int l = 0; l < n; ++l)
          if (on[l]) {
            idx.push_back(l);
            cen += v[l];
          }
        cen = cen * (1.0 / double(idx.size()));
        const Vec3 e1 = (v[idx[0]] - cen) * (1.0 / norm(v[idx[0]] - cen));
        const Vec3 e2 = cross(nn, e1);
        std::sort(idx.begin(), idx.end(), [&](int p, int q) {
          const Vec3 dp = v[p] - cen, dq = v[q] - cen;
          return std::atan2(dot(dp, e2), dot(dp, e1)) < std::atan2(dot(dq, e2), dot(dq, e1));
        });
        faces.push_back(idx);
      }
  return faces;
}

}  // namespace pcore
