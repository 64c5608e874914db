/* fix ID group nve/polyhedron/kk (also /kk/device, /kk/host): fix nve/polyhedron on Kokkos views.
   The same velocity-Verlet + NO_SQUISH step, from the same core functions (pcore::rigid_half_kick,
   rigid_drift, rigid_free_rotate in polyhedron_core/rigid.h) inside a Kokkos kernel, on the data of
   atom_style polyhedron/kk. Argument checks, inertia table, atom checks and the scalar (rotational
   kinetic energy, computed on the host) are FixNVEPolyhedron's. */
#ifdef FIX_CLASS
// clang-format off
FixStyle(nve/polyhedron/kk,FixNVEPolyhedronKokkos<LMPDeviceType>);
FixStyle(nve/polyhedron/kk/device,FixNVEPolyhedronKokkos<LMPDeviceType>);
FixStyle(nve/polyhedron/kk/host,FixNVEPolyhedronKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_FIX_NVE_POLYHEDRON_KOKKOS_H
#define LMP_FIX_NVE_POLYHEDRON_KOKKOS_H

#include "kokkos_type.h"    // first: Kokkos_Core.hpp makes the core's PCORE_FN device-callable

#include "atom_vec_polyhedron_kokkos.h"
#include "fix_nve_polyhedron.h"

namespace LAMMPS_NS {

template <class DeviceType> class FixNVEPolyhedronKokkos : public FixNVEPolyhedron {
 public:
  FixNVEPolyhedronKokkos(class LAMMPS *, int, char **);
  void init() override;
  void initial_integrate(int) override;
  void final_integrate() override;
  double compute_scalar() override;

 private:
  class AtomVecPolyhedronKokkos *avecKK;
  PolyhedronKK::tdual_double3 k_inertia;    // [type][3], the base class's inertia table
};

}    // namespace LAMMPS_NS

#endif
#endif
