// polyhedron_core/config.h -- function qualifier and fixed capacities of the geometry core.
// Header-only; no LAMMPS types. Include Kokkos_Core.hpp first to get device-callable kernels.
#pragma once

#if defined(KOKKOS_INLINE_FUNCTION)
#define PCORE_FN KOKKOS_INLINE_FUNCTION
#else
#define PCORE_FN inline
#endif

// Host builds: the per-face clipping helpers are forced inline into the kernels (gcc otherwise
// outlines them; each call costs more than their loop bodies for the small polygons of a contact).
#if defined(__GNUC__) && !defined(__CUDACC__)
#define PCORE_KERNEL_INLINE __attribute__((always_inline))
#else
#define PCORE_KERNEL_INLINE
#endif

// CUDA: the geometry entry points the pair kernels call are forced inline. In sessions 12-15 nvcc
// outlined overlap_pieces_cached<kPathEdgeFirst, false> (called from the convex and the compound
// kernels): a real call per pair, its arguments and the caller's live values through local memory,
// without the caller's constants (max_out, stride). Suspected of a 3.3x slower fused convex kernel on
// an H200; measured in session 18 (H100): not the cause, the rate did not change (docs/dev/kokkos.md).
// Kept: a call per pair cannot help either.
// scripts/check_cuda_compile.sh fails when nvcc outlines a pcore function or a kernel member again.
#if defined(__CUDACC__) && defined(KOKKOS_FORCEINLINE_FUNCTION)
#define PCORE_ENTRY_FN KOKKOS_FORCEINLINE_FUNCTION
#else
#define PCORE_ENTRY_FN PCORE_FN
#endif

namespace pcore {
constexpr int kMaxVerts = 32;   // vertices of one convex piece
constexpr int kMaxFaces = 32;   // faces of one convex piece (<= 32: face sets are 32-bit masks)
constexpr int kMaxLoop = 192;   // total face-loop indices of one convex piece
constexpr int kMaxEdges = kMaxVerts + kMaxFaces - 2;  // edges of one convex piece (Euler: V - E + F = 2)
constexpr int kMaxPieces = 8;   // convex pieces of a compound
// Polygon buffer of the clipper: a face (<= kMaxVerts vertices) gains at most one vertex per plane.
constexpr int kMaxPoly = kMaxVerts + kMaxFaces + 2;
}  // namespace pcore
