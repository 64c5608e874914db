/* fix ID group heat/polyhedron/kk ... (also /kk/device, /kk/host): fix heat/polyhedron with the
   conductance network and the explicit march on the Kokkos device (atom_style polyhedron/kk, -sf kk).

   This class IS a FixHeatPolyhedron (arguments, checks, boundaries, every/frozen logic, steady solve,
   outputs, restart are that one implementation) and its kernels call the same core formulas
   (pcore::contact_conductance, pair_conductivity, heat_flow, temperature_step, overlap_pieces_halfspace).
   What runs where:
   - links (conducting particle pairs) on the device: with pair polyhedron/volume/kk, made from the
     pair's device contact records of this step (no geometry computed twice, nothing copied to the
     host); with the CPU pair or 'contacts own', made by the base class on the host and uploaded;
   - plate conductances: one device thread per atom (the halfspace kernel);
   - flows (atomic adds), the temperature update, boundary tallies, the stability number: device;
   - host: the forward communication of temperature after each update (CommKokkos of LAMMPS
     29Sep2021 has no device path for a fix's forward comm: one device<->host copy of T per update),
     the reverse communication of flows with newton on, the steady solve (links downloaded once per
     solve), fixed temperatures at setup, the thermal energy. */
#ifdef FIX_CLASS
// clang-format off
FixStyle(heat/polyhedron/kk,FixHeatPolyhedronKokkos<LMPDeviceType>);
FixStyle(heat/polyhedron/kk/device,FixHeatPolyhedronKokkos<LMPDeviceType>);
FixStyle(heat/polyhedron/kk/host,FixHeatPolyhedronKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_FIX_HEAT_POLYHEDRON_KOKKOS_H
#define LMP_FIX_HEAT_POLYHEDRON_KOKKOS_H

#include "atom_vec_polyhedron_kokkos.h"    // first: Kokkos before the core (device-callable PCORE_FN)
#include "fix_heat_polyhedron.h"
#include "kokkos_type.h"

namespace LAMMPS_NS {

template <class DeviceType> class PairPolyhedronVolumeKokkos;

// Device copies of the fix's per-type and per-boundary tables (plain data for the kernels).
struct FixHeatPolyhedronTables {
  static constexpr int kMaxFixed = 16, kMaxPlates = 6;
  int ntypes1;    // ntypes + 1
  int groupbit, nfixed, nplates;
  int fixed_bit[kMaxFixed], fixed_bound[kMaxFixed], plate_bound[kMaxPlates];
  double plate_m[kMaxPlates][3], plate_h[kMaxPlates], plate_temp[kMaxPlates];

  // FixHeatPolyhedron::fixed_of / is_free
  KOKKOS_INLINE_FUNCTION int fixed_of(int mask) const
  {
    for (int k = 0; k < nfixed; k++)
      if (mask & fixed_bit[k]) return k;
    return -1;
  }
  KOKKOS_INLINE_FUNCTION bool is_free(int mask) const { return (mask & groupbit) && fixed_of(mask) < 0; }
};

// Largest D = sum_j H_ij / C_i of the free atoms and its lowest tag (pcore::larger_diffusivity).
struct FixHeatPolyhedronDMax {
  double d;
  tagint t;
};

template <class DeviceType> class FixHeatPolyhedronKokkos : public FixHeatPolyhedron {
 public:
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;

  FixHeatPolyhedronKokkos(class LAMMPS *, int, char **);
  void init() override;
  void setup(int) override;
  void end_of_step() override;

 protected:
  class AtomVecPolyhedronKokkos *avecKK;
  PairPolyhedronVolumeKokkos<DeviceType> *pairKK;

  FixHeatPolyhedronTables tab;
  Kokkos::View<double *, DeviceType> d_alpha_pair;                       // [ti * (ntypes+1) + tj]
  Kokkos::View<double *, DeviceType> d_lambda, d_cp, d_alpha_wall;     // [type]
  Kokkos::View<int *[2], DeviceType> d_link;                             // (i, j) of the links
  Kokkos::View<double *, DeviceType> d_link_h;
  int nlinks;
  Kokkos::View<double **, Kokkos::LayoutRight, DeviceType> d_plate_h;    // [atom][plate] conductance
  Kokkos::View<double *, DeviceType> d_qloc, d_sum_h;
  typename Kokkos::View<double *, DeviceType>::HostMirror h_qloc;    // made once (update_tables)
  bool links_on_host;    // the base class's links/plinks vectors hold the device links

 public:
  // public: nvcc refuses extended (device) lambdas in private or protected member functions
  void build_links() override;
  void check_stability() override;
  void heat_step(bool update_t) override;
  void steady_solve() override;
  void apply_fixed_temperatures() override;
  double total_energy() override;

  void update_tables();
  void build_links_device();
  void build_plate_links_device();
  void grow_links(int n);
  void grow_plates();
  void upload_links();
  void download_links();
  void reverse_on_host(Kokkos::View<double *, DeviceType> &d_arr);
};

}    // namespace LAMMPS_NS

#endif
#endif
