#include "fix_neigh_history_polyhedron_kokkos.h"

#include "atom.h"
#include "atom_kokkos.h"
#include "atom_masks.h"
#include "error.h"
#include "force.h"
#include "memory_kokkos.h"
#include "modify.h"
#include "neigh_list_kokkos.h"
#include "pair.h"

#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

namespace LAMMPS_NS {
// the list, its history entries and the per-atom partner records, as both kernels below see them
template <class DeviceType> struct NeighHistoryPartnerViews {
  typename ArrayTypes<DeviceType>::t_int_2d touch;
  typename ArrayTypes<DeviceType>::t_float_2d value;
  typename ArrayTypes<DeviceType>::t_neighbors_2d neighbors;
  typename ArrayTypes<DeviceType>::t_int_1d ilist, numneigh;
  typename ArrayTypes<DeviceType>::t_tagint_1d tag;
  typename ArrayTypes<DeviceType>::t_int_1d npartner;
  typename ArrayTypes<DeviceType>::t_tagint_2d partner;
  typename ArrayTypes<DeviceType>::t_float_2d valuepartner;
  int dnum;
};

}    // namespace LAMMPS_NS

namespace {
template <class DeviceType> using AT = ArrayTypes<DeviceType>;

// partners of each local atom: the touching entries of its own list and of other lists naming it
template <class DeviceType> struct CountPartners : NeighHistoryPartnerViews<DeviceType> {
  typedef DeviceType device_type;
  Kokkos::View<int *, DeviceType> count;
  int nlocal;
  KOKKOS_INLINE_FUNCTION void operator()(const int ii) const
  {
    const int i = this->ilist[ii];
    for (int jj = 0; jj < this->numneigh[i]; jj++)
      if (this->touch(i, jj)) {
        Kokkos::atomic_increment(&count(i));
        const int j = this->neighbors(i, jj) & NEIGHMASK;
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

// touching list entries -> per-atom partner records (both atoms when the partner is local); the
// arrays are wide enough (counted first), so no resize flag is needed
template <class DeviceType> struct FillPartners : NeighHistoryPartnerViews<DeviceType> {
  typedef DeviceType device_type;
  int nlocal;
  KOKKOS_INLINE_FUNCTION void put(const int a, const tagint other, const int i, const int jj) const
  {
    const int m = Kokkos::atomic_fetch_add(&this->npartner(a), 1);
    this->partner(a, m) = other;
    for (int k = 0; k < this->dnum; k++) this->valuepartner(a, this->dnum * m + k) = this->value(i, this->dnum * jj + k);
  }
  KOKKOS_INLINE_FUNCTION void operator()(const int ii) const
  {
    const int i = this->ilist[ii];
    for (int jj = 0; jj < this->numneigh[i]; jj++)
      if (this->touch(i, jj)) {
        const int j = this->neighbors(i, jj) & NEIGHMASK;
        put(i, this->tag(j), i, jj);
        if (j < nlocal) put(j, this->tag(i), i, jj);
      }
  }
};

// new list -> its history: an entry flagged as present in the previous list (the history bits of
// the size/history neighbour build) takes its partner's record, every other entry starts at zero
template <class DeviceType> struct RestoreFromPartners : NeighHistoryPartnerViews<DeviceType> {
  typedef DeviceType device_type;
  KOKKOS_INLINE_FUNCTION void operator()(const int ii) const
  {
    const int i = this->ilist[ii], dnum = this->dnum;
    const int np = this->npartner(i);
    for (int jj = 0; jj < this->numneigh[i]; jj++) {
      int j = this->neighbors(i, jj);
      const int rflag = j >> SBBITS & 3;
      j &= NEIGHMASK;
      int m = np;
      if (rflag) {
        const tagint jtag = this->tag(j);
        for (m = 0; m < np; m++)
          if (this->partner(i, m) == jtag) break;
      }
      this->touch(i, jj) = m < np;
      for (int k = 0; k < dnum; k++)
        this->value(i, dnum * jj + k) = m < np ? this->valuepartner(i, dnum * m + k) : 0.0;
    }
  }
};
}    // namespace

template <class DeviceType>
FixNeighHistoryPolyhedronKokkos<DeviceType>::FixNeighHistoryPolyhedronKokkos(LAMMPS *lmp, int narg, char **arg) :
    FixNeighHistory(lmp, narg, arg)
{
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;

  // the base class allocated its page-based arrays: replace them by DualViews
  memory->destroy(npartner);
  memory->sfree(partner);
  memory->sfree(valuepartner);
  npartner = nullptr;
  partner = nullptr;
  valuepartner = nullptr;
  maxpartner = 8;
  grow_arrays(atom->nmax);

  // restart data under the CPU fix's style name, in its record orientation (pack/unpack_restart): a
  // restart written by pair polyhedron/volume continues under -sf kk with its springs, and back
  // (LAMMPS matches per-atom restart data by fix ID and style)
  delete[] style;
  style = utils::strdup("NEIGH_HISTORY");
}

template <class DeviceType> FixNeighHistoryPolyhedronKokkos<DeviceType>::~FixNeighHistoryPolyhedronKokkos()
{
  if (copymode) return;
  memoryKK->destroy_kokkos(k_npartner, npartner);
  memoryKK->destroy_kokkos(k_partner, partner);
  memoryKK->destroy_kokkos(k_valuepartner, valuepartner);
}

template <class DeviceType>
template <class Space>
void FixNeighHistoryPolyhedronKokkos<DeviceType>::sync_partners()
{
  k_npartner.template sync<Space>();
  k_partner.template sync<Space>();
  k_valuepartner.template sync<Space>();
}

template <class DeviceType>
template <class Space>
void FixNeighHistoryPolyhedronKokkos<DeviceType>::modify_partners()
{
  k_npartner.template modify<Space>();
  k_partner.template modify<Space>();
  k_valuepartner.template modify<Space>();
}

template <class DeviceType> void FixNeighHistoryPolyhedronKokkos<DeviceType>::partner_views(NeighHistoryPartnerViews<DeviceType> &v)
{
  auto *k_list = static_cast<NeighListKokkos<DeviceType> *>(pair->list);
  v.touch = k_firstflag.template view<DeviceType>();
  v.value = k_firstvalue.template view<DeviceType>();
  v.neighbors = k_list->d_neighbors;
  v.ilist = k_list->d_ilist;
  v.numneigh = k_list->d_numneigh;
  v.tag = atomKK->k_tag.template view<DeviceType>();
  v.npartner = k_npartner.template view<DeviceType>();
  v.partner = k_partner.template view<DeviceType>();
  v.valuepartner = k_valuepartner.template view<DeviceType>();
  v.dnum = dnum;
}

template <class DeviceType> void FixNeighHistoryPolyhedronKokkos<DeviceType>::init()
{
  if (atom->tag_enable == 0) error->all(FLERR, "Neighbor history requires atoms have IDs");
  // this fix's pre_exchange() makes the per-atom data that atom migration carries along
  for (int i = 0; i < modify->nfix; i++) {
    if (modify->fix[i] == this) break;
    if (modify->fix[i]->pre_exchange_migrate)
      error->all(FLERR, "Fix neigh_history comes after a fix which migrates atoms in pre_exchange");
  }
}

// wider partner arrays (multiples of 8), contents kept
template <class DeviceType> void FixNeighHistoryPolyhedronKokkos<DeviceType>::ensure_maxpartner(int need)
{
  if (need <= maxpartner) return;
  maxpartner = 8 * ((need + 7) / 8);
  grow_arrays(atom->nmax);
}

template <class DeviceType> void FixNeighHistoryPolyhedronKokkos<DeviceType>::pre_exchange()
{
  const int nl = nlocal_neigh;
  maxexchange = (dnum + 1) * maxpartner + 1;
  if (!pair || !pair->list || nl <= 0 || (int) k_firstflag.extent(0) < nl) return;
  auto *k_list = static_cast<NeighListKokkos<DeviceType> *>(pair->list);
  const int inum = k_list->inum < nl ? k_list->inum : nl;
  k_firstflag.template sync<DeviceType>();
  k_firstvalue.template sync<DeviceType>();

  // partner counts per local atom (a buffer kept between re-neighbourings, grown with nlocal)
  if ((int) d_count.extent(0) < nl) d_count = Kokkos::View<int *, DeviceType>("neigh_history_pv:count", atom->nmax);
  const auto count = Kokkos::subview(d_count, std::make_pair(0, nl));
  Kokkos::deep_copy(count, 0);
  CountPartners<DeviceType> c;
  partner_views(c);
  c.count = d_count;
  c.nlocal = nl;
  Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType>(0, inum), c);
  MaxCount<DeviceType> mc;
  mc.count = d_count;
  int need = 0;
  Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType>(0, nl), mc, need);
  ensure_maxpartner(need);

  sync_partners<DeviceType>();
  FillPartners<DeviceType> f;
  partner_views(f);
  f.nlocal = nl;
  Kokkos::deep_copy(Kokkos::subview(f.npartner, std::make_pair(0, nl)), 0);
  atomKK->sync(ExecutionSpaceFromDevice<DeviceType>::space, TAG_MASK);
  Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType>(0, inum), f);
  modify_partners<DeviceType>();
  maxexchange = (dnum + 1) * maxpartner + 1;
}

template <class DeviceType> void FixNeighHistoryPolyhedronKokkos<DeviceType>::setup_post_neighbor()
{
  post_neighbor();
}

template <class DeviceType> void FixNeighHistoryPolyhedronKokkos<DeviceType>::post_neighbor()
{
  auto *k_list = static_cast<NeighListKokkos<DeviceType> *>(pair->list);
  const int inum = pair->list->inum;
  nlocal_neigh = atom->nlocal;
  nall_neigh = atom->nlocal + atom->nghost;

  if (maxatom < nlocal_neigh || k_list->maxneighs > (int) k_firstflag.extent(1)) {
    maxatom = nall_neigh;
    k_firstflag = DAT::tdual_int_2d("neighbor_history:firstflag", maxatom, k_list->maxneighs);
    k_firstvalue = DAT::tdual_float_2d("neighbor_history:firstvalue", maxatom, k_list->maxneighs * dnum);
  }
  k_firstflag.template sync<DeviceType>();
  k_firstvalue.template sync<DeviceType>();
  sync_partners<DeviceType>();    // sorting, exchange and restart changed the host copies
  atomKK->sync(ExecutionSpaceFromDevice<DeviceType>::space, TAG_MASK);

  RestoreFromPartners<DeviceType> r;
  partner_views(r);
  Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType>(0, inum), r);
  k_firstflag.template modify<DeviceType>();
  k_firstvalue.template modify<DeviceType>();
}

template <class DeviceType> double FixNeighHistoryPolyhedronKokkos<DeviceType>::memory_usage()
{
  double bytes = (double) k_firstflag.extent(0) * k_firstflag.extent(1) * sizeof(int);
  bytes += (double) k_firstvalue.extent(0) * k_firstvalue.extent(1) * sizeof(double);
  bytes += (double) 2 * k_npartner.extent(0) * sizeof(int);
  bytes += (double) 2 * k_partner.extent(0) * k_partner.extent(1) * sizeof(tagint);
  bytes += (double) 2 * k_valuepartner.extent(0) * k_valuepartner.extent(1) * sizeof(double);
  return bytes;
}

// DualView::resize keeps only the data of the side marked newest (with neither marked: the device's,
// with a fresh host mirror), so the device is made newest first
template <class DeviceType> void FixNeighHistoryPolyhedronKokkos<DeviceType>::grow_arrays(int nmax)
{
  sync_partners<DeviceType>();
  modify_partners<DeviceType>();
  memoryKK->grow_kokkos(k_npartner, npartner, nmax, "neighbor_history:npartner");
  memoryKK->grow_kokkos(k_partner, partner, nmax, maxpartner, "neighbor_history:partner");
  memoryKK->grow_kokkos(k_valuepartner, valuepartner, nmax, dnum * maxpartner, "neighbor_history:valuepartner");
}

// host side (sorting, exchange, restart): the CPU fix's record layout (count, then tag + dnum values
// per partner) on the DualViews' host rows
template <class DeviceType> void FixNeighHistoryPolyhedronKokkos<DeviceType>::copy_arrays(int i, int j, int)
{
  sync_partners<LMPHostType>();
  npartner[j] = npartner[i];
  for (int m = 0; m < npartner[i]; m++) partner[j][m] = partner[i][m];
  if (npartner[i] > 0) memmove(valuepartner[j], valuepartner[i], sizeof(double) * dnum * npartner[i]);
  modify_partners<LMPHostType>();
}

template <class DeviceType> void FixNeighHistoryPolyhedronKokkos<DeviceType>::set_arrays(int i)
{
  sync_partners<LMPHostType>();
  npartner[i] = 0;
  modify_partners<LMPHostType>();
}

template <class DeviceType> int FixNeighHistoryPolyhedronKokkos<DeviceType>::pack_exchange(int i, double *buf)
{
  sync_partners<LMPHostType>();
  int m = 0;
  buf[m++] = npartner[i];
  for (int n = 0; n < npartner[i]; n++) {
    buf[m++] = ubuf(partner[i][n]).d;
    memcpy(&buf[m], &valuepartner[i][dnum * n], dnumbytes);
    m += dnum;
  }
  return m;
}

template <class DeviceType> int FixNeighHistoryPolyhedronKokkos<DeviceType>::unpack_exchange(int nlocal, double *buf)
{
  const int np = static_cast<int>(buf[0]);
  ensure_maxpartner(np);
  sync_partners<LMPHostType>();
  int m = 1;
  npartner[nlocal] = np;
  for (int n = 0; n < np; n++) {
    partner[nlocal][n] = (tagint) ubuf(buf[m++]).i;
    memcpy(&valuepartner[nlocal][dnum * n], &buf[m], dnumbytes);
    m += dnum;
  }
  modify_partners<LMPHostType>();
  return m;
}

// restart: FixNeighHistory::write_restart() runs pre_exchange() (virtual: the device fill above) first.
// Records are written as the CPU fix keeps them, in the owner's orientation (the owner as the first
// body): the same as this fix's body-A orientation when the owner has the lower tag, else the pair's
// transfer_history() of it (negated, piece slots transposed; it is its own inverse).
template <class DeviceType> void FixNeighHistoryPolyhedronKokkos<DeviceType>::owner_orientation(tagint owner, tagint other,
                                                                                               double *v)
{
  if (owner < other) return;
  Pair *p = pair ? pair : force->pair;    // unpack_restart runs while the pair creates this fix
  if (!p) error->one(FLERR, "fix NEIGH_HISTORY_PV/KK: restart data without a pair style");
  restart_scratch.assign(v, v + dnum);
  p->transfer_history(restart_scratch.data(), v);
}

template <class DeviceType> int FixNeighHistoryPolyhedronKokkos<DeviceType>::pack_restart(int i, double *buf)
{
  sync_partners<LMPHostType>();
  const int n = FixNeighHistory::pack_restart(i, buf);
  for (int m = 0; m < npartner[i]; m++) owner_orientation(atom->tag[i], partner[i][m], &buf[3 + m * (dnum + 1)]);
  return n;
}

template <class DeviceType> int FixNeighHistoryPolyhedronKokkos<DeviceType>::size_restart(int i)
{
  sync_partners<LMPHostType>();
  return FixNeighHistory::size_restart(i);
}

template <class DeviceType> void FixNeighHistoryPolyhedronKokkos<DeviceType>::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  const int np = static_cast<int>(extra[nlocal][m++]);
  ensure_maxpartner(np);
  sync_partners<LMPHostType>();
  npartner[nlocal] = np;
  for (int n = 0; n < np; n++) {
    partner[nlocal][n] = static_cast<tagint>(extra[nlocal][m++]);
    memcpy(&valuepartner[nlocal][dnum * n], &extra[nlocal][m], dnumbytes);
    owner_orientation(atom->tag[nlocal], partner[nlocal][n], &valuepartner[nlocal][dnum * n]);
    m += dnum;
  }
  modify_partners<LMPHostType>();
}

namespace LAMMPS_NS {
template class FixNeighHistoryPolyhedronKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class FixNeighHistoryPolyhedronKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
