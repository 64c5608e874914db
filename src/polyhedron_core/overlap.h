// polyhedron_core/overlap.h -- convex x convex narrow phase: I = A ∩ B and its moments.
//
// Method (A's body frame): B's vertices and planes are moved into A's frame (body_to_a). Only planes
// that meet the other body's bounding sphere are candidates (a plane with the other's sphere entirely
// inside can neither cut the other body nor carry a face touching it). Sign-only classification tables
// (the signed distances are kept too: the first clip of every face reads them) give
//   * rejection: a plane with no vertex of the other body strictly inside separates (or only touches);
//   * per face, the planes that cut it (OR of "outside" bits of its vertices) and whether it is dead
//     (AND of "outside" bits: all its vertices outside one plane).
// A's vertices are classified against all of B's candidate planes (B's most separating plane first);
// B's vertices only against the planes of A's faces that are not entirely outside one plane of B
// (live_a): a face of A entirely outside a plane of B does not meet B, and if A ∩ B is not empty,
// A ∩ B = A' ∩ B with A' the intersection of the half-spaces of the faces of A that meet B (4b').
// The boundary of I is the union of A's faces clipped by the cutting planes of B's faces that can meet
// A (alive_b: 4d', once A ∩ B is shown not empty; else by all of B's cutting planes) and B's faces
// clipped by A's cutting planes of live_a (sign-only Sutherland-Hodgman, polygon.h), the other body's most
// separating plane first, then in index order (one global order). When no face of A keeps a polygon,
// I is empty or I = B (checked against the remaining candidate planes of A). V and the first moment
// come from cones on these polygons from a local origin inside I (a vertex of I); S_A, S_B, M_A and
// the scalar area from the same reductions.
//
// Coplanar faces (SPEC §5): a pair (f of A, g of B) where every vertex of one face lies within
// tau = 64u (r_A + r_B) of the other's plane and the normals agree to rounding (|n_f x n_g| <= 16u) is
// one coplanar face.
// Same orientation: A's face counts once in V (not clipped by g), B's face is skipped, and neither enters
// S_A, S_B, M_A or the scalar area. This keeps the count consistent when rounding classifies the two
// faces inconsistently (rotated coplanar poses). Opposite orientation: touching, V = 0 (the true V is
// below tau times the face area, inside the accuracy bound).
#pragma once
#include "polyhedron_core/contact.h"
#include "polyhedron_core/polygon.h"
#include "polyhedron_core/shape.h"

namespace pcore {

// x_rel = R_A^T (x_B - x_A), q_rel = conj(q_A) q_B: B's pose seen from A's body frame.
PCORE_FN void to_frame_of_a(const Pose& pa, const Pose& pb, Quat& q_rel, Vec3& x_rel) {
  x_rel = rotate_inv(pa.q, pb.x - pa.x);
  q_rel = conj(pa.q) * pb.q;
}

// The exact double transform the kernel applies to B's vertices (R from quat_to_matrix(q_rel)).
PCORE_FN Vec3 body_to_a_m(const Vec3& v, const Mat3& r, const Vec3& x_rel) { return mat_mul(r, v) + x_rel; }
PCORE_FN Vec3 body_to_a(const Vec3& v_body_b, const Quat& q_rel, const Vec3& x_rel) {
  return body_to_a_m(v_body_b, quat_to_matrix(q_rel), x_rel);
}

namespace detail {

// Iterates the set bits of a mask (32-bit face and vertex sets, 64-bit edge sets): the lowest set bit's
// index, cleared from m.
template <class M>
PCORE_FN int pop_lowest(M& m) {
  static_assert(sizeof(M) == 4 || sizeof(M) == 8, "32- or 64-bit masks");
#if defined(__CUDA_ARCH__)
  const int b = sizeof(M) == 8 ? __ffsll((long long)m) - 1 : __ffs((unsigned)m) - 1;
#elif defined(__GNUC__)
  const int b = sizeof(M) == 8 ? __builtin_ctzll((unsigned long long)m) : __builtin_ctz((unsigned)m);
#else
  int b = 0;
  while (!((m >> b) & M(1))) ++b;
#endif
  m &= m - M(1);
  return b;
}

// All edges of X as a mask (the warm path takes the edges that cannot have a piece out of it).
PCORE_FN unsigned long long all_edges(const Convex& X) { return X.ne >= 64 ? ~0ull : (1ull << X.ne) - 1ull; }

// 1 + the index of the highest set bit of m (0 for m = 0).
PCORE_FN int bit_span(unsigned m) {
  if (!m) return 0;
#if defined(__CUDA_ARCH__)
  return 32 - __clz(m);
#elif defined(__GNUC__)
  return 32 - __builtin_clz(m);
#else
  int n = 0;
  while (m) {
    m >>= 1;
    ++n;
  }
  return n;
#endif
}

// B moved into A's frame, with the classification tables. Lives on the stack of one kernel call;
// only the entries of candidate faces/planes are written and read.
// Doubles of one body's distance table (PairFrame): one row of the padded (even) vertex count per
// plane index up to the highest classified one (every built-in pair fits: 18 x 14 at most). Host
// only: on the GPU (no SIMD; the table would be 3.5 KB more local memory per thread, written for every
// vertex and plane) only the first plane's row is kept and the edge kernel recomputes its distances,
// as before; and classify tests one plane at a time (two at a time cost the edge-only kernel 36 more
// registers, over its cap of 128). Both give the same bits either way (-DPCORE_CLASSIFY_SCALAR: the
// GPU's choice on the host, for A/B checks).
#if defined(__CUDA_ARCH__) || defined(PCORE_CLASSIFY_SCALAR)
constexpr int kDistTab = kMaxVerts;
constexpr bool kDistRows = false;
constexpr bool kClassifyPairs = false;
constexpr bool kEdgeZeroOut = true;  // overlap_edges zeroes out again: without it nvcc spills more under
                                     // the 128-register cap (edge-only pieces: 500 -> 572 B)
#else
constexpr int kDistTab = 256;
constexpr bool kDistRows = true;
constexpr bool kClassifyPairs = true;
constexpr bool kEdgeZeroOut = false;  // out is zero on entry (overlap_core)
#endif

struct PairFrame {
  Vec3 wb[kMaxVerts];   // B's vertices in A's frame
  Vec3 nb[kMaxFaces];   // B's normals in A's frame
  double db[kMaxFaces];
  unsigned out_a[kMaxVerts];   // bit g: A's vertex i strictly outside B's plane g
  unsigned near_a[kMaxVerts];  // bit g: |dist| <= tau
  unsigned out_b[kMaxVerts];   // bit f: B's vertex j strictly outside A's plane f
  unsigned near_b[kMaxVerts];
  // Signed distances kept by classify (the first clip of every face and the edge kernel read them
  // instead of recomputing them: the same bits): A's vertices against B's plane g at dtab_a[g * sa + i]
  // (sa = A's padded vertex count), B's against A's plane f at dtab_b[f * sb + j]. When the rows do
  // not fit (kDistTab), stride 0 and only the row of the most separating plane (first_b, first_a) is
  // kept, at offset 0; the edge kernel then recomputes the distances.
  double dtab_a[kDistTab];
  double dtab_b[kDistTab];
  int stride_a, stride_b;
};

// Plane g of B in A's frame ((r, t): B's pose relative to A): n = r n_g, d = d_g + n.t. Every use
// (rejection, classification, the warm path) goes through this one expression: the same plane bits.
PCORE_FN void plane_to_a(const Convex& B, int g, const Mat3& r, const Vec3& t, Vec3& n, double& d) {
  n = mat_mul(r, B.n[g]);
  d = B.d[g] + dot(n, t);
}

// Cheap rejection only (no tables kept): bounding spheres, every plane against the other's bounding
// sphere, then every support plane (all vertices of one body outside or on one plane of the other).
PCORE_FN bool separated_rel(const Convex& A, const Convex& B, const Mat3& r, const Vec3& t) {
  const double rs = A.radius + B.radius;
  if (dot(t, t) > rs * rs) return true;
  for (int g = 0; g < B.nf; ++g) {
    Vec3 n;
    double d;
    plane_to_a(B, g, r, t, n, d);
    bool any_in = false;
    for (int i = 0; i < A.nv; ++i) any_in |= (plane_dist(n, d, A.v[i]) < 0.0);
    if (!any_in) return true;
  }
  for (int f = 0; f < A.nf; ++f) {
    bool any_in = false;
    for (int j = 0; j < B.nv; ++j) any_in |= (plane_dist(A.n[f], A.d[f], body_to_a_m(B.v[j], r, t)) < 0.0);
    if (!any_in) return true;
  }
  return false;
}

// Clips polygon buf (n points) by the planes of mask: plane first (the most separating plane of the
// other body, when in mask) first, so that the polygon shrinks early, then the others in index order
// (one global order for every face, so two faces sharing an edge cut it by the same planes in the same
// order). Returns the buffer holding the result; n is updated (< 3: empty).
PCORE_FN PCORE_KERNEL_INLINE const Vec3* clip_by_mask(Vec3* buf, Vec3* tmp, int& n, unsigned mask, int first,
                                                      const Vec3* pn, const double* pd) {
  Vec3* cur = buf;
  Vec3* nxt = tmp;
  int g = (first >= 0 && ((mask >> first) & 1u)) ? first : -1;
  if (g >= 0) mask &= ~(1u << g);
  for (; (g >= 0 || mask) && n >= 3; g = -1) {
    if (g < 0) g = pop_lowest(mask);
    const int m = clip_polygon(cur, n, nxt, pn[g], pd[g]);
    if (m < 0) continue;  // plane does not cut the polygon left
    n = m;
    Vec3* s = cur;
    cur = nxt;
    nxt = s;
  }
  return cur;
}

// First clip of face f of X (vertex positions verts) by plane g, whose distances at X's vertices are
// dg[vertex] (kept by classify): clip_polygon's rule, reading the face loop in place. Returns the
// output count into out (0 = empty), or -1 when no vertex is strictly outside (out untouched).
PCORE_FN PCORE_KERNEL_INLINE int clip_face_first(const Convex& X, int f, const Vec3* verts, const double* dg, Vec3* out) {
  const int k0 = X.loop_start[f], k1 = X.loop_start[f + 1];
  double hi = -INFINITY, lo = INFINITY;  // clip_polygon's flags
  for (int k = k0; k < k1; ++k) {
    const double s = dg[X.loop[k]];
    hi = s > hi ? s : hi;
    lo = s < lo ? s : lo;
  }
  if (!(hi > 0.0)) return -1;
  if (!(lo <= 0.0)) return 0;
  int nout = 0;
  int ip = X.loop[k1 - 1];
  double dp = dg[ip];
  for (int k = k0; k < k1; ++k) {
    const int i = X.loop[k];
    const double dc = dg[i];
    if ((dp < 0.0 && dc > 0.0) || (dp > 0.0 && dc < 0.0)) {
      out[nout++] = clip_edge_point(verts[ip], dp, verts[i], dc);
    }
    if (dc <= 0.0) out[nout++] = verts[i];
    ip = i;
    dp = dc;
  }
  return nout;
}

// Face f of X (vertex positions verts) clipped by the planes of mask (order of clip_by_mask); n = the
// count left. The first plane reads the distances kept by classify (dist[vertex]: its row of the table).
PCORE_FN PCORE_KERNEL_INLINE const Vec3* clip_face(const Convex& X, int f, const Vec3* verts, unsigned mask, int first,
                                                   const Vec3* pn, const double* pd, const double* dist, Vec3* buf,
                                                   Vec3* tmp, int& n) {
  if (first >= 0 && ((mask >> first) & 1u)) {
    const int m = clip_face_first(X, f, verts, dist, buf);
    if (m >= 0) {
      n = m;
      return clip_by_mask(buf, tmp, n, mask & ~(1u << first), -1, pn, pd);
    }
  }
  n = 0;
  for (int l = X.loop_start[f]; l < X.loop_start[f + 1]; ++l) buf[n++] = verts[X.loop[l]];
  return clip_by_mask(buf, tmp, n, mask, first, pn, pd);
}

// poly (n points, held in buf or tmp) clipped once more by pn.x <= pd, into the other buffer.
PCORE_FN const Vec3* clip_more(const Vec3* poly, int& n, Vec3* buf, Vec3* tmp, const Vec3& pn, double pd) {
  Vec3* o = poly == buf ? tmp : buf;
  const int m = clip_polygon(poly, n, o, pn, pd);
  if (m < 0) return poly;
  n = m;
  return o;
}

// Classifies points p[0..np) against the planes in mask: out[i] bit g = strictly outside plane g; the
// signed distances are kept in tab[g * st + i] with *stride = st = the padded count when the rows of
// every plane index up to the highest one in mask fit kDistTab, else st = 0 and only plane keep's row
// is kept, at tab[i] (tab null: none kept). The first clip of every face and the edge kernel read them
// instead of recomputing them: the same bits. any_near |= some |dist| <= tau (no coplanar face is possible
// otherwise; the per-vertex near bits are then built from dist, see near_bits). Returns a plane with
// no point strictly inside (separating or touching support plane), or -1: the first one in the order
// tested (first, then index order), the planes after first being tested two at a time (kXform), in one
// pass over the points. Structure of arrays so that the inner loop vectorises; the distance is plane_dist's expression term by term (same bits without
// FMA contraction).
// kXform: the planes are X's (B's) planes, moved into A's frame here by (r, t), plane by plane, into
// xn/xd (pn/pd unused), so that a pair separated by the first plane tested pays for one transform only.
// out_or (optional): the OR of out[0..np) (the planes with some point strictly outside).
template <bool kXform = false>
PCORE_FN PCORE_KERNEL_INLINE int classify(const Vec3* p, int np, unsigned mask, const Vec3* pn, const double* pd,
                                          double tau, unsigned* out, int keep, double* tab, int* stride, int& any_near,
                                          int first = -1,
                                          const Convex* X = nullptr, const Mat3* r = nullptr,
                                          const Vec3* t = nullptr, Vec3* xn = nullptr, double* xd = nullptr,
                                          unsigned* out_or = nullptr) {
#if defined(__CUDA_ARCH__) || defined(PCORE_CLASSIFY_SCALAR)
  // GPU (kDistRows, kClassifyPairs off): one plane at a time, straight from p, into out; only row keep's
  // distances are stored. The host's structure-of-arrays copies and dead scratch rows are local-memory
  // traffic on a GPU thread (~1 KB of stack), with no SIMD to pay for them. Same expression, same order
  // of planes: the same bits and the same separating plane.
  if (stride) *stride = 0;
  for (int i = 0; i < np; ++i) out[i] = 0u;
  bool nr = false;
  if (first >= 0) mask &= ~(1u << first);
  for (int g = first; g >= 0 || mask; g = -1) {
    if (g < 0) g = pop_lowest(mask);
    if (kXform) plane_to_a(*X, g, *r, *t, xn[g], xd[g]);
    const Vec3 n = kXform ? xn[g] : pn[g];
    const double d = kXform ? xd[g] : pd[g];
    const unsigned bit = 1u << g;
    double* const dist = (tab && g == keep) ? tab : nullptr;
    bool any_in = false;
    for (int i = 0; i < np; ++i) {
      const double s = plane_dist(n, d, p[i]);
      if (dist) dist[i] = s;
      out[i] |= s > 0.0 ? bit : 0u;
      nr |= std::fabs(s) <= tau;
      any_in |= s < 0.0;
    }
    if (!any_in) return g;
  }
  if (out_or) {
    unsigned oor = 0u;
    for (int i = 0; i < np; ++i) oor |= out[i];
    *out_or = oor;
  }
  any_near |= nr;
  return -1;
#else
  // 64-bit lanes throughout (masks, flags) and an even count (the last point repeated), so that the
  // inner loop vectorises without a scalar tail or type conversions.
  double px[kMaxVerts], py[kMaxVerts], pz[kMaxVerts];
  unsigned long long o64[kMaxVerts];
  for (int i = 0; i < np; ++i) {
    px[i] = p[i].x;
    py[i] = p[i].y;
    pz[i] = p[i].z;
    o64[i] = 0u;
  }
  const int npp = (np + 1) & ~1;
  if (npp != np) {
    px[np] = px[np - 1];
    py[np] = py[np - 1];
    pz[np] = pz[np - 1];
    o64[np] = 0u;
  }
  unsigned long long nr = 0u;
  double scratch[kMaxVerts];
  // rows g * st of tab when every plane up to the highest one fits, else only plane keep's, at 0
  const int nrows = bit_span(mask | (first >= 0 ? 1u << first : 0u));
  const int st = (kDistRows && tab && nrows * npp <= kDistTab) ? npp : 0;
  if (stride) *stride = st;
  // plane first (a member of mask, or -1) is tested first, alone: the likeliest separating plane;
  // for A's vertices against B's planes (kXform: the many candidate planes) the others two at a time
  // (one pass over the points for both; the lower index tested first). B's vertices against the few
  // live planes of A one at a time: pairing there cost the rejected pairs more than it saved.
  if (first >= 0) mask &= ~(1u << first);
  double scratch2[kMaxVerts];
  // plane g as one classification row: its plane (moved into A's frame first when kXform), its bit and
  // where its distances go
  struct Row {
    double nx, ny, nz, d;
    unsigned long long bit;
    double* dist;
    PCORE_FN double at(double x, double y, double z) const { return nx * x + ny * y + nz * z - d; }
  };
  auto row = [&](int g, double* scr) {
    if (kXform) plane_to_a(*X, g, *r, *t, xn[g], xd[g]);
    const Vec3& n = kXform ? xn[g] : pn[g];
    return Row{n.x, n.y, n.z, kXform ? xd[g] : pd[g], 1ull << g, st ? tab + g * st : g == keep ? tab : scr};
  };
  for (int g = first; g >= 0 || mask; g = -1) {
    if (g < 0) g = pop_lowest(mask);
    int h = -1;
    if (kClassifyPairs && kXform && g != first && mask) h = pop_lowest(mask);
    const Row a = row(g, scratch);
    unsigned long long any_in = 0u;
    if (h < 0) {
      for (int i = 0; i < npp; ++i) {
        const double s = a.at(px[i], py[i], pz[i]);
        a.dist[i] = s;
        o64[i] |= (s > 0.0 ? ~0ull : 0ull) & a.bit;
        nr |= std::fabs(s) <= tau ? ~0ull : 0ull;
        any_in |= s < 0.0 ? ~0ull : 0ull;
      }
      if (!any_in) return g;
      continue;
    }
    const Row b = row(h, scratch2);
    unsigned long long any_in2 = 0u;
    for (int i = 0; i < npp; ++i) {
      const double s = a.at(px[i], py[i], pz[i]), s2 = b.at(px[i], py[i], pz[i]);
      a.dist[i] = s;
      b.dist[i] = s2;
      o64[i] |= ((s > 0.0 ? ~0ull : 0ull) & a.bit) | ((s2 > 0.0 ? ~0ull : 0ull) & b.bit);
      nr |= (std::fabs(s) <= tau ? ~0ull : 0ull) | (std::fabs(s2) <= tau ? ~0ull : 0ull);
      any_in |= s < 0.0 ? ~0ull : 0ull;
      any_in2 |= s2 < 0.0 ? ~0ull : 0ull;
    }
    if (!any_in) return g;
    if (!any_in2) return h;
  }
  unsigned long long oor = 0u;
  for (int i = 0; i < np; ++i) {
    out[i] = unsigned(o64[i]);
    oor |= o64[i];
  }
  if (out_or) *out_or = unsigned(oor);
  any_near |= nr != 0u;
  return -1;
#endif
}

// near[i] bit g = |dist| <= tau (only when some vertex is near; classify's expression, same bits).
PCORE_FN void near_bits(const Vec3* p, int np, unsigned mask, const Vec3* pn, const double* pd, double tau,
                        unsigned* near) {
  for (int i = 0; i < np; ++i) near[i] = 0u;
  while (mask) {
    const int g = pop_lowest(mask);
    const unsigned bit = 1u << g;
    for (int i = 0; i < np; ++i) near[i] |= std::fabs(plane_dist(pn[g], pd[g], p[i])) <= tau ? bit : 0u;
  }
}

// Per candidate face f of X: cut[f] = OR of its vertices' outside bits (minus skip[f]; skip may be
// null: none); returns the faces not entirely outside one plane of the other body.
PCORE_FN PCORE_KERNEL_INLINE unsigned face_masks(const Convex& X, unsigned faces, const unsigned* out, const unsigned* skip, unsigned* cut) {
  unsigned alive = 0u;
  while (faces) {
    const int f = pop_lowest(faces);
    const unsigned keep = skip ? ~skip[f] : ~0u;
    unsigned a = ~0u, o = 0u;
    for (int k = X.loop_start[f]; k < X.loop_start[f + 1]; ++k) {
      const unsigned m = out[X.loop[k]] & keep;
      a &= m;
      o |= m;
    }
    cut[f] = o;
    if (!a) alive |= 1u << f;
  }
  return alive;
}

constexpr double kUnit = 1.1102230246251565e-16;  // u = 2^-53
constexpr double kParallel2 = (16.0 * kUnit) * (16.0 * kUnit);
constexpr double kNearParallelDot = 1.0 - 5e-11;  // cos(1e-5 rad): near-parallel pairs, split by one plane (4e)

// Separating-plane codes (SeparationCache): g + 1 for plane g of B, -(f + 1) for plane f of A, 0 none.
PCORE_FN void note_sep(int* sep, int code) {
  if (sep) *sep = code;
}

// True when the plane of code has every vertex of the other body on or outside it (V = 0).
// Leaves at the first vertex strictly inside (the usual answer for a touching pair: -0.1k Ir).
// kBox (the separation cache's test, cache_separates: persistent neighbours) first tries the other
// body's box (Convex::box): when it is entirely outside the plane by more than the rounding of the
// box's and of any vertex's distance (each below 4.01u (2|d| + 2.74 r) with |d| <= r_A + r_B + |t|;
// the margin 64u (r_A + r_B + |t|_1) is several times that), every vertex's computed distance is
// positive, which is the loop's answer: one test instead of N_v for a flat or elongated shape. The
// kernel's own support-plane test (step 3) does not: its pairs are mostly touching ones, where the
// box test fails and only costs.
PCORE_FN bool box_outside(const Vec3& box, const Vec3& n, double d, double margin) {
  return box.x > 0.0 && -d - (std::fabs(n.x) * box.x + std::fabs(n.y) * box.y + std::fabs(n.z) * box.z) > margin;
}
template <bool kBox = false>
PCORE_FN bool plane_separates(const Convex& A, const Convex& B, const Mat3& r, const Vec3& t, int code) {
  const double margin =
      kBox ? 64.0 * kUnit * (A.radius + B.radius + std::fabs(t.x) + std::fabs(t.y) + std::fabs(t.z)) : 0.0;
  if (code > 0) {
    Vec3 n;
    double d;
    plane_to_a(B, code - 1, r, t, n, d);
    if (kBox && box_outside(A.box, n, d, margin)) return true;
    for (int i = 0; i < A.nv; ++i)
      if (plane_dist(n, d, A.v[i]) < 0.0) return false;
  } else {
    const int f = -code - 1;
    const Vec3 nf = mat_mul_t(r, A.n[f]);
    const double df = A.d[f] - dot(A.n[f], t);
    if (kBox && box_outside(B.box, nf, df, margin)) return true;
    for (int j = 0; j < B.nv; ++j)
      if (plane_dist(nf, df, B.v[j]) < 0.0) return false;
  }
  return true;
}

// Steps 1-3 of the kernel (overlap_core), the cheap rejection:
//  1. bounding spheres;
//  2. every plane of each body against the other's bounding sphere: a plane with the other's sphere
//     entirely outside separates; one with it entirely inside can cut nothing, and its face touches
//     nothing, so only the planes meeting the other's sphere are candidates (both as clipping planes
//     and as faces to clip);
//  3. support-plane test of the most separating plane of A (cheap exit for neighbours; B's most
//     separating plane is the first one classify tests in 4b).
// True when V = 0 is shown; *sep then names the separating plane (0: the bounding spheres).
// Else pf holds the candidate planes and the most separating plane of each body.
struct Prefilter {
  unsigned cand_a, cand_b;
  int gbest, fbest;
};
PCORE_FN PCORE_KERNEL_INLINE bool prefilter_separates(const Convex& A, const Convex& B, const Mat3& r, const Vec3& t,
                                                      Prefilter& pf, int* sep) {
  note_sep(sep, 0);
  const double ra = A.radius, rb = B.radius, rs = ra + rb;
  if (dot(t, t) > rs * rs) return true;

  // 2. planes against spheres. B's planes in B's frame against A's origin: tb = -R^T t.
  const Vec3 tb = -mat_mul_t(r, t);
  unsigned cand_b = 0u, cand_a = 0u;
  int gbest = 0, fbest = 0;
  double sbest = -INFINITY, fscore = -INFINITY;
  for (int g = 0; g < B.nf; ++g) {
    const double s = plane_dist(B.n[g], B.d[g], tb);
    if (s > ra) {
      note_sep(sep, g + 1);
      return true;
    }
    if (s >= -ra) cand_b |= 1u << g;
    if (s > sbest) {
      sbest = s;
      gbest = g;
    }
  }
  for (int f = 0; f < A.nf; ++f) {
    const double s = plane_dist(A.n[f], A.d[f], t);
    if (s > rb) {
      note_sep(sep, -(f + 1));
      return true;
    }
    if (s >= -rb) cand_a |= 1u << f;
    if (s > fscore) {
      fscore = s;
      fbest = f;
    }
  }

  // 3. support plane of the most separating plane of A.
  if (plane_separates(A, B, r, t, -(fbest + 1))) {
    note_sep(sep, -(fbest + 1));
    return true;
  }
  pf.cand_a = cand_a;
  pf.cand_b = cand_b;
  pf.gbest = gbest;
  pf.fbest = fbest;
  return false;
}

// The Contact from the reductions over the boundary of I (out zero on entry; left so when V <= 0):
// V = acc.v3 / 3, centroid from acc (guarded), S = (S_A - S_B) / 2, M_A, scalar area of dA ∩ B.
template <bool kFull>
PCORE_FN PCORE_KERNEL_INLINE void contact_from_boundary(const VolumeAcc& acc, double rs, const Vec3& sa, const Vec3& sb,
                                                        const Vec3& ma, double scal, Contact& out) {
  const double v = acc.v3 * (1.0 / 3.0);
  if (!(v > 0.0)) return;
  out.overlap = 1;
  out.volume = v;
  if (kFull) {
    out.centroid = volume_acc_centroid(acc, v, 4.0 * rs);
    out.area_vector = (sa - sb) * 0.5;
    contact_finish_area(out);
    out.moment_a = ma;
    out.surface_area = scal;
  }
}

}  // namespace detail
}  // namespace pcore
#include "polyhedron_core/overlap_edges.h"  // the edge kernel tried first (reads PairFrame, the helpers above)
#include "polyhedron_core/overlap_warm.h"   // temporal coherence of touching pairs (reads the edge kernel)
namespace pcore {
namespace detail {

// The kernel. kFull: everything of Contact; else only the volume (out.volume). kPath: OverlapPath.
// kWarm: warm (with q_rel, the quaternion r was made from) receives the classification of a touching
// pair that took the edge kernel (overlap_warm.h), or margin 0.
//  1-3. prefilter_separates (bounding spheres, planes against spheres, a support plane);
//  4. coplanar pairs among candidates; classification tables of all vertices against the other body's
//     candidate planes (a full support-plane test on the way); in general position the edge kernel
//     (overlap_edges.h, 4d), else (or when it gives up) clipping of the faces that survive by the
//     planes that cut them, most separating plane first; moments.
template <bool kFull, int kPath = kPathEdgeFirst, bool kWarm = false>
PCORE_FN void overlap_core(const Convex& A, const Convex& B, const Mat3& r, const Vec3& t, Contact& out,
                           int* sep = nullptr, WarmCache* warm = nullptr, const Quat* q_rel = nullptr) {
  out = contact_zero();
  if (kWarm) warm->margin = 0.0;
  Prefilter pf;
  if (prefilter_separates(A, B, r, t, pf, sep)) return;
  const double rs = A.radius + B.radius;
  const unsigned cand_a = pf.cand_a, cand_b = pf.cand_b;
  const int gbest = pf.gbest, fbest = pf.fbest;
  PairFrame P;

  // 4a. B's candidate planes in A's frame: computed by classify (4b), plane by plane.

  // 4b. classification of every vertex against the other body's candidate planes; a candidate plane
  // with no vertex of the other body strictly inside separates (full support-plane test). near bits:
  // |dist| <= tau (coplanarity candidates); near_b / near_a: their OR per body.
  const double tau = 64.0 * kUnit * rs;
  int any_near = 0;
  unsigned out_any_a = 0u;  // the planes of B with a vertex of A strictly outside
  const int gsep = classify<true>(A.v, A.nv, cand_b, nullptr, nullptr, tau, P.out_a, gbest, P.dtab_a, &P.stride_a, any_near,
                                  ((cand_b >> gbest) & 1u) ? gbest : -1, &B, &r, &t, P.nb, P.db, &out_any_a);
  if (gsep >= 0) return note_sep(sep, gsep + 1);

  // 4b'. live_a: the candidate faces of A not entirely outside one plane of B by more than tau (a face
  // entirely outside a plane of B does not meet B). Only these planes of A can bound I on B's side:
  // if A ∩ B is not empty, A ∩ B = A' ∩ B with A' the intersection of the half-spaces of the faces of
  // A that meet B (a point of A' ∩ B outside A would leave A, on the segment from a point of A ∩ B,
  // through a face of A that meets B, whose half-space excludes it). So B's vertices are classified,
  // and B's faces clipped, against live_a only. When dA contributes nothing (A ∩ B empty, or I = B),
  // the other candidate planes are tested after the clipping of A's faces (below).
  const bool near_a_done = any_near != 0;
  if (near_a_done) near_bits(A.v, A.nv, cand_b, P.nb, P.db, tau, P.near_a);
  // The same pass gives A's face masks for the case without coplanar pairs (face_masks with no skip):
  // cut_a[f] = OR of the outside bits of f's vertices, alive0_a = the faces not entirely outside one
  // plane of B.
  unsigned live_a = 0u, alive0_a = 0u;
  unsigned cut_a[kMaxFaces], cut_b[kMaxFaces];
  for (unsigned ma = cand_a; ma;) {
    const int f = pop_lowest(ma);
    unsigned a = ~0u, o = 0u, al = ~0u;
    if (near_a_done) {
      for (int k = A.loop_start[f]; k < A.loop_start[f + 1]; ++k) {
        const unsigned m = P.out_a[A.loop[k]];
        a &= m;
        o |= m;
        al &= m & ~P.near_a[A.loop[k]];
      }
    } else {
      for (int k = A.loop_start[f]; k < A.loop_start[f + 1]; ++k) {
        const unsigned m = P.out_a[A.loop[k]];
        a &= m;
        o |= m;
      }
      al = a;
    }
    cut_a[f] = o;
    if (!a) alive0_a |= 1u << f;
    if (!al) live_a |= 1u << f;
  }
  for (int j = 0; j < B.nv; ++j) P.wb[j] = body_to_a_m(B.v[j], r, t);
  const int fsep = classify(P.wb, B.nv, live_a, A.n, A.d, tau, P.out_b, fbest, P.dtab_b, &P.stride_b, any_near);
  if (fsep >= 0) return note_sep(sep, -(fsep + 1));

  // 4c. coplanar pairs (f, g): one face within tau of the other's plane (near bits of all its
  // vertices) and normals parallel to rounding. Same orientation: A's face counts once, unclipped by g;
  // B's face is skipped. Opposite orientation: touching face to face, V = 0. Skipped when no vertex is
  // near a plane (the common case).
  unsigned copl_a = 0u, skip_b = 0u;
  unsigned skip_a[kMaxFaces];  // read only when copl_a is set
  if (any_near) {
    for (unsigned ma = cand_a; ma;) skip_a[pop_lowest(ma)] = 0u;
    if (!near_a_done) near_bits(A.v, A.nv, cand_b, P.nb, P.db, tau, P.near_a);
    near_bits(P.wb, B.nv, live_a, A.n, A.d, tau, P.near_b);
    unsigned near_fa[kMaxFaces], near_fb[kMaxFaces];
    unsigned any_near = 0u;
    for (unsigned ma = cand_a; ma;) {
      const int f = pop_lowest(ma);
      unsigned nr = ~0u;
      for (int k = A.loop_start[f]; k < A.loop_start[f + 1]; ++k) nr &= P.near_a[A.loop[k]];
      near_fa[f] = nr & cand_b;
      any_near |= near_fa[f];
    }
    for (unsigned mb = cand_b; mb;) {
      const int g = pop_lowest(mb);
      unsigned nr = ~0u;
      for (int k = B.loop_start[g]; k < B.loop_start[g + 1]; ++k) nr &= P.near_b[B.loop[k]];
      near_fb[g] = nr & live_a;
      any_near |= near_fb[g];
    }
    for (unsigned ma = any_near ? cand_a : 0u; ma;) {
      const int f = pop_lowest(ma);
      for (unsigned mb = cand_b; mb;) {
        const int g = pop_lowest(mb);
        if (!(((near_fa[f] >> g) & 1u) || ((near_fb[g] >> f) & 1u))) continue;
        const Vec3 nf = A.n[f], ng = P.nb[g];
        if (norm2(cross(nf, ng)) > kParallel2) continue;
        if (dot(nf, ng) < 0.0) return;  // touching face to face: V = 0
        copl_a |= 1u << f;
        skip_a[f] |= 1u << g;
        skip_b |= 1u << g;
      }
    }
  }
  // Without near vertices, a face of B whose plane has every vertex of A strictly inside (by more than
  // tau) does not meet A: it need not be masked or clipped (its polygon would be empty). (The same test
  // for A's faces removes too few to pay for itself.)
  const unsigned faces_b = cand_b & ~skip_b & (any_near ? ~0u : out_any_a);
  const unsigned alive_a = (copl_a ? face_masks(A, cand_a, P.out_a, skip_a, cut_a) : alive0_a) & live_a;
  const unsigned alive_b = face_masks(B, faces_b, P.out_b, nullptr, cut_b);
  if (!alive_a && !alive_b) return;

  // 4e. Near-parallel live pairs (f, g), same orientation, not coplanar: the line f ∩ g is
  // ill-conditioned (it moves by ~u R / angle), and clipping f by g and g by f placed it twice,
  // independently: a gap or a double cover in the boundary, a V error ~ R x that strip. Both faces are
  // split instead by ONE plane, dist_g - dist_f (= dist_g on f, = -dist_f on g: exact arithmetic is
  // unchanged): f keeps one side, g the complement, and V no longer depends on where the line falls.
  // One partner per face (the best aligned).
  unsigned par_a = 0u, par_b = 0u;
  int partner_a[kMaxFaces], partner_b[kMaxFaces];
  int npc = 0, pc_f[kMaxFaces], pc_g[kMaxFaces];
  double pc_c[kMaxFaces];
  for (unsigned ma = alive_a & ~copl_a; ma;) {
    const int f = pop_lowest(ma);
    const Vec3 nf = A.n[f];
    for (unsigned mb = alive_b; mb;) {
      const int g = pop_lowest(mb);
      const double c = dot(nf, P.nb[g]);
      if (c > kNearParallelDot && npc < kMaxFaces) {  // rare
        pc_f[npc] = f;
        pc_g[npc] = g;
        pc_c[npc++] = c;
      }
    }
  }
  for (int i = 0; i < npc; ++i) {
    bool best = true;
    for (int j = 0; j < npc; ++j)
      best &= !((pc_f[j] == pc_f[i] || pc_g[j] == pc_g[i]) && (pc_c[j] > pc_c[i] || (pc_c[j] == pc_c[i] && j < i)));
    if (!best) continue;
    const int f = pc_f[i], g = pc_g[i];
    par_a |= 1u << f;
    par_b |= 1u << g;
    partner_a[f] = g;
    partner_b[g] = f;
    cut_a[f] &= ~(1u << g);
    cut_b[g] &= ~(1u << f);
  }
  // 4d. General position (no coplanarity candidate, no near-parallel pair): the edge kernel
  // (overlap_edges.h); it gives up when its combinatorial check fails, and the clipping below runs.
  CoreScratch scratch;
  if (kPath != kPathClipOnly) {
    if (!any_near && !npc && overlap_edges<kFull>(A, B, P, cand_a, live_a, alive_a, alive_b, rs, out, scratch.edge)) {
      if (kWarm && out.overlap == 1)
        warm_cache_build(A, B, *q_rel, r, t, P, cand_a, cand_b, live_a, alive_a, alive_b, tau, *warm);
      return;
    }
    if (kPath == kPathEdgeOnly) {
      out.overlap = -1;
      return;
    }
  }
  // clipping order (clip_by_mask): the most separating plane of the other body first, then index order
  const int first_b = gbest, first_a = fbest;
  // their rows of the distance tables (read only when the plane is in the clipping mask: classified)
  const double* const dist_first_b = P.dtab_a + ((kDistRows && ((cand_b >> first_b) & 1u)) ? first_b * P.stride_a : 0);
  const double* const dist_first_a = P.dtab_b + ((kDistRows && ((live_a >> first_a) & 1u)) ? first_a * P.stride_b : 0);

  // 4c. clipping and moments.
  VolumeAcc acc;
  volume_acc_init(acc);
  Vec3 sa = {0.0, 0.0, 0.0}, sb = {0.0, 0.0, 0.0}, ma_sum = {0.0, 0.0, 0.0};
  double scal = 0.0;
  Vec3* const buf = scratch.clip.buf;
  Vec3* const tmp = scratch.clip.tmp;
  int npoly_a = 0;

  // 4d'. The symmetric restriction: A's faces are clipped only by the planes of alive_b (B's faces
  // not entirely outside one plane of live_a, so every face of B that meets A). If A ∩ B is not
  // empty, A ∩ B = A ∩ B' with B' the half-spaces of those faces (4b''s argument with the bodies
  // swapped), so f ∩ B' = f ∩ B for every face f of A; the other planes of cut_a[f] mostly cut
  // nothing (no-op clips). Without coplanar candidates only (any_near: the near bits would enter
  // alive_b; the full masks are used). A ∩ B is shown not empty (up to rounding, which bounds what
  // the dropped planes could add to a sliver of that width) by a vertex of A inside every candidate
  // plane of B, or a clipped face that none of its dropped planes cut, or a point of a clipped face
  // inside its dropped planes; else (A ∩ B empty, or not shown) the faces are clipped again with
  // the full masks, as before.
  const bool restrict_a = !any_near;
  bool shown = false;  // A ∩ B not empty
  if (restrict_a)
    for (int i = 0; i < A.nv; ++i) shown |= P.out_a[i] == 0u;
  for (int pass = restrict_a ? 0 : 1; pass < 2; ++pass) {
    const unsigned keep_b = pass == 0 ? alive_b : ~0u;
    for (unsigned m = alive_a; m;) {
      const int f = pop_lowest(m);
      int n;
      const Vec3* poly = clip_face(A, f, A.v, cut_a[f] & keep_b, first_b, P.nb, P.db, dist_first_b, buf, tmp, n);
      if (((par_a >> f) & 1u) && n >= 3) {  // 4e: keep dist_g - dist_f <= 0
        const int g = partner_a[f];
        poly = clip_more(poly, n, buf, tmp, P.nb[g] - A.n[f], P.db[g] - A.d[f]);
      }
      if (n < 3) continue;
      if (!shown) {
        const unsigned dropped = cut_a[f] & ~keep_b;
        shown = !dropped;
        for (int k = 0; k < n && !shown; ++k) {
          bool in = true;
          for (unsigned mg = dropped; mg && in;) {
            const int g = pop_lowest(mg);
            in = plane_dist(P.nb[g], P.db[g], poly[k]) <= 0.0;
          }
          shown = in;
        }
      }
      ++npoly_a;
      const Vec3 nf = A.n[f];
      const PolyMoments pm = polygon_moments<kFull>(poly, n, nf);
      volume_acc_add<kFull>(acc, pm, nf);
      if (kFull && !((copl_a >> f) & 1u)) {
        sa += nf * pm.area;
        ma_sum += cross(polygon_first_moment(pm), nf);
        scal += pm.area;
      }
    }
    if (shown || !npoly_a) break;  // nothing clipped: the full masks would clip nothing either
    volume_acc_init(acc);  // not shown: again with the full masks
    sa = {0.0, 0.0, 0.0};
    ma_sum = {0.0, 0.0, 0.0};
    scal = 0.0;
    npoly_a = 0;
  }
  // No part of dA inside B: I has no boundary on dA, so I is empty or I = B. Unless B lies inside
  // every plane of A (no vertex strictly outside a candidate plane; the other planes have B's sphere
  // inside), V = 0 and B's faces need not be clipped (the common exit of neighbours that only an
  // edge x edge axis separates).
  if (!npoly_a) {
    unsigned any_out = 0u;
    for (int j = 0; j < B.nv; ++j) any_out |= P.out_b[j];
    if (any_out) return;
    const unsigned rest = cand_a & ~live_a;  // the candidate planes of A not tested yet (4b')
    if (rest) {
      unsigned out2[kMaxVerts];
      int nr2 = 0;
      const int fsep2 = classify(P.wb, B.nv, rest, A.n, A.d, tau, out2, -1, nullptr, nullptr, nr2);
      if (fsep2 >= 0) return note_sep(sep, -(fsep2 + 1));
      for (int j = 0; j < B.nv; ++j) any_out |= out2[j];
      if (any_out) return;
    }
  }
  for (unsigned m = alive_b; m;) {
    const int g = pop_lowest(m);
    int n;
    const Vec3* poly = clip_face(B, g, P.wb, cut_b[g], first_a, A.n, A.d, dist_first_a, buf, tmp, n);
    if (((par_b >> g) & 1u) && n >= 3) {  // 4e: the complement, dist_f - dist_g <= 0
      const int f = partner_b[g];
      poly = clip_more(poly, n, buf, tmp, A.n[f] - P.nb[g], A.d[f] - P.db[g]);
    }
    if (n < 3) continue;
    const Vec3 ng = P.nb[g];
    const PolyMoments pm = polygon_moments<kFull>(poly, n, ng);
    volume_acc_add<kFull>(acc, pm, ng);
    if (kFull) sb += ng * pm.area;
  }

  contact_from_boundary<kFull>(acc, rs, sa, sb, ma_sum, scal, out);
}

}  // namespace detail

// Every vector in A's body frame (centroid relative to A's body origin).
PCORE_FN Contact overlap_convex_rel(const Convex& A, const Convex& B, const Quat& q_rel, const Vec3& x_rel) {
  Contact c;
  detail::overlap_core<true>(A, B, quat_to_matrix(q_rel), x_rel, c);
  return c;
}

namespace detail {
// to_frame_of_a with A's rotation matrix kept (same bits: rotate_inv is mat_mul_t of that matrix).
PCORE_FN void frame_of_a_m(const Pose& pa, const Pose& pb, Mat3& ra, Mat3& r, Vec3& x) {
  ra = quat_to_matrix(pa.q);
  x = mat_mul_t(ra, pb.x - pa.x);
  r = quat_to_matrix(conj(pa.q) * pb.q);
}
}  // namespace detail

// overlap_convex through one path of the kernel (detail::OverlapPath): kPathEdgeFirst is overlap_convex;
// kPathClipOnly the clipper alone (same results: A/B of the two kernels, bench/narrow_phase_kk);
// kPathEdgeOnly the edge kernel without the clipper compiled in, overlap = -1 for a deferred pair.
template <int kPath>
PCORE_FN Contact overlap_convex_path(const Convex& A, const Pose& pa, const Convex& B, const Pose& pb) {
  Mat3 ra, r;
  Vec3 x;
  detail::frame_of_a_m(pa, pb, ra, r, x);
  Contact c;
  detail::overlap_core<true, kPath>(A, B, r, x, c);
  if (c.overlap <= 0) return c;
  return contact_rotate(c, ra);
}

PCORE_FN Contact overlap_convex(const Convex& A, const Pose& pa, const Convex& B, const Pose& pb) {
  return overlap_convex_path<detail::kPathEdgeFirst>(A, pa, B, pb);
}

// overlap_convex without the clipper compiled in (GPU: fewer registers and less stack for the common
// path): the result of overlap_convex, or overlap = -1 when the pair is not in general position for the
// edge kernel (a coplanarity candidate, a near-parallel live pair, an inconsistent crossing); such a
// pair must go through overlap_convex (a second pass over the deferred pairs).
PCORE_FN Contact overlap_convex_edge_only(const Convex& A, const Pose& pa, const Convex& B, const Pose& pb) {
  return overlap_convex_path<detail::kPathEdgeOnly>(A, pa, B, pb);
}

PCORE_FN double overlap_volume_convex(const Convex& A, const Pose& pa, const Convex& B, const Pose& pb) {
  Quat q;
  Vec3 x;
  to_frame_of_a(pa, pb, q, x);
  Contact c;
  detail::overlap_core<false>(A, B, quat_to_matrix(q), x, c);
  return c.volume;
}

// Temporal coherence for persistent neighbour pairs (kept in the pair's contact history): what
// separated the pair last time is tried first; a hit costs one support test. plane: 0 none, g + 1
// plane g of B, -(f + 1) plane f of A (set by the kernel whenever one plane separates); axis (A's body
// frame, not normalised; zero = none): an edge x edge axis separating by more than rounding, searched
// only when the kernel finds V = 0 and no separating plane. Results are those of overlap_convex.
// Zero-initialise a new cache; compound shapes need one per piece pair.
struct SeparationCache {
  int plane;
  Vec3 axis;
};

// A cache kept as kSeparationCacheDoubles doubles (a LAMMPS contact-history slot).
constexpr int kSeparationCacheDoubles = 4;
PCORE_FN SeparationCache separation_cache_load(const double* h) {
  return SeparationCache{int(h[0]), Vec3{h[1], h[2], h[3]}};
}
PCORE_FN void separation_cache_store(const SeparationCache& c, double* h) {
  h[0] = double(c.plane);
  h[1] = c.axis.x;
  h[2] = c.axis.y;
  h[3] = c.axis.z;
}

namespace detail {

// max over A of axis.v + margin < min over B (posed by r, t) of axis.w: an axis separating the bodies
// by more than rounding (margin 64u (r_A + r_B) |axis|_1), so that the kernel too gives V = 0.
PCORE_FN bool axis_separates(const Convex& A, const Convex& B, const Mat3& r, const Vec3& t, const Vec3& axis) {
  // (comparisons, not std::fmax/fmin: gcc calls libm for those, ~10 Ir per vertex; no NaN here)
  double amax = dot(axis, A.v[0]);
  for (int i = 1; i < A.nv; ++i) {
    const double s = dot(axis, A.v[i]);
    amax = s > amax ? s : amax;
  }
  const Vec3 ab = mat_mul_t(r, axis);
  double bmin = dot(ab, B.v[0]);
  for (int j = 1; j < B.nv; ++j) {
    const double s = dot(ab, B.v[j]);
    bmin = s < bmin ? s : bmin;
  }
  const double margin =
      64.0 * kUnit * (A.radius + B.radius) * (std::fabs(axis.x) + std::fabs(axis.y) + std::fabs(axis.z));
  return amax + margin < bmin + dot(axis, t);
}

// Searches the edge x edge axes (each edge once: the edge tables, convex_build_edges) for a strictly
// separating one, oriented from A to B; returns the zero vector when none separates (or a body has no
// edge table: the cache then keeps no axis). Cost ~ E_A E_B (N_A + N_B): only on a cache miss.
PCORE_FN Vec3 find_edge_axis(const Convex& A, const Convex& B, const Mat3& r, const Vec3& t) {
  for (int e = 0; e < A.ne; ++e) {
    const Vec3 ea = A.v[A.edge[e][1]] - A.v[A.edge[e][0]];
    for (int h = 0; h < B.ne; ++h) {
      Vec3 ax = cross(ea, mat_mul(r, B.v[B.edge[h][1]] - B.v[B.edge[h][0]]));
      if (dot(ax, t) < 0.0) ax = -ax;
      if (axis_separates(A, B, r, t, ax)) return ax;
    }
  }
  return {0.0, 0.0, 0.0};
}

}  // namespace detail

namespace detail {
// What separated the pair last time (plane or edge x edge axis of the cache), tested again.
PCORE_FN bool cache_separates(const Convex& A, const Convex& B, const Mat3& r, const Vec3& x,
                              const SeparationCache& cache) {
  const int code = cache.plane;
  if ((code > 0 && code <= B.nf) || (code < 0 && -code <= A.nf)) return plane_separates<true>(A, B, r, x, code);
  if (code == 0 && norm2(cache.axis) > 0.0) return axis_separates(A, B, r, x, cache.axis);
  return false;
}

// The kernel with the cache, in A's frame (r, x): what separated the pair last time first, then the
// full kernel, which records its separating plane; when it finds V = 0 without one, an edge x edge axis
// is searched and kept (not when the bounding spheres are apart: the kernel's first test rejects such
// a pair anyway, and a compound's piece pairs are often so). out is in A's frame (as overlap_core's).
// kPath: overlap_core's (kPathEdgeOnly: out.overlap = -1 for a pair left to the default path).
// kWarm: warm (the pair's WarmCache, with q_rel: r's quaternion) is tried before the full kernel and
// rebuilt by it (overlap_warm.h); the results are the same bits either way.
template <int kPath = kPathEdgeFirst, bool kWarm = false>
PCORE_FN void overlap_core_cached(const Convex& A, const Convex& B, const Mat3& r, const Vec3& x, Contact& out,
                                  SeparationCache& cache, WarmCache* warm = nullptr, const Quat* q_rel = nullptr) {
  if (kWarm) warm->hit = 0;
  if (cache_separates(A, B, r, x, cache)) {
    out = contact_zero();
    return;
  }
  // kWarm: a touching pair whose classification cannot have changed skips it (the same bits)
  const bool hit = kWarm && overlap_core_warm<true>(A, B, *q_rel, r, x, out, *warm, &cache.plane);
  if (kWarm) warm->hit = hit;
  if (!hit) overlap_core<true, kPath, kWarm>(A, B, r, x, out, &cache.plane, warm, q_rel);
  cache.axis = {0.0, 0.0, 0.0};
  const double rs = A.radius + B.radius;
  if (!out.overlap && cache.plane == 0 && dot(x, x) <= rs * rs) cache.axis = find_edge_axis(A, B, r, x);
}

// The cheap part of overlap_core_cached alone: true when the cache or the kernel's steps 1-3
// (prefilter_separates) show V = 0, with the cache then as overlap_core_cached leaves it (so that
// overlap_core_cached need not run). False (cache untouched): overlap_core_cached must run.
PCORE_FN bool separated_core_cached(const Convex& A, const Convex& B, const Mat3& r, const Vec3& x,
                                    SeparationCache& cache) {
  if (cache_separates(A, B, r, x, cache)) return true;
  Prefilter pf;
  int code = 0;
  if (!prefilter_separates(A, B, r, x, pf, &code)) return false;
  cache.plane = code;
  cache.axis = {0.0, 0.0, 0.0};
  return true;
}
}  // namespace detail

PCORE_FN Contact overlap_convex_cached(const Convex& A, const Pose& pa, const Convex& B, const Pose& pb,
                                       SeparationCache& cache) {
  const Vec3 dx = pb.x - pa.x;
  const double rs = A.radius + B.radius;
  if (dot(dx, dx) > rs * rs) return contact_zero();
  Mat3 ra, r;
  Vec3 x;
  detail::frame_of_a_m(pa, pb, ra, r, x);
  Contact c;
  detail::overlap_core_cached(A, B, r, x, c, cache);
  if (!c.overlap) return c;
  return contact_rotate(c, ra);
}

PCORE_FN bool separated_convex(const Convex& A, const Pose& pa, const Convex& B, const Pose& pb) {
  Quat q;
  Vec3 x;
  to_frame_of_a(pa, pb, q, x);
  return detail::separated_rel(A, B, quat_to_matrix(q), x);
}

}  // namespace pcore
