/* fix ID group wall/polyhedron/kk ... (also /kk/device, /kk/host): fix wall/polyhedron with its force
   loop on the Kokkos device (atom_style polyhedron/kk, -sf kk). This class IS a FixWallPolyhedron
   (arguments, checks, time-step test, outputs, exchange and restart of the history are that one
   implementation); the kernel runs the CPU loop body for one atom per thread: the same
   pcore::overlap_pieces_halfspace and pcore::contact_law calls in the same order, so the forces are
   bit-for-bit those of the CPU fix. The per-atom history lives in a DualView whose host side is the
   base class's `history` array: the kernel works on the device side, the host-side functions of the
   base (copy for sorting, exchange, restart) sync it to the host first and mark it modified there.
   Outputs (wall forces, touching counts, energy) are a parallel reduction into device memory, copied
   to the host only when thermo or a compute asks for them (compute_scalar/vector): no wait for the
   device in the time step. */
#ifdef FIX_CLASS
// clang-format off
FixStyle(wall/polyhedron/kk,FixWallPolyhedronKokkos<LMPDeviceType>);
FixStyle(wall/polyhedron/kk/device,FixWallPolyhedronKokkos<LMPDeviceType>);
FixStyle(wall/polyhedron/kk/host,FixWallPolyhedronKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_FIX_WALL_POLYHEDRON_KOKKOS_H
#define LMP_FIX_WALL_POLYHEDRON_KOKKOS_H

#include "atom_vec_polyhedron_kokkos.h"    // first: Kokkos before the core (device-callable PCORE_FN)
#include "fix_wall_polyhedron.h"
#include "kokkos_type.h"

namespace LAMMPS_NS {

// The fix's outputs of one step: per wall fx fy fz and the touching count, then the energy.
struct FixWallPolyhedronOut {
  double v[FixWallPolyhedron::kMaxWalls * FixWallPolyhedron::kOut + 1];
  KOKKOS_INLINE_FUNCTION FixWallPolyhedronOut()
  {
    for (int k = 0; k < FixWallPolyhedron::kMaxWalls * FixWallPolyhedron::kOut + 1; k++) v[k] = 0.0;
  }
  KOKKOS_INLINE_FUNCTION void operator+=(const FixWallPolyhedronOut &o)
  {
    for (int k = 0; k < FixWallPolyhedron::kMaxWalls * FixWallPolyhedron::kOut + 1; k++) v[k] += o.v[k];
  }
  KOKKOS_INLINE_FUNCTION void operator+=(const volatile FixWallPolyhedronOut &o) volatile
  {
    for (int k = 0; k < FixWallPolyhedron::kMaxWalls * FixWallPolyhedron::kOut + 1; k++) v[k] += o.v[k];
  }
};

template <class DeviceType> struct FixWallPolyhedronKernel {
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;
  typedef FixWallPolyhedronOut value_type;

  typename AT::t_x_array_randomread x;
  typename AT::t_v_array_randomread v, angmom;
  Kokkos::View<const double *[4], Kokkos::LayoutRight, DeviceType, Kokkos::MemoryTraits<Kokkos::RandomAccess>> quat;
  typename AT::t_f_array f, torque;
  typename AT::t_int_1d_randomread type, mask;
  typename AT::t_float_1d_randomread rmass;
  typename AT::t_float_2d history;
  Kokkos::View<const pcore::Shape *, DeviceType> shape;
  Kokkos::View<const int *, DeviceType> type_shape;
  Kokkos::View<const double *, DeviceType> type_aref;
  Kokkos::View<const double *[3], DeviceType> type_inertia;
  pcore::LawParams law;
  int nwall, npmax, groupbit, history_update;
  int wallwhich[FixWallPolyhedron::kMaxWalls];
  double wall_coord[FixWallPolyhedron::kMaxWalls];
  double dt;

  KOKKOS_INLINE_FUNCTION void operator()(const int i, FixWallPolyhedronOut &out) const;
};

template <class DeviceType> class FixWallPolyhedronKokkos : public FixWallPolyhedron {
 public:
  typedef DeviceType device_type;
  FixWallPolyhedronKokkos(class LAMMPS *, int, char **);
  ~FixWallPolyhedronKokkos() override;
  void init() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  double compute_scalar() override;
  double compute_vector(int) override;

 protected:
  class AtomVecPolyhedronKokkos *avecKK;
  DAT::tdual_float_2d k_history;
  Kokkos::View<double *, DeviceType> d_type_aref;
  Kokkos::View<double *[3], DeviceType> d_type_inertia;
  Kokkos::View<FixWallPolyhedronOut, DeviceType> d_out;    // the last wall_forces()' outputs
  int out_on_device;                                        // d_out newer than local_out

  void wall_forces(int history_update) override;
  void fetch_out();
};

}    // namespace LAMMPS_NS

#endif
#endif
