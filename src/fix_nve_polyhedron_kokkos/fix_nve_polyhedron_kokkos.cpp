#include "fix_nve_polyhedron_kokkos.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "error.h"

#include "polyhedron_core/rigid.h"

#include <type_traits>
#include <utility>

using namespace LAMMPS_NS;

namespace {

// The two half steps as kernels; plain structs of views (not the fix) so a copy is cheap and safe.
template <class DeviceType, int INITIAL> struct NVEPolyhedronFunctor {
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;
  typename AT::t_x_array x;
  typename AT::t_v_array v, angmom;
  typename AT::t_f_array_const f, torque;
  typename AT::t_float_1d_randomread rmass;
  typename AT::t_int_1d_randomread type, mask;
  typename std::decay<decltype(std::declval<PolyhedronKK::tdual_quat &>().template view<DeviceType>())>::type quat;
  typename std::decay<decltype(std::declval<PolyhedronKK::tdual_double3 &>().template view<DeviceType>())>::type inertia;
  double dtv, dtf;
  int groupbit;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const
  {
    if (!(mask(i) & groupbit)) return;
    double vi[3] = {v(i, 0), v(i, 1), v(i, 2)};
    double li[3] = {angmom(i, 0), angmom(i, 1), angmom(i, 2)};
    const double fi[3] = {f(i, 0), f(i, 1), f(i, 2)};
    const double ti[3] = {torque(i, 0), torque(i, 1), torque(i, 2)};
    pcore::rigid_half_kick(dtf, rmass(i), vi, fi, li, ti);
    if (INITIAL) {
      double xi[3] = {x(i, 0), x(i, 1), x(i, 2)};
      pcore::rigid_drift(dtv, xi, vi);
      double qi[4] = {quat(i, 0), quat(i, 1), quat(i, 2), quat(i, 3)};
      const int t = type(i);
      const double in[3] = {inertia(t, 0), inertia(t, 1), inertia(t, 2)};
      pcore::rigid_free_rotate(qi, li, in, dtv);
      for (int k = 0; k < 3; k++) x(i, k) = xi[k];
      for (int k = 0; k < 4; k++) quat(i, k) = qi[k];
    }
    for (int k = 0; k < 3; k++) v(i, k) = vi[k], angmom(i, k) = li[k];
  }
};

}    // namespace

template <class DeviceType>
FixNVEPolyhedronKokkos<DeviceType>::FixNVEPolyhedronKokkos(LAMMPS *lmp, int narg, char **arg) :
    FixNVEPolyhedron(lmp, narg, arg), avecKK(nullptr)
{
  avecKK = dynamic_cast<AtomVecPolyhedronKokkos *>(atom->avec);
  if (!avecKK)
    error->all(FLERR, "fix {}: atom style is '{}', not polyhedron/kk; run with -k on ... -sf kk (or "
               "use atom_style polyhedron/kk) so the atoms live in Kokkos views", style, atom->atom_style);
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = X_MASK | V_MASK | F_MASK | MASK_MASK | RMASS_MASK | TYPE_MASK | ANGMOM_MASK |
      TORQUE_MASK | QUAT_MASK;
  datamask_modify = X_MASK | V_MASK | ANGMOM_MASK | QUAT_MASK;
}

template <class DeviceType> void FixNVEPolyhedronKokkos<DeviceType>::init()
{
  avecKK = dynamic_cast<AtomVecPolyhedronKokkos *>(atom->avec);
  if (!avecKK) error->all(FLERR, "fix {}: atom style is no longer polyhedron/kk", style);
  // the base checks masses and radii against the shapes on the host
  atomKK->sync(Host, TAG_MASK | TYPE_MASK | MASK_MASK | RMASS_MASK | RADIUS_MASK);
  FixNVEPolyhedron::init();
  const int nt = atom->ntypes;
  k_inertia = PolyhedronKK::tdual_double3("nve/polyhedron/kk:inertia", nt + 1);
  for (int t = 0; t <= nt; t++)
    for (int k = 0; k < 3; k++) k_inertia.h_view(t, k) = inertia[3 * t + k];
  k_inertia.modify<LMPHostType>();
  k_inertia.sync<DeviceType>();
}

template <class DeviceType> void FixNVEPolyhedronKokkos<DeviceType>::initial_integrate(int)
{
  atomKK->sync(execution_space, datamask_read);
  atomKK->modified(execution_space, datamask_modify);
  NVEPolyhedronFunctor<DeviceType, 1> fn;
  fn.x = atomKK->k_x.view<DeviceType>();
  fn.v = atomKK->k_v.view<DeviceType>();
  fn.angmom = atomKK->k_angmom.view<DeviceType>();
  fn.f = atomKK->k_f.view<DeviceType>();
  fn.torque = atomKK->k_torque.view<DeviceType>();
  fn.rmass = atomKK->k_rmass.view<DeviceType>();
  fn.type = atomKK->k_type.view<DeviceType>();
  fn.mask = atomKK->k_mask.view<DeviceType>();
  fn.quat = avecKK->k_quat.view<DeviceType>();
  fn.inertia = k_inertia.view<DeviceType>();
  fn.dtv = dtv;
  fn.dtf = dtf;
  fn.groupbit = groupbit;
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;
  Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType>(0, nlocal), fn);
}

template <class DeviceType> void FixNVEPolyhedronKokkos<DeviceType>::final_integrate()
{
  const unsigned int rd = V_MASK | F_MASK | MASK_MASK | RMASS_MASK | ANGMOM_MASK | TORQUE_MASK;
  atomKK->sync(execution_space, rd);
  atomKK->modified(execution_space, V_MASK | ANGMOM_MASK);
  NVEPolyhedronFunctor<DeviceType, 0> fn;
  fn.v = atomKK->k_v.view<DeviceType>();
  fn.angmom = atomKK->k_angmom.view<DeviceType>();
  fn.f = atomKK->k_f.view<DeviceType>();
  fn.torque = atomKK->k_torque.view<DeviceType>();
  fn.rmass = atomKK->k_rmass.view<DeviceType>();
  fn.mask = atomKK->k_mask.view<DeviceType>();
  fn.dtv = dtv;
  fn.dtf = dtf;
  fn.groupbit = groupbit;
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;
  Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType>(0, nlocal), fn);
}

template <class DeviceType> double FixNVEPolyhedronKokkos<DeviceType>::compute_scalar()
{
  atomKK->sync(Host, MASK_MASK | TYPE_MASK | QUAT_MASK | ANGMOM_MASK);
  return FixNVEPolyhedron::compute_scalar();
}

namespace LAMMPS_NS {
template class FixNVEPolyhedronKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class FixNVEPolyhedronKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS
