#include "pair_polyhedron_volume_kokkos.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "comm.h"
#include "compute.h"
#include "error.h"
#include "fix_neigh_history_polyhedron_kokkos.h"
#include "force.h"
#include "kokkos.h"
#include "memory_kokkos.h"
#include "modify.h"
#include "neigh_list_kokkos.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include "polyhedron_contact_list.h"
#include "polyhedron_core/rigid.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <type_traits>
#include <utility>

using namespace LAMMPS_NS;

namespace {
constexpr int H = pcore::kLawHistory;

// the split's geometry kernel (Tag: with or without warm caches) under its register cap (nvcc takes
// ~255 without one): split_on 1 = at most 128 (LaunchBounds<128, 4>), 3 = 170 (<128, 3>), 2 = none
template <class Tag, class Kernel> void launch_geometry(const Kernel &k, const int n, const int split_on)
{
  typedef typename Kernel::device_type D;
  if (split_on == 2) Kokkos::parallel_for(Kokkos::RangePolicy<D, Tag>(0, n), k);
  else if (split_on == 3) Kokkos::parallel_for(Kokkos::RangePolicy<D, Tag, Kokkos::LaunchBounds<128, 3>>(0, n), k);
  else Kokkos::parallel_for(Kokkos::RangePolicy<D, Tag, Kokkos::LaunchBounds<128, 4>>(0, n), k);
}
}    // namespace

/* ----------------------------------------------------------------------
   kernel 1 (parallel_scan over ilist): the bounding-sphere test of the CPU style, before anything
   else; rejected neighbours get touch = 0 and a zero history (as the CPU style), candidates are
   compacted into cand[] in (ilist, neighbour) order. Writes only in the final pass and only below
   the capacity of cand (the caller reruns with a larger buffer when the total does not fit).
------------------------------------------------------------------------- */

template <class DeviceType>
KOKKOS_INLINE_FUNCTION void PairPolyhedronVolumeKernel<DeviceType>::candidates(const int ii, int &offset,
                                                                             const bool final) const
{
  const int i = ilist[ii];
  const int jnum = numneigh[i];
  const double xi = x(i, 0), yi = x(i, 1), zi = x(i, 2), ri = radius[i];
  for (int jj = 0; jj < jnum; jj++) {
    const int j = neighbors(i, jj) & NEIGHMASK;
    const double dx = xi - x(j, 0), dy = yi - x(j, 1), dz = zi - x(j, 2);
    const double rsq = dx * dx + dy * dy + dz * dz;
    const double radsum = ri + radius[j];
    if (rsq >= radsum * radsum) {
      if (final) {
        touch(i, jj) = 0;
        if (update_history) zero_history(i, jj);
        else if (warm_slots)    // the CPU style's rule: an outdated warm cache must not survive a setup
          store_warm(i, jj, pcore::WarmCache{});
      }
      continue;
    }
    if (final && offset < (int) cand.extent(0)) {
      cand(offset, 0) = i;
      cand(offset, 1) = jj;
    }
    offset++;
  }
}

/* ----------------------------------------------------------------------
   kernel 2 (parallel_for over the candidates): the screen. A pair shown apart ends as the pair
   kernel would end it (touch = 0, the law's history zeroed, the caches as the core leaves them); the
   others are marked, and a scan (compact) gathers them into clip[] in candidate order.
------------------------------------------------------------------------- */

template <class DeviceType>
template <int MAXPC>
KOKKOS_FORCEINLINE_FUNCTION int PairPolyhedronVolumeKernel<DeviceType>::screen(const int c) const
{
  if (P * P > MAXPC) return 1;
  const PairSlot ps = slot_of(c);
  pcore::SeparationCache sc[MAXPC];
  load_caches(ps, sc);
  if (!pcore::pieces_separated_cached<MAXPC>(shape_of(ps.a), pose_of(ps.a), shape_of(ps.b), pose_of(ps.b), sc, P))
    return 1;
  touch(ps.i, ps.jj) = 0;
  if (update_history) {
    store_caches(ps, sc);
    for (int k = 0; k < P * P * H; k++) hist(ps.i, ps.base + k) = 0.0;
  } else if (warm_slots)    // setup: no warm cache of an earlier run survives (shapes may have changed)
    store_warm(ps.i, ps.jj, pcore::WarmCache{});
  return 0;
}

/* ----------------------------------------------------------------------
   kernel 3 (one thread per candidate pair): what the CPU style's inner loop does for one neighbour,
   history in body-A orientation (see the header), f/torque by atomic adds. pair() = the geometry
   (overlap_pieces_cached) then apply() (the law and everything after it); the split kernels of the
   convex path run the two halves as separate launches: geometry_pass() and law_pass().
------------------------------------------------------------------------- */

template <class DeviceType>
template <int MAXPC, bool kWarm, int kPath>
KOKKOS_FORCEINLINE_FUNCTION void PairPolyhedronVolumeKernel<DeviceType>::pair(const int c, EV_FLOAT &ev) const
{
  static_assert(!kWarm || MAXPC == 1, "warm caches are kept for convex shapes only");
  const PairSlot ps = slot_of(c);
  if (record) rec(rec_base + c, 2) = 0.0;    // V = 0 marks "no contact" for the host copy
  const pcore::Pose pa = pose_of(ps.a), pb = pose_of(ps.b);
  pcore::PieceContact pc[MAXPC];
  pcore::SeparationCache sc[MAXPC];
  load_caches(ps, sc);
  int npc, hit = 0;
  if (kWarm) {
    pcore::WarmCache wc = load_warm(ps);
    npc = pcore::overlap_pieces_cached<kPath, true>(shape_of(ps.a), pa, shape_of(ps.b), pb, pc, MAXPC, sc, P, &wc);
    store_warm(ps.i, ps.jj, wc);    // also in setup, as the CPU style (a cache never changes a result)
    hit = wc.hit;
  } else
    npc = pcore::overlap_pieces_cached<kPath>(shape_of(ps.a), pa, shape_of(ps.b), pb, pc, MAXPC, sc, P);
  if (update_history) store_caches(ps, sc);
  if (count_stats) stat(rec_base + c) = counted_once(ps) ? (npc > 0 ? 1 : 0) | (hit ? 2 : 0) : 0;
  apply(c, ps, pa, pb, pc, npc, ev);
}

/* ----------------------------------------------------------------------
   split kernel 3a (convex shapes): the geometry alone, with the core's edge kernel alone (no clipper
   compiled into this kernel: fewer registers and less local memory than the fused kernel's 255 and
   ~9.6 KB). The contact goes to geom(c); a pair not in general position is marked in defer(c) with
   nothing written (the fused kernel runs on it afterwards, from the same history).
------------------------------------------------------------------------- */

template <class DeviceType>
template <bool kWarm>
KOKKOS_FORCEINLINE_FUNCTION void PairPolyhedronVolumeKernel<DeviceType>::geometry_pass(const int c) const
{
  const PairSlot ps = slot_of(c);
  pcore::PieceContact pc[1];
  pcore::SeparationCache sc[1];
  load_caches(ps, sc);
  int npc, hit = 0;
  if (kWarm) {
    pcore::WarmCache wc = load_warm(ps);
    npc = pcore::overlap_pieces_cached<pcore::detail::kPathEdgeOnly, true>(shape_of(ps.a), pose_of(ps.a), shape_of(ps.b),
                                                                          pose_of(ps.b), pc, 1, sc, P, &wc);
    if (npc >= 0) store_warm(ps.i, ps.jj, wc);    // a deferred pair: the full kernel decides, from the same history
    hit = wc.hit;
  } else
    npc = pcore::overlap_pieces_cached<pcore::detail::kPathEdgeOnly>(shape_of(ps.a), pose_of(ps.a), shape_of(ps.b),
                                                                    pose_of(ps.b), pc, 1, sc, P);
  defer(c) = npc < 0;
  // a deferred pair: counted in its full pass
  if (count_stats) stat(c) = (npc > 0 && counted_once(ps)) ? (1 | (hit ? 2 : 0)) : 0;
  if (npc < 0) return;
  if (update_history) store_caches(ps, sc);
  if (npc == 0) {
    geom(c, 0) = 0.0;    // V = 0: no contact (law_pass reads nothing else)
    return;
  }
  double g[pcore::kContactDoubles];
  pcore::contact_store(pc[0].c, g);
  for (int k = 0; k < pcore::kContactDoubles; k++) geom(c, k) = g[k];
}

// split kernel 3b: apply() on the contact of geometry_pass() (deferred pairs: only their "no contact" row)
template <class DeviceType>
KOKKOS_FORCEINLINE_FUNCTION void PairPolyhedronVolumeKernel<DeviceType>::law_pass(const int c, EV_FLOAT &ev) const
{
  if (record) rec(rec_base + c, 2) = 0.0;
  if (defer(c)) return;
  const PairSlot ps = slot_of(c);
  pcore::PieceContact pc[1];
  const int npc = geom(c, 0) > 0.0 ? 1 : 0;
  if (npc) {
    double g[pcore::kContactDoubles];
    for (int k = 0; k < pcore::kContactDoubles; k++) g[k] = geom(c, k);
    pc[0].k = pc[0].l = 0;
    pc[0].c = pcore::contact_load(g);
  }
  apply(c, ps, pose_of(ps.a), pose_of(ps.b), pc, npc, ev);
}

/* ----------------------------------------------------------------------
   the law and everything after the geometry, for pair c (slot ps) with npc piece contacts pc
------------------------------------------------------------------------- */

template <class DeviceType>
KOKKOS_FORCEINLINE_FUNCTION void PairPolyhedronVolumeKernel<DeviceType>::apply(const int c, const PairSlot &ps,
                                                                        const pcore::Pose &pa, const pcore::Pose &pb,
                                                                        const pcore::PieceContact *pc, const int npc,
                                                                        EV_FLOAT &ev) const
{
  const int i = ps.i, jj = ps.jj, j = ps.j, a = ps.a, b = ps.b, base = ps.base;
  const bool swap = ps.swap;
  const int row = rec_base + c;
  if (npc == 0) {
    touch(i, jj) = 0;
    if (update_history)    // the law's history only: the caches stay
      for (int k = 0; k < P * P * H; k++) hist(i, base + k) = 0.0;
    return;
  }
  touch(i, jj) = 1;

  // the motion of A and B (PairPolyhedronVolume::make_bodies, from device arrays)
  pcore::LawBodies bodies;
  bodies.d = pb.x - pa.x;
  bodies.va = pcore::Vec3{v(a, 0), v(a, 1), v(a, 2)};
  bodies.vb = pcore::Vec3{v(b, 0), v(b, 1), v(b, 2)};
  {
    double q[4], L[3], in[3], w[3];
    for (int k = 0; k < 4; k++) q[k] = quat(a, k);
    for (int k = 0; k < 3; k++) L[k] = angmom(a, k), in[k] = inertia(type[a], k);
    pcore::rigid_omega_world(q, L, in, w);
    bodies.wa = pcore::Vec3{w[0], w[1], w[2]};
    for (int k = 0; k < 4; k++) q[k] = quat(b, k);
    for (int k = 0; k < 3; k++) L[k] = angmom(b, k), in[k] = inertia(type[b], k);
    pcore::rigid_omega_world(q, L, in, w);
    bodies.wb = pcore::Vec3{w[0], w[1], w[2]};
  }
  bodies.mstar = rmass[a] * rmass[b] / (rmass[a] + rmass[b]);
  bodies.aref = aref(type[a], type[b]);
  const pcore::LawParams &lp = law(type[i], type[j]);

  unsigned long long used = 0;    // P*P <= 64 slots
  pcore::PairSum sum = pcore::pair_sum_zero();
  double hl[H];
  for (int m = 0; m < npc; m++) {
    const pcore::Contact &ct = pc[m].c;
    const int slot = pc[m].k * P + pc[m].l;    // body-A orientation: no sign, no transposition
    used |= 1ull << slot;
    for (int k = 0; k < H; k++) hl[k] = hist(i, base + H * slot + k);
    const pcore::LawResult r = pcore::contact_law(ct, bodies, lp, dt_law, hl);
    if (update_history)
      for (int k = 0; k < H; k++) hist(i, base + H * slot + k) = hl[k];
    pcore::pair_sum_add(sum, ct, r);
  }
  if (update_history)
    for (int s = 0; s < P * P; s++)
      if (!(used >> s & 1ull))
        for (int k = 0; k < H; k++) hist(i, base + H * s + k) = 0.0;

  // list orientation (force on j from i)
  const pcore::Vec3 fj = swap ? sum.force_b * -1.0 : sum.force_b;
  const pcore::Vec3 ti = swap ? sum.torque_b : sum.torque_a, tj = swap ? sum.torque_a : sum.torque_b;
  const double evdwl = sum.energy;
  Kokkos::atomic_add(&f(i, 0), -fj.x);
  Kokkos::atomic_add(&f(i, 1), -fj.y);
  Kokkos::atomic_add(&f(i, 2), -fj.z);
  Kokkos::atomic_add(&torque(i, 0), ti.x);
  Kokkos::atomic_add(&torque(i, 1), ti.y);
  Kokkos::atomic_add(&torque(i, 2), ti.z);
  const bool jlocal = newton_pair || j < nlocal;
  if (jlocal) {
    Kokkos::atomic_add(&f(j, 0), fj.x);
    Kokkos::atomic_add(&f(j, 1), fj.y);
    Kokkos::atomic_add(&f(j, 2), fj.z);
    Kokkos::atomic_add(&torque(j, 0), tj.x);
    Kokkos::atomic_add(&torque(j, 1), tj.y);
    Kokkos::atomic_add(&torque(j, 2), tj.z);
  }

  // dissipation rate (PairPolyhedronVolume::tally_dissipation): carried in the reduction's ecoul slot,
  // which this style never uses for Coulomb energy
  ev.ecoul += polyhedron::pair_share(newton_pair, j, nlocal) * sum.power_loss;

  // Pair::ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0, F_i, del) with F_i = -fj, del = x_i - x_j
  if (eflag_global || vflag_global || eflag_atom || vflag_atom) {
    const double delx = x(i, 0) - x(j, 0), dely = x(i, 1) - x(j, 1), delz = x(i, 2) - x(j, 2);
    const double fx = -fj.x, fy = -fj.y, fz = -fj.z;
    const double vv[6] = {delx * fx, dely * fy, delz * fz, delx * fy, delx * fz, dely * fz};
    const double wi = (newton_pair || i < nlocal) ? 0.5 : 0.0, wj = jlocal ? 0.5 : 0.0;
    if (eflag_global) ev.evdwl += (wi + wj) * evdwl;
    if (vflag_global)
      for (int k = 0; k < 6; k++) ev.v[k] += (wi + wj) * vv[k];
    if (eflag_atom) {
      if (wi > 0.0) Kokkos::atomic_add(&eatom(i), 0.5 * evdwl);
      if (wj > 0.0) Kokkos::atomic_add(&eatom(j), 0.5 * evdwl);
    }
    if (vflag_atom)
      for (int k = 0; k < 6; k++) {
        if (wi > 0.0) Kokkos::atomic_add(&vatom(i, k), 0.5 * vv[k]);
        if (wj > 0.0) Kokkos::atomic_add(&vatom(j, k), 0.5 * vv[k]);
      }
  }

  // contact record (PairPolyhedronVolume::compute's ContactRecord, as doubles)
  if (record) {
    const pcore::Vec3 nab = pcore::pair_sum_normal(sum);
    const pcore::Vec3 nrm = swap ? nab * -1.0 : nab;
    const pcore::Vec3 dc = pcore::pair_sum_centroid(sum) + (pa.x - pcore::Vec3{x(i, 0), x(i, 1), x(i, 2)});
    rec(row, 0) = i;
    rec(row, 1) = j;
    rec(row, 2) = sum.volume;
    rec(row, 3) = sum.area;
    rec(row, 4) = sum.surface_area;
    rec(row, 5) = nrm.x;
    rec(row, 6) = nrm.y;
    rec(row, 7) = nrm.z;
    rec(row, 8) = dc.x;
    rec(row, 9) = dc.y;
    rec(row, 10) = dc.z;
    rec(row, 11) = fj.x;
    rec(row, 12) = fj.y;
    rec(row, 13) = fj.z;
  }
}

/* ---------------------------------------------------------------------- */

template <class DeviceType>
PairPolyhedronVolumeKokkos<DeviceType>::PairPolyhedronVolumeKokkos(LAMMPS *lmp) :
    PairPolyhedronVolume(lmp), avecKK(nullptr), fix_historyKK(nullptr), neighflag(0), params_dirty(1),
    want_records(0), rec_step(-1), rec_n(0), rec_newton(0), host_list_step(-1), host_list_build(-1)
{
  // experiment switch (docs/dev/kokkos.md): the convex kernel with __launch_bounds__(128, 4), i.e. at
  // most 128 registers and twice the resident warps of the 255-register default, at the price of spills
  const char *lb = getenv("POLYHEDRON_KK_LAUNCH_BOUNDS");
  launch_bounded = lb && lb[0] == '1';
  // A/B switch of the screening pass (bench/bed_gpu): results are the same either way
  const char *sw = getenv("POLYHEDRON_KK_SCREEN");
  screen_on = !(sw && sw[0] == '0');
  // A/B switch of the split pair kernel (edge pass, then the full kernel over the pairs it defers):
  // results are the same either way
  // (0, the default: the fused kernel; 1: geometry kernel capped at 128 registers; 2: no cap; 3: 170).
  // The default stays fused until the split is measured faster on a GPU (docs/dev/kokkos.md).
  const char *sp = getenv("POLYHEDRON_KK_SPLIT");
  split_on = (sp && sp[0] >= '0' && sp[0] <= '3') ? sp[0] - '0' : 0;
  // A/B switch of the narrow-phase path for touching convex pairs (session 15: a settled 1e5 cube bed
  // ran 3.3x slower on an H200 than with the code of session 7, whose kernel had no edge path yet):
  // POLYHEDRON_KK_PATH=clip runs the fused convex kernel with the clipper alone (TagConvexClip; it takes
  // precedence over the split, warm and launch-bounded kernels). Results are the same either way.
  const char *pth = getenv("POLYHEDRON_KK_PATH");
  clip_only = pth && std::strcmp(pth, "clip") == 0;
  // the warm-cache kernels (pair_style ... warm yes, every shape convex): on host backends by default;
  // on a GPU only with POLYHEDRON_KK_WARM=1 (measured ~12 % slower there on an H200: the cache's
  // history traffic and the hit/miss divergence cost more than the saved work, docs/dev/kokkos.md);
  // POLYHEDRON_KK_WARM=0: off everywhere.
  // Results are the same either way.
  const char *wm = getenv("POLYHEDRON_KK_WARM");
  warm_env = (wm && (wm[0] == '0' || wm[0] == '1')) ? wm[0] - '0' : -1;
  count_stats = 0;
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = X_MASK | V_MASK | F_MASK | TORQUE_MASK | ANGMOM_MASK | TYPE_MASK | TAG_MASK | RMASS_MASK |
      RADIUS_MASK | QUAT_MASK | ENERGY_MASK | VIRIAL_MASK;
  datamask_modify = F_MASK | TORQUE_MASK | ENERGY_MASK | VIRIAL_MASK;
}

template <class DeviceType> PairPolyhedronVolumeKokkos<DeviceType>::~PairPolyhedronVolumeKokkos()
{
  if (copymode) return;
  if (allocated) {
    memoryKK->destroy_kokkos(k_eatom, eatom);
    memoryKK->destroy_kokkos(k_vatom, vatom);
    eatom = nullptr;
    vatom = nullptr;
  }
}

template <class DeviceType> const char *PairPolyhedronVolumeKokkos<DeviceType>::history_fix_style() const
{
  return std::is_same<DeviceType, LMPHostType>::value && !std::is_same<DeviceType, LMPDeviceType>::value
      ? "NEIGH_HISTORY_PV/KK/HOST"
      : "NEIGH_HISTORY_PV/KK/DEVICE";
}

template <class DeviceType> void PairPolyhedronVolumeKokkos<DeviceType>::init_style()
{
  avecKK = dynamic_cast<AtomVecPolyhedronKokkos *>(atom->avec);
  if (!avecKK)
    error->all(FLERR, "pair_style polyhedron/volume/kk: atom style is '{}', not polyhedron/kk; use "
               "'atom_style polyhedron/kk' (or -sf kk)", atom->atom_style);

  PairPolyhedronVolume::init_style();    // checks, type tables, history fix (history_fix_style()), request

  fix_historyKK = dynamic_cast<FixNeighHistoryPolyhedronKokkos<DeviceType> *>(fix_history);
  if (!fix_historyKK)
    error->all(FLERR, "pair_style polyhedron/volume/kk: its history fix is not a Kokkos fix (was the "
               "pair style changed between runs? define it again with pair_style)");

  neighflag = lmp->kokkos->neighflag;
  NeighRequest *rq = neighbor->requests[neighbor->nrequest - 1];
  rq->kokkos_host = std::is_same<DeviceType, LMPHostType>::value && !std::is_same<DeviceType, LMPDeviceType>::value;
  rq->kokkos_device = std::is_same<DeviceType, LMPDeviceType>::value;
  if (neighflag == HALF || neighflag == HALFTHREAD) {
    rq->full = 0;
    rq->half = 1;
  } else
    error->all(FLERR, "pair_style polyhedron/volume/kk: needs a half neighbour list; use '-pk kokkos neigh half'");
  if (npiece_max * npiece_max > 64)
    error->all(FLERR, "pair_style polyhedron/volume/kk: {} x {} piece pairs exceed 64 history slots",
               npiece_max, npiece_max);

  // a consumer of the contact list: record the contacts on the device from the first step on
  for (int k = 0; k < modify->nfix; k++)
    if (strncmp(modify->fix[k]->style, "heat/polyhedron", 15) == 0) want_records = 1;
  for (int k = 0; k < modify->ncompute; k++)
    if (strncmp(modify->compute[k]->style, "polyhedron/", 11) == 0) want_records = 1;
  // compute pair reads pvector: count the touching pairs and warm hits then (compute() does it on the
  // steps with energy tallied)
  count_stats = 0;
  for (int k = 0; k < modify->ncompute; k++)
    if (strcmp(modify->compute[k]->style, "pair") == 0) count_stats = 1;
  params_dirty = 1;
  rec_step = -1;
}

// newton_pair on: fix NEIGH_HISTORY_PV/KK, like the stock fix neigh/history/kk it follows, has no
// reverse communication of the history of pairs with ghost atoms (the CPU fix has), so a contact whose
// pair moves to the other atom's list at a re-neighbouring loses its tangential spring. Without
// friction there is no history. On a GPU, newton on needs
// patches/lammps-29Sep2021-npair-kokkos-size-newton-gpu.patch (the size-neighbour GPU build dropped
// cross-bin pairs with j < i): with it, lammps.kokkos_pair_newton_on_kk agrees with the CPU style to
// 1e-10 on an H100 (session 5; without it 1e-2 and 82 vs 80 contacts after 1200 steps, session 4).
template <class DeviceType> void PairPolyhedronVolumeKokkos<DeviceType>::setup()
{
  PairPolyhedronVolume::setup();
  if (!force->newton_pair) return;
  for (int t = 1; t <= atom->ntypes; t++)
    for (int u = t; u <= atom->ntypes; u++)
      if (mu[t][u] > 0.0)
        error->all(FLERR, "pair_style polyhedron/volume/kk: newton_pair on loses the tangential history of "
                   "contacts with ghost atoms (its history fix, like LAMMPS 29Sep2021's fix neigh/history/kk, "
                   "does not reverse-communicate it); use newton off (-pk kokkos neigh half newton off), or mu 0 (types {} {} "
                   "have mu {})", t, u, mu[t][u]);
}

template <class DeviceType> double PairPolyhedronVolumeKokkos<DeviceType>::init_one(int i, int j)
{
  params_dirty = 1;
  return PairPolyhedronVolume::init_one(i, j);
}

// The per-type tables of the base class (law parameters, inertia, A_ref) on the device: the CPU
// style's own values, so that both styles use the same bits.
template <class DeviceType> void PairPolyhedronVolumeKokkos<DeviceType>::update_params()
{
  const int n = atom->ntypes + 1;
  d_law = Kokkos::View<pcore::LawParams **, DeviceType>("polyhedron/volume/kk:law", n, n);
  d_aref = Kokkos::View<double **, DeviceType>("polyhedron/volume/kk:aref", n, n);
  d_inertia = Kokkos::View<double *[3], DeviceType>("polyhedron/volume/kk:inertia", n);
  auto h_law = Kokkos::create_mirror_view(d_law);
  auto h_aref = Kokkos::create_mirror_view(d_aref);
  auto h_inertia = Kokkos::create_mirror_view(d_inertia);
  for (int t = 1; t < n; t++) {
    for (int k = 0; k < 3; k++) h_inertia(t, k) = inertia[3 * t + k];
    for (int u = 1; u < n; u++) {
      h_law(t, u) = law_params[t][u];
      h_aref(t, u) = aref_of(t, u);
    }
  }
  Kokkos::deep_copy(d_law, h_law);
  Kokkos::deep_copy(d_aref, h_aref);
  Kokkos::deep_copy(d_inertia, h_inertia);
  params_dirty = 0;
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> void PairPolyhedronVolumeKokkos<DeviceType>::compute(int eflag_in, int vflag_in)
{
  if (params_dirty) update_params();
  ev_init(eflag_in, vflag_in, 0);

  if (eflag_atom) {
    memoryKK->destroy_kokkos(k_eatom, eatom);
    memoryKK->create_kokkos(k_eatom, eatom, maxeatom, "pair:eatom");
  }
  if (vflag_atom) {
    memoryKK->destroy_kokkos(k_vatom, vatom);
    memoryKK->create_kokkos(k_vatom, vatom, maxvatom, "pair:vatom");
  }

  atomKK->sync(execution_space, datamask_read);
  if (eflag_in || vflag_in) atomKK->modified(execution_space, datamask_modify);
  else atomKK->modified(execution_space, F_MASK | TORQUE_MASK);

  PairPolyhedronVolumeKernel<DeviceType> k;
  k.x = atomKK->k_x.view<DeviceType>();
  k.v = atomKK->k_v.view<DeviceType>();
  k.angmom = atomKK->k_angmom.view<DeviceType>();
  k.quat = avecKK->k_quat.template view<DeviceType>();
  k.f = atomKK->k_f.view<DeviceType>();
  k.torque = atomKK->k_torque.view<DeviceType>();
  k.type = atomKK->k_type.view<DeviceType>();
  k.tag = atomKK->k_tag.view<DeviceType>();
  k.rmass = atomKK->k_rmass.view<DeviceType>();
  k.radius = atomKK->k_radius.view<DeviceType>();
  k.shape = avecKK->k_shape.template view<DeviceType>();
  k.type_shape = avecKK->k_type_shape.template view<DeviceType>();
  k.law = d_law;
  k.aref = d_aref;
  k.inertia = d_inertia;
  if (eflag_atom) k.eatom = k_eatom.view<DeviceType>();
  if (vflag_atom) k.vatom = k_vatom.view<DeviceType>();

  NeighListKokkos<DeviceType> *k_list = static_cast<NeighListKokkos<DeviceType> *>(list);
  k.neighbors = k_list->d_neighbors;
  k.ilist = k_list->d_ilist;
  k.numneigh = k_list->d_numneigh;
  fix_historyKK->k_firstflag.template sync<DeviceType>();
  fix_historyKK->k_firstvalue.template sync<DeviceType>();
  k.touch = fix_historyKK->k_firstflag.template view<DeviceType>();
  k.hist = fix_historyKK->k_firstvalue.template view<DeviceType>();

  k.P = npiece_max;
  k.dnum = dnum;
  k.nlocal = atom->nlocal;
  k.newton_pair = force->newton_pair;
  // setup (run start): no second increment of the springs (as the CPU style, dt = 0 there)
  k.update_history = update->setupflag ? 0 : 1;
  k.dt_law = k.update_history ? dt : 0.0;
  k.eflag_global = eflag_global;
  k.vflag_global = vflag_global;
  k.eflag_atom = eflag_atom;
  k.vflag_atom = vflag_atom;
  k.record = want_records;
  k.warm_slots = warm_slots;
  // compute pair reads pvector only on the steps it has energy tallied for (ComputePair::compute_vector
  // stops otherwise): count there only, so other steps pay no extra reduction
  k.count_stats = count_stats && eflag_global;
  const bool warm_kk =
      !clip_only && warm && warm_slots && (warm_env == 1 || (warm_env < 0 && execution_space == Host));

  // kernel 1: candidates (rerun once with a larger buffer when they do not fit)
  const int inum = list->inum;
  int ncand = 0;
  PairPolyhedronVolumeScan<DeviceType> scan;
  scan.k = k;
  scan.k.cand = d_cand;
  Kokkos::parallel_scan(Kokkos::RangePolicy<DeviceType>(0, inum), scan, ncand);
  if (ncand > (int) d_cand.extent(0)) {
    d_cand = Kokkos::View<int *[2], DeviceType>("polyhedron/volume/kk:cand", ncand + ncand / 4 + 16);
    scan.k.cand = d_cand;
    Kokkos::parallel_scan(Kokkos::RangePolicy<DeviceType>(0, inum), scan, ncand);
  }
  k.cand = d_cand;

  // kernel 2: the screen; kernel 3 then runs over what it passes on
  typedef PairPolyhedronVolumeKernel<DeviceType> K;
  if (screen_on && ncand > 0) {
    if ((int) d_clip.extent(0) < ncand) {
      d_clip = Kokkos::View<int *[2], DeviceType>("polyhedron/volume/kk:clip", d_cand.extent(0));
      d_keep = Kokkos::View<int *, DeviceType>("polyhedron/volume/kk:keep", d_cand.extent(0));
    }
    k.clip = d_clip;
    k.keep = d_keep;
    if (npiece_max == 1) {
      PairPolyhedronVolumeScreen<DeviceType, 1> scr;
      scr.k = k;
      Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType>(0, ncand), scr);
    } else {
      PairPolyhedronVolumeScreen<DeviceType, pcore::kMaxPieces * pcore::kMaxPieces> scr;
      scr.k = k;
      Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType>(0, ncand), scr);
    }
    int nclip = 0;
    PairPolyhedronVolumeScan<DeviceType, 1> cmp;
    cmp.k = k;
    Kokkos::parallel_scan(Kokkos::RangePolicy<DeviceType>(0, ncand), cmp, nclip);
    k.cand = d_clip;
    ncand = nclip;
  }
  if (want_records && (int) d_rec.extent(0) < ncand)
    d_rec = Kokkos::View<double **, Kokkos::LayoutRight, DeviceType>("polyhedron/volume/kk:rec",
                                                                     ncand + ncand / 4 + 16, kPPVRecord);
  k.rec = d_rec;
  k.rec_base = 0;
  if (k.count_stats) {    // a row per candidate, and per deferred pair of the split (at most as many again)
    if ((int) d_stat.extent(0) < 2 * ncand) d_stat = Kokkos::View<int *, DeviceType>("polyhedron/volume/kk:stat", 2 * ncand + 32);
    k.stat = d_stat;
  }

  // kernel 3: the pairs. Convex shapes with split_on: split into the geometry kernel (the core's edge kernel
  // alone, no clipper, law or atomics in it: fewer registers, more resident warps) and the law kernel,
  // then the fused kernel over the few pairs the geometry kernel defers (not in general position),
  // compacted; their records follow the others. Compounds: the fused kernel.
  EV_FLOAT ev;
  int nrec = ncand;
  if (ncand > 0 && npiece_max == 1 && clip_only)
    Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType, typename K::TagConvexClip>(0, ncand), k, ev);
  else if (ncand > 0 && split_on && npiece_max == 1 && !launch_bounded) {
    if ((int) d_defer.extent(0) < ncand) {
      const int n = ncand + ncand / 4 + 16;
      d_defer = Kokkos::View<int *, DeviceType>("polyhedron/volume/kk:defer", n);
      d_deferred = Kokkos::View<int *[2], DeviceType>("polyhedron/volume/kk:deferred", n);
      d_geom = Kokkos::View<double *[pcore::kContactDoubles], DeviceType>("polyhedron/volume/kk:geom", n);
    }
    k.defer = d_defer;
    k.deferred = d_deferred;
    k.geom = d_geom;
    if (warm_kk) launch_geometry<typename K::TagConvexGeomWarm>(k, ncand, split_on);
    else launch_geometry<typename K::TagConvexGeom>(k, ncand, split_on);
    Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType, typename K::TagConvexLaw>(0, ncand), k, ev);
    int ndefer = 0;
    PairPolyhedronVolumeScan<DeviceType, 2> cmp;
    cmp.k = k;
    Kokkos::parallel_scan(Kokkos::RangePolicy<DeviceType>(0, ncand), cmp, ndefer);
    if (ndefer > 0) {
      nrec = ncand + ndefer;
      if (want_records && (int) d_rec.extent(0) < nrec) {    // grow, keeping the rows written so far
        Kokkos::View<double **, Kokkos::LayoutRight, DeviceType> grown("polyhedron/volume/kk:rec",
                                                                       nrec + nrec / 4 + 16, kPPVRecord);
        Kokkos::deep_copy(Kokkos::subview(grown, std::make_pair(0, ncand), Kokkos::ALL()),
                          Kokkos::subview(d_rec, std::make_pair(0, ncand), Kokkos::ALL()));
        d_rec = grown;
      }
      K k2 = k;
      k2.cand = d_deferred;
      k2.rec = d_rec;
      k2.rec_base = ncand;
      EV_FLOAT ev2;
      if (warm_kk)
        Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType, typename K::TagConvexWarm>(0, ndefer), k2, ev2);
      else
        Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType, typename K::TagConvex>(0, ndefer), k2, ev2);
      ev += ev2;
    }
  } else if (ncand > 0 && npiece_max == 1 && launch_bounded)
    Kokkos::parallel_reduce(
        Kokkos::RangePolicy<DeviceType, typename K::TagConvex, Kokkos::LaunchBounds<128, 4>>(0, ncand), k, ev);
  else if (ncand > 0 && npiece_max == 1 && warm_kk)
    Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType, typename K::TagConvexWarm>(0, ncand), k, ev);
  else if (ncand > 0 && npiece_max == 1)
    Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType, typename K::TagConvex>(0, ncand), k, ev);
  else if (ncand > 0)
    Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType, typename K::TagPieces>(0, ncand), k, ev);

  fix_historyKK->k_firstflag.template modify<DeviceType>();
  fix_historyKK->k_firstvalue.template modify<DeviceType>();

  if (eflag_global) eng_vdwl += ev.evdwl;
  tally_dissipation(ev.ecoul, k.update_history != 0);
  // [2] touching pairs served by their warm caches, [3] touching pairs (as the CPU style)
  pvector[2] = pvector[3] = 0.0;
  if (k.count_stats && nrec > 0) {
    auto st = d_stat;
    long long both = 0;    // touching + hits * 2^32 (one sum: Kokkos 3.4 reduces one value per launch)
    Kokkos::parallel_reduce(
        Kokkos::RangePolicy<DeviceType>(0, nrec),
        KOKKOS_LAMBDA(const int r, long long &sum) { sum += (st(r) & 1) + ((long long) ((st(r) >> 1) & 1) << 32); },
        both);
    pvector[2] = double(both >> 32);
    pvector[3] = double(both & 0xffffffffLL);
  }
  if (vflag_global)
    for (int m = 0; m < 6; m++) virial[m] += ev.v[m];
  if (eflag_atom) {
    k_eatom.template modify<DeviceType>();
    k_eatom.template sync<LMPHostType>();
  }
  if (vflag_atom) {
    k_vatom.template modify<DeviceType>();
    k_vatom.template sync<LMPHostType>();
  }

  // the host contact list is made from these records when a consumer asks (extract)
  rec_step = want_records ? update->ntimestep : -1;
  rec_n = want_records ? nrec : 0;
  rec_newton = force->newton_pair;
  contacts.step = -1;
  contacts.n = 0;
  contacts.rec = nullptr;
}

/* ----------------------------------------------------------------------
   contact list on the host: one device->host copy of the candidate records of the last compute
   (rows with V = 0 were candidates without contact), in the order of the device's candidate list
------------------------------------------------------------------------- */

template <class DeviceType> void PairPolyhedronVolumeKokkos<DeviceType>::fill_host_contacts()
{
  records.clear();
  if (rec_n > 0) {
    auto sub = Kokkos::subview(d_rec, std::make_pair(0, rec_n), Kokkos::ALL());
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sub);
    for (int c = 0; c < rec_n; c++) {
      if (!(h(c, 2) > 0.0)) continue;
      polyhedron::ContactRecord r;
      r.i = (int) h(c, 0);
      r.j = (int) h(c, 1);
      r.volume = h(c, 2);
      r.area = h(c, 3);
      r.surface_area = h(c, 4);
      for (int k = 0; k < 3; k++) {
        r.normal[k] = h(c, 5 + k);
        r.dc[k] = h(c, 8 + k);
        r.force[k] = h(c, 11 + k);
      }
      records.push_back(r);
    }
  }
  contacts.step = rec_step;
  contacts.n = (int) records.size();
  contacts.newton = (int) rec_newton;
  contacts.rec = records.empty() ? nullptr : records.data();
}

template <class DeviceType>
bool PairPolyhedronVolumeKokkos<DeviceType>::device_records(Kokkos::View<double **, Kokkos::LayoutRight, DeviceType> &rec,
                                                            int &n, int &newton)
{
  want_records = 1;
  if (rec_step < 0 || rec_step != update->ntimestep) return false;
  rec = d_rec;
  n = rec_n;
  newton = (int) rec_newton;
  return true;
}

template <class DeviceType> void *PairPolyhedronVolumeKokkos<DeviceType>::extract(const char *str, int &dim)
{
  if (strcmp(str, "polyhedron/contacts") == 0) {
    dim = 0;
    // an unforeseen consumer: records from the next compute on (this step's list stays stale)
    want_records = 1;
    if (rec_step >= 0 && rec_step == update->ntimestep && contacts.step != rec_step) fill_host_contacts();
    return (void *) &contacts;
  }
  return PairPolyhedronVolume::extract(str, dim);
}

/* ----------------------------------------------------------------------
   single() (compute pair/local): the CPU style's single() on host copies; only the history lookup
   differs (device neighbour list and history, body-A orientation)
------------------------------------------------------------------------- */

template <class DeviceType>
const double *PairPolyhedronVolumeKokkos<DeviceType>::single_history(int i, int j, int /*a*/, bool &a_is_listj)
{
  a_is_listj = false;    // body-A orientation
  if (!fix_historyKK || !list) return nullptr;
  if (host_list_step != update->ntimestep || host_list_build != neighbor->lastcall) {
    NeighListKokkos<DeviceType> *k_list = static_cast<NeighListKokkos<DeviceType> *>(list);
    h_neighbors = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), k_list->d_neighbors);
    h_numneigh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), k_list->d_numneigh);
    fix_historyKK->k_firstvalue.template sync<LMPHostType>();
    host_list_step = update->ntimestep;
    host_list_build = neighbor->lastcall;
  }
  auto hv = fix_historyKK->k_firstvalue.h_view;
  for (int pass = 0; pass < 2; pass++) {
    const int o = pass ? j : i, p = pass ? i : j;
    if (o >= atom->nlocal || o >= (int) h_numneigh.extent(0)) continue;
    for (int jj = 0; jj < h_numneigh(o); jj++)
      if ((h_neighbors(o, jj) & NEIGHMASK) == p) return &hv(o, dnum * jj);
  }
  return nullptr;
}

template <class DeviceType>
double PairPolyhedronVolumeKokkos<DeviceType>::single(int i, int j, int itype, int jtype, double rsq,
                                                      double factor_coul, double factor_lj, double &fforce)
{
  atomKK->sync(Host, X_MASK | V_MASK | ANGMOM_MASK | TYPE_MASK | TAG_MASK | RMASS_MASK | QUAT_MASK);
  return PairPolyhedronVolume::single(i, j, itype, jtype, rsq, factor_coul, factor_lj, fforce);
}

template <class DeviceType> double PairPolyhedronVolumeKokkos<DeviceType>::memory_usage()
{
  double bytes = PairPolyhedronVolume::memory_usage();
  bytes += (double) (d_cand.extent(0) + d_clip.extent(0)) * 2 * sizeof(int) + (double) d_keep.extent(0) * sizeof(int);
  bytes += (double) d_rec.extent(0) * kPPVRecord * sizeof(double);
  return bytes;
}

namespace LAMMPS_NS {
template class PairPolyhedronVolumeKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class PairPolyhedronVolumeKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
