#!/usr/bin/env python3
"""Restitution of a 1-DOF impact under the volume law (SPEC §1.3, §5), by quadrature (RK4).

  m* d'' = -k_v V(d) - 2 zeta sqrt(k_v A_c(d) m*) d',  V = c_V d^p,  A_c = c_A d^(p-1)

Edge-on (90-degree edge of a cube into a face, edge length a): V = a d^2, A_c = 2 a d (p = 2).
Vertex-on (cube corner along its body diagonal into a face): V = (sqrt 3 / 2) d^3, A_c = (3 sqrt 3 / 2) d^2
(p = 3; vertex-on for completeness). In units d = L u, t = T s with T^2 = m*/(k_v c_V L^(p-1)) the equation is
  u'' = -u^p - 2 zeta sqrt(c_A/c_V) u^((p-1)/2) u',  u(0) = 0, u'(0) = 1,
independent of the impact speed; e = -u'(end of contact). Prints a LAMMPS line
  variable eref equal E
for the deck to include. Usage: pair_impact_quadrature.py e {edge|vertex} [nsteps]
"""
import math
import sys


def restitution(e, kind, n=40000):
    zeta = -math.log(e) / math.sqrt(math.pi ** 2 + math.log(e) ** 2) if e < 1 else 0.0
    if kind == "edge":
        p, ratio = 2.0, 2.0          # c_A / c_V = 2a / a
    else:
        p, ratio = 3.0, 3.0          # (3 sqrt3/2) / (sqrt3/2)
    c = 2.0 * zeta * math.sqrt(ratio)

    def acc(u, w):
        if u <= 0.0:
            return 0.0
        return -u ** p - c * u ** ((p - 1) / 2) * w

    # contact time scale of the undamped problem is O(1): step until u returns to 0
    h = 10.0 / n
    u, w = 0.0, 1.0
    for _ in range(100 * n):
        k1u, k1w = w, acc(u, w)
        k2u, k2w = w + 0.5 * h * k1w, acc(u + 0.5 * h * k1u, w + 0.5 * h * k1w)
        k3u, k3w = w + 0.5 * h * k2w, acc(u + 0.5 * h * k2u, w + 0.5 * h * k2w)
        k4u, k4w = w + h * k3w, acc(u + h * k3u, w + h * k3w)
        un = u + h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u)
        wn = w + h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w)
        if un <= 0.0 and w < 0.0:
            # linear interpolation of w to the crossing u = 0
            frac = u / (u - un)
            return -(w + frac * (wn - w))
        u, w = un, wn
    raise RuntimeError("no separation")


if __name__ == "__main__":
    e = float(sys.argv[1])
    kind = sys.argv[2]
    n = int(sys.argv[3]) if len(sys.argv) > 3 else 40000
    print(f"variable eref equal {restitution(e, kind, n):.12g}")
