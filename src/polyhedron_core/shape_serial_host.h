// polyhedron_core/shape_serial_host.h -- exact text serialisation of a whole Shape as one token
// (no blanks), for restart files: every field of Shape and of its pieces is written (%.17g, which
// round-trips doubles exactly), so the shape read back is bit-identical to the one written, with no
// recomputation of mass properties or principal frame. Format "pshape1,<fields...>", comma-separated.
#pragma once
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "polyhedron_core/shape.h"

namespace pcore {

namespace detail {
inline void ser_put(std::string& s, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, ",%.17g", v);
  s += buf;
}
inline void ser_put(std::string& s, int v) { s += "," + std::to_string(v); }
inline void ser_put(std::string& s, const Vec3& v) {
  ser_put(s, v.x);
  ser_put(s, v.y);
  ser_put(s, v.z);
}

struct SerReader {
  const char* p;
  const char* end;
  std::string next() {
    if (p >= end || *p != ',') throw std::runtime_error("serialised shape: truncated");
    ++p;
    const char* q = p;
    while (p < end && *p != ',') ++p;
    return std::string(q, p);
  }
  double num() {
    const std::string t = next();
    char* e = nullptr;
    const double v = std::strtod(t.c_str(), &e);
    if (t.empty() || *e != '\0' || !std::isfinite(v)) throw std::runtime_error("serialised shape: bad number '" + t + "'");
    return v;
  }
  int integer(int lo, int hi) {
    const std::string t = next();
    char* e = nullptr;
    const long v = std::strtol(t.c_str(), &e, 10);
    if (t.empty() || *e != '\0' || v < lo || v > hi)
      throw std::runtime_error("serialised shape: integer '" + t + "' out of range [" + std::to_string(lo) + ", " +
                               std::to_string(hi) + "]");
    return int(v);
  }
  Vec3 vec() {
    const double x = num(), y = num(), z = num();
    return {x, y, z};
  }
};
}  // namespace detail

inline std::string serialise_shape(const Shape& sh) {
  std::string s = "pshape1";
  using detail::ser_put;
  ser_put(s, sh.kind);
  ser_put(s, sh.npieces);
  ser_put(s, sh.sphere_radius);
  ser_put(s, sh.volume);
  ser_put(s, sh.inertia);
  ser_put(s, sh.radius);
  ser_put(s, sh.surface_area);
  ser_put(s, sh.nv);
  ser_put(s, sh.ne);
  ser_put(s, sh.nf);
  for (int k = 0; k < sh.npieces; ++k) {
    const Convex& c = sh.piece[k];
    ser_put(s, c.nv);
    ser_put(s, c.nf);
    for (int i = 0; i < c.nv; ++i) ser_put(s, c.v[i]);
    for (int f = 0; f < c.nf; ++f) ser_put(s, c.n[f]);
    for (int f = 0; f < c.nf; ++f) ser_put(s, c.d[f]);
    for (int f = 0; f <= c.nf; ++f) ser_put(s, c.loop_start[f]);
    for (int j = 0; j < c.loop_start[c.nf]; ++j) ser_put(s, c.loop[j]);
    ser_put(s, c.volume);
    ser_put(s, c.centroid);
    ser_put(s, c.radius);
  }
  return s;
}

// Inverse of serialise_shape; throws std::runtime_error on any malformed or out-of-capacity field.
inline Shape deserialise_shape(const std::string& text) {
  const std::string magic = "pshape1";
  if (text.compare(0, magic.size(), magic) != 0) throw std::runtime_error("serialised shape: missing 'pshape1' header");
  detail::SerReader r{text.c_str() + magic.size(), text.c_str() + text.size()};
  Shape sh{};
  sh.kind = r.integer(SHAPE_CONVEX, SHAPE_SPHERE);
  sh.npieces = r.integer(0, kMaxPieces);
  sh.sphere_radius = r.num();
  sh.volume = r.num();
  sh.inertia = r.vec();
  sh.radius = r.num();
  sh.surface_area = r.num();
  sh.nv = r.integer(0, 1 << 20);
  sh.ne = r.integer(0, 1 << 20);
  sh.nf = r.integer(0, 1 << 20);
  for (int k = 0; k < sh.npieces; ++k) {
    Convex& c = sh.piece[k];
    c.nv = r.integer(0, kMaxVerts);
    c.nf = r.integer(0, kMaxFaces);
    for (int i = 0; i < c.nv; ++i) c.v[i] = r.vec();
    for (int f = 0; f < c.nf; ++f) c.n[f] = r.vec();
    for (int f = 0; f < c.nf; ++f) c.d[f] = r.num();
    int prev = 0;
    for (int f = 0; f <= c.nf; ++f) prev = c.loop_start[f] = r.integer(f == 0 ? 0 : prev, kMaxLoop);
    for (int j = 0; j < c.loop_start[c.nf]; ++j) c.loop[j] = r.integer(0, c.nv > 0 ? c.nv - 1 : 0);
    convex_build_edges(c);  // derived, not stored
    convex_build_box(c);
    c.volume = r.num();
    c.centroid = r.vec();
    c.radius = r.num();
  }
  if (r.p != r.end) throw std::runtime_error("serialised shape: extra fields");
  if (!(sh.volume > 0.0)) throw std::runtime_error("serialised shape: volume must be positive");
  return sh;
}

}  // namespace pcore
