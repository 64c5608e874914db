/* fix NEIGH_HISTORY_PV/KK (internal; created by pair_style polyhedron/volume/kk): LAMMPS 29Sep2021's
   fix neigh/history/kk with two repairs, both found by tests/lammps/kokkos_pair.cmake:
   - copy_arrays() (used by atom sorting and by exchange to fill holes) copies ONE double per partner
     instead of the partner's dnum doubles (valuepartner[j][m] = valuepartner[i][m]); with the
     polyhedron history (dnum = 6 P^2) that scrambles the tangential springs at every sort;
   - pre_exchange() grows the partner arrays when an atom has more than maxpartner (8 at first)
     contacts, but keeps using its old device views (d_partner/d_valuepartner are refreshed only in
     grow_arrays()): out-of-bounds writes and lost springs in dense packings. Here pre_exchange()
     first counts the partners of every atom on the device and, when they do not fit, grows the
     arrays through grow_arrays() (which refreshes the views), so the stock loop never resizes.
   Everything else is the stock fix.
   Known limits of the stock fix that this one keeps (documented in docs/dev/kokkos.md): pre_exchange
   fills the partner arrays on the device without marking them modified, and sort/exchange work on the
   host copies, so on a GPU build (separate memory) the history survives neither atom sorting nor
   atom migration between ranks: init() refuses those cases there instead of giving wrong springs. */
#ifdef FIX_CLASS
// clang-format off
FixStyle(NEIGH_HISTORY_PV/KK,FixNeighHistoryPolyhedronKokkos<LMPDeviceType>);
FixStyle(NEIGH_HISTORY_PV/KK/DEVICE,FixNeighHistoryPolyhedronKokkos<LMPDeviceType>);
FixStyle(NEIGH_HISTORY_PV/KK/HOST,FixNeighHistoryPolyhedronKokkos<LMPHostType>);
// clang-format on
#else

#ifndef LMP_FIX_NEIGH_HISTORY_POLYHEDRON_KOKKOS_H
#define LMP_FIX_NEIGH_HISTORY_POLYHEDRON_KOKKOS_H

#include "fix_neigh_history_kokkos.h"

namespace LAMMPS_NS {

template <class DeviceType> class FixNeighHistoryPolyhedronKokkos : public FixNeighHistoryKokkos<DeviceType> {
 public:
  FixNeighHistoryPolyhedronKokkos(class LAMMPS *, int, char **);
  void init() override;
  void pre_exchange() override;
  void copy_arrays(int, int, int) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
