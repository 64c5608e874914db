#include "fix_neigh_history_polyhedron_kokkos.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "neigh_list_kokkos.h"
#include "pair.h"

#include <cstring>
#include <type_traits>

using namespace LAMMPS_NS;

template <class DeviceType>
FixNeighHistoryPolyhedronKokkos<DeviceType>::FixNeighHistoryPolyhedronKokkos(LAMMPS *lmp, int narg, char **arg) :
    FixNeighHistoryKokkos<DeviceType>(lmp, narg, arg)
{
}

template <class DeviceType> void FixNeighHistoryPolyhedronKokkos<DeviceType>::init()
{
  FixNeighHistoryKokkos<DeviceType>::init();
  // separate device memory: the stock fix's partner arrays do not follow sort/exchange (see header)
  constexpr bool separate =
      !std::is_same<typename DeviceType::memory_space, typename LMPHostType::memory_space>::value;
  if (separate) {
    if (this->atom->sortfreq > 0) {
      // sorting only reorders memory: switching it off changes no result, losing history would
      if (this->comm->me == 0)
        this->error->warning(FLERR, "pair_style polyhedron/volume/kk on a GPU: atom sorting switched off "
                             "(LAMMPS 29Sep2021's fix neigh/history/kk loses contact history when atoms "
                             "are sorted); 'atom_modify sort 0 0' silences this");
      this->atom->sortfreq = 0;
    }
    if (this->comm->nprocs > 1)
      this->error->all(FLERR, "pair_style polyhedron/volume/kk on a GPU: LAMMPS 29Sep2021's fix "
                       "neigh/history/kk loses contact history when atoms migrate between ranks; run on one rank");
  }
}

namespace {
// partners of each local atom: touching entries of its own list and of other lists naming it
template <class DeviceType> struct CountPartners {
  typedef DeviceType device_type;
  typename ArrayTypes<DeviceType>::t_int_2d touch;
  typename ArrayTypes<DeviceType>::t_neighbors_2d neighbors;
  typename ArrayTypes<DeviceType>::t_int_1d ilist, numneigh;
  Kokkos::View<int *, DeviceType> count;
  int nlocal;
  KOKKOS_INLINE_FUNCTION void operator()(const int ii) const
  {
    const int i = ilist[ii];
    for (int jj = 0; jj < numneigh[i]; jj++)
      if (touch(i, jj)) {
        Kokkos::atomic_increment(&count(i));
        const int j = neighbors(i, jj) & NEIGHMASK;
        if (j < nlocal) Kokkos::atomic_increment(&count(j));
      }
  }
};
template <class DeviceType> struct MaxCount {
  typedef DeviceType device_type;
  typedef int value_type;
  Kokkos::View<int *, DeviceType> count;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, int &m) const
  {
    if (count(i) > m) m = count(i);
  }
  KOKKOS_INLINE_FUNCTION void join(volatile int &a, const volatile int &b) const
  {
    if (b > a) a = b;
  }
  KOKKOS_INLINE_FUNCTION void init(int &a) const { a = 0; }
};
}    // namespace

template <class DeviceType> void FixNeighHistoryPolyhedronKokkos<DeviceType>::pre_exchange()
{
  const int nl = this->nlocal_neigh;
  if (this->pair && this->pair->list && nl > 0) {
    this->k_firstflag.template sync<DeviceType>();
    auto *k_list = static_cast<NeighListKokkos<DeviceType> *>(this->pair->list);
    CountPartners<DeviceType> c;
    c.touch = this->k_firstflag.template view<DeviceType>();
    c.neighbors = k_list->d_neighbors;
    c.ilist = k_list->d_ilist;
    c.numneigh = k_list->d_numneigh;
    c.nlocal = nl;
    c.count = Kokkos::View<int *, DeviceType>("neigh_history_pv:count", nl);
    Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType>(0, k_list->inum < nl ? k_list->inum : nl), c);
    MaxCount<DeviceType> mc;
    mc.count = c.count;
    int need = 0;
    Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType>(0, nl), mc, need);
    if (need > this->maxpartner) {
      this->maxpartner = 8 * ((need + 7) / 8);
      this->grow_arrays(this->atom->nmax);    // new partner arrays AND fresh device views
    }
  }
  FixNeighHistoryKokkos<DeviceType>::pre_exchange();
}

// the stock copy of the partner count and tags, then the partners' full records
template <class DeviceType> void FixNeighHistoryPolyhedronKokkos<DeviceType>::copy_arrays(int i, int j, int delflag)
{
  FixNeighHistoryKokkos<DeviceType>::copy_arrays(i, j, delflag);    // syncs the host, marks it modified
  const int n = this->dnum * this->npartner[i];
  if (n > 0) memmove(this->valuepartner[j], this->valuepartner[i], sizeof(double) * n);
}

namespace LAMMPS_NS {
template class FixNeighHistoryPolyhedronKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class FixNeighHistoryPolyhedronKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
