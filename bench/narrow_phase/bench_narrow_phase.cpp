// bench_narrow_phase: ns per pair of the polyhedron_core kernels on one core, every built-in pair
// combination (sphere x polyhedron is unsupported and skipped), bed-like poses (poses.h).
//   full     overlap_shape (V, c, S, |S|, n, M_A, scalar area)
//   volume   overlap_volume_shape (volume-only fast path)
//   rejected overlap_shape on non-touching neighbours (inside the bounding spheres, V = 0)
//   cached   overlap_convex_cached on the same neighbours, each with its SeparationCache filled by a
//            previous pass (a persistent neighbour pair of a slowly moving bed; convex pairs only)
//   step     the touching pairs moved by a settled-bed step (poses.h settled_step) through
//            overlap_pieces_cached as pair_style polyhedron/volume calls it, caches built at the
//            original poses: 'cold' without warm caches (warm no, and compounds), 'warm' with them
//            (overlap_warm.h; convex pairs only, as the pair style). Both give the same bits (the
//            run checks that the sums of V agree exactly), so their error is the kernel's.
// Each timing is the median over repeats of the thread CPU time of one pass over the pose set
// (CPU time, so that other processes on the machine do not inflate it), with min and max; the
// variants of a shape pair are timed interleaved (time_interleaved).
// Usage: bench_narrow_phase [--pairs N] [--repeats R] [--out DIR] [--shapes a,b,...]
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "bench_args.h"
#include "poses.h"
#include "polyhedron_core/builtin_host.h"

using namespace pcore;
using namespace pcore_bench;

namespace {
double cpu_ns() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e9 + double(ts.tv_nsec);
}
struct Stat {
  double med, lo, hi;
};
Stat stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v.front(), v.back()};
}
volatile double g_sink = 0.0;

// The variants of one shape pair, timed interleaved: repeat r runs one pass of every variant in turn,
// so that a slow spell of this shared VM (frequency, a neighbour on the core) falls on all of them
// alike. Each variant: a pass over its pose set (n pairs); a warm-up pass of each first.
struct Variant {
  size_t n;
  std::function<void()> pass;
};
std::vector<Stat> time_interleaved(int repeats, const std::vector<Variant>& vs) {
  std::vector<std::vector<double>> t(vs.size());
  for (const Variant& v : vs) v.pass();
  for (int r = 0; r < repeats; ++r)
    for (size_t k = 0; k < vs.size(); ++k) {
      const double t0 = cpu_ns();
      vs[k].pass();
      t[k].push_back((cpu_ns() - t0) / double(vs[k].n));
    }
  std::vector<Stat> out;
  for (auto& tk : t) out.push_back(stats(tk));
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  BenchArgs args;
  if (!parse_bench_args(argc, argv, args)) return 2;
  const int npairs = args.pairs, repeats = args.repeats;
  const std::string outdir = args.out;
  const std::vector<std::string>& names = args.shapes;
  std::ostringstream csv, md;
  csv << "shape_a,shape_b,pairs,touching_frac,full_ns_median,full_ns_min,full_ns_max,volume_ns_median,"
         "volume_ns_min,volume_ns_max,rejected_ns_median,rejected_ns_min,rejected_ns_max,mean_v_rel,"
         "cached_ns_median,cached_ns_min,cached_ns_max,cold_ns_median,cold_ns_min,cold_ns_max,warm_ns_median,"
         "warm_ns_min,warm_ns_max\n";
  md << "| A | B | touching | full ns (min-max) | volume-only ns (min-max) | rejected ns (min-max) | rejected, "
        "cached ns (min-max) | step, cold ns (min-max) | step, warm ns (min-max) |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  {  // ~0.5 s of kernel work before the first timing: the first shape pair measured cold ran up to 1.6x
     // slower than a repeat of it (clock ramp, caches of a VM core)
    const Shape W = make_builtin(names[0], 0.125);
    const auto wp = make_bed_poses(W, W, 200, 1, 0.0);
    const double t0 = cpu_ns();
    while (cpu_ns() - t0 < 5e8)
      for (const auto& p : wp) g_sink = g_sink + overlap_volume_shape(W, p.a, W, p.b);
  }
  uint64_t seed = 20261213;
  for (size_t ia = 0; ia < names.size(); ++ia)
    for (size_t ib = ia; ib < names.size(); ++ib) {
      const Shape A = make_builtin(names[ia], 0.125), B = make_builtin(names[ib], 0.125);
      if (!supported_pair(A.kind, B.kind)) continue;
      const auto touch = make_bed_poses(A, B, npairs, seed++, 0.0);
      const auto neigh = make_bed_poses(A, B, npairs, seed++, 1.0);
      int nt = 0;
      double vsum = 0.0;
      for (const auto& p : touch) {
        const Contact c = overlap_shape(A, p.a, B, p.b);
        nt += c.overlap;
        vsum += c.volume / A.volume;
      }
      int nn = 0;
      for (const auto& p : neigh) nn += overlap_shape(A, p.a, B, p.b).overlap;
      const bool convex = A.kind == SHAPE_CONVEX && B.kind == SHAPE_CONVEX;
      // separation caches of the neighbours from a previous pass ('cached'); one settled-bed step of the
      // touching pairs, caches from the original poses ('step' cold and warm)
      std::vector<SeparationCache> cache(neigh.size(), SeparationCache{0, {0.0, 0.0, 0.0}});
      if (convex)
        for (size_t i = 0; i < neigh.size(); ++i)
          overlap_convex_cached(A.piece[0], neigh[i].a, B.piece[0], neigh[i].b, cache[i]);
      const std::vector<Pose> moved = settled_step(touch, std::cbrt(0.5 * (A.volume + B.volume)));
      PairCaches cc(touch.size(), A, B), wc(touch.size(), A, B);
      for (size_t i = 0; i < touch.size(); ++i) {
        pieces_cached_volume(A, touch[i].a, B, touch[i].b, cc, i, false);
        pieces_cached_volume(A, touch[i].a, B, touch[i].b, wc, i, true);
      }
      double vcold = 0.0, vwarm = 0.0;
      std::vector<Variant> vs = {
          {touch.size(),
           [&] {
             double s = 0;
             for (const auto& p : touch) s += overlap_shape(A, p.a, B, p.b).volume;
             g_sink = g_sink + s;
           }},
          {touch.size(),
           [&] {
             double s = 0;
             for (const auto& p : touch) s += overlap_volume_shape(A, p.a, B, p.b);
             g_sink = g_sink + s;
           }},
          {neigh.size(),
           [&] {
             double s = 0;
             for (const auto& p : neigh) s += overlap_shape(A, p.a, B, p.b).volume;
             g_sink = g_sink + s;
           }},
          {touch.size(), [&] {
             double s = 0;
             for (size_t i = 0; i < touch.size(); ++i) s += pieces_cached_volume(A, touch[i].a, B, moved[i], cc, i, false);
             g_sink = g_sink + s;
             vcold = s;
           }}};
      if (convex) {
        vs.push_back({neigh.size(), [&] {
                        double s = 0;
                        for (size_t i = 0; i < neigh.size(); ++i)
                          s += overlap_convex_cached(A.piece[0], neigh[i].a, B.piece[0], neigh[i].b, cache[i]).volume;
                        g_sink = g_sink + s;
                      }});
        vs.push_back({touch.size(), [&] {
                        double s = 0;
                        for (size_t i = 0; i < touch.size(); ++i)
                          s += pieces_cached_volume(A, touch[i].a, B, moved[i], wc, i, true);
                        g_sink = g_sink + s;
                        vwarm = s;
                      }});
      }
      const std::vector<Stat> st = time_interleaved(repeats, vs);
      const Stat full = st[0], vol = st[1], rej = st[2], cold = st[3];
      const Stat cached = convex ? st[4] : Stat{0.0, 0.0, 0.0}, warm = convex ? st[5] : Stat{0.0, 0.0, 0.0};
      if (convex && vwarm != vcold) {
        std::fprintf(stderr, "bench_narrow_phase: %s x %s: warm and cold sums of V differ (%.17g vs %.17g)\n",
                     names[ia].c_str(), names[ib].c_str(), vwarm, vcold);
        return 1;
      }
      const double tf = double(nt) / double(touch.size());
      char line[512];
      std::snprintf(line, sizeof line,
                    "%s,%s,%d,%.4f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.3e,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f\n",
                    names[ia].c_str(), names[ib].c_str(), npairs, tf, full.med, full.lo, full.hi, vol.med, vol.lo,
                    vol.hi, rej.med, rej.lo, rej.hi, vsum / double(touch.size()), cached.med, cached.lo, cached.hi,
                    cold.med, cold.lo, cold.hi, warm.med, warm.lo, warm.hi);
      csv << line;
      char cl[64] = "-", wl[64] = "-";
      if (convex) std::snprintf(cl, sizeof cl, "%.0f (%.0f-%.0f)", cached.med, cached.lo, cached.hi);
      if (convex) std::snprintf(wl, sizeof wl, "%.0f (%.0f-%.0f)", warm.med, warm.lo, warm.hi);
      std::snprintf(line, sizeof line,
                    "| %s | %s | %.3f | %.0f (%.0f-%.0f) | %.0f (%.0f-%.0f) | %.0f (%.0f-%.0f) | %s | %.0f (%.0f-%.0f) | %s |\n",
                    names[ia].c_str(), names[ib].c_str(), tf, full.med, full.lo, full.hi, vol.med, vol.lo, vol.hi,
                    rej.med, rej.lo, rej.hi, cl, cold.med, cold.lo, cold.hi, wl);
      md << line;
      std::printf("%-9s x %-9s touching %.3f (neighbours touching: %d)  full %7.1f ns  volume %7.1f ns  rejected %7.1f ns"
                  "  cached %7.1f ns  step cold %7.1f ns  warm %7.1f ns\n",
                  names[ia].c_str(), names[ib].c_str(), tf, nn, full.med, vol.med, rej.med, cached.med, cold.med,
                  warm.med);
      std::fflush(stdout);
    }
  std::ofstream(outdir + "/narrow_phase.csv") << csv.str();
  std::ofstream(outdir + "/narrow_phase.md")
      << "# Narrow phase, polyhedron_core kernels\n\n"
      << "ns per pair, one core, thread CPU time, median of " << repeats << " passes over " << npairs
      << " pairs (min-max; the variants of a shape pair timed interleaved, one pass of each in turn). Bed-like poses from poses.h: Haar-uniform orientations, overlap depth "
         "10^U(-4,-2) of L = V^(1/3); 'rejected' = non-touching neighbours inside the bounding spheres; "
         "'cached' = the same neighbours through overlap_convex_cached with the SeparationCache of a previous "
         "pass (convex pairs only); 'step' = the touching pairs after one settled-bed step (B moved by 1e-9 L "
         "and 1e-9 rad) through overlap_pieces_cached with the caches of the original poses, as pair_style "
         "polyhedron/volume calls it: 'cold' without warm caches, 'warm' with them (convex pairs only; the "
         "same bits as cold, checked: the sums of V agree exactly).\n\n"
      << md.str();
  std::printf("wrote %s/narrow_phase.{md,csv}\n", outdir.c_str());
  return 0;
}
