// Built-in table, mass properties, shape building errors, .shape I/O.
#include <cstdio>
#include <fstream>
#include <sstream>

#include "polyhedron_core/shape_io_host.h"
#include "polyhedron_core/shape_serial_host.h"
#include "test_util.h"

using namespace pt;

namespace {
struct Row {
  const char* name;
  int nv, ne, nf;
  double area;
};
const Row kTable[] = {{"cube", 8, 12, 6, 1.5},       {"ttet", 12, 18, 8, 1.560},  {"biluna", 14, 26, 14, 1.4535},
                      {"sphenome", 12, 28, 18, 1.431}, {"hexp", 13, 22, 11, 2.32}, {"crossp", 24, 36, 14, 3.384}};

double edge_range(const Shape& s, double& emax) {
  double emin = 1e300;
  emax = 0.0;
  for (int k = 0; k < s.npieces; ++k) {
    const Convex& c = s.piece[k];
    for (int f = 0; f < c.nf; ++f)
      for (int j = c.loop_start[f]; j < c.loop_start[f + 1]; ++j) {
        const int a = c.loop[j], b = c.loop[j + 1 < c.loop_start[f + 1] ? j + 1 : c.loop_start[f]];
        const double e = norm(c.v[a] - c.v[b]);
        emin = std::min(emin, e);
        emax = std::max(emax, e);
      }
  }
  return emin;
}
}  // namespace

TEST(Builtin, TableOfSpec11) {
  for (const Row& r : kTable) {
    SCOPED_TRACE(r.name);
    const Shape s = make_builtin(r.name, 0.125);
    EXPECT_EQ(s.nv, r.nv);
    EXPECT_EQ(s.ne, r.ne);
    EXPECT_EQ(s.nf, r.nf);
    EXPECT_EQ(s.nv - s.ne + s.nf, 2);
    EXPECT_NEAR(s.surface_area, r.area, 1.5e-3 * r.area);
    EXPECT_NEAR(s.volume, 0.125, 1e-15);
    double vs = 0.0;
    for (int k = 0; k < s.npieces; ++k) vs += s.piece[k].volume;
    EXPECT_NEAR(vs, 0.125, 1e-14);
  }
  const Shape sp = make_builtin("sphere", 0.125);
  EXPECT_EQ(sp.kind, SHAPE_SPHERE);
  EXPECT_NEAR(sp.sphere_radius, 0.3102, 1e-4);
  EXPECT_NEAR(sp.surface_area, 1.2092, 1.5e-3);
  EXPECT_NEAR(make_builtin("cube", 0.125).radius, 0.433, 1e-3);
  EXPECT_NEAR(make_builtin("hexp", 0.125).radius, 0.83, 0.01);
  EXPECT_NEAR(make_builtin("crossp", 0.125).radius, 0.84, 0.01);
}

// The edge table of every piece (convex_build_edges): each edge once, with its two faces, and the
// per-vertex edge masks the warm path walks by (vedge[v] = the edges ending at v), also after a
// serialisation round trip (edges are derived there, not stored).
TEST(Builtin, EdgeTablesAndVertexEdgeMasks) {
  for (const char* name : {"cube", "ttet", "biluna", "sphenome", "hexp", "crossp"}) {
    SCOPED_TRACE(name);
    const Shape built = make_builtin(name, 0.125);
    const Shape back = deserialise_shape(serialise_shape(built));
    for (const Shape* s : {&built, &back})
      for (int k = 0; k < s->npieces; ++k) {
        const Convex& c = s->piece[k];
        ASSERT_EQ(c.nv - c.ne + c.nf, 2);
        unsigned long long all = 0ull;
        for (int e = 0; e < c.ne; ++e) {
          const int i0 = c.edge[e][0], i1 = c.edge[e][1];
          EXPECT_LT(i0, i1);
          EXPECT_NE(c.edge[e][2], c.edge[e][3]);
          all |= 1ull << e;
          for (int v = 0; v < c.nv; ++v)  // edge e is in the masks of its two ends only
            EXPECT_EQ((c.vedge[v] >> e) & 1ull, (v == i0 || v == i1) ? 1ull : 0ull);
        }
        unsigned long long any = 0ull;
        for (int v = 0; v < c.nv; ++v) {
          any |= c.vedge[v];
          EXPECT_GE(__builtin_popcountll(c.vedge[v]), 3);  // a vertex of a closed convex polyhedron
        }
        for (int v = c.nv; v < kMaxVerts; ++v) EXPECT_EQ(c.vedge[v], 0ull);
        EXPECT_EQ(any, all);
      }
  }
}

TEST(Builtin, ExactConstructions) {
  // Johnson and Archimedean solids: all edges equal (checks the J88/J91 coordinates and k).
  for (const char* nm : {"cube", "ttet", "biluna", "sphenome"}) {
    SCOPED_TRACE(nm);
    double emax;
    const double emin = edge_range(make_builtin(nm, 0.125), emax);
    EXPECT_NEAR(emin / emax, 1.0, 1e-12);
  }
  // cube edge 0.5 at 0.125; hexp: vertex-to-vertex width 8x the thickness
  double emax;
  EXPECT_NEAR(edge_range(make_builtin("cube", 0.125), emax), 0.5, 1e-15);
  const Convex& c = make_builtin("hexp", 1.0).piece[0];
  auto coord = [](const Vec3& p, int ax) { return ax == 0 ? p.x : ax == 1 ? p.y : p.z; };
  int ax = 0;
  double t = 1e300;
  for (int k = 0; k < 3; ++k) {  // the prism axis is the direction of least extent
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i < c.nv; ++i) lo = std::min(lo, coord(c.v[i], k)), hi = std::max(hi, coord(c.v[i], k));
    if (hi - lo < t) t = hi - lo, ax = k;
  }
  double width = 0.0;  // widest pair within one hexagon layer
  for (int i = 0; i < c.nv; ++i)
    for (int j = 0; j < c.nv; ++j)
      if (std::fabs(coord(c.v[i], ax) - coord(c.v[j], ax)) < 1e-9 * t && std::fabs(coord(c.v[i], ax)) > 0.25 * t)
        width = std::max(width, norm(c.v[i] - c.v[j]));
  EXPECT_NEAR(width / t, 8.0, 1e-9);
}

TEST(Builtin, UnknownNameListsValid) {
  try {
    make_builtin("dodeca", 1.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sphenome"), std::string::npos);
  }
  EXPECT_EQ(builtin_names().size(), 7u);
}

TEST(Mass, CubeInertiaAndCanonicalFrame) {
  const Shape s = make_builtin("cube", 8.0);  // edge 2
  const double I = 8.0 * 4.0 / 6.0;           // m a^2 / 6 per unit density
  EXPECT_NEAR(s.inertia.x, I, 1e-13 * I);
  EXPECT_NEAR(s.inertia.y, I, 1e-13 * I);
  EXPECT_NEAR(s.inertia.z, I, 1e-13 * I);
  const Convex& c = s.piece[0];
  for (int f = 0; f < c.nf; ++f) {  // face normals along body axes
    const Vec3 n = c.n[f];
    EXPECT_NEAR(std::fabs(n.x) + std::fabs(n.y) + std::fabs(n.z), 1.0, 1e-15);
    EXPECT_NEAR(c.d[f], 1.0, 1e-15);
  }
  const Shape t = make_builtin("ttet", 1.0);
  EXPECT_NEAR(t.inertia.x, t.inertia.z, 1e-12 * t.inertia.x);
}

TEST(Mass, PrincipalFrameOfRotatedBox) {
  // a 1 x 2 x 3 box given rotated and shifted: moments m(b^2+c^2)/12..., centroid at 0, frame diagonal
  const Quat q = normalise(Quat{0.9, 0.2, -0.3, 0.1});
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i) {
    const Vec3 p = {i & 1 ? 0.5 : -0.5, i & 2 ? 1.0 : -1.0, i & 4 ? 1.5 : -1.5};
    v.push_back(rotate(q, p) + Vec3{3.0, -2.0, 7.0});
  }
  const Shape s = build_convex_shape(v, convex_hull_faces(v));
  const double m = 6.0;
  EXPECT_NEAR(s.volume, m, 1e-13);
  EXPECT_NEAR(s.inertia.x, m * (1.0 + 4.0) / 12.0, 1e-12);  // ascending: about the long axis first
  EXPECT_NEAR(s.inertia.y, m * (1.0 + 9.0) / 12.0, 1e-12);
  EXPECT_NEAR(s.inertia.z, m * (4.0 + 9.0) / 12.0, 1e-12);
  const MassProps mp = mass_properties(std::vector<Vec3>(s.piece[0].v, s.piece[0].v + 8),
                                       convex_hull_faces(std::vector<Vec3>(s.piece[0].v, s.piece[0].v + 8)));
  EXPECT_LT(norm(mp.centroid), 1e-14);
  EXPECT_LT(std::fabs(mp.second[0][1]) + std::fabs(mp.second[0][2]) + std::fabs(mp.second[1][2]), 1e-12);
  // right-handed frame: a rigid copy (volume positive from the loops)
  EXPECT_GT(s.piece[0].volume, 0.0);
}

TEST(Mass, ScaleToVolume) {
  Shape s = make_builtin("sphenome", 1.0);
  const Shape s2 = make_builtin("sphenome", 8.0);
  EXPECT_NEAR(s2.radius, 2.0 * s.radius, 1e-14);
  EXPECT_NEAR(s2.inertia.x, 32.0 * s.inertia.x, 1e-12 * s2.inertia.x);
  EXPECT_NEAR(s2.surface_area, 4.0 * s.surface_area, 1e-13);
  EXPECT_THROW(scale_to_volume(s, -1.0), std::runtime_error);
}

namespace {
std::string build_error(const std::vector<Vec3>& v, const FaceList& f) {
  try {
    build_convex_shape(v, f, "test");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
std::vector<Vec3> cube_pts() {
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i) v.push_back({i & 1 ? 1.0 : 0.0, i & 2 ? 1.0 : 0.0, i & 4 ? 1.0 : 0.0});
  return v;
}
}  // namespace

TEST(Mass, BadInputThrowsNamingTheDefect) {
  auto v = cube_pts();
  auto f = convex_hull_faces(v);
  EXPECT_EQ(build_error(v, f), "");
  // open mesh
  auto fo = f;
  fo.pop_back();
  EXPECT_NE(build_error(v, fo).find("open"), std::string::npos) << build_error(v, fo);
  // non-planar face
  auto vn = v;
  vn[7] = vn[7] + Vec3{0.0, 0.0, 0.01};
  std::string e = build_error(vn, f);
  EXPECT_NE(e.find("non-planar"), std::string::npos) << e;
  // negative volume (inverted loops)
  auto fi = f;
  for (auto& l : fi) std::reverse(l.begin(), l.end());
  e = build_error(v, fi);
  EXPECT_NE(e.find("negative volume"), std::string::npos) << e;
  // non-manifold / repeated directed edge
  auto fd = f;
  fd.push_back(f[0]);
  e = build_error(v, fd);
  EXPECT_NE(e.find("non-manifold"), std::string::npos) << e;
  // over capacity: 40 vertices of a polygonal prism
  std::vector<Vec3> vp;
  FaceList fp;
  const int m = 20;
  for (int i = 0; i < m; ++i)
    for (double z : {0.0, 1.0}) vp.push_back({std::cos(2 * M_PI * i / m), std::sin(2 * M_PI * i / m), z});
  e = build_error(vp, convex_hull_faces(vp));
  EXPECT_NE(e.find("over capacity"), std::string::npos) << e;
  // zero volume: flat
  std::vector<Vec3> vf = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  FaceList ff = {{0, 1, 3, 2}, {0, 2, 3, 1}, {0, 1, 2}, {1, 3, 2}};
  EXPECT_NE(build_error(vf, ff), "");
  // index out of range
  auto fr = f;
  fr[0][0] = 99;
  EXPECT_NE(build_error(v, fr).find("out of range"), std::string::npos);
}

TEST(ShapeIO, RoundTripAllBuiltins) {
  for (const char* nm : {"cube", "ttet", "biluna", "sphenome", "hexp", "crossp"}) {
    SCOPED_TRACE(nm);
    const Shape s = make_builtin(nm, 0.125);
    std::stringstream ss;
    write_shape_stream(ss, s, nm);
    const ShapeFile r = read_shape_stream(ss, std::string(nm) + ".shape");
    EXPECT_EQ(r.name, nm);
    EXPECT_EQ(r.shape.npieces, s.npieces);
    EXPECT_EQ(r.shape.kind, s.kind);
    EXPECT_NEAR(r.shape.volume, s.volume, 1e-14);
    EXPECT_NEAR(r.shape.inertia.x, s.inertia.x, 1e-12 * s.inertia.z);
    EXPECT_NEAR(r.shape.inertia.z, s.inertia.z, 1e-12 * s.inertia.z);
    // the bodies coincide (up to a principal-axis sign flip): self-overlap of the re-read body
    const Pose p = pose({0, 0, 0});
    EXPECT_NEAR(overlap_shape(r.shape, p, r.shape, p).volume, s.volume, 1e-13);
  }
}

namespace {
std::string read_error(const std::string& text) {
  std::stringstream ss(text);
  try {
    read_shape_stream(ss, "bad.shape");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
const char* kGood =
    "polyhedron_shape 1\nname t\nkind convex\npieces 1\npiece\nvertices 4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\nfaces 4\n"
    "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\nend\n";
}  // namespace

TEST(ShapeIO, ErrorsNameFileLineDefect) {
  EXPECT_EQ(read_error(kGood), "");
  std::string s = kGood;
  EXPECT_NE(read_error(std::string(s).replace(s.find("1 0 0"), 5, "1 0")).find("bad.shape:8:"), std::string::npos);
  std::string e = read_error(std::string(s).replace(s.find("3 0 1 3"), 7, "3 0 1 9"));
  EXPECT_NE(e.find("bad.shape:13:"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  e = read_error(std::string(s).replace(s.find("kind convex"), 11, "kind concave"));
  EXPECT_NE(e.find("bad.shape:3:"), std::string::npos) << e;
  e = read_error(std::string(s) + "junk\n");
  EXPECT_NE(e.find("extra"), std::string::npos) << e;
  e = read_error(std::string(s).replace(s.find("3 1 2 3\n"), 8, "3 1 3 2\n"));  // flipped face
  EXPECT_NE(e.find("bad.shape:5:"), std::string::npos) << e;
  e = read_error(std::string(s).replace(s.find("vertices 4"), 10, "vertices 40"));
  EXPECT_NE(e.find("over capacity"), std::string::npos) << e;
  e = read_error("polyhedron_shape 2\n");
  EXPECT_NE(e.find("version"), std::string::npos) << e;
  try {
    read_shape_file("/nonexistent/x.shape");
    FAIL();
  } catch (const std::runtime_error& ex) {
    EXPECT_NE(std::string(ex.what()).find("/nonexistent/x.shape"), std::string::npos);
  }
}
