// polyhedron_core/compound.h -- shapes made of convex pieces, and kind dispatch.
// Callers must reject sphere x polyhedron pairs (supported_pair() == false); overlap_shape returns an
// empty contact for them, which is NOT a statement that they do not touch.
#pragma once
#include "polyhedron_core/halfspace.h"
#include "polyhedron_core/overlap.h"
#include "polyhedron_core/sphere.h"

namespace pcore {

struct PieceContact {
  int k, l;  // piece of A, piece of B
  Contact c;
};

PCORE_FN bool supported_pair(int kind_a, int kind_b) {
  const bool sa = kind_a == SHAPE_SPHERE, sb = kind_b == SHAPE_SPHERE;
  return sa == sb;
}

// B's pose seen from A for the narrow phase (shape_pair_frame): B's rotation r relative to A (from q)
// and offset x in A's frame.
struct ShapePairFrame {
  Mat3 r;
  Vec3 x;
  Quat q;
};
// False when the bounding spheres are apart (fr then undefined). ra: A's rotation matrix,
// quat_to_matrix(pa.q) (the same bits whether made per pair or once per particle by a caller with
// many pairs per particle).
PCORE_FN bool shape_pair_frame(const Shape& A, const Pose& pa, const Mat3& ra, const Shape& B, const Pose& pb,
                               ShapePairFrame& fr) {
  const Vec3 dx = pb.x - pa.x;
  const double rs = A.radius + B.radius;
  if (dot(dx, dx) > rs * rs) return false;
  fr.x = mat_mul_t(ra, dx);  // to_frame_of_a's x (rotate_inv is mat_mul_t of this matrix)
  fr.q = conj(pa.q) * pb.q;
  fr.r = quat_to_matrix(fr.q);
  return true;
}

namespace detail {
// shape_pair_frame with A's rotation matrix made here (to_frame_of_a's r, x and q, the same bits).
PCORE_FN bool shape_pair_frame(const Shape& A, const Pose& pa, const Shape& B, const Pose& pb, Mat3& r, Vec3& x,
                               Quat& q) {
  ShapePairFrame fr;
  if (!pcore::shape_pair_frame(A, pa, quat_to_matrix(pa.q), B, pb, fr)) return false;
  r = fr.r;
  x = fr.x;
  q = fr.q;
  return true;
}
PCORE_FN bool shape_pair_frame(const Shape& A, const Pose& pa, const Shape& B, const Pose& pb, Mat3& r, Vec3& x) {
  Quat q;
  return shape_pair_frame(A, pa, B, pb, r, x, q);
}
}  // namespace detail

// True when the separation cache of every piece pair shows it apart (overlap_core_cached's first
// test; fr from shape_pair_frame): overlap_pieces_cached would return 0 and leave every cache, the
// warm ones included, as it is. The pair styles skip such a persistent neighbour before they load its
// warm cache (in a settled bed of flat or elongated particles most pairs inside the bounding spheres
// are such neighbours). Spheres (no caches): false.
PCORE_FN bool pieces_apart_by_cache(const Shape& A, const Shape& B, const ShapePairFrame& fr,
                                    const SeparationCache* cache, int stride) {
  if (!supported_pair(A.kind, B.kind) || A.kind == SHAPE_SPHERE) return false;
  for (int k = 0; k < A.npieces; ++k)
    for (int l = 0; l < B.npieces; ++l)
      if (!detail::cache_separates(A.piece[k], B.piece[l], fr.r, fr.x, cache[k * stride + l])) return false;
  return true;
}

namespace detail {
// A sphere pair's one entry (0, 0), or none.
PCORE_FN int overlap_pieces_sphere(const Shape& A, const Pose& pa, const Shape& B, const Pose& pb, PieceContact* out) {
  const Contact c = overlap_sphere_sphere(A.sphere_radius, pa.x, B.sphere_radius, pb.x);
  if (!c.overlap) return 0;
  out[0].k = 0;
  out[0].l = 0;
  out[0].c = c;
  return 1;
}

// overlap_pieces_cached's piece loop for polyhedral shapes, in A's frame (r, x, q: shape_pair_frame's;
// ra: A's rotation matrix, for the results in world axes).
template <int kPath, bool kWarm>
PCORE_ENTRY_FN int overlap_pieces_frame(const Shape& A, const Shape& B, const Mat3& r, const Vec3& x, const Quat& q,
                                        const Mat3& ra, PieceContact* out, int max_out, SeparationCache* cache,
                                        int stride, WarmCache* warm) {
  int n = 0;
  for (int k = 0; k < A.npieces; ++k)
    for (int l = 0; l < B.npieces; ++l) {
      Contact c;
      if (kWarm && cache)
        overlap_core_cached<kPath, true>(A.piece[k], B.piece[l], r, x, c, cache[k * stride + l],
                                         &warm[k * stride + l], &q);
      else if (cache) overlap_core_cached<kPath>(A.piece[k], B.piece[l], r, x, c, cache[k * stride + l]);
      else overlap_core<true, kPath>(A.piece[k], B.piece[l], r, x, c);
      if (kPath == kPathEdgeOnly && c.overlap < 0) return -1;
      if (!c.overlap) continue;
      if (n < max_out) {
        out[n].k = k;
        out[n].l = l;
        out[n].c = contact_rotate(c, ra);
        ++n;
      }
    }
  return n;
}
}  // namespace detail

// One entry per piece pair with V > 0 (at most max_out), vectors in world axes, centroid relative to
// x_A. Returns the number written. Spheres: one entry (0,0) for a sphere pair.
// cache (optional): a SeparationCache per piece pair, cache[k * stride + l] (k of A, l of B; zero-
// initialised for a new neighbour pair): the same entries, but a persistent neighbour pair that was
// separated by a plane or an edge x edge axis costs one support test per piece pair. Spheres ignore it.
// kPath = detail::kPathEdgeOnly: the edge kernel alone (no clipper compiled in); returns -1 when a piece
// pair is not in general position for it (out and cache then hold partial results: discard them and
// run the default path on the same inputs).
// kWarm: warm (with cache: a WarmCache per piece pair, same indexing, zero-initialised like cache) lets
// a touching piece pair whose classification cannot have changed skip it (overlap_warm.h): the same
// results, cheaper in a settled packing.
// overlap_pieces_cached_frame: the same with the pair's frame given (fr from shape_pair_frame, which
// must have returned true, with ra), for a caller that has it already (one call site of the piece loop
// each: on a GPU two inlined copies of the kernel in one function would double its stack).
template <int kPath = detail::kPathEdgeFirst, bool kWarm = false>
PCORE_ENTRY_FN int overlap_pieces_cached(const Shape& A, const Pose& pa, const Shape& B, const Pose& pb, PieceContact* out,
                                   int max_out, SeparationCache* cache, int stride, WarmCache* warm = nullptr) {
  if (!supported_pair(A.kind, B.kind) || max_out <= 0) return 0;
  if (A.kind == SHAPE_SPHERE) return detail::overlap_pieces_sphere(A, pa, B, pb, out);
  Mat3 r;
  Vec3 x;
  Quat q;
  if (!detail::shape_pair_frame(A, pa, B, pb, r, x, q)) return 0;
  return detail::overlap_pieces_frame<kPath, kWarm>(A, B, r, x, q, quat_to_matrix(pa.q), out, max_out, cache, stride,
                                                    warm);
}
template <int kPath = detail::kPathEdgeFirst, bool kWarm = false>
PCORE_ENTRY_FN int overlap_pieces_cached_frame(const Shape& A, const Pose& pa, const Shape& B, const Pose& pb,
                                         const ShapePairFrame& fr, const Mat3& ra, PieceContact* out, int max_out,
                                         SeparationCache* cache, int stride, WarmCache* warm = nullptr) {
  if (!supported_pair(A.kind, B.kind) || max_out <= 0) return 0;
  if (A.kind == SHAPE_SPHERE) return detail::overlap_pieces_sphere(A, pa, B, pb, out);
  return detail::overlap_pieces_frame<kPath, kWarm>(A, B, fr.r, fr.x, fr.q, ra, out, max_out, cache, stride, warm);
}

// The cheap part of overlap_pieces_cached (bounding spheres; per piece pair the cache, then the
// kernel's planes-against-spheres and support-plane tests): true when it shows that no piece pair
// overlaps, with the caches then as overlap_pieces_cached leaves them (it would return 0). False
// (caches untouched): overlap_pieces_cached must run. Spheres: false unless the spheres are apart.
// The Kokkos pair style runs it as its own pass, so that the pair kernel gets only the pairs that need
// the clip (fewer idle threads per warp). MAXP: room for the piece pairs' caches on the stack (1 for a
// convex-only kernel); more piece pairs than that: false.
template <int MAXP = kMaxPieces * kMaxPieces>
PCORE_FN bool pieces_separated_cached(const Shape& A, const Pose& pa, const Shape& B, const Pose& pb,
                                      SeparationCache* cache, int stride) {
  if (!supported_pair(A.kind, B.kind)) return true;
  Mat3 r;
  Vec3 x;
  if (!detail::shape_pair_frame(A, pa, B, pb, r, x)) return true;
  if (A.kind == SHAPE_SPHERE || A.npieces * B.npieces > MAXP) return false;
  SeparationCache c[MAXP];
  for (int k = 0; k < A.npieces; ++k)
    for (int l = 0; l < B.npieces; ++l) {
      c[k * B.npieces + l] = cache[k * stride + l];
      if (!detail::separated_core_cached(A.piece[k], B.piece[l], r, x, c[k * B.npieces + l])) return false;
    }
  for (int k = 0; k < A.npieces; ++k)
    for (int l = 0; l < B.npieces; ++l) cache[k * stride + l] = c[k * B.npieces + l];
  return true;
}

PCORE_FN int overlap_pieces(const Shape& A, const Pose& pa, const Shape& B, const Pose& pb, PieceContact* out,
                            int max_out) {
  return overlap_pieces_cached(A, pa, B, pb, out, max_out, nullptr, 0);
}

// Sums piece contacts into one per-particle-pair contact: V, S, M_A, scalar area summed, centroid
// volume-weighted, |S| of the summed S. (SPEC §5 heat uses A_c = sum |S_kl|: sum it from overlap_pieces.)
PCORE_FN Contact contact_sum(const PieceContact* pc, int n) {
  Contact s = contact_zero();
  Vec3 cm = {0.0, 0.0, 0.0};
  for (int i = 0; i < n; ++i) {
    const Contact& c = pc[i].c;
    s.volume += c.volume;
    cm += c.centroid * c.volume;
    s.area_vector += c.area_vector;
    s.moment_a += c.moment_a;
    s.surface_area += c.surface_area;
  }
  if (!(s.volume > 0.0)) return contact_zero();
  s.overlap = 1;
  s.centroid = cm * (1.0 / s.volume);
  contact_finish_area(s);
  return s;
}

PCORE_FN Contact overlap_shape(const Shape& A, const Pose& pa, const Shape& B, const Pose& pb) {
  if (!supported_pair(A.kind, B.kind)) return contact_zero();
  if (A.kind == SHAPE_SPHERE) return overlap_sphere_sphere(A.sphere_radius, pa.x, B.sphere_radius, pb.x);
  if (A.npieces == 1 && B.npieces == 1) return overlap_convex(A.piece[0], pa, B.piece[0], pb);
  PieceContact pc[kMaxPieces * kMaxPieces];
  const int n = overlap_pieces(A, pa, B, pb, pc, kMaxPieces * kMaxPieces);
  return contact_sum(pc, n);
}

// Volume-only fast path for any supported pair (sum over piece pairs).
PCORE_FN double overlap_volume_shape(const Shape& A, const Pose& pa, const Shape& B, const Pose& pb) {
  if (!supported_pair(A.kind, B.kind)) return 0.0;
  if (A.kind == SHAPE_SPHERE) return overlap_sphere_sphere(A.sphere_radius, pa.x, B.sphere_radius, pb.x).volume;
  Mat3 r;
  Vec3 x;
  if (!detail::shape_pair_frame(A, pa, B, pb, r, x)) return 0.0;
  double v = 0.0;
  for (int k = 0; k < A.npieces; ++k)
    for (int l = 0; l < B.npieces; ++l) {
      Contact c;
      detail::overlap_core<false>(A.piece[k], B.piece[l], r, x, c);
      v += c.volume;
    }
  return v;
}

// Piece contacts of a shape against the wall {m.x <= h}, keyed (k, 0).
PCORE_FN int overlap_pieces_halfspace(const Shape& A, const Pose& pa, Vec3 m, double h, PieceContact* out,
                                      int max_out) {
  if (max_out <= 0) return 0;
  if (A.kind == SHAPE_SPHERE) {
    const Contact c = overlap_sphere_halfspace(A.sphere_radius, pa.x, m, h);
    if (!c.overlap) return 0;
    out[0].k = 0;
    out[0].l = 0;
    out[0].c = c;
    return 1;
  }
  int n = 0;
  for (int k = 0; k < A.npieces && n < max_out; ++k) {
    const Contact c = overlap_halfspace(A.piece[k], pa, m, h);
    if (!c.overlap) continue;
    out[n].k = k;
    out[n].l = 0;
    out[n].c = c;
    ++n;
  }
  return n;
}

PCORE_FN Contact overlap_shape_halfspace(const Shape& A, const Pose& pa, Vec3 m, double h) {
  PieceContact pc[kMaxPieces];
  const int n = overlap_pieces_halfspace(A, pa, m, h, pc, kMaxPieces);
  return contact_sum(pc, n);
}

// Volume of the part of a shape below the plane: V(P ∩ {m.x <= h}) (m unit, world), any kind
// (compound: sum over pieces; sphere: exact cap). 0 / the shape's volume when the bounding sphere lies
// entirely above / below the plane, so sums of slabs telescope to exactly shape.volume.
PCORE_FN double overlap_volume_below(const Shape& A, const Pose& pa, Vec3 m, double h) {
  const double s = dot(m, pa.x);
  if (h <= s - A.radius) return 0.0;
  if (h >= s + A.radius) return A.volume;
  if (A.kind == SHAPE_SPHERE) return overlap_sphere_halfspace(A.sphere_radius, pa.x, m, h).volume;
  double v = 0.0;
  for (int k = 0; k < A.npieces; ++k) v += overlap_volume_halfspace(A.piece[k], pa, m, h);
  return v;
}

// Volume of a shape inside the slab {lo <= m.x < hi}: V(P ∩ {m.x <= hi}) - V(P ∩ {m.x <= lo}).
PCORE_FN double overlap_volume_slab(const Shape& A, const Pose& pa, Vec3 m, double lo, double hi) {
  if (!(hi > lo)) return 0.0;
  return overlap_volume_below(A, pa, m, hi) - overlap_volume_below(A, pa, m, lo);
}

}  // namespace pcore
