/* atom_style polyhedron/kk (also polyhedron/kk/device, polyhedron/kk/host): atom_style polyhedron with
   every per-atom field in a Kokkos DualView, so a run with -k on ... -sf kk keeps the whole time step on
   the device.

   Shared with the CPU style: this class IS an AtomVecPolyhedron (src/atom_vec_polyhedron/
   atom_vec_polyhedron.h, the non-AtomVec interface both styles derive from). Everything that is not
   field storage -- the ShapeTable `shapes`, its argcopy (restart) serialisation, shapes_changed(),
   set_from_shape(), property_atom, the data-file format, the field lists -- is that one
   implementation. Code that finds the style with dynamic_cast<AtomVecPolyhedron *>(atom->avec) gets
   the host arrays quat/temperature/heatflow of either style (here: the h_view data of the DualViews,
   valid after atomKK->sync(Host, QUAT_MASK | ...)).

   Device data for Kokkos styles (pair/fix/compute .../kk):
     k_quat        [nmax][4]  w,i,j,k (body -> world), LayoutRight: &d_quat(i,0) is a double[4]
     k_temperature [nmax]
     k_heatflow    [nmax]     accumulated per step, reverse-communicated (on the host, see below)
   and atomKK's k_x k_v k_f k_rmass k_radius k_angmom k_torque k_tag k_type k_mask k_image.
   Sync/modify with atomKK->sync(space, mask) / atomKK->modified(space, mask) and the masks below
   together with those of atom_masks.h (X_MASK, V_MASK, F_MASK, RMASS_MASK, RADIUS_MASK, ANGMOM_MASK,
   TORQUE_MASK, ...).

   Shape table on the device (refreshed whenever the table changes; shapes_version counts refreshes,
   so a style that caches the views can tell):
     k_shape       [nshapes]   pcore::Shape (plain data, ~23 KB each), 0-based: entry k = shape k+1
     k_type_shape  [ntypes+1]  0-based index into k_shape of each atom type, -1 = type has no shape
     k_type_inertia[ntypes+1][3] principal moments (density * shape inertia), 0 for unbound types
     k_type_mass   [ntypes+1]   mass of an atom of that type (0 when unbound)
   All are DualViews; both sides are current after a refresh (no sync needed, only view<DeviceType>()).

   Communication (CommKokkos of LAMMPS 29Sep2021):
     on the device (pack/unpack kernels here): forward (x + quat; with comm_modify vel yes x v quat
       angmom), self-swap and the single-rank fused self copy, border (x tag type mask radius rmass quat
       temperature [+ v angmom]), exchange (x v tag type mask image radius rmass angmom quat
       temperature).
     on the host: reverse communication (f torque heatflow: comm_f_only = 0, so CommKokkos uses its
       classic host path for every Kokkos atom style that reverse-communicates more than f, as
       sphere/kk does for torque), and everything LAMMPS itself does on the host for all Kokkos styles
       (exchange/borders with fixes that carry per-atom data, bordergroup, multi-cutoff comm;
       restart, data files, create_atoms, sort).
*/
#ifdef ATOM_CLASS
// clang-format off
AtomStyle(polyhedron/kk,AtomVecPolyhedronKokkos);
AtomStyle(polyhedron/kk/device,AtomVecPolyhedronKokkos);
AtomStyle(polyhedron/kk/host,AtomVecPolyhedronKokkos);
// clang-format on
#else

#ifndef LMP_ATOM_VEC_POLYHEDRON_KOKKOS_H
#define LMP_ATOM_VEC_POLYHEDRON_KOKKOS_H

#include "atom_vec_kokkos.h"    // first: Kokkos_Core.hpp makes the core's PCORE_FN device-callable
#include "kokkos_type.h"

#include "atom_vec_polyhedron.h"
#include "polyhedron_core/shape.h"

// Sync/modified bits of the fields this style adds (the bits above DVECTOR_MASK are free in
// atom_masks.h of LAMMPS 29Sep2021; SAMETAG_MASK and EXTENDED_MASK are the two top bits).
#if defined(QUAT_MASK) || defined(TEMPERATURE_MASK) || defined(HEATFLOW_MASK)
#error "atom_vec_polyhedron_kokkos.h: QUAT_MASK/TEMPERATURE_MASK/HEATFLOW_MASK already defined"
#endif
#define QUAT_MASK 0x08000000
#define TEMPERATURE_MASK 0x10000000
#define HEATFLOW_MASK 0x20000000
#define POLYHEDRON_MASK (QUAT_MASK | TEMPERATURE_MASK | HEATFLOW_MASK)

namespace LAMMPS_NS {

// View types of the added fields.
struct PolyhedronKK {
  typedef Kokkos::DualView<double *[4], Kokkos::LayoutRight, LMPDeviceType> tdual_quat;
  typedef tdual_quat::t_dev t_quat;
  typedef tdual_quat::t_host h_quat;
  typedef Kokkos::DualView<pcore::Shape *, LMPDeviceType::array_layout, LMPDeviceType> tdual_shape;
  typedef Kokkos::DualView<double *[3], Kokkos::LayoutRight, LMPDeviceType> tdual_double3;
};

class AtomVecPolyhedronKokkos : public AtomVecKokkos, public AtomVecPolyhedron {
 public:
  AtomVecPolyhedronKokkos(class LAMMPS *);
  ~AtomVecPolyhedronKokkos() override;

  void process_args(int, char **) override;
  void init() override;
  void grow(int) override;
  void grow_pointers() override;
  void copy(int, int, int) override;

  // host communication (classic CommBrick paths): the generic AtomVec field loops over the host views
  int pack_comm(int, int *, double *, int, int *) override;
  int pack_comm_vel(int, int *, double *, int, int *) override;
  void unpack_comm(int, int, double *) override;
  void unpack_comm_vel(int, int, double *) override;
  int pack_reverse(int, int, double *) override;
  void unpack_reverse(int, int *, double *) override;
  int pack_border(int, int *, double *, int, int *) override;
  int pack_border_vel(int, int *, double *, int, int *) override;
  void unpack_border(int, int, double *) override;
  void unpack_border_vel(int, int, double *) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(double *) override;

  // restart, data file, create_atoms, property/atom: the shared (generic) implementations on the host
  int size_restart() override;
  int pack_restart(int, double *) override;
  int unpack_restart(double *) override;
  void create_atom(int, double *) override;
  void create_atom_post(int) override;
  void data_atom(double *, imageint, char **) override;
  void data_atom_post(int) override;
  void pack_data(double **) override;
  void data_vel(int, char **) override;
  void pack_vel(double **) override;
  void write_vel(FILE *, int, double **) override;
  int property_atom(char *) override;
  void pack_property_atom(int, double *, int, int) override;
  double memory_usage() override;

  // device communication
  int pack_comm_kokkos(const int &n, const DAT::tdual_int_2d &k_sendlist, const int &iswap,
                       const DAT::tdual_xfloat_2d &buf, const int &pbc_flag, const int pbc[]) override;
  void unpack_comm_kokkos(const int &n, const int &nfirst, const DAT::tdual_xfloat_2d &buf) override;
  int pack_comm_vel_kokkos(const int &n, const DAT::tdual_int_2d &k_sendlist, const int &iswap,
                           const DAT::tdual_xfloat_2d &buf, const int &pbc_flag,
                           const int pbc[]) override;
  void unpack_comm_vel_kokkos(const int &n, const int &nfirst,
                              const DAT::tdual_xfloat_2d &buf) override;
  int pack_comm_self(const int &n, const DAT::tdual_int_2d &list, const int &iswap,
                     const int nfirst, const int &pbc_flag, const int pbc[]) override;
  int pack_comm_self_fused(const int &n, const DAT::tdual_int_2d &list,
                           const DAT::tdual_int_1d &sendnum_scan, const DAT::tdual_int_1d &firstrecv,
                           const DAT::tdual_int_1d &pbc_flag, const DAT::tdual_int_2d &pbc,
                           const DAT::tdual_int_1d &g2l) override;
  int pack_border_kokkos(int n, DAT::tdual_int_2d k_sendlist, DAT::tdual_xfloat_2d buf, int iswap,
                         int pbc_flag, int *pbc, ExecutionSpace space) override;
  void unpack_border_kokkos(const int &n, const int &nfirst, const DAT::tdual_xfloat_2d &buf,
                            ExecutionSpace space) override;
  int pack_border_vel_kokkos(int n, DAT::tdual_int_2d k_sendlist, DAT::tdual_xfloat_2d buf,
                             int iswap, int pbc_flag, int *pbc, ExecutionSpace space) override;
  void unpack_border_vel_kokkos(const int &n, const int &nfirst, const DAT::tdual_xfloat_2d &buf,
                                ExecutionSpace space) override;
  int pack_exchange_kokkos(const int &nsend, DAT::tdual_xfloat_2d &buf,
                           DAT::tdual_int_1d k_sendlist, DAT::tdual_int_1d k_copylist,
                           ExecutionSpace space, int dim, X_FLOAT lo, X_FLOAT hi) override;
  int unpack_exchange_kokkos(DAT::tdual_xfloat_2d &k_buf, int nrecv, int nlocal, int dim,
                             X_FLOAT lo, X_FLOAT hi, ExecutionSpace space) override;

  void sync(ExecutionSpace space, unsigned int mask) override;
  void modified(ExecutionSpace space, unsigned int mask) override;
  void sync_overlapping_device(ExecutionSpace space, unsigned int mask) override;

  // AtomVecPolyhedron host-access hooks: every field to the host / host copy is the newest.
  void sync_host() override;
  void modified_host() override;

  // ---- the added per-atom fields (host pointers quat/temperature/heatflow are in AtomVecPolyhedron)
  PolyhedronKK::tdual_quat k_quat;
  PolyhedronKK::t_quat d_quat;
  PolyhedronKK::h_quat h_quat;
  DAT::tdual_float_1d k_temperature, k_heatflow;
  DAT::t_float_1d d_temperature, d_heatflow;
  HAT::t_float_1d h_temperature, h_heatflow;

  // ---- the shape table on the device (see the comment at the top)
  PolyhedronKK::tdual_shape k_shape;
  DAT::tdual_int_1d k_type_shape;
  PolyhedronKK::tdual_double3 k_type_inertia;
  DAT::tdual_float_1d k_type_mass;
  int shapes_version;
  // Rebuild the four shape views from `shapes` (called on every table change and in init()).
  void refresh_device_shapes();

 protected:
  void shapes_updated() override;

 private:
  DAT::t_tagint_1d d_tag;
  HAT::t_tagint_1d h_tag;
  DAT::t_imageint_1d d_image;
  HAT::t_imageint_1d h_image;
  DAT::t_int_1d d_type, d_mask;
  HAT::t_int_1d h_type, h_mask;
  DAT::t_x_array d_x;
  DAT::t_v_array d_v;
  DAT::t_f_array d_f;
  DAT::t_float_1d d_radius, d_rmass;
  HAT::t_float_1d h_radius, h_rmass;
  DAT::t_v_array d_angmom;
  HAT::t_v_array h_angmom;
  DAT::t_f_array d_torque;
  HAT::t_f_array h_torque;
  DAT::tdual_int_1d k_count;
};

}    // namespace LAMMPS_NS

#endif
#endif
