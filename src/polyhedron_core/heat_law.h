// polyhedron_core/heat_law.h -- contact conduction of SPEC §1.4 (paper eq. 5-7), one formula each.
#pragma once
#include <cmath>
#include "polyhedron_core/config.h"

namespace pcore {

// H_c = alpha lambda sqrt(A_c)  (W/K): conductance of a contact of area A_c (A_c = |S|, or the section
// area against a plate).
PCORE_FN double contact_conductance(double alpha, double lambda, double area) {
  return area > 0.0 ? alpha * lambda * std::sqrt(area) : 0.0;
}

// Conductivity of an unlike pair: the harmonic mean (equal values give the value itself).
PCORE_FN double harmonic_mean(double a, double b) { return (a + b > 0.0) ? 2.0 * a * b / (a + b) : 0.0; }

// Conductivity of a contact between materials of conductivities a and b (the harmonic mean; equal
// values exactly the value itself).
PCORE_FN double pair_conductivity(double a, double b) { return a == b ? a : harmonic_mean(a, b); }

// Heat flow into i from j: Q_ij = H (T_j - T_i).
PCORE_FN double heat_flow(double h, double ti, double tj) { return h * (tj - ti); }

// Explicit update (eq. 7): T += dt Q / (m c_p).
PCORE_FN double temperature_step(double t, double q, double dt, double heat_capacity) {
  return t + dt * q / heat_capacity;
}

// Stability check (SPEC §5): does diffusivity d of the atom tagged t replace the largest so far (dmax of
// tag tmax, 0 = none)? Ties go to the lower tag, so every rank count and thread order names one atom.
PCORE_FN bool larger_diffusivity(double d, long long t, double dmax, long long tmax) {
  return d > dmax || (d == dmax && d > 0.0 && (tmax == 0 || t < tmax));
}

}  // namespace pcore
