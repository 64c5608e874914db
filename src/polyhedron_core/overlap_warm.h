// polyhedron_core/overlap_warm.h -- temporal coherence for touching convex pairs: the classification of
// a previous evaluation reused while the relative motion since then provably cannot have changed it.
// Included by overlap.h only (reads PairFrame, the prefilter and the edge kernel).
//
// Why: in a settled bed a contact keeps its topology for thousands of steps, but overlap_core
// re-derives it every step (prefilter, classification of every vertex against the other body's
// candidate planes, face masks: ~55 % of a touching cube pair's instructions). The edge kernel
// (overlap_edges.h) needs only the outside bits of the vertices on edges that meet the other body,
// and the face masks.
//
// Exactness. A cache is written only when overlap_core took the edge kernel in general position and
// found V > 0. It keeps the relative pose (q0, t0), the masks, the vertices on edges with a piece
// (inv_a, inv_b) and a margin m: the smallest |signed distance| of a classified vertex-plane pair
// minus 3 tau (tau = 64u (r_A + r_B); the rounding of a computed distance then and now, and of the two
// rotation matrices, is below ~100u (r_A + r_B), so every |d| stays above tau), and the near-parallel reserve of step 4e as a length. A distance (r n_g).(v - t) - d_g of A's
// vertex against B's plane g, or n_f.(r v + t) - d_f of B's vertex against A's plane f, moves by at
// most |r - r0| (r_A + r_B + |t|) + |r0| |t - t0| when the pose goes from (r0, t0) to (r, t), and
// |r(q) - r(q0)|_2 <= |q - q0| |q + q0| (quat_to_matrix(q) is v -> q v q*, so r(q) - r(q0) is
// v -> (a v b* + b v a*) / 2 with a = q - q0, b = q + q0, and |a v b*| = |a| |v| |b|; |r0| = |q0|^2). While that bound is below m, every classification bit, every near
// bit (all |d| stay > tau) and the 4e decision are the same as a fresh classification would give.
// The prefilter's decisions are in the margin too (bounding spheres rs - |t|; every plane against the
// other's sphere, |s -+ r|; for every plane of A the depth of B's deepest vertex, since any of them
// may be the support plane tested), as the centre of one body in the other's frame moves by no more
// than the bound: so it is skipped, with the cached candidate masks. The warm path then
// recomputes the outside bits of the inv vertices only (the others: all bits set; an edge with such
// an end had no piece, as the cold path skipped it: an end inside every plane would put its
// neighbours in inv), and runs overlap_edges on the same inputs with distance rows recomputed by
// plane_dist (classify's expression: the same bits). So the result is bit-identical to overlap_core's:
// the cache changes the cost, never the answer. Anything unexpected (the edge kernel giving up, V = 0)
// falls back to the full kernel, which rebuilds the cache.
#pragma once

namespace pcore {

// A touching pair's classification (zero-initialise: margin 0 = none). Shapes must not change under a
// cache (the styles clear them when a run starts).
struct WarmCache {
  Quat q;          // relative rotation (conj(q_A) q_B, as computed) of the evaluation
  Vec3 t;          // B's centroid in A's frame
  double margin;   // > 0: valid while the motion bound stays below it
  unsigned cand_a, cand_b, live_a, alive_a, alive_b, inv_a, inv_b;
  int hit;         // set by overlap_core_cached: 1 when this evaluation came from the cache (not stored)
};

// A WarmCache as kWarmCacheDoubles doubles (a LAMMPS contact-history slot; masks as exact integers).
constexpr int kWarmCacheDoubles = 15;
PCORE_FN WarmCache warm_cache_load(const double* h) {
  WarmCache w;
  w.hit = 0;
  w.q = Quat{h[0], h[1], h[2], h[3]};
  w.t = Vec3{h[4], h[5], h[6]};
  w.margin = h[7];
  unsigned* m[7] = {&w.cand_a, &w.cand_b, &w.live_a, &w.alive_a, &w.alive_b, &w.inv_a, &w.inv_b};
  for (int k = 0; k < 7; ++k) *m[k] = (h[8 + k] >= 0.0 && h[8 + k] < 4294967296.0) ? unsigned(h[8 + k]) : 0u;
  if (!(w.margin > 0.0)) w.margin = 0.0;  // also NaN
  return w;
}
PCORE_FN void warm_cache_store(const WarmCache& w, double* h) {
  h[0] = w.q.w;
  h[1] = w.q.x;
  h[2] = w.q.y;
  h[3] = w.q.z;
  h[4] = w.t.x;
  h[5] = w.t.y;
  h[6] = w.t.z;
  h[7] = w.margin;
  const unsigned m[7] = {w.cand_a, w.cand_b, w.live_a, w.alive_a, w.alive_b, w.inv_a, w.inv_b};
  for (int k = 0; k < 7; ++k) h[8 + k] = double(m[k]);
}

namespace detail {

// Upper bound on how far any classified distance can have moved since the cache's pose (see above).
PCORE_FN double warm_motion_bound(const Convex& A, const Convex& B, const Quat& q, const Vec3& t, const WarmCache& w) {
  const Quat qd{q.w - w.q.w, q.x - w.q.x, q.y - w.q.y, q.z - w.q.z}, qs{q.w + w.q.w, q.x + w.q.x, q.y + w.q.y, q.z + w.q.z};
  const double dr = std::sqrt(quat_norm2(qd) * quat_norm2(qs));
  const double n0 = quat_norm2(w.q);  // |r0| = |q0|^2
  // (1 + 1e-9): the bound's own rounding
  return (dr * (A.radius + B.radius + norm(t)) + (n0 > 1.0 ? n0 : 1.0) * norm(t - w.t)) * (1.0 + 1e-9);
}

// The smallest |signed distance| of the points p[0..np) from the planes of mask: classify's rows when
// kept (tab, row g at g * stride), else recomputed with plane_dist (the same bits).
PCORE_FN double min_abs_dist(unsigned mask, const Vec3* pn, const double* pd, const Vec3* p, int np,
                             const double* tab, int stride) {
  double dmin = INFINITY;
  while (mask) {
    const int g = pop_lowest(mask);
    for (int i = 0; i < np; ++i) {
      const double a = std::fabs((kDistRows && stride) ? tab[g * stride + i] : plane_dist(pn[g], pd[g], p[i]));
      dmin = a < dmin ? a : dmin;
    }
  }
  return dmin;
}

// The vertices of X on an edge that is not entirely outside one plane (outside bits out): the edges
// the edge kernel clips.
PCORE_FN unsigned edge_vertices(const Convex& X, const unsigned* out) {
  unsigned v = 0u;
  for (int e = 0; e < X.ne; ++e) {
    const int i0 = X.edge[e][0], i1 = X.edge[e][1];
    if (!(out[i0] & out[i1])) v |= (1u << i0) | (1u << i1);
  }
  return v;
}

// Builds w after overlap_core found V > 0 through the edge kernel in general position (tables in P;
// stride 0: distances recomputed with plane_dist, the same bits).
PCORE_FN void warm_cache_build(const Convex& A, const Convex& B, const Quat& q, const Mat3& r, const Vec3& t,
                               const PairFrame& P,
                               unsigned cand_a, unsigned cand_b, unsigned live_a, unsigned alive_a, unsigned alive_b,
                               double tau, WarmCache& w) {
  w.margin = 0.0;
  double dmin = min_abs_dist(cand_b, P.nb, P.db, A.v, A.nv, P.dtab_a, P.stride_a);
  const double db = min_abs_dist(live_a, A.n, A.d, P.wb, B.nv, P.dtab_b, P.stride_b);
  dmin = db < dmin ? db : dmin;
  // the prefilter (steps 1-3): spheres; planes against spheres (B's planes against A's origin tb in
  // B's frame, A's against t); the support-plane test of every plane of A (any of them may be the
  // most separating one after a motion): B's deepest vertex must stay strictly inside
  const double ra = A.radius, rb = B.radius;
  double pmin = ra + rb - norm(t);
  const Vec3 tb = -mat_mul_t(r, t);
  for (int g = 0; g < B.nf; ++g) {  // distance of s from the thresholds -r_A and r_A: ||s| - r_A|
    const double e = std::fabs(std::fabs(plane_dist(B.n[g], B.d[g], tb)) - ra);
    pmin = e < pmin ? e : pmin;
  }
  for (int f = 0; f < A.nf; ++f) {
    const double e = std::fabs(std::fabs(plane_dist(A.n[f], A.d[f], t)) - rb);
    pmin = e < pmin ? e : pmin;
    double deep = INFINITY;  // (P.wb: all of B's vertices, moved by overlap_core)
    for (int j = 0; j < B.nv; ++j) {
      const double d = plane_dist(A.n[f], A.d[f], P.wb[j]);
      deep = d < deep ? d : deep;
    }
    pmin = -deep < pmin ? -deep : pmin;
  }
  dmin = pmin < dmin ? pmin : dmin;
  double cmax = -1.0;  // 4e: the best aligned live pair
  for (unsigned ma = alive_a; ma;) {
    const int f = pop_lowest(ma);
    for (unsigned mb = alive_b; mb;) {
      const double c = dot(A.n[f], P.nb[pop_lowest(mb)]);
      cmax = c > cmax ? c : cmax;
    }
  }
  // 4e compares c with kNearParallelDot; c moves by at most |r - r0| (unit normals), and the bound
  // is |r - r0| (r_A + r_B + ...): the angle reserve times r_A + r_B as a length (64u: the rounding of c
  // and of the matrices)
  const double mpar = (kNearParallelDot - cmax - 64.0 * kUnit) * (A.radius + B.radius);
  const double m = (dmin - 3.0 * tau) < mpar ? dmin - 3.0 * tau : mpar;
  if (!(m > 0.0)) return;
  const unsigned inv_a = edge_vertices(A, P.out_a), inv_b = edge_vertices(B, P.out_b);
  w.q = q;
  w.t = t;
  w.cand_a = cand_a;
  w.cand_b = cand_b;
  w.live_a = live_a;
  w.alive_a = alive_a;
  w.alive_b = alive_b;
  w.inv_a = inv_a;
  w.inv_b = inv_b;
  w.margin = m;
}

// The warm path: true when out (and *sep) are what overlap_core gives for (r, t), from the cache;
// false: overlap_core must run (out undefined).
template <bool kFull>
PCORE_FN bool overlap_core_warm(const Convex& A, const Convex& B, const Quat& q, const Mat3& r, const Vec3& t,
                                Contact& out, const WarmCache& w, int* sep) {
  if (!(w.margin > 0.0) || !A.ne || !B.ne) return false;
  if (!(warm_motion_bound(A, B, q, t, w) < w.margin)) return false;
  out = contact_zero();
  note_sep(sep, 0);  // the prefilter's answer for a pair it does not separate
  PairFrame P;
  P.stride_a = P.stride_b = 0;
  for (unsigned m = w.cand_b; m;) {  // classify's row(): the same plane bits
    const int g = pop_lowest(m);
    plane_to_a(B, g, r, t, P.nb[g], P.db[g]);
  }
  // the inv vertices' bits as classify gives them, the others all set (their edges have no piece);
  // written out, not through a helper: gcc's code for a shared helper cost ~40 Ir more per pair
  for (int i = 0; i < A.nv; ++i) P.out_a[i] = ~0u;
  for (int j = 0; j < B.nv; ++j) P.out_b[j] = ~0u;
  for (unsigned mi = w.inv_a; mi;) {
    const int i = pop_lowest(mi);
    unsigned o = 0u;
    for (unsigned m = w.cand_b; m;) {
      const int g = pop_lowest(m);
      o |= plane_dist(P.nb[g], P.db[g], A.v[i]) > 0.0 ? 1u << g : 0u;
    }
    P.out_a[i] = o;
  }
  for (unsigned mj = w.inv_b; mj;) {
    const int j = pop_lowest(mj);
    P.wb[j] = body_to_a_m(B.v[j], r, t);
    unsigned o = 0u;
    for (unsigned m = w.live_a; m;) {
      const int f = pop_lowest(m);
      o |= plane_dist(A.n[f], A.d[f], P.wb[j]) > 0.0 ? 1u << f : 0u;
    }
    P.out_b[j] = o;
  }
  // the edges with both ends in inv (the others have an end outside every plane: no piece), in index order
  unsigned long long dead_a = 0ull, dead_b = 0ull;
  for (unsigned m = ~w.inv_a & (A.nv >= 32 ? ~0u : (1u << A.nv) - 1u); m;) dead_a |= A.vedge[pop_lowest(m)];
  for (unsigned m = ~w.inv_b & (B.nv >= 32 ? ~0u : (1u << B.nv) - 1u); m;) dead_b |= B.vedge[pop_lowest(m)];
  CoreScratch scratch;
  scratch.edge.edges_a = all_edges(A) & ~dead_a;
  scratch.edge.edges_b = all_edges(B) & ~dead_b;
  if (!overlap_edges<kFull, true>(A, B, P, w.cand_a, w.live_a, w.alive_a, w.alive_b, A.radius + B.radius, out, scratch.edge))
    return false;
  return out.overlap == 1;
}

}  // namespace detail
}  // namespace pcore
