// hash_narrow_phase: A/B check of a kernel change, over the bed poses of all 21 polyhedral pairs
// (3000 touching + 3000 neighbours each, the seeds of bench_narrow_phase):
//   hash_narrow_phase hash              FNV-1a hash of every output bit of overlap_shape and of two passes
//                                       of overlap_pieces_cached (entries and caches); the poses are made
//                                       by this build's kernel (poses.h bisects on V > 0)
//   hash_narrow_phase gen POSES         writes the poses (make them with the OLD build)
//   hash_narrow_phase eval POSES OUT    per pose: overlap flag, V, S, scalar area, volume-only V -> OUT
//   hash_narrow_phase compare OUT1 OUT2 poses differing, overlap flags changed, max relative V and S
//                                       difference, max |dV| / V_A
// Build it once against the old headers (e.g. `git show main:src/polyhedron_core/...` into a folder,
// -I that folder first) and once against the new ones; see results/README.md.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "poses.h"
#include "polyhedron_core/builtin_host.h"

using namespace pcore;
using namespace pcore_bench;

namespace {

uint64_t g_hash = 1469598103934665603ull;
void mix(const void* p, size_t n) {
  const unsigned char* c = static_cast<const unsigned char*>(p);
  for (size_t i = 0; i < n; ++i) {
    g_hash ^= c[i];
    g_hash *= 1099511628211ull;
  }
}
void mix_contact(const Contact& c) {
  mix(&c.overlap, sizeof c.overlap);
  const double v[] = {c.volume,        c.centroid.x,    c.centroid.y,    c.centroid.z, c.area_vector.x,
                      c.area_vector.y, c.area_vector.z, c.contact_area,  c.normal.x,   c.normal.y,
                      c.normal.z,      c.surface_area,  c.moment_a.x,    c.moment_a.y, c.moment_a.z};
  mix(v, sizeof v);
}

constexpr int kRecord = 7;  // overlap, V, S (3), scalar area, volume-only V

int compare(const char* f1, const char* f2) {
  FILE* a = std::fopen(f1, "rb");
  FILE* b = std::fopen(f2, "rb");
  if (!a || !b) return 2;
  double x[kRecord], y[kRecord];
  long n = 0, differ = 0, flags = 0;
  double dv = 0.0, ds = 0.0, dva = 0.0;
  while (std::fread(x, sizeof x, 1, a) == 1 && std::fread(y, sizeof y, 1, b) == 1) {
    ++n;
    if (std::memcmp(x, y, sizeof x) != 0) ++differ;
    if (x[0] != y[0]) {
      ++flags;
      continue;
    }
    for (int k : {1, 6}) {
      const double s = std::fmax(std::fabs(x[k]), std::fabs(y[k]));
      if (s > 0.0) dv = std::fmax(dv, std::fabs(x[k] - y[k]) / s);
      dva = std::fmax(dva, std::fabs(x[k] - y[k]) / 0.125);  // the shapes' volume (make_builtin(.., 0.125))
    }
    const double sn = std::sqrt(x[2] * x[2] + x[3] * x[3] + x[4] * x[4]);
    const double d = std::sqrt((x[2] - y[2]) * (x[2] - y[2]) + (x[3] - y[3]) * (x[3] - y[3]) + (x[4] - y[4]) * (x[4] - y[4]));
    if (sn > 0.0) ds = std::fmax(ds, d / sn);
  }
  std::printf("poses %ld, differing %ld, overlap flag changed %ld, max rel dV %.3g, max |dS|/|S| %.3g, max |dV|/V_A %.3g\n",
              n, differ, flags, dv, ds, dva);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "hash";
  if (mode == "compare") return argc > 3 ? compare(argv[2], argv[3]) : 2;
  FILE* poses_file = nullptr;
  FILE* dump = nullptr;
  if (mode == "gen" && argc > 2) poses_file = std::fopen(argv[2], "wb");
  if (mode == "eval" && argc > 3) {
    poses_file = std::fopen(argv[2], "rb");
    dump = std::fopen(argv[3], "wb");
  }
  if (mode != "hash" && !poses_file) {
    std::fprintf(stderr, "usage: %s hash | gen POSES | eval POSES OUT | compare OUT1 OUT2\n", argv[0]);
    return 2;
  }
  const char* names[] = {"cube", "ttet", "biluna", "sphenome", "hexp", "crossp"};
  int k = 0;
  for (int ia = 0; ia < 6; ++ia)
    for (int ib = ia; ib < 6; ++ib, ++k) {
      const Shape A = make_builtin(names[ia], 0.125), B = make_builtin(names[ib], 0.125);
      for (int neighbours = 0; neighbours < 2; ++neighbours) {
        std::vector<PairPose> poses;
        if (mode == "eval") {
          int n = 0;
          if (std::fread(&n, sizeof n, 1, poses_file) != 1) return 1;
          poses.resize(size_t(n));
          if (std::fread(poses.data(), sizeof(PairPose), poses.size(), poses_file) != poses.size()) return 1;
        } else {
          poses = make_bed_poses(A, B, 3000, 20261213 + 2 * k + neighbours, neighbours ? 1.0 : 0.0);
        }
        if (mode == "gen") {
          const int n = int(poses.size());
          std::fwrite(&n, sizeof n, 1, poses_file);
          std::fwrite(poses.data(), sizeof(PairPose), poses.size(), poses_file);
          continue;
        }
        SeparationCache sc[kMaxPieces * kMaxPieces];
        PieceContact pc[kMaxPieces * kMaxPieces];
        for (const auto& p : poses) {
          const Contact c = overlap_shape(A, p.a, B, p.b);
          mix_contact(c);
          std::memset(sc, 0, sizeof sc);
          for (int rep = 0; rep < 2; ++rep) {
            const int n = overlap_pieces_cached(A, p.a, B, p.b, pc, kMaxPieces * kMaxPieces, sc, kMaxPieces);
            mix(&n, sizeof n);
            for (int i = 0; i < n; ++i) mix_contact(pc[i].c);
            for (const auto& s : sc) {
              mix(&s.plane, sizeof s.plane);
              mix(&s.axis, sizeof s.axis);
            }
          }
          if (dump) {
            const double rec[kRecord] = {double(c.overlap), c.volume, c.area_vector.x, c.area_vector.y,
                                         c.area_vector.z, c.surface_area, overlap_volume_shape(A, p.a, B, p.b)};
            std::fwrite(rec, sizeof rec, 1, dump);
          }
        }
      }
    }
  if (poses_file) std::fclose(poses_file);
  if (dump) std::fclose(dump);
  if (mode != "gen") std::printf("%016llx\n", static_cast<unsigned long long>(g_hash));
  return 0;
}
