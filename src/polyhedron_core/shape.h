// polyhedron_core/shape.h -- shape data (plain, fixed capacity, host and device).
#pragma once
#include "polyhedron_core/vec.h"

namespace pcore {

// One convex piece. Face f: outward unit normal n[f], plane n[f].x = d[f], vertex loop
// loop[loop_start[f] .. loop_start[f+1]) counter-clockwise seen from outside.
// Vertices in the BODY frame (principal frame, origin at the body centroid).
struct Convex {
  int nv, nf;
  Vec3 v[kMaxVerts];
  Vec3 n[kMaxFaces];
  double d[kMaxFaces];
  int loop_start[kMaxFaces + 1];
  int loop[kMaxLoop];
  double volume;
  Vec3 centroid;  // the piece's own centroid in the body frame (0 for a single convex body)
  double radius;  // max |v| about the BODY origin
  // Edges (derived from the loops by convex_build_edges): edge[e] = {i0, i1, the face whose loop runs
  // i0 -> i1, the face running i1 -> i0}, i0 < i1. ne = 0: not built (the edge kernel is not used).
  int ne;
  unsigned char edge[kMaxEdges][4];
  // vedge[v] bit e: vertex v is an end of edge e (convex_build_edges; the warm path's edge set)
  unsigned long long vedge[kMaxVerts];
  // max |v.k| over the vertices per body axis: a box about the body origin holding the piece, tighter
  // than the bounding sphere for flat and elongated pieces (convex_build_box; zero: not built)
  Vec3 box;
};

// The vertex after loop entry k of face f (cyclic).
static_assert(kMaxEdges <= 64, "edge sets are 64-bit masks");

PCORE_FN int loop_next(const Convex& c, int f, int k) {
  return c.loop[k + 1 < c.loop_start[f + 1] ? k + 1 : c.loop_start[f]];
}

// Fills the edge table from the face loops; ne = 0 unless every edge has both faces (closed surface).
PCORE_FN void convex_build_edges(Convex& c) {
  c.ne = 0;
  for (int v = 0; v < kMaxVerts; ++v) c.vedge[v] = 0ull;
  int ne = 0;
  for (int f = 0; f < c.nf; ++f)
    for (int k = c.loop_start[f]; k < c.loop_start[f + 1]; ++k) {
      const int a = c.loop[k], b = loop_next(c, f, k);
      if (a > b) continue;  // listed from the face running b -> a
      int twin = -1;
      for (int g = 0; g < c.nf && twin < 0; ++g)
        for (int l = c.loop_start[g]; l < c.loop_start[g + 1]; ++l)
          if (c.loop[l] == b && loop_next(c, g, l) == a) twin = g;
      if (twin < 0 || a == b || ne == kMaxEdges) return;
      c.edge[ne][0] = (unsigned char)a;
      c.edge[ne][1] = (unsigned char)b;
      c.edge[ne][2] = (unsigned char)f;
      c.edge[ne][3] = (unsigned char)twin;
      c.vedge[a] |= 1ull << ne;
      c.vedge[b] |= 1ull << ne;
      ++ne;
    }
  c.ne = ne;
}

// Fills c.box from the vertices (derived, like the edge table).
PCORE_FN void convex_build_box(Convex& c) {
  c.box = {0.0, 0.0, 0.0};
  for (int i = 0; i < c.nv; ++i) {
    const double x = std::fabs(c.v[i].x), y = std::fabs(c.v[i].y), z = std::fabs(c.v[i].z);
    c.box.x = x > c.box.x ? x : c.box.x;
    c.box.y = y > c.box.y ? y : c.box.y;
    c.box.z = z > c.box.z ? z : c.box.z;
  }
}

enum ShapeKind { SHAPE_CONVEX = 0, SHAPE_COMPOUND = 1, SHAPE_SPHERE = 2 };

struct Shape {
  int kind;
  int npieces;
  Convex piece[kMaxPieces];
  double sphere_radius;
  double volume;
  Vec3 inertia;  // principal moments per unit density
  double radius;  // bounding radius about the body origin
  double surface_area;
  int nv, ne, nf;  // counts of the whole body's boundary
};

// q rotates body frame -> world; x = world position of the body origin (centroid).
struct Pose {
  Vec3 x;
  Quat q;
};

}  // namespace pcore
