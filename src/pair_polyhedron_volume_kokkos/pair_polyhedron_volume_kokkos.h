/* pair_style polyhedron/volume/kk (also /kk/device, /kk/host): pair_style polyhedron/volume with the
   whole force computation on the Kokkos device (atom_style polyhedron/kk, -k on ... -sf kk,
   -pk kokkos neigh half [newton off]).

   Same physics as the CPU style, by construction: this class IS a PairPolyhedronVolume (settings,
   pair_coeff, mixing, law parameters, time-step check, restart, extract of the coefficients are that
   one implementation), and its kernel calls the same core functions (pcore::overlap_pieces, then
   pcore::contact_law per piece pair, lower tag = body A). What differs:
   - the data: x, v, angmom, quat, type, tag, rmass, radius and the neighbour list are read on the
     device, f and torque (and the history) are written there; shapes come from the atom style's
     device shape table (AtomVecPolyhedronKokkos::k_shape / k_type_shape);
   - the history (fix NEIGH_HISTORY_PV/KK, device resident) is stored in BODY-A orientation (slot
     (piece of the lower tag) * P + (piece of the other), F_t = force on the higher tag), not in the
     CPU style's list orientation: LAMMPS 29Sep2021's fix neigh/history/kk hands a record to the
     partner atom unchanged (it never calls Pair::transfer_history), and an orientation that does not
     depend on which atom's list holds the pair is what such a copy keeps valid. The values are
     bit-for-bit the ones the CPU style hands to the law (it negates/transposes exactly);
   - the contact list for fix heat/polyhedron and compute polyhedron/contact: written on the device
     every step while a consumer exists, copied to the host only when extract("polyhedron/contacts")
     asks for it (see extract()).

   Kernels (compute()): (1) a scan over the local atoms: bounding-sphere test of every neighbour
   (what the CPU style does first), zero the history of the rejected ones, compact the candidates
   (i, jj) in (ilist, neighbour) order; (2) the screen over the candidates: pairs that their
   separation caches or the core's cheap tests show apart (pcore::pieces_separated_cached) are
   finished there, the others compacted by a second scan; (3) one thread per remaining pair: the core's
   overlap_pieces_cached (the clip), the law, history, f/torque by atomic adds on both atoms,
   energy/virial as a reduction (with POLYHEDRON_KK_SPLIT=1..3 and convex shapes: a geometry kernel,
   a law kernel, and this kernel on the pairs the geometry kernel defers; docs/dev/kokkos.md). The screen changes no result (the pair kernel would reach the same
   answer and caches): it keeps the pairs that need the clip together, so that fewer threads of a
   warp idle while others clip. */
#ifdef PAIR_CLASS
// clang-format off
PairStyle(polyhedron/volume/kk,PairPolyhedronVolumeKokkos<LMPDeviceType>);
PairStyle(polyhedron/volume/kk/device,PairPolyhedronVolumeKokkos<LMPDeviceType>);
PairStyle(polyhedron/volume/kk/host,PairPolyhedronVolumeKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_PAIR_POLYHEDRON_VOLUME_KOKKOS_H
#define LMP_PAIR_POLYHEDRON_VOLUME_KOKKOS_H

#include "atom_vec_polyhedron_kokkos.h"    // first: Kokkos before the core (device-callable PCORE_FN)
#include "kokkos_type.h"
#include "pair_kokkos.h"
#include "pair_polyhedron_volume.h"

#include "polyhedron_core/compound.h"
#include "polyhedron_core/contact_law.h"

namespace LAMMPS_NS {

template <class DeviceType> class FixNeighHistoryPolyhedronKokkos;

// Doubles per contact record on the device: i, j, V, A_c, S_area, normal(3), dc(3), force(3)
constexpr int kPPVRecord = 14;

// Device data of one compute() (a plain functor: no LAMMPS object is copied to the device).
template <class DeviceType> struct PairPolyhedronVolumeKernel {
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;
  typedef EV_FLOAT value_type;

  typename AT::t_x_array_randomread x;
  typename AT::t_v_array_randomread v, angmom;
  Kokkos::View<const double *[4], Kokkos::LayoutRight, DeviceType, Kokkos::MemoryTraits<Kokkos::RandomAccess>> quat;
  typename AT::t_f_array f, torque;
  typename AT::t_int_1d_randomread type;
  typename AT::t_tagint_1d tag;
  typename AT::t_float_1d_randomread rmass, radius;
  typename AT::t_neighbors_2d neighbors;
  typename AT::t_int_1d_randomread ilist, numneigh;
  typename AT::t_int_2d touch;
  typename AT::t_float_2d hist;
  Kokkos::View<int *[2], DeviceType> cand;                  // (i, jj) of the candidate pairs
  Kokkos::View<int *[2], DeviceType> clip;                  // the candidates the screen passes on
  Kokkos::View<int *, DeviceType> keep;                     // [cand]: 1 = passed on by the screen
  Kokkos::View<int *, DeviceType> defer;                    // [pair]: 1 = left by the edge pass (split)
  Kokkos::View<int *[2], DeviceType> deferred;              // (i, jj) of those, for the full pass
  Kokkos::View<double *[pcore::kContactDoubles], DeviceType> geom;    // [pair]: the Contact (split; V = 0: none)
  Kokkos::View<int *, DeviceType> stat;    // [row] (count_stats): bit 0 touching, bit 1 from its warm cache
  Kokkos::View<const pcore::Shape *, DeviceType> shape;    // the atom style's table
  Kokkos::View<const int *, DeviceType> type_shape;
  Kokkos::View<const pcore::LawParams **, DeviceType> law;  // [itype][jtype]
  Kokkos::View<const double **, DeviceType> aref;           // [itype][jtype] (V_i V_j)^(1/3)
  Kokkos::View<const double *[3], DeviceType> inertia;      // [type]
  Kokkos::View<double **, Kokkos::LayoutRight, DeviceType> rec;    // [cand][kPPVRecord]
  typename AT::t_efloat_1d eatom;
  typename AT::t_virial_array vatom;

  int P, dnum, nlocal, newton_pair, update_history, record, eflag_global, vflag_global, eflag_atom,
      vflag_atom;
  int warm_slots;     // the history ends with a warm cache (P = 1), whether the warm kernels run or not
  int count_stats;    // write stat(row) (a compute pair wants the touching and warm-hit counts)
  int rec_base;    // row of rec for pair 0 of this launch (the full pass of the split writes after the edge pass)
  double dt_law;

  // scan over ilist: bounding-sphere candidates, compacted; rejected neighbours lose their history
  KOKKOS_INLINE_FUNCTION void candidates(const int ii, int &offset, const bool final) const;
  // screen of candidate c (pcore::pieces_separated_cached): a pair that its separation caches or the
  // kernel's cheap tests show apart is finished here (as the pair kernel would); returns 1 for the
  // others, which compact() then gathers into clip[] for the pair kernel
  template <int MAXPC> KOKKOS_FORCEINLINE_FUNCTION int screen(const int c) const;
  // scan step over the candidates: those with flag(c) set gathered into to[] in candidate order
  // (flag/to = keep/clip after the screen, defer/deferred after the split's geometry pass)
  KOKKOS_INLINE_FUNCTION void compact(const Kokkos::View<int *, DeviceType> &flag,
                                      const Kokkos::View<int *[2], DeviceType> &to, const int c, int &offset,
                                      const bool final) const
  {
    if (!flag(c)) return;
    if (final) {
      to(offset, 0) = cand(c, 0);
      to(offset, 1) = cand(c, 1);
    }
    offset++;
  }
  // one candidate pair; MAXPC = room for piece-pair contacts (1 when every shape is convex: the
  // kernel's local-memory stack shrinks by the 63 unused PieceContact entries, ~9.6 KB per thread).
  // kWarm (MAXPC = 1): the pair's warm cache is tried first (pcore's overlap_warm.h: the same bits as
  // without it, cheaper for a touching pair whose classification cannot have changed), as the CPU style
  // kPath: the core's path for touching pairs (edge kernel first, or the clipper alone: TagConvexClip,
  // POLYHEDRON_KK_PATH=clip, an A/B switch for the GPU; the same results either way)
  template <int MAXPC, bool kWarm = false, int kPath = pcore::detail::kPathEdgeFirst>
  KOKKOS_FORCEINLINE_FUNCTION void pair(const int c, EV_FLOAT &ev) const;
  // the split convex path: geometry_pass() (the core's edge kernel alone: a kernel without the clipper,
  // the law or the atomics, so far fewer registers) writes the contact to geom; law_pass() applies the
  // law to it; a pair geometry_pass() cannot take (not in general position) is marked in defer and runs
  // through pair<1> afterwards. Same results as pair<1> on every pair.
  template <bool kWarm> KOKKOS_FORCEINLINE_FUNCTION void geometry_pass(const int c) const;
  KOKKOS_FORCEINLINE_FUNCTION void law_pass(const int c, EV_FLOAT &ev) const;
  struct PairSlot;
  KOKKOS_FORCEINLINE_FUNCTION void apply(const int c, const PairSlot &ps, const pcore::Pose &pa, const pcore::Pose &pb,
                                         const pcore::PieceContact *pc, const int npc, EV_FLOAT &ev) const;
  struct TagConvex {};
  struct TagPieces {};
  struct TagConvexGeom {};
  struct TagConvexLaw {};
  struct TagConvexWarm {};
  struct TagConvexGeomWarm {};
  struct TagConvexClip {};
  KOKKOS_FORCEINLINE_FUNCTION void operator()(TagConvex, const int c, EV_FLOAT &ev) const { pair<1>(c, ev); }
  KOKKOS_FORCEINLINE_FUNCTION void operator()(TagConvexWarm, const int c, EV_FLOAT &ev) const { pair<1, true>(c, ev); }
  KOKKOS_FORCEINLINE_FUNCTION void operator()(TagConvexClip, const int c, EV_FLOAT &ev) const
  {
    pair<1, false, pcore::detail::kPathClipOnly>(c, ev);
  }
  KOKKOS_FORCEINLINE_FUNCTION void operator()(TagPieces, const int c, EV_FLOAT &ev) const
  {
    pair<pcore::kMaxPieces * pcore::kMaxPieces>(c, ev);
  }
  KOKKOS_FORCEINLINE_FUNCTION void operator()(TagConvexGeom, const int c) const { geometry_pass<false>(c); }
  KOKKOS_FORCEINLINE_FUNCTION void operator()(TagConvexGeomWarm, const int c) const { geometry_pass<true>(c); }
  KOKKOS_FORCEINLINE_FUNCTION void operator()(TagConvexLaw, const int c, EV_FLOAT &ev) const { law_pass(c, ev); }

  // candidate c: list atom i, its neighbour slot jj and atom j; bodies a (lower tag) and b; the
  // history slot's start (base) and its separation caches' (cbase: after the law part, A, B orientation)
  struct PairSlot {
    int i, jj, j, a, b, base, cbase;
    bool swap;
  };
  KOKKOS_INLINE_FUNCTION PairSlot slot_of(const int c) const
  {
    PairSlot s;
    s.i = cand(c, 0);
    s.jj = cand(c, 1);
    s.j = neighbors(s.i, s.jj) & NEIGHMASK;
    s.swap = tag[s.j] < tag[s.i];
    s.a = s.swap ? s.j : s.i;
    s.b = s.swap ? s.i : s.j;
    s.base = dnum * s.jj;
    s.cbase = s.base + P * P * pcore::kLawHistory;
    return s;
  }
  // compute pair's counts take each contact once over all ranks (with newton off a pair with a ghost
  // is evaluated on both sides)
  KOKKOS_INLINE_FUNCTION bool counted_once(const PairSlot &s) const
  {
    return polyhedron::counted_once(newton_pair, s.j, nlocal, tag[s.i], tag[s.j]);
  }
  KOKKOS_INLINE_FUNCTION const pcore::Shape &shape_of(const int a) const { return shape(type_shape(type[a])); }
  KOKKOS_INLINE_FUNCTION pcore::Pose pose_of(const int a) const
  {
    return pcore::Pose{pcore::Vec3{x(a, 0), x(a, 1), x(a, 2)},
                       pcore::Quat{quat(a, 0), quat(a, 1), quat(a, 2), quat(a, 3)}};
  }
  KOKKOS_INLINE_FUNCTION void load_caches(const PairSlot &s, pcore::SeparationCache *sc) const
  {
    double cd[pcore::kSeparationCacheDoubles];
    for (int p = 0; p < P * P; p++) {
      for (int q = 0; q < pcore::kSeparationCacheDoubles; q++)
        cd[q] = hist(s.i, s.cbase + pcore::kSeparationCacheDoubles * p + q);
      sc[p] = pcore::separation_cache_load(cd);
    }
  }
  KOKKOS_INLINE_FUNCTION void store_caches(const PairSlot &s, const pcore::SeparationCache *sc) const
  {
    double cd[pcore::kSeparationCacheDoubles];
    for (int p = 0; p < P * P; p++) {
      pcore::separation_cache_store(sc[p], cd);
      for (int q = 0; q < pcore::kSeparationCacheDoubles; q++)
        hist(s.i, s.cbase + pcore::kSeparationCacheDoubles * p + q) = cd[q];
    }
  }

  // the warm cache of a convex pair (P = 1): right after its separation cache, as in the CPU style.
  // At a run's start (setup: update_history 0) it is not trusted and is rebuilt, as there.
  KOKKOS_INLINE_FUNCTION int warm_base(const int jj) const
  {
    return dnum * jj + pcore::kLawHistory + pcore::kSeparationCacheDoubles;
  }
  KOKKOS_INLINE_FUNCTION pcore::WarmCache load_warm(const PairSlot &s) const
  {
    if (!update_history) return pcore::WarmCache{};
    double wd[pcore::kWarmCacheDoubles];
    for (int q = 0; q < pcore::kWarmCacheDoubles; q++) wd[q] = hist(s.i, warm_base(s.jj) + q);
    return pcore::warm_cache_load(wd);
  }
  KOKKOS_INLINE_FUNCTION void store_warm(const int i, const int jj, const pcore::WarmCache &w) const
  {
    double wd[pcore::kWarmCacheDoubles];
    pcore::warm_cache_store(w, wd);
    for (int q = 0; q < pcore::kWarmCacheDoubles; q++) hist(i, warm_base(jj) + q) = wd[q];
  }

  KOKKOS_INLINE_FUNCTION void zero_history(int i, int jj) const
  {
    for (int k = 0; k < dnum; k++) hist(i, dnum * jj + k) = 0.0;
  }
};

// the scans as functors (parallel_scan takes the functor's value_type: an int here): kernel 1 over
// ilist (candidates, kMode 0), the compaction of the screen's survivors over the candidates (1), or of
// the pairs the split's edge pass deferred (2)
template <class DeviceType, int kMode = 0> struct PairPolyhedronVolumeScan {
  typedef DeviceType device_type;
  typedef int value_type;
  PairPolyhedronVolumeKernel<DeviceType> k;
  KOKKOS_INLINE_FUNCTION void operator()(const int n, int &offset, const bool final) const
  {
    if (kMode == 1) k.compact(k.keep, k.clip, n, offset, final);
    else if (kMode == 2) k.compact(k.defer, k.deferred, n, offset, final);
    else k.candidates(n, offset, final);
  }
};

// the screen (parallel_for over the candidates; a scan would run it twice)
template <class DeviceType, int MAXPC> struct PairPolyhedronVolumeScreen {
  typedef DeviceType device_type;
  PairPolyhedronVolumeKernel<DeviceType> k;
  KOKKOS_INLINE_FUNCTION void operator()(const int c) const { k.keep(c) = k.template screen<MAXPC>(c); }
};

template <class DeviceType> class PairPolyhedronVolumeKokkos : public PairPolyhedronVolume {
 public:
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;

  PairPolyhedronVolumeKokkos(class LAMMPS *);
  ~PairPolyhedronVolumeKokkos() override;

  void compute(int, int) override;
  void init_style() override;
  void setup() override;
  double init_one(int, int) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;

  // The device contact records of the last compute (kPPVRecord doubles per candidate; rec(c, 2) = V
  // = 0: no contact) for fix heat/polyhedron/kk, when they are of the current step; also turns the
  // recording on for the following steps.
  bool device_records(Kokkos::View<double **, Kokkos::LayoutRight, DeviceType> &rec, int &n, int &newton);

 protected:
  class AtomVecPolyhedronKokkos *avecKK;
  FixNeighHistoryPolyhedronKokkos<DeviceType> *fix_historyKK;
  int neighflag;
  int params_dirty;
  int launch_bounded;    // POLYHEDRON_KK_LAUNCH_BOUNDS=1: the register-capped convex kernel
  int screen_on;         // the screening pass before the pair kernel (POLYHEDRON_KK_SCREEN=0: off)
  int split_on;          // the split convex kernels (POLYHEDRON_KK_SPLIT=1..3; 0, the default: fused)
  int warm_env;          // POLYHEDRON_KK_WARM: -1 unset (warm kernels on host backends only), 0 off, 1 on
  int clip_only;         // POLYHEDRON_KK_PATH=clip: the fused convex kernel with the clipper alone
  int count_stats;       // a compute pair exists: count touching pairs and warm hits (pvector [3], [4])

  Kokkos::View<pcore::LawParams **, DeviceType> d_law;
  Kokkos::View<double **, DeviceType> d_aref;
  Kokkos::View<double *[3], DeviceType> d_inertia;
  Kokkos::View<int *[2], DeviceType> d_cand, d_clip;
  Kokkos::View<int *, DeviceType> d_keep, d_defer;
  Kokkos::View<int *[2], DeviceType> d_deferred;
  Kokkos::View<double *[pcore::kContactDoubles], DeviceType> d_geom;
  Kokkos::View<int *, DeviceType> d_stat;
  Kokkos::View<double **, Kokkos::LayoutRight, DeviceType> d_rec;
  DAT::tdual_efloat_1d k_eatom;
  DAT::tdual_virial_array k_vatom;

  // contact list: records of the last compute on the device, host copy made on demand
  int want_records;          // 1 while a consumer exists (init_style) or has asked (extract)
  bigint rec_step;           // step of the device records, -1 when the last compute wrote none
  int rec_n;                 // candidates of that compute (rows of d_rec)
  double rec_newton;

  // host copies of the device neighbour list for single() (compute pair/local), per step
  bigint host_list_step, host_list_build;
  typename ArrayTypes<LMPHostType>::t_neighbors_2d h_neighbors;
  typename ArrayTypes<LMPHostType>::t_int_1d h_numneigh;

  const char *history_fix_style() const override;
  const double *single_history(int i, int j, int a, bool &a_is_listj) override;
  void update_params();
  void fill_host_contacts();
};

}    // namespace LAMMPS_NS

#endif
#endif
