// polyhedron_core/vec.h -- 3-vectors and unit quaternions (plain data, host and device).
#pragma once
#include <cmath>
#include "polyhedron_core/config.h"

namespace pcore {

struct Vec3 {
  double x, y, z;
};

PCORE_FN Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
PCORE_FN Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
PCORE_FN Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
PCORE_FN Vec3 operator*(const Vec3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
PCORE_FN Vec3 operator*(double s, const Vec3& a) { return {a.x * s, a.y * s, a.z * s}; }
PCORE_FN Vec3& operator+=(Vec3& a, const Vec3& b) { a.x += b.x; a.y += b.y; a.z += b.z; return a; }
PCORE_FN Vec3& operator-=(Vec3& a, const Vec3& b) { a.x -= b.x; a.y -= b.y; a.z -= b.z; return a; }
PCORE_FN double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
PCORE_FN Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
PCORE_FN double norm2(const Vec3& a) { return dot(a, a); }
PCORE_FN double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

struct Quat {
  double w, x, y, z;
};

// Hamilton product a*b (apply b first, then a).
PCORE_FN Quat quat_mul(const Quat& a, const Quat& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
PCORE_FN Quat operator*(const Quat& a, const Quat& b) { return quat_mul(a, b); }
PCORE_FN Quat conj(const Quat& q) { return {q.w, -q.x, -q.y, -q.z}; }
PCORE_FN double quat_norm2(const Quat& q) { return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z; }
PCORE_FN Quat normalise(const Quat& q) {
  const double s = 1.0 / std::sqrt(quat_norm2(q));
  return {q.w * s, q.x * s, q.y * s, q.z * s};
}
PCORE_FN Quat normalize(const Quat& q) { return normalise(q); }
// Normalise a (w, x, y, z) array in place; false (and q untouched) when |q| is 0 or not finite.
PCORE_FN bool normalise_in_place(double* q) {
  const double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (!(n2 > 0.0) || !std::isfinite(n2)) return false;
  const Quat u = normalise(Quat{q[0], q[1], q[2], q[3]});
  q[0] = u.w; q[1] = u.x; q[2] = u.y; q[3] = u.z;
  return true;
}

// Row-major rotation matrix of a unit quaternion: world = R * body.
struct Mat3 {
  double m[3][3];
};
PCORE_FN Mat3 quat_to_matrix(const Quat& q) {
  const double ww = q.w * q.w, xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const double xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z, wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  Mat3 r;
  r.m[0][0] = ww + xx - yy - zz; r.m[0][1] = 2.0 * (xy - wz);     r.m[0][2] = 2.0 * (xz + wy);
  r.m[1][0] = 2.0 * (xy + wz);     r.m[1][1] = ww - xx + yy - zz; r.m[1][2] = 2.0 * (yz - wx);
  r.m[2][0] = 2.0 * (xz - wy);     r.m[2][1] = 2.0 * (yz + wx);     r.m[2][2] = ww - xx - yy + zz;
  return r;
}
PCORE_FN Vec3 mat_mul(const Mat3& r, const Vec3& v) {
  return {r.m[0][0] * v.x + r.m[0][1] * v.y + r.m[0][2] * v.z, r.m[1][0] * v.x + r.m[1][1] * v.y + r.m[1][2] * v.z,
          r.m[2][0] * v.x + r.m[2][1] * v.y + r.m[2][2] * v.z};
}
PCORE_FN Vec3 mat_mul_t(const Mat3& r, const Vec3& v) {
  return {r.m[0][0] * v.x + r.m[1][0] * v.y + r.m[2][0] * v.z, r.m[0][1] * v.x + r.m[1][1] * v.y + r.m[2][1] * v.z,
          r.m[0][2] * v.x + r.m[1][2] * v.y + r.m[2][2] * v.z};
}
// rotate(q, v) = R(q) v (body -> world); rotate_inv(q, v) = R(q)^T v (world -> body).
PCORE_FN Vec3 rotate(const Quat& q, const Vec3& v) { return mat_mul(quat_to_matrix(q), v); }
PCORE_FN Vec3 rotate_inv(const Quat& q, const Vec3& v) { return mat_mul_t(quat_to_matrix(q), v); }

}  // namespace pcore
