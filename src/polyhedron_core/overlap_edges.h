// polyhedron_core/overlap_edges.h -- edge-based evaluation of I = A ∩ B from the classification tables
// of overlap_core (no polygon clipping). Included by overlap.h only (it reads PairFrame and the helpers
// defined there); overlap_core tries it first and clips only when it gives up.
//
// Method (general position: overlap_core calls it only when no vertex is within tau of a plane and no
// live face pair is near-parallel). Every edge of I is
//   * a piece of an edge of A inside B (Cyrus-Beck from the outside bits: the entering plane with the
//     largest parameter, the exiting one with the smallest), on two faces of A, or the same for B
//     inside A' (B's vertices are classified against live_a only; see overlap_core 4b'), or
//   * the segment of the line f ∩ g (f of A, g of B) inside I, whose two ends are the points where a
//     piece of an edge of A leaves or enters B through g, or a piece of an edge of B crosses f.
// Each face's boundary is walked counter-clockwise seen from outside (its loop direction), so the role
// of a crossing point on the segment (f, g) follows from the direction of the edge piece it ends:
// where a piece of f's edge starts (enters B through g), the boundary of f ∩ B arrives along (f, g): the
// END of that segment on f. On g the segment runs the other way (direction n_f x n_g on f). Each key
// (f, g) must receive exactly one START and one END; anything else (degenerate positions, a table too
// small) makes the kernel give up. The outputs are those of the clipper's polygons, from sums over the
// (directed edge, face) incidences instead: per face F, a fan from a point c of F (the first one met),
// w = n_F.(e_s x e_e), e = p - c, gives polygon_moments' area = sum w / 2 and q = sum w (e_s + e_e) / 2
// with p0 = c (the fan's triangles (c, p_s, p_e) tile F with signs), and the clipper's reductions
// follow: volume_acc_add (cones from o, the first point of I found), S_A, S_B, M_A, scalar area.
// Each piece is computed from the edge's canonical orientation (lower vertex index first), so the two
// faces sharing an edge, and the two keys sharing a crossing point, get bit-identical points.
#pragma once

namespace pcore {
namespace detail {

// Which path overlap_core takes: the edge kernel with the clipper as fallback (the default), the
// clipper alone, or the edge kernel alone: out.overlap = -1 where it would fall back
// (overlap_convex_edge_only: a first pass without the clipper compiled in; tests).
enum OverlapPath : int { kPathEdgeFirst = 0, kPathClipOnly = 1, kPathEdgeOnly = 2 };

// Boundary sums of one face F of I, fanned from a point c of F (the first one met, so that the cross
// products stay local as in polygon_moments; a far origin cancels ~u |p - o|^2 per term): a2 = sum w,
// q2 = sum w (e_s + e_e), w = n_F.(e_s x e_e), e = p - c, over F's directed edges (polygon_moments' a2,
// q2 for a fan from c).
struct EdgeFaceSums {
  double a2;
  Vec3 q2;
  Vec3 c;
};

// Keys (f, g) in a small open-addressing table; more keys than kEdgeKeyMax: give up (deep overlaps).
constexpr int kEdgeKeySlots = 32;
constexpr int kEdgeKeyMax = 24;
constexpr unsigned kEdgeKeyBits = 0x7FFu;  // 1 + (f | g << 5)
constexpr unsigned kEdgeRoleEnd = 0x800u;  // the stored point is the segment's END on f
constexpr unsigned kEdgeKeyDone = 0x1000u;
// Face sums for at most this many live faces of A and B together (deep overlaps give up), so that
// EdgeState fits in the clipper's polygon buffers (CoreScratch).
constexpr int kEdgeFaceMax = 39;

enum EdgeStatus : int { kEdgeOk = 0, kEdgeGiveUp = 1, kEdgeEmpty = 2 };

struct EdgeState {
  EdgeFaceSums face[kEdgeFaceMax];            // A's alive faces first, then B's
  unsigned char slot_a[kMaxFaces], slot_b[kMaxFaces];  // face -> index into face[]
  unsigned ref_a, ref_b;                      // faces whose sums are started (c set)
  unsigned short key[kEdgeKeySlots];
  Vec3 kp[kEdgeKeySlots];
  Vec3 o;
  int has_o, nkeys, open, a_pieces;
  unsigned long long edges_a, edges_b;  // overlap_edges<kFull, true>: the edges to walk (set by the caller)
};

// The edge kernel's state and the clipper's polygon buffers share overlap_core's stack (a GPU thread's
// local memory): only one of them is live at a time.
union CoreScratch {
  EdgeState edge;
  struct {
    Vec3 buf[kMaxPoly], tmp[kMaxPoly];
  } clip;
};
static_assert(sizeof(EdgeState) <= 2 * kMaxPoly * sizeof(Vec3), "the edge kernel must not grow overlap_core's stack");

// Directed edge ps -> pe of face F (unit normal n) into F's sums; the first edge of a face fixes c = ps
// (its own term is then zero).
template <bool kFull>
PCORE_FN PCORE_KERNEL_INLINE void edge_face_add(EdgeState& st, bool is_a, int F, const Vec3& n, const Vec3& ps,
                                                const Vec3& pe) {
  unsigned& ref = is_a ? st.ref_a : st.ref_b;
  EdgeFaceSums& s = st.face[is_a ? st.slot_a[F] : st.slot_b[F]];
  if (!((ref >> F) & 1u)) {
    ref |= 1u << F;
    s.c = ps;
    s.a2 = 0.0;
    s.q2 = {0.0, 0.0, 0.0};
    return;
  }
  const Vec3 e1 = ps - s.c, e2 = pe - s.c;
  const double w = dot(n, cross(e1, e2));
  s.a2 += w;
  if (kFull) s.q2 += (e1 + e2) * w;
}

// A crossing point p of the segment on key (f, g), START (end = false) or END on f. The second point
// of a key closes the segment: start -> end on f, end -> start on g.
template <bool kFull>
PCORE_FN PCORE_KERNEL_INLINE bool edge_key_point(EdgeState& st, int f, int g, bool end, const Vec3& p, const Vec3& nf,
                                                 const Vec3& ng) {
  const unsigned k = 1u + unsigned(f | (g << 5));
  unsigned h = (k * 0x9E3779B1u) >> 27;  // kEdgeKeySlots = 32
  for (int probe = 0; probe < kEdgeKeySlots; ++probe, h = (h + 1u) & (kEdgeKeySlots - 1)) {
    const unsigned e = st.key[h];
    if (!e) {
      if (++st.nkeys > kEdgeKeyMax) return false;
      st.key[h] = (unsigned short)(k | (end ? kEdgeRoleEnd : 0u));
      st.kp[h] = p;
      ++st.open;
      return true;
    }
    if ((e & kEdgeKeyBits) != k) continue;
    if ((e & kEdgeKeyDone) || (((e & kEdgeRoleEnd) != 0) == end)) return false;  // a third point, or two of one role
    st.key[h] = (unsigned short)(e | kEdgeKeyDone);
    --st.open;
    const Vec3& ps = end ? st.kp[h] : p;
    const Vec3& pe = end ? p : st.kp[h];
    edge_face_add<kFull>(st, true, f, nf, ps, pe);
    edge_face_add<kFull>(st, false, g, ng, pe, ps);
    return true;
  }
  return false;
}

// The edges of body X (vertices verts, normals xn, outside bits outx against the other body's planes
// pn/pd, all in A's frame), clipped by the other body (Cyrus-Beck from the bits; the distances from
// classify's table dtab (row g at g * stride), or, stride 0, recomputed with plane_dist, the
// classification's expression, so their signs are the table's). Each piece adds
// to its two faces; its crossing points go to the keys of both faces. kIsA: X is A (keys (F, plane)),
// else B (keys (plane, F)). faces: X's faces whose sums are set up; other_faces: the same for the
// other body. kMask: walk only the edges of emask, in index order (the warm path's edges with both ends
// on live edges: the others have no piece), else every edge with a piece. Returns kEdgeOk, kEdgeGiveUp
// or kEdgeEmpty (V = 0 shown).
template <bool kFull, bool kIsA, bool kMask>
PCORE_FN PCORE_KERNEL_INLINE int edge_pieces(const Convex& X, unsigned faces, unsigned other_faces, const Vec3* verts,
                                              const Vec3* xn, const unsigned* outx, const Vec3* pn, const double* pd,
                                              const double* dtab, int stride, const Vec3* na, const Vec3* nb,
                                              EdgeState& st, unsigned long long emask) {
  // The edges to walk, in index order. kMask (the warm path): those of emask, nearly all with a piece.
  // Else the edges with a piece (not both ends outside one plane) among all, found first without a
  // branch per edge: most edges of a touching pair have none, and the per-edge test was mispredicted
  // often (-7 % wall time for cube pairs; in the warm path the pre-pass cost more than it saved).
  unsigned long long walk = emask;
  if (!kMask) {
    walk = 0ull;
    for (int e = 0; e < X.ne; ++e)
      walk |= (unsigned long long)((outx[X.edge[e][0]] & outx[X.edge[e][1]]) == 0u) << e;
  }
  while (walk) {
    const int e = pop_lowest(walk);
    const int i0 = X.edge[e][0], i1 = X.edge[e][1];
    const unsigned o0 = outx[i0], o1 = outx[i1];
    if (kMask && (o0 & o1)) continue;  // both ends outside one plane: no piece
    Vec3 p0 = verts[i0], p1 = verts[i1];
    int g0 = -1, g1 = -1;  // the planes the piece [t0, t1] of i0 -> i1 starts and ends on (-1: a vertex)
    if (o0 | o1) {
      double t0 = 0.0, t1 = 1.0, d00 = 0.0, d01 = 0.0, d10 = 0.0, d11 = 0.0;
      for (unsigned m = o0; m;) {  // i0 outside, i1 inside: entering
        const int g = pop_lowest(m);
        const double* dg = dtab + g * stride;
        const double d0 = (kDistRows && stride) ? dg[i0] : plane_dist(pn[g], pd[g], verts[i0]);
        const double d1 = (kDistRows && stride) ? dg[i1] : plane_dist(pn[g], pd[g], verts[i1]);
        const double t = d0 / (d0 - d1);
        if (t > t0) {
          t0 = t;
          g0 = g;
          d00 = d0;
          d01 = d1;
        }
      }
      for (unsigned m = o1; m;) {  // exiting
        const int g = pop_lowest(m);
        const double* dg = dtab + g * stride;
        const double d0 = (kDistRows && stride) ? dg[i0] : plane_dist(pn[g], pd[g], verts[i0]);
        const double d1 = (kDistRows && stride) ? dg[i1] : plane_dist(pn[g], pd[g], verts[i1]);
        const double t = d0 / (d0 - d1);
        if (t < t1) {
          t1 = t;
          g1 = g;
          d10 = d0;
          d11 = d1;
        }
      }
      if (!(t0 < t1)) continue;
      if ((g0 >= 0 && !((other_faces >> g0) & 1u)) || (g1 >= 0 && !((other_faces >> g1) & 1u))) return kEdgeGiveUp;
      if (g0 >= 0) p0 = clip_edge_point(verts[i0], d00, verts[i1], d01);
      if (g1 >= 0) p1 = clip_edge_point(verts[i0], d10, verts[i1], d11);
    }
    // ff runs i0 -> i1, fr runs i1 -> i0. Neither is entirely outside a plane (the piece would be dead),
    // so a face missing from faces is not a candidate: its plane has the other body's bounding sphere
    // strictly inside. For B that proves A ∩ B empty (the piece, in A' ∩ B, is outside A's sphere, while
    // A' ∩ B = A ∩ B when that is not empty); for A only rounding can do it: give up.
    const int ff = X.edge[e][2], fr = X.edge[e][3];
    if (!((faces >> ff) & (faces >> fr) & 1u)) return kIsA ? kEdgeGiveUp : kEdgeEmpty;
    if (!st.has_o) {
      st.o = p0;
      st.has_o = 1;
    }
    if (kIsA) st.a_pieces = 1;
    edge_face_add<kFull>(st, kIsA, ff, xn[ff], p0, p1);
    edge_face_add<kFull>(st, kIsA, fr, xn[fr], p1, p0);
    // On ff (direction i0 -> i1) p0 is where the piece starts: the END of the segment (ff, g0) there,
    // p1 the START of (ff, g1); on fr the reverse. Keys are (A's face, B's face); a segment's direction
    // on B's face is the reverse of its direction on A's, hence the roles swap for B.
    if (g0 >= 0) {
      if (!edge_key_point<kFull>(st, kIsA ? ff : g0, kIsA ? g0 : ff, kIsA, p0, na[kIsA ? ff : g0], nb[kIsA ? g0 : ff]))
        return kEdgeGiveUp;
      if (!edge_key_point<kFull>(st, kIsA ? fr : g0, kIsA ? g0 : fr, !kIsA, p0, na[kIsA ? fr : g0], nb[kIsA ? g0 : fr]))
        return kEdgeGiveUp;
    }
    if (g1 >= 0) {
      if (!edge_key_point<kFull>(st, kIsA ? ff : g1, kIsA ? g1 : ff, !kIsA, p1, na[kIsA ? ff : g1], nb[kIsA ? g1 : ff]))
        return kEdgeGiveUp;
      if (!edge_key_point<kFull>(st, kIsA ? fr : g1, kIsA ? g1 : fr, kIsA, p1, na[kIsA ? fr : g1], nb[kIsA ? g1 : fr]))
        return kEdgeGiveUp;
    }
  }
  return kEdgeOk;
}

// Adds the faces with sums (normals xn) to acc as polygon moments (a fan from c: polygon_moments' area,
// p0 = c, q), and for A (kIsA) to S_A, M_A and the scalar area, for B to S_B: the clipper's reductions.
template <bool kFull, bool kIsA>
PCORE_FN PCORE_KERNEL_INLINE void edge_faces_finish(const EdgeState& st, const Vec3* xn, VolumeAcc& acc, Vec3& s,
                                                    Vec3& ma, double& scal) {
  for (unsigned m = kIsA ? st.ref_a : st.ref_b; m;) {
    const int F = pop_lowest(m);
    const EdgeFaceSums& fs = st.face[kIsA ? st.slot_a[F] : st.slot_b[F]];
    const Vec3 n = xn[F];
    PolyMoments pm;
    pm.area = 0.5 * fs.a2;
    pm.p0 = fs.c;
    pm.q = fs.q2 * 0.5;
    volume_acc_add<kFull>(acc, pm, n);
    if (kFull) {
      s += n * pm.area;
      if (kIsA) {
        ma += cross(polygon_first_moment(pm), n);
        scal += pm.area;
      }
    }
  }
}

// The edge kernel after overlap_core's classification (tables in P; alive_a/alive_b: the faces not
// entirely outside one plane of the other body, no coplanar pair; kMask: walk only the edges of
// st.edges_a/st.edges_b, set by the caller, see edge_pieces). out is zero on entry (overlap_core
// sets it so). True: out is the result (left zero when V = 0). False: give up (out untouched), the
// clipper must run.
template <bool kFull, bool kMask = false>
PCORE_FN bool overlap_edges(const Convex& A, const Convex& B, const PairFrame& P, unsigned cand_a, unsigned live_a,
                            unsigned alive_a, unsigned alive_b, double rs, Contact& out, EdgeState& st) {
  if (!A.ne || !B.ne) return false;  // no edge tables (a Convex not built by make_convex_raw)
  for (int h = 0; h < kEdgeKeySlots; ++h) st.key[h] = 0u;
  st.o = {0.0, 0.0, 0.0};
  st.has_o = st.nkeys = st.open = st.a_pieces = 0;
  st.ref_a = st.ref_b = 0u;
  int nface = 0;
  for (unsigned m = alive_a; m; ++nface) st.slot_a[pop_lowest(m)] = (unsigned char)nface;
  for (unsigned m = alive_b; m; ++nface) st.slot_b[pop_lowest(m)] = (unsigned char)nface;
  if (nface > kEdgeFaceMax) return false;
  int status = edge_pieces<kFull, true, kMask>(A, alive_a, alive_b, A.v, A.n, P.out_a, P.nb, P.db, P.dtab_a, P.stride_a, A.n, P.nb,
                                        st, kMask ? st.edges_a : 0ull);
  if (status == kEdgeOk)
    status = edge_pieces<kFull, false, kMask>(B, alive_b, alive_a, P.wb, P.nb, P.out_b, A.n, A.d, P.dtab_b, P.stride_b, A.n,
                                       P.nb, st, kMask ? st.edges_b : 0ull);
  if (status == kEdgeEmpty) {
    if (kEdgeZeroOut) out = contact_zero();
    return true;
  }
  if (status != kEdgeOk) return false;
  if (st.open) return false;  // a key with one end only
  if (!st.a_pieces) {
    // No edge of A meets B. Nothing on dA at all: I is empty, or I = B (then no vertex of B is outside
    // a live plane; the clipper checks the other planes). Segments (f, g) only: they prove I nonempty
    // only if A ∩ B is (B was clipped by live_a alone, 4b'): a point of I is inside every other plane
    // of A then (a vertex of I on a plane whose face is outside B cannot be).
    if (!st.nkeys) {
      unsigned any_out = 0u;
      for (int j = 0; j < B.nv; ++j) any_out |= P.out_b[j];
      if (!any_out) return false;
      if (kEdgeZeroOut) out = contact_zero();
      return true;
    }
    for (unsigned m = cand_a & ~live_a; m;) {
      const int f = pop_lowest(m);
      if (plane_dist(A.n[f], A.d[f], st.o) > 0.0) {
        if (kEdgeZeroOut) out = contact_zero();
        return true;
      }
    }
  }
  VolumeAcc acc;
  volume_acc_init(acc);
  acc.o = st.o;
  acc.has_o = 1;
  double scal = 0.0;
  Vec3 sa = {0.0, 0.0, 0.0}, sb = {0.0, 0.0, 0.0}, ma = {0.0, 0.0, 0.0};
  edge_faces_finish<kFull, true>(st, A.n, acc, sa, ma, scal);
  edge_faces_finish<kFull, false>(st, P.nb, acc, sb, ma, scal);
  if (kEdgeZeroOut) out = contact_zero();
  contact_from_boundary<kFull>(acc, rs, sa, sb, ma, scal, out);
  return true;
}

}  // namespace detail
}  // namespace pcore
