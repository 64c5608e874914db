// count_narrow_phase: the pose sets of bench_narrow_phase for one shape pair, with only the kernel
// calls instrumented, for machine-independent instruction counts under valgrind:
//   valgrind --tool=callgrind --collect-atstart=no ./count_narrow_phase cube cube full 1000
// mode: full (overlap_shape, touching), volume (overlap_volume_shape, touching), rejected
// (overlap_shape, non-touching neighbours), cached (overlap_convex_cached on the neighbours, caches
// filled by an uninstrumented pass; convex shapes only), warm (overlap_pieces_cached with warm caches,
// overlap_warm.h, on the touching pairs moved by a settled-bed step, 1e-9 L and 1e-9 rad, after an
// uninstrumented pass at the original poses built the caches), cold (the same loop and poses
// through overlap_pieces_cached without warm caches: warm's baseline), clip (overlap_convex_path with the
// clipper alone, kPathClipOnly, on the touching pairs; convex shapes only: the GPU A/B path). Seeds as bench_narrow_phase for the same pair index
// (argument 5, default 0 = the first combination, cube x cube). Divide Ir by the pair count.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

#include "poses.h"
#include "polyhedron_core/builtin_host.h"

using namespace pcore;
using namespace pcore_bench;

volatile double g_sink = 0.0;

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s A B full|volume|rejected|cached|warm|cold|clip [pairs] [combination index]\n", argv[0]);
    return 2;
  }
  const Shape A = make_builtin(argv[1], 0.125), B = make_builtin(argv[2], 0.125);
  const std::string mode = argv[3];
  const int n = argc > 4 ? std::atoi(argv[4]) : 1000;
  const uint64_t k = argc > 5 ? uint64_t(std::atoi(argv[5])) : 0u;
  const bool cached = mode == "cached", cold = mode == "cold", warm = mode == "warm" || cold;
  const bool rejected = mode == "rejected" || cached;
  const auto poses = make_bed_poses(A, B, n, 20261213 + 2 * k + (rejected ? 1 : 0), rejected ? 1.0 : 0.0);
  double s = 0.0;
  std::vector<SeparationCache> cache(poses.size(), SeparationCache{0, {0.0, 0.0, 0.0}});
  if (cached)
    for (size_t i = 0; i < poses.size(); ++i)
      overlap_convex_cached(A.piece[0], poses[i].a, B.piece[0], poses[i].b, cache[i]);
  PairCaches pcache(warm ? poses.size() : 0, A, B);
  std::vector<Pose> moved;
  if (warm) {
    for (size_t i = 0; i < poses.size(); ++i) pieces_cached_volume(A, poses[i].a, B, poses[i].b, pcache, i, true);
    moved = settled_step(poses, std::cbrt(0.125));
  }
  CALLGRIND_START_INSTRUMENTATION;
  if (warm)
    for (size_t i = 0; i < poses.size(); ++i) s += pieces_cached_volume(A, poses[i].a, B, moved[i], pcache, i, !cold);
  else if (cached)
    for (size_t i = 0; i < poses.size(); ++i)
      s += overlap_convex_cached(A.piece[0], poses[i].a, B.piece[0], poses[i].b, cache[i]).volume;
  else if (mode == "clip")
    for (const auto& p : poses)
      s += overlap_convex_path<detail::kPathClipOnly>(A.piece[0], p.a, B.piece[0], p.b).volume;
  else if (mode == "volume")
    for (const auto& p : poses) s += overlap_volume_shape(A, p.a, B, p.b);
  else
    for (const auto& p : poses) s += overlap_shape(A, p.a, B, p.b).volume;
  CALLGRIND_STOP_INSTRUMENTATION;
  g_sink = s;
  std::printf("%s x %s %s: %d pairs, sum V = %.17g\n", argv[1], argv[2], mode.c_str(), n, s);
  return 0;
}
