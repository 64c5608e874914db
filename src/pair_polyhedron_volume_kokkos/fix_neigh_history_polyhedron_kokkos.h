/* fix NEIGH_HISTORY_PV/KK (internal; created by pair_style polyhedron/volume/kk): the per-contact
   history of the /kk pair style, device resident. It is LAMMPS 29Sep2021's fix neigh/history/kk
   (same data: firstflag/firstvalue per neighbour on the device, npartner/partner/valuepartner per atom
   in DualViews) rewritten with its bugs repaired; each was found by a test of tests/lammps:
   - copy_arrays() (atom sorting, holes left by exchange) copied ONE double per partner instead of
     dnum: the tangential springs were scrambled at every sort (kokkos_pair_bed, OpenMP);
   - pre_exchange() grew the partner arrays when an atom had more than maxpartner contacts but kept
     its old device views: out-of-bounds writes and lost springs in dense packings (kokkos_pair_box).
     Here the partners of every atom are counted first and the arrays grown before the fill;
   - the partner arrays were filled on the device without being marked modified, while sorting,
     exchange and restart read the host copies: with separate device memory (CUDA) the history did not
     survive a sort or a migration; post_neighbor() never synced them back to the device either;
   - grow_arrays() synced the host, resized, and marked the host modified: Kokkos 3.4's DualView::resize
     keeps the device data and hands back a fresh, empty host mirror when neither side is newer, so on
     CUDA the empty host copy became "newest" (the atom style's grow() has the same trap; it makes the
     device newest first, as done here);
   - unpack_restart() was the CPU fix's, which points partner[i] into its own page memory: the /kk
     fix's DualViews never saw the restart data, so read_restart lost every spring on every backend.
   Restart data are written under the CPU fix's style name (NEIGH_HISTORY) and record orientation, so
   restart files move between pair polyhedron/volume and polyhedron/volume/kk with their springs.
   The rule kept throughout: host readers sync to the host, host writers also mark the host modified,
   device kernels sync to and mark the device. */
#ifdef FIX_CLASS
// clang-format off
FixStyle(NEIGH_HISTORY_PV/KK,FixNeighHistoryPolyhedronKokkos<LMPDeviceType>);
FixStyle(NEIGH_HISTORY_PV/KK/DEVICE,FixNeighHistoryPolyhedronKokkos<LMPDeviceType>);
FixStyle(NEIGH_HISTORY_PV/KK/HOST,FixNeighHistoryPolyhedronKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_FIX_NEIGH_HISTORY_POLYHEDRON_KOKKOS_H
#define LMP_FIX_NEIGH_HISTORY_POLYHEDRON_KOKKOS_H

#include "fix_neigh_history.h"
#include "kokkos_type.h"

#include <vector>

namespace LAMMPS_NS {

template <class DeviceType> struct NeighHistoryPartnerViews;

template <class DeviceType> class FixNeighHistoryPolyhedronKokkos : public FixNeighHistory {
 public:
  FixNeighHistoryPolyhedronKokkos(class LAMMPS *, int, char **);
  ~FixNeighHistoryPolyhedronKokkos() override;

  void init() override;
  void pre_exchange() override;
  void setup_post_neighbor() override;
  void post_neighbor() override;
  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;

  // per neighbour-list entry, written by the pair style's kernel
  typename DAT::tdual_int_2d k_firstflag;
  typename DAT::tdual_float_2d k_firstvalue;

 private:
  typename ArrayTypes<DeviceType>::tdual_int_1d k_npartner;
  typename ArrayTypes<DeviceType>::tdual_tagint_2d k_partner;
  typename ArrayTypes<DeviceType>::tdual_float_2d k_valuepartner;
  Kokkos::View<int *, DeviceType> d_count;    // pre_exchange: partners per local atom
  std::vector<double> restart_scratch;        // owner_orientation: one record
  template <class Space> void sync_partners();
  template <class Space> void modify_partners();
  void ensure_maxpartner(int need);
  void owner_orientation(tagint owner, tagint other, double *v);
  void partner_views(NeighHistoryPartnerViews<DeviceType> &v);    // the kernels' views
};

}    // namespace LAMMPS_NS

#endif
#endif
