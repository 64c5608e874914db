#include "fix_heat_polyhedron_kokkos.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "neighbor.h"
#include "pair_polyhedron_volume_kokkos.h"
#include "update.h"
#include "utils.h"

#include "polyhedron_contact_list.h"
#include "polyhedron_core/compound.h"
#include "polyhedron_core/heat_law.h"

#include <type_traits>

using namespace LAMMPS_NS;

static const char cmd[] = "fix heat/polyhedron/kk";

// the kernels read these; the fix writes temperature and heatflow (syncs are done here, not by Modify)
static constexpr unsigned int kHeatRead =
    X_MASK | MASK_MASK | TYPE_MASK | TAG_MASK | RMASS_MASK | QUAT_MASK | TEMPERATURE_MASK | HEATFLOW_MASK;

namespace {

// Conductance of candidate record c of pair polyhedron/volume/kk (0: no contact, an atom outside the
// group, or H = 0), with its atoms i, j (FixHeatPolyhedron::build_links_from_pair and conductance()).
template <class DeviceType> struct FixHeatLinkOf {
  Kokkos::View<double **, Kokkos::LayoutRight, DeviceType> rec;
  typename ArrayTypes<DeviceType>::t_int_1d mask, type;
  Kokkos::View<double *, DeviceType> alpha_pair, lambda;
  int ntypes1, groupbit;
  KOKKOS_INLINE_FUNCTION double operator()(const int c, int &i, int &j) const
  {
    if (!(rec(c, 2) > 0.0)) return 0.0;
    i = (int) rec(c, 0);
    j = (int) rec(c, 1);
    if (!(mask[i] & groupbit) || !(mask[j] & groupbit)) return 0.0;
    const int ti = type[i], tj = type[j];
    return pcore::contact_conductance(alpha_pair(ti * ntypes1 + tj), pcore::pair_conductivity(lambda(ti), lambda(tj)),
                                      rec(c, 3));
  }
};

// max over the free atoms of D_i = (sum of link and plate conductances) / C_i, ties to the lower tag
template <class DeviceType> struct FixHeatDMaxKernel {
  typedef DeviceType device_type;
  typedef FixHeatPolyhedronDMax value_type;
  typename ArrayTypes<DeviceType>::t_int_1d mask, type;
  typename ArrayTypes<DeviceType>::t_tagint_1d tag;
  typename ArrayTypes<DeviceType>::t_float_1d rmass;
  Kokkos::View<double *, DeviceType> cp, sum_h;
  Kokkos::View<double **, Kokkos::LayoutRight, DeviceType> plate_h;
  FixHeatPolyhedronTables t;

  KOKKOS_INLINE_FUNCTION void operator()(const int i, value_type &b) const
  {
    if (!t.is_free(mask[i])) return;
    double s = sum_h(i);
    for (int p = 0; p < t.nplates; p++) s += plate_h(i, p);
    const double d = s / (rmass[i] * cp(type[i]));
    if (pcore::larger_diffusivity(d, tag[i], b.d, b.t)) b.d = d, b.t = tag[i];
  }
  KOKKOS_INLINE_FUNCTION void init(value_type &v) const
  {
    v.d = 0.0;
    v.t = 0;
  }
  KOKKOS_INLINE_FUNCTION void join(volatile value_type &a, const volatile value_type &b) const
  {
    if (pcore::larger_diffusivity(b.d, b.t, a.d, a.t)) {
      a.d = b.d;
      a.t = b.t;
    }
  }
};

}    // namespace

template <class DeviceType>
FixHeatPolyhedronKokkos<DeviceType>::FixHeatPolyhedronKokkos(LAMMPS *lmp, int narg, char **arg) :
    FixHeatPolyhedron(lmp, narg, arg), avecKK(nullptr), pairKK(nullptr), nlinks(0), links_on_host(false)
{
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = EMPTY_MASK;
  datamask_modify = EMPTY_MASK;
  if ((int) fixed.size() > FixHeatPolyhedronTables::kMaxFixed)
    error->all(FLERR, "{}: at most {} fixed groups, got {}", cmd, FixHeatPolyhedronTables::kMaxFixed,
               fixed.size());
  if ((int) plates.size() > FixHeatPolyhedronTables::kMaxPlates)
    error->all(FLERR, "{}: at most {} plates, got {}", cmd, FixHeatPolyhedronTables::kMaxPlates, plates.size());
}

template <class DeviceType> void FixHeatPolyhedronKokkos<DeviceType>::init()
{
  avecKK = dynamic_cast<AtomVecPolyhedronKokkos *>(atom->avec);
  if (!avecKK)
    error->all(FLERR, "{}: atom style is '{}', not polyhedron/kk; use 'atom_style polyhedron/kk' (or -sf kk)",
               cmd, atom->atom_style);
  FixHeatPolyhedron::init();
  // the device contact records of pair polyhedron/volume/kk (same device type); other pair styles:
  // the host contact list (base class) and an upload
  pairKK = use_pair ? dynamic_cast<PairPolyhedronVolumeKokkos<DeviceType> *>(force->pair) : nullptr;
  update_tables();
  if (comm->me == 0)
    utils::logmesg(lmp, "{}: links from {}; flows and temperature march on the device\n", cmd,
                   pairKK ? "the device contact records of pair polyhedron/volume/kk"
                          : (use_pair ? "the host contact list of the pair (uploaded)"
                                      : "the fix's own neighbour list on the host (uploaded)"));
}

// the per-type and per-boundary tables on the device (types, groups and plates are fixed after init)
template <class DeviceType> void FixHeatPolyhedronKokkos<DeviceType>::update_tables()
{
  const int nt1 = atom->ntypes + 1;
  tab.ntypes1 = nt1;
  tab.groupbit = groupbit;
  tab.nfixed = (int) fixed.size();
  tab.nplates = (int) plates.size();
  for (int k = 0; k < tab.nfixed; k++) tab.fixed_bit[k] = fixed[k].bit, tab.fixed_bound[k] = fixed_bound[k];
  for (int p = 0; p < tab.nplates; p++) {
    tab.plate_bound[p] = plate_bound[p];
    tab.plate_m[p][0] = plates[p].m.x;
    tab.plate_m[p][1] = plates[p].m.y;
    tab.plate_m[p][2] = plates[p].m.z;
    tab.plate_h[p] = plates[p].h;
    tab.plate_temp[p] = plates[p].temp;
  }
  d_alpha_pair = Kokkos::View<double *, DeviceType>("heat/polyhedron/kk:alpha_pair", nt1 * nt1);
  d_lambda = Kokkos::View<double *, DeviceType>("heat/polyhedron/kk:lambda", nt1);
  d_cp = Kokkos::View<double *, DeviceType>("heat/polyhedron/kk:cp", nt1);
  d_alpha_wall = Kokkos::View<double *, DeviceType>("heat/polyhedron/kk:alpha_wall", nt1);
  auto h_ap = Kokkos::create_mirror_view(d_alpha_pair);
  auto h_l = Kokkos::create_mirror_view(d_lambda);
  auto h_cp = Kokkos::create_mirror_view(d_cp);
  auto h_aw = Kokkos::create_mirror_view(d_alpha_wall);
  for (int k = 0; k < nt1 * nt1; k++) h_ap(k) = alpha_pair[k];
  for (int t = 0; t < nt1; t++) {
    h_l(t) = t ? lambda_of(t) : 0.0;
    h_cp(t) = t ? cp_of(t) : 0.0;
    h_aw(t) = alpha_wall_type[t];
  }
  Kokkos::deep_copy(d_alpha_pair, h_ap);
  Kokkos::deep_copy(d_lambda, h_l);
  Kokkos::deep_copy(d_cp, h_cp);
  Kokkos::deep_copy(d_alpha_wall, h_aw);
  d_qloc = Kokkos::View<double *, DeviceType>("heat/polyhedron/kk:qloc", nbound > 0 ? nbound : 1);
  h_qloc = Kokkos::create_mirror_view(d_qloc);
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> void FixHeatPolyhedronKokkos<DeviceType>::setup(int vflag)
{
  // the base class checks shapes and sets fixed temperatures on host data
  atomKK->sync(Host, MASK_MASK | TYPE_MASK | TAG_MASK | RMASS_MASK | TEMPERATURE_MASK);
  FixHeatPolyhedron::setup(vflag);
}

template <class DeviceType> void FixHeatPolyhedronKokkos<DeviceType>::end_of_step()
{
  FixHeatPolyhedron::end_of_step();
}

template <class DeviceType> void FixHeatPolyhedronKokkos<DeviceType>::apply_fixed_temperatures()
{
  atomKK->sync(Host, MASK_MASK | TEMPERATURE_MASK);
  FixHeatPolyhedron::apply_fixed_temperatures();
  atomKK->modified(Host, TEMPERATURE_MASK);
}

template <class DeviceType> double FixHeatPolyhedronKokkos<DeviceType>::total_energy()
{
  atomKK->sync(Host, MASK_MASK | TYPE_MASK | RMASS_MASK | TEMPERATURE_MASK);
  return FixHeatPolyhedron::total_energy();
}

/* ----------------------------------------------------------------------
   links
------------------------------------------------------------------------- */

template <class DeviceType> void FixHeatPolyhedronKokkos<DeviceType>::build_links()
{
  Kokkos::View<double **, Kokkos::LayoutRight, DeviceType> rec;
  int nrec = 0, newton = 1;
  if (pairKK && pairKK->device_records(rec, nrec, newton)) {
    links_newton = newton;
    atomKK->sync(execution_space, kHeatRead);
    // links from the pair's records: V > 0, both atoms in the group, H > 0 (build_links_from_pair)
    auto mask = atomKK->k_mask.view<DeviceType>();
    auto type = atomKK->k_type.view<DeviceType>();
    const FixHeatLinkOf<DeviceType> link_h_of{rec, mask, type, d_alpha_pair, d_lambda, tab.ntypes1, groupbit};
    int n = 0;
    Kokkos::parallel_reduce(
        Kokkos::RangePolicy<DeviceType>(0, nrec),
        KOKKOS_LAMBDA(const int c, int &cnt) {
          int i = 0, j = 0;
          cnt += link_h_of(c, i, j) > 0.0;
        },
        n);
    grow_links(n);
    auto link = d_link;
    auto link_h = d_link_h;
    Kokkos::parallel_scan(
        Kokkos::RangePolicy<DeviceType>(0, nrec), KOKKOS_LAMBDA(const int c, int &off, const bool final) {
          int i = 0, j = 0;
          const double h = link_h_of(c, i, j);
          if (!(h > 0.0)) return;
          if (final) {
            link(off, 0) = i;
            link(off, 1) = j;
            link_h(off) = h;
          }
          off++;
        });
    nlinks = n;
    build_plate_links_device();

    // contacts counted once over all ranks (FixHeatPolyhedron::build_links)
    auto tag = atomKK->k_tag.view<DeviceType>();
    const int nlocal = atom->nlocal, lnewton = links_newton;
    bigint cnt = 0, nall = 0;
    Kokkos::parallel_reduce(
        Kokkos::RangePolicy<DeviceType>(0, nlinks),
        KOKKOS_LAMBDA(const int k, bigint &m) {
          const int i = link(k, 0), j = link(k, 1);
          m += polyhedron::counted_once(lnewton, j, nlocal, tag[i], tag[j]);
        },
        cnt);
    MPI_Allreduce(&cnt, &nall, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    ncontacts = (double) nall;
    links_nbuild = neighbor->lastcall;
    links_valid = true;
    links_on_host = false;
    return;
  }
  // host: the base class (CPU pair's list, or the fix's own neighbour list), then an upload
  atomKK->sync(Host, kHeatRead);
  FixHeatPolyhedron::build_links();
  upload_links();
}

// one thread per owned atom: the conductance to every plate it touches (build_plate_links)
template <class DeviceType> void FixHeatPolyhedronKokkos<DeviceType>::build_plate_links_device()
{
  const int nlocal = atom->nlocal, np = tab.nplates;
  grow_plates();
  if (np == 0) return;
  auto x = atomKK->k_x.view<DeviceType>();
  auto quat = avecKK->k_quat.template view<DeviceType>();
  auto mask = atomKK->k_mask.view<DeviceType>();
  auto type = atomKK->k_type.view<DeviceType>();
  auto shape = avecKK->k_shape.template view<DeviceType>();
  auto type_shape = avecKK->k_type_shape.template view<DeviceType>();
  auto alpha_wall = d_alpha_wall;
  auto lambda = d_lambda;
  auto plate_h = d_plate_h;
  const FixHeatPolyhedronTables t = tab;
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, nlocal), KOKKOS_LAMBDA(const int i) {
        for (int p = 0; p < t.nplates; p++) plate_h(i, p) = 0.0;
        if (!(mask[i] & t.groupbit)) return;
        const int si = type_shape(type[i]);
        if (si < 0) return;
        const pcore::Shape &s = shape(si);
        const pcore::Pose pose{pcore::Vec3{x(i, 0), x(i, 1), x(i, 2)},
                               pcore::Quat{quat(i, 0), quat(i, 1), quat(i, 2), quat(i, 3)}};
        for (int p = 0; p < t.nplates; p++) {
          const pcore::Vec3 m{t.plate_m[p][0], t.plate_m[p][1], t.plate_m[p][2]};
          if (pcore::dot(m, pose.x) - t.plate_h[p] > s.radius) continue;    // bounding sphere clear
          pcore::PieceContact pc[pcore::kMaxPieces];
          const int n = pcore::overlap_pieces_halfspace(s, pose, m, t.plate_h[p], pc, pcore::kMaxPieces);
          double area = 0.0;    // section area A_w (sum over pieces)
          for (int k = 0; k < n; k++) area += pc[k].c.contact_area;
          plate_h(i, p) = pcore::contact_conductance(alpha_wall(type[i]), lambda(type[i]), area);
        }
      });
}

// room for n links (25 % more, so that a slowly growing count does not reallocate every step)
template <class DeviceType> void FixHeatPolyhedronKokkos<DeviceType>::grow_links(int n)
{
  if (n <= (int) d_link.extent(0)) return;
  d_link = Kokkos::View<int *[2], DeviceType>("heat/polyhedron/kk:link", n + n / 4 + 16);
  d_link_h = Kokkos::View<double *, DeviceType>("heat/polyhedron/kk:link_h", n + n / 4 + 16);
}

// one conductance per owned atom and plate
template <class DeviceType> void FixHeatPolyhedronKokkos<DeviceType>::grow_plates()
{
  if ((int) d_plate_h.extent(0) >= atom->nlocal && (int) d_plate_h.extent(1) == tab.nplates) return;
  d_plate_h = Kokkos::View<double **, Kokkos::LayoutRight, DeviceType>("heat/polyhedron/kk:plate_h", atom->nmax,
                                                                      tab.nplates);
}

// the base class's links/plinks (host) -> device
template <class DeviceType> void FixHeatPolyhedronKokkos<DeviceType>::upload_links()
{
  nlinks = (int) links.size();
  grow_links(nlinks);
  auto h_link = Kokkos::create_mirror_view(d_link);
  auto h_link_h = Kokkos::create_mirror_view(d_link_h);
  for (int k = 0; k < nlinks; k++) {
    h_link(k, 0) = links[k].i;
    h_link(k, 1) = links[k].j;
    h_link_h(k) = links[k].h;
  }
  Kokkos::deep_copy(d_link, h_link);
  Kokkos::deep_copy(d_link_h, h_link_h);
  const int np = tab.nplates;
  grow_plates();
  auto h_plate = Kokkos::create_mirror_view(d_plate_h);
  for (int i = 0; i < atom->nlocal; i++)
    for (int p = 0; p < np; p++) h_plate(i, p) = 0.0;
  for (const PlateLink &l : plinks) h_plate(l.i, l.p) = l.h;
  Kokkos::deep_copy(d_plate_h, h_plate);
  links_on_host = true;
}

// device -> the base class's links/plinks (for the steady solve)
template <class DeviceType> void FixHeatPolyhedronKokkos<DeviceType>::download_links()
{
  if (links_on_host) return;
  auto h_link = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d_link);
  auto h_link_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d_link_h);
  auto h_plate = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d_plate_h);
  links.clear();
  for (int k = 0; k < nlinks; k++) links.push_back({h_link(k, 0), h_link(k, 1), h_link_h(k)});
  plinks.clear();
  for (int i = 0; i < atom->nlocal; i++)
    for (int p = 0; p < tab.nplates; p++)
      if (h_plate(i, p) > 0.0) plinks.push_back({i, p, h_plate(i, p)});
  links_on_host = true;
}

// reverse communication (sum) of a device per-atom array through the host (FixHeatPolyhedron::reverse)
template <class DeviceType>
void FixHeatPolyhedronKokkos<DeviceType>::reverse_on_host(Kokkos::View<double *, DeviceType> &d_arr)
{
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d_arr);
  reverse({h.data()});
  Kokkos::deep_copy(d_arr, h);
}

/* ----------------------------------------------------------------------
   stability number: D_i = sum_j H_ij / C_i (FixHeatPolyhedron::check_stability)
------------------------------------------------------------------------- */

template <class DeviceType> void FixHeatPolyhedronKokkos<DeviceType>::check_stability()
{
  atomKK->sync(execution_space, kHeatRead);
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  if ((int) d_sum_h.extent(0) < nall) d_sum_h = Kokkos::View<double *, DeviceType>("heat/polyhedron/kk:sum_h", atom->nmax);
  auto sh = d_sum_h;
  auto link = d_link;
  auto link_h = d_link_h;
  const int lnewton = links_newton;
  Kokkos::deep_copy(Kokkos::subview(sh, std::make_pair(0, nall)), 0.0);
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, nlinks), KOKKOS_LAMBDA(const int k) {
        const int i = link(k, 0), j = link(k, 1);
        Kokkos::atomic_add(&sh(i), link_h(k));
        if (lnewton || j < nlocal) Kokkos::atomic_add(&sh(j), link_h(k));
      });
  if (links_newton) reverse_on_host(sh);

  auto mask = atomKK->k_mask.view<DeviceType>();
  auto type = atomKK->k_type.view<DeviceType>();
  auto tag = atomKK->k_tag.view<DeviceType>();
  auto rmass = atomKK->k_rmass.view<DeviceType>();
  auto cp = d_cp;
  auto plate_h = d_plate_h;
  const FixHeatPolyhedronTables t = tab;
  FixHeatPolyhedronDMax best{0.0, 0};
  const FixHeatDMaxKernel<DeviceType> kdmax{mask, type, tag, rmass, cp, sh, plate_h, t};
  Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType>(0, nlocal), kdmax, best);
  report_stability(best.d, best.t);
}

/* ----------------------------------------------------------------------
   one evaluation of the flows; with update_t the explicit step (FixHeatPolyhedron::heat_step)
------------------------------------------------------------------------- */

template <class DeviceType> void FixHeatPolyhedronKokkos<DeviceType>::heat_step(bool update_t)
{
  atomKK->sync(execution_space, kHeatRead);
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  auto temp = avecKK->k_temperature.template view<DeviceType>();
  auto hf = avecKK->k_heatflow.template view<DeviceType>();
  auto mask = atomKK->k_mask.view<DeviceType>();
  auto type = atomKK->k_type.view<DeviceType>();
  auto rmass = atomKK->k_rmass.view<DeviceType>();
  auto link = d_link;
  auto link_h = d_link_h;
  auto plate_h = d_plate_h;
  auto qloc = d_qloc;
  auto cp = d_cp;
  const FixHeatPolyhedronTables t = tab;
  const int lnewton = links_newton;
  Kokkos::deep_copy(Kokkos::subview(hf, std::make_pair(0, nall)), 0.0);
  Kokkos::deep_copy(qloc, 0.0);

  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, nlinks), KOKKOS_LAMBDA(const int k) {
        const int i = link(k, 0), j = link(k, 1);
        const double dq = pcore::heat_flow(link_h(k), temp(i), temp(j));    // into i
        const bool own_j = lnewton || j < nlocal;
        Kokkos::atomic_add(&hf(i), dq);
        if (own_j) Kokkos::atomic_add(&hf(j), -dq);
        if (t.nfixed == 0) return;
        // Q_b = sum_{i in b, j not in b} H_ij (T_i - T_j): heat into the bed through fixed group b
        const int fi = t.fixed_of(mask[i]), fj = t.fixed_of(mask[j]);
        if (fi == fj) return;
        if (fi >= 0) Kokkos::atomic_add(&qloc(t.fixed_bound[fi]), -dq);
        if (fj >= 0 && own_j) Kokkos::atomic_add(&qloc(t.fixed_bound[fj]), dq);
      });
  if (links_newton) {
    avecKK->k_heatflow.template modify<DeviceType>();
    avecKK->k_heatflow.template sync<LMPHostType>();
    double *h = avec->heatflow;
    reverse({h});
    for (int i = nlocal; i < nall; i++) h[i] = 0.0;    // so LAMMPS' own reverse comm adds nothing twice
    avecKK->k_heatflow.template modify<LMPHostType>();
    avecKK->k_heatflow.template sync<DeviceType>();
  }
  const double dt = dt_thermal();
  const int doupdate = update_t ? 1 : 0;
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, nlocal), KOKKOS_LAMBDA(const int i) {
        for (int p = 0; p < t.nplates; p++) {
          const double h = plate_h(i, p);
          if (!(h > 0.0)) continue;
          const double dq = pcore::heat_flow(h, temp(i), t.plate_temp[p]);
          hf(i) += dq;
          Kokkos::atomic_add(&qloc(t.plate_bound[p]), dq);
        }
        if (doupdate && t.is_free(mask[i]))
          temp(i) = pcore::temperature_step(temp(i), hf(i), dt, rmass[i] * cp(type[i]));
      });
  avecKK->k_heatflow.template modify<DeviceType>();
  Kokkos::deep_copy(h_qloc, qloc);
  for (int b = 0; b < nbound; b++) qlocal[b] = h_qloc(b);
  if (update_t) {
    // temperature is not in the atom style's per-step forward comm: the fix's (host) forward comm
    avecKK->k_temperature.template modify<DeviceType>();
    avecKK->k_temperature.template sync<LMPHostType>();
    forward({avec->temperature});
    avecKK->k_temperature.template modify<LMPHostType>();
  }
  reduce_boundary_flows(update_t);
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> void FixHeatPolyhedronKokkos<DeviceType>::steady_solve()
{
  atomKK->sync(Host, MASK_MASK | TYPE_MASK | RMASS_MASK | TEMPERATURE_MASK);
  download_links();
  FixHeatPolyhedron::steady_solve();
  atomKK->modified(Host, TEMPERATURE_MASK);
}

namespace LAMMPS_NS {
template class FixHeatPolyhedronKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class FixHeatPolyhedronKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
