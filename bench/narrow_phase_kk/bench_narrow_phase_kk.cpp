// bench_narrow_phase_kk: narrow-phase throughput of the polyhedron_core kernels through Kokkos (issue #6):
// pairs/s of one parallel_for over N pairs in the default execution space (the GPU on a CUDA build),
// next to ns/pair of the same functor on one host core (Kokkos::Serial), same poses, same code.
//
// Kernels (one thread per pair, results written to a View):
//   pieces  pcore::overlap_pieces + contact_sum, the entry point of pair polyhedron/volume/kk
//           (PieceContact pc[kMaxPieces^2] on the stack, as there); every supported pair
//   pieces1 the same with PieceContact pc[1] (the pair style's variant when every shape is convex);
//           pairs of single-piece shapes (convex, sphere)
//   convex  pcore::overlap_convex on piece 0 (what overlap_shape calls for convex x convex); convex pairs
//   edges   pcore::overlap_convex_edge_only on piece 0: the edge kernel without the clipper compiled in
//           (fewer registers and stack); a pair it cannot take (not in general position) is deferred,
//           V = -1, counted in the 'deferred' column (a second pass would run overlap_convex on those)
//   clip    pcore::overlap_convex_path<kPathClipOnly> on piece 0: the clipper alone (the kernel before the
//           edge kernel, 1ee4398; pair polyhedron/volume/kk's POLYHEDRON_KK_PATH=clip); convex pairs
// Output per pair: V, centroid (3), area vector S (3) = 7 doubles.
// Pose sets per shape pair (bench/narrow_phase/poses.h, make_bed_poses):
//   touching  frac_neighbours 0 (seed as bench_narrow_phase: its first pairs are these)
//   mix       frac_neighbours F (default 0.5): touching pairs and non-touching neighbours interleaved
//   rejected  frac_neighbours 1 (seed as bench_narrow_phase's neighbour set)
// U unique poses per set are generated on the host (the bisection for the touching distance costs ~50
// kernel calls per pose) and tiled N/U times on the device: thread i uses pose i % U.
// Timing: device = wall time of the parallel_for between two Kokkos::fence(), after warm-up launches;
// host = thread CPU time (and wall time) of one Serial pass over the U poses. Mean and sample sd over
// repeats. Agreement: every device result row against the host row of the same pose.
//
// Usage: bench_narrow_phase_kk [--out DIR | DIR] [--pairs N] [--unique U] [--repeats R]
//          [--host-repeats R] [--neighbour-frac F] [--cases a:b,c:d,...] [--sets touching,mix,rejected]
//          [--volume V] [--kokkos-... options]
#include <Kokkos_Core.hpp>

#include "polyhedron_core/compound.h"  // after Kokkos: PCORE_FN = KOKKOS_INLINE_FUNCTION

#include "polyhedron_core/builtin_host.h"
#include "poses.h"  // bench/narrow_phase

#if defined(KOKKOS_ENABLE_CUDA)
#include <cuda_runtime.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace {
using namespace pcore;

#if defined(KOKKOS_ENABLE_SERIAL)
using HostExec = Kokkos::Serial;
#else
using HostExec = Kokkos::DefaultHostExecutionSpace;  // run with 1 thread for a one-core figure
#endif
using DevExec = Kokkos::DefaultExecutionSpace;
using DevMem = DevExec::memory_space;
using HostMem = Kokkos::HostSpace;

constexpr int kOut = 7;                              // V, c.x c.y c.z, S.x S.y S.z
constexpr int kMaxPC = kMaxPieces * kMaxPieces;      // as pair polyhedron/volume/kk

struct PosePair {
  Pose a, b;
};

enum KernelKind { KERNEL_PIECES = 0, KERNEL_PIECES1 = 1, KERNEL_CONVEX = 2, KERNEL_EDGES = 3, KERNEL_CLIP = 4 };
const char* kernel_name(int k) {
  return k == KERNEL_PIECES ? "pieces" : k == KERNEL_PIECES1 ? "pieces1" : k == KERNEL_CONVEX ? "convex"
       : k == KERNEL_EDGES ? "edges" : "clip";
}

template <class MemSpace, int K>
struct NarrowPhase {
  Kokkos::View<const Shape*, MemSpace> shapes;  // [0] = A, [1] = B
  Kokkos::View<const PosePair*, MemSpace> poses;
  Kokkos::View<double* [kOut], MemSpace> out;
  int nunique;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const PosePair p = poses(i % nunique);
    const Shape& A = shapes(0);
    const Shape& B = shapes(1);
    Contact c;
    if constexpr (K == KERNEL_PIECES || K == KERNEL_PIECES1) {
      constexpr int maxpc = K == KERNEL_PIECES ? kMaxPC : 1;
      PieceContact pc[maxpc];
      const int n = overlap_pieces(A, p.a, B, p.b, pc, maxpc);
      c = contact_sum(pc, n);
    } else if constexpr (K == KERNEL_CONVEX) {
      c = overlap_convex(A.piece[0], p.a, B.piece[0], p.b);
    } else if constexpr (K == KERNEL_EDGES) {
      c = overlap_convex_edge_only(A.piece[0], p.a, B.piece[0], p.b);
      if (c.overlap < 0) c.volume = -1.0;  // deferred
    } else {
      c = overlap_convex_path<pcore::detail::kPathClipOnly>(A.piece[0], p.a, B.piece[0], p.b);
    }
    out(i, 0) = c.volume;
    out(i, 1) = c.centroid.x;
    out(i, 2) = c.centroid.y;
    out(i, 3) = c.centroid.z;
    out(i, 4) = c.area_vector.x;
    out(i, 5) = c.area_vector.y;
    out(i, 6) = c.area_vector.z;
  }
};

double thread_cpu_s() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct MeanSd {
  double mean = 0.0, sd = 0.0;
};
MeanSd mean_sd(const std::vector<double>& v) {
  MeanSd s;
  if (v.empty()) return s;
  for (double x : v) s.mean += x;
  s.mean /= double(v.size());
  if (v.size() > 1) {
    double q = 0.0;
    for (double x : v) q += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(q / double(v.size() - 1));
  }
  return s;
}

struct Args {
  std::string out;
  int pairs = 1 << 20;
  int unique = 8192;
  int repeats = 10;
  int host_repeats = 5;
  double frac = 0.5;
  double volume = 0.125;  // as bench_narrow_phase (scale-free kernels; cm^3 of the paper)
  std::vector<std::pair<std::string, std::string>> cases = {
      {"cube", "cube"}, {"sphenome", "sphenome"}, {"hexp", "hexp"},     {"ttet", "ttet"},
      {"sphere", "sphere"}, {"cube", "sphenome"}, {"crossp", "crossp"}};
  std::vector<std::string> sets = {"touching", "mix", "rejected"};
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> r;
  std::stringstream ss(s);
  std::string t;
  while (std::getline(ss, t, sep))
    if (!t.empty()) r.push_back(t);
  return r;
}

bool parse(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    const bool has = i + 1 < argc;
    if (s == "--out" && has) a.out = argv[++i];
    else if (s == "--pairs" && has) a.pairs = std::atoi(argv[++i]);
    else if (s == "--unique" && has) a.unique = std::atoi(argv[++i]);
    else if (s == "--repeats" && has) a.repeats = std::atoi(argv[++i]);
    else if (s == "--host-repeats" && has) a.host_repeats = std::atoi(argv[++i]);
    else if (s == "--neighbour-frac" && has) a.frac = std::atof(argv[++i]);
    else if (s == "--volume" && has) a.volume = std::atof(argv[++i]);
    else if (s == "--sets" && has) a.sets = split(argv[++i], ',');
    else if (s == "--cases" && has) {
      a.cases.clear();
      for (const auto& c : split(argv[++i], ',')) {
        const auto ab = split(c, ':');
        if (ab.size() != 2) return false;
        a.cases.emplace_back(ab[0], ab[1]);
      }
    } else if (s.rfind("--", 0) != 0 && a.out.empty()) a.out = s;
    else return false;
  }
  for (const auto& s : a.sets)
    if (s != "touching" && s != "mix" && s != "rejected") return false;
  return !a.out.empty() && a.pairs > 0 && a.unique > 0 && a.repeats > 0 && a.host_repeats > 0 &&
         a.frac >= 0.0 && a.frac <= 1.0;
}

// Seeds: bench_narrow_phase seeds combination k (upper triangle of builtin_names(), sphere x polyhedron
// skipped) with 20261213 + 2k (touching) and + 2k + 1 (neighbours); the same here, so that the first
// pairs of those two sets are the CPU benchmark's. The mix set gets 20261213 + 1000 + k.
int combination_index(const std::string& a, const std::string& b) {
  const auto names = builtin_names();
  const auto ia = std::find(names.begin(), names.end(), a) - names.begin();
  const auto ib = std::find(names.begin(), names.end(), b) - names.begin();
  const long lo = std::min(ia, ib), hi = std::max(ia, ib);
  int k = 0;
  for (long i = 0; i < long(names.size()); ++i)
    for (long j = i; j < long(names.size()); ++j) {
      const bool si = names[size_t(i)] == "sphere", sj = names[size_t(j)] == "sphere";
      if (si != sj) continue;
      if (i == lo && j == hi) return k;
      ++k;
    }
  return k;
}

struct Row {
  std::string a, b, set, kernel;
  int unique = 0, pairs = 0;
  double gen_touching = 0.0, touching = 0.0;  // generated as touching / measured V > 0 (host)
  MeanSd dev_pps, host_ns, host_wall_ns;
  double max_rel_v = 0.0, max_rel_s = 0.0, max_dc_rel = 0.0;
  long mismatches = 0;
  long deferred = 0;  // edges kernel: poses left to the second pass (V = -1)
};

template <int K>
void run_kernel(Row& row, const Args& args, const Kokkos::View<Shape*, DevMem>& d_shapes,
                const Kokkos::View<Shape*, HostMem>& h_shapes, const Kokkos::View<PosePair*, DevMem>& d_poses,
                const Kokkos::View<PosePair*, HostMem>& h_poses, double L) {
  const int U = int(h_poses.extent(0)), N = row.pairs;
  Kokkos::View<double* [kOut], DevMem> d_out("d_out", size_t(N));
  Kokkos::View<double* [kOut], HostMem> h_out("h_out", size_t(U));
  const NarrowPhase<DevMem, K> fd{d_shapes, d_poses, d_out, U};
  const NarrowPhase<HostMem, K> fh{h_shapes, h_poses, h_out, U};
  const std::string label = std::string("narrow_phase_") + kernel_name(K);

  // device: two warm-up launches (module load, local-memory allocation), then timed repetitions
  for (int w = 0; w < 2; ++w) Kokkos::parallel_for(label, Kokkos::RangePolicy<DevExec>(0, N), fd);
  Kokkos::fence();
  std::vector<double> pps;
  for (int r = 0; r < args.repeats; ++r) {
    Kokkos::fence();
    Kokkos::Timer t;
    Kokkos::parallel_for(label, Kokkos::RangePolicy<DevExec>(0, N), fd);
    Kokkos::fence();
    pps.push_back(double(N) / t.seconds());
  }
  row.dev_pps = mean_sd(pps);

  // one host core: the same functor over the U unique poses
  Kokkos::parallel_for(label + "_host", Kokkos::RangePolicy<HostExec>(0, U), fh);  // warm-up
  HostExec().fence();
  std::vector<double> ns, wall;
  for (int r = 0; r < args.host_repeats; ++r) {
    HostExec().fence();
    Kokkos::Timer t;
    const double c0 = thread_cpu_s();
    Kokkos::parallel_for(label + "_host", Kokkos::RangePolicy<HostExec>(0, U), fh);
    HostExec().fence();
    const double c1 = thread_cpu_s();
    wall.push_back(1e9 * t.seconds() / double(U));
    ns.push_back(1e9 * (c1 - c0) / double(U));
  }
  row.host_ns = mean_sd(ns);
  row.host_wall_ns = mean_sd(wall);

  // agreement: every device row against the host row of the same pose
  auto m_out = Kokkos::create_mirror_view_and_copy(HostMem(), d_out);
  long touching = 0;
  for (int u = 0; u < U; ++u) {
    touching += h_out(u, 0) > 0.0;
    row.deferred += h_out(u, 0) < 0.0;
  }
  row.touching = double(touching) / double(U);
  auto rel = [](double d, double h) {
    const double s = std::max(std::fabs(d), std::fabs(h));
    return s > 0.0 ? std::fabs(d - h) / s : 0.0;
  };
  for (int i = 0; i < N; ++i) {
    const int u = i % U;
    row.max_rel_v = std::max(row.max_rel_v, rel(m_out(i, 0), h_out(u, 0)));
    const Vec3 sd{m_out(i, 4), m_out(i, 5), m_out(i, 6)}, sh{h_out(u, 4), h_out(u, 5), h_out(u, 6)};
    const double ns_ = std::max(norm(sd), norm(sh));
    if (ns_ > 0.0) row.max_rel_s = std::max(row.max_rel_s, norm(sd - sh) / ns_);
    const Vec3 cd{m_out(i, 1), m_out(i, 2), m_out(i, 3)}, ch{h_out(u, 1), h_out(u, 2), h_out(u, 3)};
    row.max_dc_rel = std::max(row.max_dc_rel, norm(cd - ch) / L);
    row.mismatches += (m_out(i, 0) > 0.0) != (h_out(u, 0) > 0.0);
  }
}

std::string device_description() {
  std::ostringstream o;
  o << DevExec::name() << " (concurrency " << DevExec::concurrency() << ")";
#if defined(KOKKOS_ENABLE_CUDA)
  cudaDeviceProp prop;
  int dev = 0;
  cudaGetDevice(&dev);
  if (cudaGetDeviceProperties(&prop, dev) == cudaSuccess)
    o << ", " << prop.name << ", " << prop.multiProcessorCount << " SMs, sm_" << prop.major << prop.minor << ", "
      << (prop.totalGlobalMem >> 20) << " MiB";
#endif
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  Kokkos::initialize(argc, argv);  // removes its own --kokkos-* arguments
  int rc = 0;
  {
    Args args;
    if (!parse(argc, argv, args)) {
      std::fprintf(stderr,
                   "usage: %s [--out DIR | DIR] [--pairs N] [--unique U] [--repeats R] [--host-repeats R]\n"
                   "          [--neighbour-frac F] [--cases a:b,c:d,...] [--sets touching,mix,rejected] "
                   "[--volume V]\n",
                   argv[0]);
      Kokkos::finalize();
      return 2;
    }
    mkdir(args.out.c_str(), 0755);
    const int U = std::min(args.unique, args.pairs);
    const int N = std::max(1, args.pairs / U) * U;  // a whole number of tiles
    const std::string dev = device_description();
    const std::string host = std::string(HostExec::name()) + " (concurrency " +
                             std::to_string(HostExec::concurrency()) + ")";
    std::printf("bench_narrow_phase_kk: device %s; host %s\n", dev.c_str(), host.c_str());
    std::printf("  %d pairs per launch (%d unique poses x %d), %d timed launches; host %d passes over %d poses;"
                " mix: neighbour fraction %.2f\n",
                N, U, N / U, args.repeats, args.host_repeats, U, args.frac);
    std::fflush(stdout);

    std::vector<Row> rows;
    for (const auto& ab : args.cases) {
      Shape A, B;
      try {
        A = make_builtin(ab.first, args.volume);
        B = make_builtin(ab.second, args.volume);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_narrow_phase_kk: %s\n", e.what());
        rc = 2;
        continue;
      }
      if (!supported_pair(A.kind, B.kind)) {
        std::printf("%s x %s: unsupported pair (sphere x polyhedron), skipped\n", ab.first.c_str(), ab.second.c_str());
        continue;
      }
      const bool convex = A.kind == SHAPE_CONVEX && B.kind == SHAPE_CONVEX;
      const bool single = A.npieces <= 1 && B.npieces <= 1;  // convex or sphere: pc[1] is enough
      const double L = std::cbrt(0.5 * (A.volume + B.volume));
      Kokkos::View<Shape*, DevMem> d_shapes("shapes", 2);
      auto h_shapes = Kokkos::create_mirror_view(HostMem(), d_shapes);
      h_shapes(0) = A;
      h_shapes(1) = B;
      Kokkos::deep_copy(d_shapes, h_shapes);
      Kokkos::View<Shape*, HostMem> h_shapes_own("h_shapes", 2);  // host kernel's own copy
      Kokkos::deep_copy(h_shapes_own, h_shapes);
      const int k = combination_index(ab.first, ab.second);
      for (const auto& set : args.sets) {
        const double frac = set == "touching" ? 0.0 : set == "rejected" ? 1.0 : args.frac;
        const uint64_t seed = set == "touching" ? 20261213u + 2u * uint64_t(k)
                              : set == "rejected" ? 20261213u + 2u * uint64_t(k) + 1u
                                                  : 20261213u + 1000u + uint64_t(k);
        Kokkos::Timer tg;
        const auto poses = pcore_bench::make_bed_poses(A, B, U, seed, frac);
        const double tgen = tg.seconds();
        Kokkos::View<PosePair*, HostMem> h_poses("h_poses", size_t(U));
        int gen_touching = 0;
        for (int u = 0; u < U; ++u) {
          h_poses(u) = PosePair{poses[size_t(u)].a, poses[size_t(u)].b};
          gen_touching += poses[size_t(u)].touching;
        }
        Kokkos::View<PosePair*, DevMem> d_poses("d_poses", size_t(U));
        Kokkos::deep_copy(d_poses, h_poses);
        for (int kern = KERNEL_PIECES; kern <= KERNEL_CLIP; ++kern) {
          if ((kern == KERNEL_CONVEX || kern == KERNEL_EDGES || kern == KERNEL_CLIP) && !convex) continue;
          if (kern == KERNEL_PIECES1 && !single) continue;
          Row row;
          row.a = ab.first;
          row.b = ab.second;
          row.set = set;
          row.kernel = kernel_name(kern);
          row.unique = U;
          row.pairs = N;
          row.gen_touching = double(gen_touching) / double(U);
          if (kern == KERNEL_PIECES)
            run_kernel<KERNEL_PIECES>(row, args, d_shapes, h_shapes_own, d_poses, h_poses, L);
          else if (kern == KERNEL_PIECES1)
            run_kernel<KERNEL_PIECES1>(row, args, d_shapes, h_shapes_own, d_poses, h_poses, L);
          else if (kern == KERNEL_CONVEX)
            run_kernel<KERNEL_CONVEX>(row, args, d_shapes, h_shapes_own, d_poses, h_poses, L);
          else if (kern == KERNEL_EDGES)
            run_kernel<KERNEL_EDGES>(row, args, d_shapes, h_shapes_own, d_poses, h_poses, L);
          else
            run_kernel<KERNEL_CLIP>(row, args, d_shapes, h_shapes_own, d_poses, h_poses, L);
          std::printf("%-9s x %-9s %-8s %-7s touching %.3f  device %9.4g pairs/s (sd %.2g)  host %7.1f ns/pair "
                      "(sd %.1f)  x%.0f  max rel dV %.1e dS %.1e  mismatches %ld  deferred %ld  (poses %.1f s)\n",
                      row.a.c_str(), row.b.c_str(), row.set.c_str(), row.kernel.c_str(), row.touching,
                      row.dev_pps.mean, row.dev_pps.sd, row.host_ns.mean, row.host_ns.sd,
                      row.dev_pps.mean * row.host_ns.mean * 1e-9, row.max_rel_v, row.max_rel_s, row.mismatches,
                      row.deferred, tgen);
          std::fflush(stdout);
          rows.push_back(row);
        }
      }
    }

    std::ostringstream csv, md;
    csv << "shape_a,shape_b,set,kernel,unique_poses,device_pairs,generated_touching_share,touching_share,"
           "device_pairs_per_s_mean,device_pairs_per_s_sd,host_ns_per_pair_mean,host_ns_per_pair_sd,"
           "host_wall_ns_per_pair_mean,host_wall_ns_per_pair_sd,device_vs_one_core,max_rel_diff_volume,"
           "max_rel_diff_area_vector,max_diff_centroid_over_L,contact_mismatches,deferred\n";
    md << "| A x B | set | touching | kernel | device pairs/s (sd) | host ns/pair (sd) | device / 1 core | "
          "max rel diff V | max rel diff S | mismatches | deferred |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : rows) {
      char line[1024];
      const double speed = r.dev_pps.mean * r.host_ns.mean * 1e-9;
      std::snprintf(line, sizeof line,
                    "%s,%s,%s,%s,%d,%d,%.4f,%.4f,%.6g,%.3g,%.2f,%.2f,%.2f,%.2f,%.1f,%.3e,%.3e,%.3e,%ld,%ld\n",
                    r.a.c_str(), r.b.c_str(), r.set.c_str(), r.kernel.c_str(), r.unique, r.pairs, r.gen_touching,
                    r.touching, r.dev_pps.mean, r.dev_pps.sd, r.host_ns.mean, r.host_ns.sd, r.host_wall_ns.mean,
                    r.host_wall_ns.sd, speed, r.max_rel_v, r.max_rel_s, r.max_dc_rel, r.mismatches, r.deferred);
      csv << line;
      std::snprintf(line, sizeof line,
                    "| %s x %s | %s | %.3f | %s | %.3g (%.1g) | %.0f (%.0f) | %.0f | %.1e | %.1e | %ld | %ld |\n",
                    r.a.c_str(), r.b.c_str(), r.set.c_str(), r.touching, r.kernel.c_str(), r.dev_pps.mean,
                    r.dev_pps.sd, r.host_ns.mean, r.host_ns.sd, speed, r.max_rel_v, r.max_rel_s, r.mismatches, r.deferred);
      md << line;
    }
    const std::string base = args.out + "/narrow_phase_kk";
    std::ofstream(base + ".csv") << csv.str();
    std::ofstream(base + ".md")
        << "# Narrow phase through Kokkos: device pairs/s and one host core ns/pair\n\n"
        << "Device: " << dev << ". Host: " << host << ", one core.\n\n"
        << "Each device figure: " << N << " pairs per parallel_for (" << U << " unique bed-like poses from "
        << "bench/narrow_phase/poses.h, tiled " << N / U << "x), mean (sample sd) of " << args.repeats
        << " launches after 2 warm-up launches, wall time between Kokkos::fence() calls. Host: the same functor "
        << "on " << host << " over the " << U << " poses, thread CPU time, mean (sd) of " << args.host_repeats
        << " passes. Kernels: `pieces` = pcore::overlap_pieces + contact_sum (the entry point of pair "
        << "polyhedron/volume/kk, PieceContact[64] on the stack), `pieces1` = the same with PieceContact[1] "
        << "(single-piece pairs), `convex` = pcore::overlap_convex (convex pairs), `edges` = "
        << "pcore::overlap_convex_edge_only (the edge kernel alone; 'deferred' = poses it leaves to a second pass), "
        << "`clip` = pcore::overlap_convex_path<kPathClipOnly> (the clipper alone). "
        << "Output per pair: V, centroid, area vector (7 doubles to a View). Sets: touching (all generated as "
        << "touching), mix (neighbour fraction " << args.frac << " of non-touching neighbours inside the bounding "
        << "spheres), rejected (all neighbours). 'touching' = measured share with V > 0. Max rel diff: over all "
        << N << " device results against the host result of the same pose (|d-h|/max(|d|,|h|); S by vector norm); "
        << "mismatches = pairs where device and host disagree on V > 0. Geometry only: no contact law, no "
        << "atomics, no neighbour list.\n\n"
        << md.str();
    std::printf("wrote %s.{md,csv}\n", base.c_str());
  }
  Kokkos::finalize();
  return rc;
}
