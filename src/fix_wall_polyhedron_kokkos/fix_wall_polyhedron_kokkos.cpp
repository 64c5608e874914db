#include "fix_wall_polyhedron_kokkos.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "error.h"
#include "memory_kokkos.h"

#include "polyhedron_core/compound.h"
#include "polyhedron_core/rigid.h"

#include <type_traits>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   one atom against every wall: FixWallPolyhedron::wall_forces' loop body, from device arrays
------------------------------------------------------------------------- */

template <class DeviceType>
KOKKOS_INLINE_FUNCTION void FixWallPolyhedronKernel<DeviceType>::operator()(const int i, FixWallPolyhedronOut &out) const
{
  constexpr int H = pcore::kLawHistory;
  constexpr int kOut = FixWallPolyhedron::kOut;
  if (!(mask[i] & groupbit)) return;
  const int si = type_shape(type[i]);
  if (si < 0) return;
  const pcore::Shape &s = shape(si);
  const double mtr[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const pcore::Pose pose{pcore::Vec3{x(i, 0), x(i, 1), x(i, 2)},
                         pcore::Quat{quat(i, 0), quat(i, 1), quat(i, 2), quat(i, 3)}};
  pcore::LawBodies b;
  b.vb = b.wb = pcore::Vec3{0.0, 0.0, 0.0};
  bool have_motion = false;
  double hl[H];
  for (int w = 0; w < nwall; w++) {
    const int ww = wallwhich[w];
    const pcore::Vec3 m{mtr[ww][0], mtr[ww][1], mtr[ww][2]};
    const double h = (ww % 2 == 0) ? wall_coord[w] : -wall_coord[w];
    const int hw = w * npmax * H;
    pcore::PieceContact pc[pcore::kMaxPieces];
    int n = 0;
    if (pcore::dot(m, pose.x) - h < s.radius) n = pcore::overlap_pieces_halfspace(s, pose, m, h, pc, npmax);
    int touched = 0;
    for (int c = 0; c < n; c++) {
      if (!have_motion) {
        double q[4], L[3], in[3], wworld[3];
        for (int k = 0; k < 4; k++) q[k] = quat(i, k);
        for (int k = 0; k < 3; k++) L[k] = angmom(i, k), in[k] = type_inertia(type[i], k);
        pcore::rigid_omega_world(q, L, in, wworld);
        b.va = pcore::Vec3{v(i, 0), v(i, 1), v(i, 2)};
        b.wa = pcore::Vec3{wworld[0], wworld[1], wworld[2]};
        b.mstar = rmass[i];
        b.aref = type_aref(type[i]);
        b.d = pcore::Vec3{0.0, 0.0, 0.0};
        have_motion = true;
      }
      const int k = pc[c].k;
      touched |= 1 << k;
      for (int q = 0; q < H; q++) hl[q] = history(i, hw + k * H + q);
      const pcore::LawResult r = pcore::contact_law(pc[c].c, b, law, dt, hl);
      if (history_update)
        for (int q = 0; q < H; q++) history(i, hw + k * H + q) = hl[q];
      // one thread per atom: plain adds, in the CPU fix's order
      f(i, 0) -= r.force_b.x;
      f(i, 1) -= r.force_b.y;
      f(i, 2) -= r.force_b.z;
      torque(i, 0) += r.torque_a.x;
      torque(i, 1) += r.torque_a.y;
      torque(i, 2) += r.torque_a.z;
      out.v[kOut * w + 0] -= r.force_b.x;
      out.v[kOut * w + 1] -= r.force_b.y;
      out.v[kOut * w + 2] -= r.force_b.z;
      out.v[FixWallPolyhedron::kMaxWalls * kOut] += r.energy;
    }
    if (touched) out.v[kOut * w + 3] += 1.0;
    if (history_update)
      for (int k = 0; k < npmax; k++)
        if (!((touched >> k) & 1))
          for (int q = 0; q < H; q++) history(i, hw + k * H + q) = 0.0;
  }
}

/* ---------------------------------------------------------------------- */

template <class DeviceType>
FixWallPolyhedronKokkos<DeviceType>::FixWallPolyhedronKokkos(LAMMPS *lmp, int narg, char **arg) :
    FixWallPolyhedron(lmp, narg, arg), avecKK(nullptr), d_out("wall/polyhedron/kk:out"), out_on_device(0)
{
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = X_MASK | V_MASK | F_MASK | TORQUE_MASK | ANGMOM_MASK | MASK_MASK | TYPE_MASK | RMASS_MASK |
      QUAT_MASK;
  datamask_modify = F_MASK | TORQUE_MASK;
  avecKK = dynamic_cast<AtomVecPolyhedronKokkos *>(atom->avec);
  if (!avecKK)
    error->all(FLERR, "fix wall/polyhedron/kk: atom style is '{}', not polyhedron/kk; use 'atom_style "
               "polyhedron/kk' (or -sf kk)", atom->atom_style);
  // the base constructor grew a host-only array: replace it by the DualView (zero, as set_arrays)
  memory->destroy(history);
  history = nullptr;
  grow_arrays(atom->nmax);
}

template <class DeviceType> FixWallPolyhedronKokkos<DeviceType>::~FixWallPolyhedronKokkos()
{
  if (copymode) return;
  memoryKK->destroy_kokkos(k_history, history);
  history = nullptr;
}

template <class DeviceType> void FixWallPolyhedronKokkos<DeviceType>::init()
{
  FixWallPolyhedron::init();
  avecKK = dynamic_cast<AtomVecPolyhedronKokkos *>(atom->avec);
  if (!avecKK) error->all(FLERR, "fix wall/polyhedron/kk: atom style is no longer polyhedron/kk");
  const int n = atom->ntypes + 1;
  d_type_aref = Kokkos::View<double *, DeviceType>("wall/polyhedron/kk:aref", n);
  d_type_inertia = Kokkos::View<double *[3], DeviceType>("wall/polyhedron/kk:inertia", n);
  auto h_aref = Kokkos::create_mirror_view(d_type_aref);
  auto h_in = Kokkos::create_mirror_view(d_type_inertia);
  for (int t = 0; t < n; t++) {
    h_aref(t) = type_aref[t];
    for (int k = 0; k < 3; k++) h_in(t, k) = type_inertia[3 * t + k];
  }
  Kokkos::deep_copy(d_type_aref, h_aref);
  Kokkos::deep_copy(d_type_inertia, h_in);
}

template <class DeviceType> void FixWallPolyhedronKokkos<DeviceType>::wall_forces(int history_update)
{
  atomKK->sync(execution_space, datamask_read);
  k_history.template sync<DeviceType>();

  FixWallPolyhedronKernel<DeviceType> k;
  k.x = atomKK->k_x.view<DeviceType>();
  k.v = atomKK->k_v.view<DeviceType>();
  k.angmom = atomKK->k_angmom.view<DeviceType>();
  k.quat = avecKK->k_quat.template view<DeviceType>();
  k.f = atomKK->k_f.view<DeviceType>();
  k.torque = atomKK->k_torque.view<DeviceType>();
  k.type = atomKK->k_type.view<DeviceType>();
  k.mask = atomKK->k_mask.view<DeviceType>();
  k.rmass = atomKK->k_rmass.view<DeviceType>();
  k.history = k_history.template view<DeviceType>();
  k.shape = avecKK->k_shape.template view<DeviceType>();
  k.type_shape = avecKK->k_type_shape.template view<DeviceType>();
  k.type_aref = d_type_aref;
  k.type_inertia = d_type_inertia;
  k.law = law;
  k.nwall = nwall;
  k.npmax = npmax;
  k.groupbit = groupbit;
  k.history_update = history_update;
  k.dt = dt;
  for (int w = 0; w < kMaxWalls; w++) {
    k.wallwhich[w] = w < nwall ? wallwhich[w] : 0;
    k.wall_coord[w] = w < nwall ? wall_coord[w] : 0.0;
  }

  // reduced into device memory: no fence here (a host result would make the host wait every step)
  Kokkos::parallel_reduce(Kokkos::RangePolicy<DeviceType>(0, atom->nlocal), k, d_out);
  k_history.template modify<DeviceType>();
  atomKK->modified(execution_space, datamask_modify);
  out_on_device = 1;
  out_reduced = 0;
}

template <class DeviceType> void FixWallPolyhedronKokkos<DeviceType>::fetch_out()
{
  if (!out_on_device) return;
  FixWallPolyhedronOut out;
  Kokkos::deep_copy(out, d_out);
  for (int m = 0; m <= kMaxWalls * kOut; m++) local_out[m] = out.v[m];
  out_on_device = 0;
}

template <class DeviceType> double FixWallPolyhedronKokkos<DeviceType>::compute_scalar()
{
  fetch_out();
  return FixWallPolyhedron::compute_scalar();
}

template <class DeviceType> double FixWallPolyhedronKokkos<DeviceType>::compute_vector(int n)
{
  fetch_out();
  return FixWallPolyhedron::compute_vector(n);
}

/* per-atom history on the host (sorting, exchange, restart): the base class's code on the DualView's
   host side, synced before and marked modified after -------------------------------------------- */

// DualView::resize keeps only the newest side's data (with neither marked newer: the device's, and a
// fresh, empty host mirror on CUDA), so the device is made newest first; host users sync before use
template <class DeviceType> void FixWallPolyhedronKokkos<DeviceType>::grow_arrays(int nmax)
{
  k_history.template sync<DeviceType>();
  k_history.template modify<DeviceType>();
  memoryKK->grow_kokkos(k_history, history, nmax, nhist, "wall/polyhedron/kk:history");
}

template <class DeviceType> void FixWallPolyhedronKokkos<DeviceType>::copy_arrays(int i, int j, int delflag)
{
  k_history.template sync<LMPHostType>();
  FixWallPolyhedron::copy_arrays(i, j, delflag);
  k_history.template modify<LMPHostType>();
}

template <class DeviceType> void FixWallPolyhedronKokkos<DeviceType>::set_arrays(int i)
{
  k_history.template sync<LMPHostType>();
  FixWallPolyhedron::set_arrays(i);
  k_history.template modify<LMPHostType>();
}

template <class DeviceType> int FixWallPolyhedronKokkos<DeviceType>::pack_exchange(int i, double *buf)
{
  k_history.template sync<LMPHostType>();
  return FixWallPolyhedron::pack_exchange(i, buf);
}

template <class DeviceType> int FixWallPolyhedronKokkos<DeviceType>::unpack_exchange(int nlocal, double *buf)
{
  k_history.template sync<LMPHostType>();
  const int n = FixWallPolyhedron::unpack_exchange(nlocal, buf);
  k_history.template modify<LMPHostType>();
  return n;
}

template <class DeviceType> int FixWallPolyhedronKokkos<DeviceType>::pack_restart(int i, double *buf)
{
  k_history.template sync<LMPHostType>();
  return FixWallPolyhedron::pack_restart(i, buf);
}

template <class DeviceType> void FixWallPolyhedronKokkos<DeviceType>::unpack_restart(int nlocal, int nth)
{
  k_history.template sync<LMPHostType>();
  FixWallPolyhedron::unpack_restart(nlocal, nth);
  k_history.template modify<LMPHostType>();
}

namespace LAMMPS_NS {
template class FixWallPolyhedronKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class FixWallPolyhedronKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
