/* atom_style polyhedron/kk: see the header for the data layout, the masks and the comm paths.
   Host paths reuse the generic AtomVec field loops (same field lists as atom_style polyhedron, set by
   AtomVecPolyhedron::setup_polyhedron_fields) on the host views, with a sync before and a
   modified() after; device paths are the kernels below. */
#include "atom_vec_polyhedron_kokkos.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "comm_kokkos.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "kokkos.h"
#include "memory_kokkos.h"
#include "modify.h"

#include <type_traits>
#include <utility>

using namespace LAMMPS_NS;

namespace {

// The view of DualView DV in memory space of D (host or device), by value.
template <class D, class DV>
using view_of = typename std::decay<decltype(std::declval<DV &>().template view<D>())>::type;

// Per-atom values of each buffer kind (the host paths use the generic AtomVec layouts).
constexpr int NCOMM = 3 + 4;                            // x quat
constexpr int NCOMM_VEL = 3 + 3 + 4 + 3;                // x v quat angmom
constexpr int NBORDER = 3 + 3 + 1 + 1 + 4 + 1;          // x tag type mask radius rmass quat temperature
constexpr int NBORDER_VEL = NBORDER + 3 + 3;            // + v angmom
constexpr int NEXCHANGE = 1 + 3 + 3 + 4 + 2 + 3 + 4 + 1;    // count x v tag type mask image radius rmass angmom quat temperature

const unsigned int COMM_MASK = X_MASK | QUAT_MASK;
const unsigned int COMM_VEL_MASK = X_MASK | V_MASK | QUAT_MASK | ANGMOM_MASK;
const unsigned int BORDER_MASK =
    X_MASK | TAG_MASK | TYPE_MASK | MASK_MASK | RADIUS_MASK | RMASS_MASK | QUAT_MASK | TEMPERATURE_MASK;
const unsigned int BORDER_VEL_MASK = BORDER_MASK | V_MASK | ANGMOM_MASK;
const unsigned int EXCHANGE_MASK = X_MASK | V_MASK | TAG_MASK | TYPE_MASK | MASK_MASK | IMAGE_MASK |
    RADIUS_MASK | RMASS_MASK | ANGMOM_MASK | QUAT_MASK | TEMPERATURE_MASK;
const unsigned int COPY_MASK = EXCHANGE_MASK;
const unsigned int REVERSE_MASK = F_MASK | TORQUE_MASK | HEATFLOW_MASK;

// Periodic image shift of a forward-communicated position (as AtomVecKokkos_PackComm does).
struct Shift {
  double xprd, yprd, zprd, xy, xz, yz;
  double pbc[6];
  double h_rate[6];
  int deform_groupbit;
  Shift(const Domain *domain, const int *p, const double *hr, int dgb) :
      xprd(domain->xprd), yprd(domain->yprd), zprd(domain->zprd), xy(domain->xy), xz(domain->xz),
      yz(domain->yz), deform_groupbit(dgb)
  {
    for (int k = 0; k < 6; k++) pbc[k] = p ? p[k] : 0;
    for (int k = 0; k < 6; k++) h_rate[k] = hr ? hr[k] : 0.0;
  }
  template <int PBC, int TRI> KOKKOS_INLINE_FUNCTION void apply(const double *xin, double *xout) const
  {
    xout[0] = xin[0];
    xout[1] = xin[1];
    xout[2] = xin[2];
    if (PBC) {
      if (TRI) {
        xout[0] += pbc[0] * xprd + pbc[5] * xy + pbc[4] * xz;
        xout[1] += pbc[1] * yprd + pbc[3] * yz;
        xout[2] += pbc[2] * zprd;
      } else {
        xout[0] += pbc[0] * xprd;
        xout[1] += pbc[1] * yprd;
        xout[2] += pbc[2] * zprd;
      }
    }
  }
  KOKKOS_INLINE_FUNCTION void vremap(double *v) const
  {
    v[0] += pbc[0] * h_rate[0] + pbc[5] * h_rate[5] + pbc[4] * h_rate[4];
    v[1] += pbc[1] * h_rate[1] + pbc[3] * h_rate[3];
    v[2] += pbc[2] * h_rate[2];
  }
};

// Forward comm: pack the list of swap iswap into buf, or (SELF) write the ghosts nfirst.. directly.
template <class D, int PBC, int TRI, int VEL, int VREMAP, int SELF> struct PackCommFunctor {
  typedef D device_type;
  typedef ArrayTypes<D> AT;
  typename AT::t_x_array x;
  typename AT::t_v_array v, angmom;
  typename AT::t_int_1d mask;
  view_of<D, PolyhedronKK::tdual_quat> quat;
  typename AT::t_xfloat_2d_um buf;
  typename AT::t_int_2d_const list;
  int iswap, nfirst;
  Shift s;

  PackCommFunctor(AtomKokkos *atomKK, AtomVecPolyhedronKokkos *avec, const DAT::tdual_xfloat_2d &k_buf,
                  const DAT::tdual_int_2d &k_list, int iswap_, int nfirst_, const Shift &s_) :
      x(atomKK->k_x.view<D>()), v(atomKK->k_v.view<D>()), angmom(atomKK->k_angmom.view<D>()),
      mask(atomKK->k_mask.view<D>()), quat(avec->k_quat.view<D>()), list(k_list.view<D>()),
      iswap(iswap_), nfirst(nfirst_), s(s_)
  {
    if (!SELF) {
      const int n = VEL ? NCOMM_VEL : NCOMM;
      const size_t maxsend = (k_buf.view<D>().extent(0) * k_buf.view<D>().extent(1)) / n;
      buf = typename AT::t_xfloat_2d_um(k_buf.view<D>().data(), maxsend, n);
    }
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int &i) const
  {
    const int j = list(iswap, i);
    double xi[3] = {x(j, 0), x(j, 1), x(j, 2)}, xo[3];
    s.template apply<PBC, TRI>(xi, xo);
    double vo[3] = {0.0, 0.0, 0.0};
    if (VEL) {
      vo[0] = v(j, 0);
      vo[1] = v(j, 1);
      vo[2] = v(j, 2);
      if (VREMAP && (mask(j) & s.deform_groupbit)) s.vremap(vo);
    }
    if (SELF) {
      const int g = i + nfirst;
      for (int k = 0; k < 3; k++) x(g, k) = xo[k];
      for (int k = 0; k < 4; k++) quat(g, k) = quat(j, k);
      if (VEL)
        for (int k = 0; k < 3; k++) v(g, k) = vo[k], angmom(g, k) = angmom(j, k);
    } else {
      int m = 0;
      for (int k = 0; k < 3; k++) buf(i, m++) = xo[k];
      if (VEL)
        for (int k = 0; k < 3; k++) buf(i, m++) = vo[k];
      for (int k = 0; k < 4; k++) buf(i, m++) = quat(j, k);
      if (VEL)
        for (int k = 0; k < 3; k++) buf(i, m++) = angmom(j, k);
    }
  }
};

template <class D, int VEL> struct UnpackCommFunctor {
  typedef D device_type;
  typedef ArrayTypes<D> AT;
  typename AT::t_x_array x;
  typename AT::t_v_array v, angmom;
  view_of<D, PolyhedronKK::tdual_quat> quat;
  typename AT::t_xfloat_2d_const_um buf;
  int first;

  UnpackCommFunctor(AtomKokkos *atomKK, AtomVecPolyhedronKokkos *avec, const DAT::tdual_xfloat_2d &k_buf,
                    int first_) :
      x(atomKK->k_x.view<D>()), v(atomKK->k_v.view<D>()), angmom(atomKK->k_angmom.view<D>()),
      quat(avec->k_quat.view<D>()), first(first_)
  {
    const int n = VEL ? NCOMM_VEL : NCOMM;
    const size_t maxsend = (k_buf.view<D>().extent(0) * k_buf.view<D>().extent(1)) / n;
    buf = typename AT::t_xfloat_2d_const_um(k_buf.view<D>().data(), maxsend, n);
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int &i) const
  {
    const int g = i + first;
    int m = 0;
    for (int k = 0; k < 3; k++) x(g, k) = buf(i, m++);
    if (VEL)
      for (int k = 0; k < 3; k++) v(g, k) = buf(i, m++);
    for (int k = 0; k < 4; k++) quat(g, k) = buf(i, m++);
    if (VEL)
      for (int k = 0; k < 3; k++) angmom(g, k) = buf(i, m++);
  }
};

// Single rank: every swap at once (CommKokkos's fused self copy), x and quat.
template <class D, int TRI> struct PackCommSelfFusedFunctor {
  typedef D device_type;
  typedef ArrayTypes<D> AT;
  typename AT::t_x_array x;
  view_of<D, PolyhedronKK::tdual_quat> quat;
  typename AT::t_int_2d_const list, pbc;
  typename AT::t_int_1d_const pbc_flag, firstrecv, sendnum_scan, g2l;
  double xprd, yprd, zprd, xy, xz, yz;

  PackCommSelfFusedFunctor(AtomKokkos *atomKK, AtomVecPolyhedronKokkos *avec,
                           const DAT::tdual_int_2d &k_list, const DAT::tdual_int_2d &k_pbc,
                           const DAT::tdual_int_1d &k_pbc_flag, const DAT::tdual_int_1d &k_firstrecv,
                           const DAT::tdual_int_1d &k_sendnum_scan, const DAT::tdual_int_1d &k_g2l,
                           const Domain *domain) :
      x(atomKK->k_x.view<D>()), quat(avec->k_quat.view<D>()), list(k_list.view<D>()),
      pbc(k_pbc.view<D>()), pbc_flag(k_pbc_flag.view<D>()), firstrecv(k_firstrecv.view<D>()),
      sendnum_scan(k_sendnum_scan.view<D>()), g2l(k_g2l.view<D>()), xprd(domain->xprd),
      yprd(domain->yprd), zprd(domain->zprd), xy(domain->xy), xz(domain->xz), yz(domain->yz)
  {
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int &ii) const
  {
    int iswap = 0;
    while (ii >= sendnum_scan[iswap]) iswap++;
    const int i = iswap > 0 ? ii - sendnum_scan[iswap - 1] : ii;
    const int nfirst = firstrecv[iswap];
    const int nlocal = firstrecv[0];
    int j = list(iswap, i);
    if (j >= nlocal) j = g2l(j - nlocal);
    const int g = i + nfirst;
    double dx = 0.0, dy = 0.0, dz = 0.0;
    if (pbc_flag(ii)) {
      if (TRI) {
        dx = pbc(ii, 0) * xprd + pbc(ii, 5) * xy + pbc(ii, 4) * xz;
        dy = pbc(ii, 1) * yprd + pbc(ii, 3) * yz;
        dz = pbc(ii, 2) * zprd;
      } else {
        dx = pbc(ii, 0) * xprd;
        dy = pbc(ii, 1) * yprd;
        dz = pbc(ii, 2) * zprd;
      }
    }
    x(g, 0) = x(j, 0) + dx;
    x(g, 1) = x(j, 1) + dy;
    x(g, 2) = x(j, 2) + dz;
    for (int k = 0; k < 4; k++) quat(g, k) = quat(j, k);
  }
};

// Borders: x tag type mask radius rmass quat temperature [v angmom]
template <class D, int PBC, int VEL, int VREMAP> struct PackBorderFunctor {
  typedef D device_type;
  typedef ArrayTypes<D> AT;
  typename AT::t_xfloat_2d_um buf;
  typename AT::t_int_2d_const list;
  int iswap;
  typename AT::t_x_array x;
  typename AT::t_v_array v, angmom;
  typename AT::t_tagint_1d tag;
  typename AT::t_int_1d type, mask;
  typename AT::t_float_1d radius, rmass, temperature;
  view_of<D, PolyhedronKK::tdual_quat> quat;
  double dx, dy, dz;
  Shift s;

  PackBorderFunctor(AtomKokkos *atomKK, AtomVecPolyhedronKokkos *avec, const DAT::tdual_xfloat_2d &k_buf,
                    const DAT::tdual_int_2d &k_list, int iswap_, double dx_, double dy_, double dz_,
                    const Shift &s_) :
      list(k_list.view<D>()), iswap(iswap_), x(atomKK->k_x.view<D>()), v(atomKK->k_v.view<D>()),
      angmom(atomKK->k_angmom.view<D>()), tag(atomKK->k_tag.view<D>()),
      type(atomKK->k_type.view<D>()), mask(atomKK->k_mask.view<D>()),
      radius(atomKK->k_radius.view<D>()), rmass(atomKK->k_rmass.view<D>()),
      temperature(avec->k_temperature.view<D>()), quat(avec->k_quat.view<D>()), dx(dx_), dy(dy_),
      dz(dz_), s(s_)
  {
    const int n = VEL ? NBORDER_VEL : NBORDER;
    const size_t maxsend = (k_buf.view<D>().extent(0) * k_buf.view<D>().extent(1)) / n;
    buf = typename AT::t_xfloat_2d_um(k_buf.view<D>().data(), maxsend, n);
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int &i) const
  {
    const int j = list(iswap, i);
    buf(i, 0) = x(j, 0) + (PBC ? dx : 0.0);
    buf(i, 1) = x(j, 1) + (PBC ? dy : 0.0);
    buf(i, 2) = x(j, 2) + (PBC ? dz : 0.0);
    buf(i, 3) = d_ubuf(tag(j)).d;
    buf(i, 4) = d_ubuf(type(j)).d;
    buf(i, 5) = d_ubuf(mask(j)).d;
    buf(i, 6) = radius(j);
    buf(i, 7) = rmass(j);
    for (int k = 0; k < 4; k++) buf(i, 8 + k) = quat(j, k);
    buf(i, 12) = temperature(j);
    if (VEL) {
      double vo[3] = {v(j, 0), v(j, 1), v(j, 2)};
      if (PBC && VREMAP && (mask(j) & s.deform_groupbit)) s.vremap(vo);
      for (int k = 0; k < 3; k++) buf(i, 13 + k) = vo[k];
      for (int k = 0; k < 3; k++) buf(i, 16 + k) = angmom(j, k);
    }
  }
};

template <class D, int VEL> struct UnpackBorderFunctor {
  typedef D device_type;
  typedef ArrayTypes<D> AT;
  typename AT::t_xfloat_2d_const_um buf;
  typename AT::t_x_array x;
  typename AT::t_v_array v, angmom;
  typename AT::t_tagint_1d tag;
  typename AT::t_int_1d type, mask;
  typename AT::t_float_1d radius, rmass, temperature;
  view_of<D, PolyhedronKK::tdual_quat> quat;
  int first;

  UnpackBorderFunctor(AtomKokkos *atomKK, AtomVecPolyhedronKokkos *avec,
                      const DAT::tdual_xfloat_2d &k_buf, int first_) :
      x(atomKK->k_x.view<D>()), v(atomKK->k_v.view<D>()), angmom(atomKK->k_angmom.view<D>()),
      tag(atomKK->k_tag.view<D>()), type(atomKK->k_type.view<D>()), mask(atomKK->k_mask.view<D>()),
      radius(atomKK->k_radius.view<D>()), rmass(atomKK->k_rmass.view<D>()),
      temperature(avec->k_temperature.view<D>()), quat(avec->k_quat.view<D>()), first(first_)
  {
    const int n = VEL ? NBORDER_VEL : NBORDER;
    const size_t maxsend = (k_buf.view<D>().extent(0) * k_buf.view<D>().extent(1)) / n;
    buf = typename AT::t_xfloat_2d_const_um(k_buf.view<D>().data(), maxsend, n);
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int &i) const
  {
    const int g = i + first;
    for (int k = 0; k < 3; k++) x(g, k) = buf(i, k);
    tag(g) = (tagint) d_ubuf(buf(i, 3)).i;
    type(g) = (int) d_ubuf(buf(i, 4)).i;
    mask(g) = (int) d_ubuf(buf(i, 5)).i;
    radius(g) = buf(i, 6);
    rmass(g) = buf(i, 7);
    for (int k = 0; k < 4; k++) quat(g, k) = buf(i, 8 + k);
    temperature(g) = buf(i, 12);
    if (VEL) {
      for (int k = 0; k < 3; k++) v(g, k) = buf(i, 13 + k);
      for (int k = 0; k < 3; k++) angmom(g, k) = buf(i, 16 + k);
    }
  }
};

// Exchange: pack the leaving atoms, and fill their slots from the copy list (as sphere/kk does).
template <class D> struct ExchangeFields {
  typedef ArrayTypes<D> AT;
  typename AT::t_x_array x;
  typename AT::t_v_array v, angmom;
  typename AT::t_tagint_1d tag;
  typename AT::t_int_1d type, mask;
  typename AT::t_imageint_1d image;
  typename AT::t_float_1d radius, rmass, temperature;
  view_of<D, PolyhedronKK::tdual_quat> quat;
  ExchangeFields(AtomKokkos *atomKK, AtomVecPolyhedronKokkos *avec) :
      x(atomKK->k_x.view<D>()), v(atomKK->k_v.view<D>()), angmom(atomKK->k_angmom.view<D>()),
      tag(atomKK->k_tag.view<D>()), type(atomKK->k_type.view<D>()), mask(atomKK->k_mask.view<D>()),
      image(atomKK->k_image.view<D>()), radius(atomKK->k_radius.view<D>()),
      rmass(atomKK->k_rmass.view<D>()), temperature(avec->k_temperature.view<D>()),
      quat(avec->k_quat.view<D>())
  {
  }
  KOKKOS_INLINE_FUNCTION void copy(int j, int i) const    // atom j -> slot i
  {
    for (int k = 0; k < 3; k++) x(i, k) = x(j, k), v(i, k) = v(j, k), angmom(i, k) = angmom(j, k);
    for (int k = 0; k < 4; k++) quat(i, k) = quat(j, k);
    tag(i) = tag(j);
    type(i) = type(j);
    mask(i) = mask(j);
    image(i) = image(j);
    radius(i) = radius(j);
    rmass(i) = rmass(j);
    temperature(i) = temperature(j);
  }
};

template <class D> struct PackExchangeFunctor {
  typedef D device_type;
  typedef ArrayTypes<D> AT;
  ExchangeFields<D> a;
  typename AT::t_xfloat_2d_um buf;
  typename AT::t_int_1d_const sendlist, copylist;

  PackExchangeFunctor(AtomKokkos *atomKK, AtomVecPolyhedronKokkos *avec, const DAT::tdual_xfloat_2d &k_buf,
                      const DAT::tdual_int_1d &k_sendlist, const DAT::tdual_int_1d &k_copylist) :
      a(atomKK, avec), sendlist(k_sendlist.view<D>()), copylist(k_copylist.view<D>())
  {
    const size_t maxsend = (k_buf.view<D>().extent(0) * k_buf.view<D>().extent(1)) / NEXCHANGE;
    buf = typename AT::t_xfloat_2d_um(k_buf.view<D>().data(), maxsend, NEXCHANGE);
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int &mysend) const
  {
    const int i = sendlist(mysend);
    int m = 0;
    buf(mysend, m++) = NEXCHANGE;
    for (int k = 0; k < 3; k++) buf(mysend, m++) = a.x(i, k);
    for (int k = 0; k < 3; k++) buf(mysend, m++) = a.v(i, k);
    buf(mysend, m++) = d_ubuf(a.tag(i)).d;
    buf(mysend, m++) = d_ubuf(a.type(i)).d;
    buf(mysend, m++) = d_ubuf(a.mask(i)).d;
    buf(mysend, m++) = d_ubuf(a.image(i)).d;
    buf(mysend, m++) = a.radius(i);
    buf(mysend, m++) = a.rmass(i);
    for (int k = 0; k < 3; k++) buf(mysend, m++) = a.angmom(i, k);
    for (int k = 0; k < 4; k++) buf(mysend, m++) = a.quat(i, k);
    buf(mysend, m++) = a.temperature(i);
    const int j = copylist(mysend);
    if (j > -1) a.copy(j, i);
  }
};

template <class D> struct UnpackExchangeFunctor {
  typedef D device_type;
  typedef ArrayTypes<D> AT;
  ExchangeFields<D> a;
  typename AT::t_xfloat_2d_um buf;
  typename AT::t_int_1d nlocal;
  int dim;
  double lo, hi;

  UnpackExchangeFunctor(AtomKokkos *atomKK, AtomVecPolyhedronKokkos *avec,
                        const DAT::tdual_xfloat_2d &k_buf, const DAT::tdual_int_1d &k_nlocal, int dim_,
                        double lo_, double hi_) :
      a(atomKK, avec), nlocal(k_nlocal.view<D>()), dim(dim_), lo(lo_), hi(hi_)
  {
    const size_t maxsend = (k_buf.view<D>().extent(0) * k_buf.view<D>().extent(1)) / NEXCHANGE;
    buf = typename AT::t_xfloat_2d_um(k_buf.view<D>().data(), maxsend, NEXCHANGE);
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int &myrecv) const
  {
    const double xd = buf(myrecv, dim + 1);
    if (xd < lo || xd >= hi) return;
    const int i = Kokkos::atomic_fetch_add(&nlocal(0), 1);
    int m = 1;
    for (int k = 0; k < 3; k++) a.x(i, k) = buf(myrecv, m++);
    for (int k = 0; k < 3; k++) a.v(i, k) = buf(myrecv, m++);
    a.tag(i) = (tagint) d_ubuf(buf(myrecv, m++)).i;
    a.type(i) = (int) d_ubuf(buf(myrecv, m++)).i;
    a.mask(i) = (int) d_ubuf(buf(myrecv, m++)).i;
    a.image(i) = (imageint) d_ubuf(buf(myrecv, m++)).i;
    a.radius(i) = buf(myrecv, m++);
    a.rmass(i) = buf(myrecv, m++);
    for (int k = 0; k < 3; k++) a.angmom(i, k) = buf(myrecv, m++);
    for (int k = 0; k < 4; k++) a.quat(i, k) = buf(myrecv, m++);
    a.temperature(i) = buf(myrecv, m++);
  }
};

}    // namespace

/* ---------------------------------------------------------------------------------------------
   construction, storage
   --------------------------------------------------------------------------------------------- */

AtomVecPolyhedronKokkos::AtomVecPolyhedronKokkos(LAMMPS *lmp) :
    AtomVecKokkos(lmp), AtomVecPolyhedron(lmp, this), shapes_version(0)
{
  // AtomVecKokkos and its views need an initialised Kokkos (LAMMPS itself would abort inside Kokkos)
  if (!lmp->kokkos)
    error->all(FLERR, "atom_style polyhedron/kk: Kokkos is not active; run with -k on ... (and -sf kk "
               "for atom_style polyhedron), or use atom_style polyhedron without Kokkos");
  atomKK = (AtomKokkos *) atom;
  commKK = (CommKokkos *) comm;
  setup_polyhedron_fields();
  setup_fields();
  no_comm_vel_flag = 0;
  no_border_vel_flag = 0;
  k_count = DAT::tdual_int_1d("atom:polyhedron:count", 1);
  refresh_device_shapes();
}

AtomVecPolyhedronKokkos::~AtomVecPolyhedronKokkos()
{
  // AtomKokkos frees its own arrays (x, radius, angmom, ...); ours are freed here.
  memoryKK->destroy_kokkos(k_quat, quat);
  memoryKK->destroy_kokkos(k_temperature, temperature);
  memoryKK->destroy_kokkos(k_heatflow, heatflow);
  orphan_polyhedron_fields();
}

void AtomVecPolyhedronKokkos::process_args(int narg, char **arg)
{
  parse_shape_args(narg, arg);
}

void AtomVecPolyhedronKokkos::init()
{
  AtomVec::init();
  refresh_device_shapes();    // ntypes is known now
}

void AtomVecPolyhedronKokkos::grow(int n)
{
  auto DELTA = LMP_KOKKOS_AV_DELTA;
  int step = MAX(DELTA, nmax * 0.01);
  if (n == 0) nmax += step;
  else nmax = n;
  atom->nmax = nmax;
  if (nmax < 0 || nmax > MAXSMALLINT)
    error->one(FLERR, "atom_style polyhedron/kk: per-processor system is too big ({} atoms)", nmax);

  // DualView::resize keeps the side marked modified: make the device the newest everywhere
  atomKK->sync(Device, ALL_MASK);
  atomKK->modified(Device, ALL_MASK);

  memoryKK->grow_kokkos(atomKK->k_tag, atomKK->tag, nmax, "atom:tag");
  memoryKK->grow_kokkos(atomKK->k_type, atomKK->type, nmax, "atom:type");
  memoryKK->grow_kokkos(atomKK->k_mask, atomKK->mask, nmax, "atom:mask");
  memoryKK->grow_kokkos(atomKK->k_image, atomKK->image, nmax, "atom:image");
  memoryKK->grow_kokkos(atomKK->k_x, atomKK->x, nmax, "atom:x");
  memoryKK->grow_kokkos(atomKK->k_v, atomKK->v, nmax, "atom:v");
  memoryKK->grow_kokkos(atomKK->k_f, atomKK->f, nmax, "atom:f");
  memoryKK->grow_kokkos(atomKK->k_radius, atomKK->radius, nmax, "atom:radius");
  memoryKK->grow_kokkos(atomKK->k_rmass, atomKK->rmass, nmax, "atom:rmass");
  memoryKK->grow_kokkos(atomKK->k_angmom, atomKK->angmom, nmax, "atom:angmom");
  memoryKK->grow_kokkos(atomKK->k_torque, atomKK->torque, nmax, "atom:torque");
  memoryKK->grow_kokkos(k_quat, quat, nmax, "atom:quat");
  memoryKK->grow_kokkos(k_temperature, temperature, nmax, "atom:temperature");
  memoryKK->grow_kokkos(k_heatflow, heatflow, nmax, "atom:heatflow");

  grow_pointers();
  atomKK->sync(Host, ALL_MASK);

  if (atom->nextra_grow)
    for (int iextra = 0; iextra < atom->nextra_grow; iextra++)
      modify->fix[atom->extra_grow[iextra]]->grow_arrays(nmax);
}

void AtomVecPolyhedronKokkos::grow_pointers()
{
  // AtomVec's own pointers: the generic field loops (host paths) use them
  tag = atomKK->tag;
  type = atomKK->type;
  mask = atomKK->mask;
  image = atomKK->image;
  x = atomKK->x;
  v = atomKK->v;
  f = atomKK->f;

  d_tag = atomKK->k_tag.d_view;
  h_tag = atomKK->k_tag.h_view;
  d_type = atomKK->k_type.d_view;
  h_type = atomKK->k_type.h_view;
  d_mask = atomKK->k_mask.d_view;
  h_mask = atomKK->k_mask.h_view;
  d_image = atomKK->k_image.d_view;
  h_image = atomKK->k_image.h_view;
  d_x = atomKK->k_x.d_view;
  h_x = atomKK->k_x.h_view;
  d_v = atomKK->k_v.d_view;
  h_v = atomKK->k_v.h_view;
  d_f = atomKK->k_f.d_view;
  h_f = atomKK->k_f.h_view;
  d_radius = atomKK->k_radius.d_view;
  h_radius = atomKK->k_radius.h_view;
  d_rmass = atomKK->k_rmass.d_view;
  h_rmass = atomKK->k_rmass.h_view;
  d_angmom = atomKK->k_angmom.d_view;
  h_angmom = atomKK->k_angmom.h_view;
  d_torque = atomKK->k_torque.d_view;
  h_torque = atomKK->k_torque.h_view;
  d_quat = k_quat.d_view;
  h_quat = k_quat.h_view;
  d_temperature = k_temperature.d_view;
  h_temperature = k_temperature.h_view;
  d_heatflow = k_heatflow.d_view;
  h_heatflow = k_heatflow.h_view;
}

void AtomVecPolyhedronKokkos::copy(int i, int j, int delflag)
{
  atomKK->sync(Host, COPY_MASK);
  AtomVec::copy(i, j, delflag);
  atomKK->modified(Host, COPY_MASK);
}

/* ---------------------------------------------------------------------------------------------
   host communication (CommBrick paths): generic loops over the host views
   --------------------------------------------------------------------------------------------- */

int AtomVecPolyhedronKokkos::pack_comm(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  atomKK->sync(Host, COMM_MASK);
  return AtomVec::pack_comm(n, list, buf, pbc_flag, pbc);
}

int AtomVecPolyhedronKokkos::pack_comm_vel(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  atomKK->sync(Host, COMM_VEL_MASK | MASK_MASK);
  return AtomVec::pack_comm_vel(n, list, buf, pbc_flag, pbc);
}

void AtomVecPolyhedronKokkos::unpack_comm(int n, int first, double *buf)
{
  atomKK->sync(Host, COMM_MASK);
  AtomVec::unpack_comm(n, first, buf);
  atomKK->modified(Host, COMM_MASK);
}

void AtomVecPolyhedronKokkos::unpack_comm_vel(int n, int first, double *buf)
{
  atomKK->sync(Host, COMM_VEL_MASK);
  AtomVec::unpack_comm_vel(n, first, buf);
  atomKK->modified(Host, COMM_VEL_MASK);
}

int AtomVecPolyhedronKokkos::pack_reverse(int n, int first, double *buf)
{
  atomKK->sync(Host, REVERSE_MASK);
  return AtomVec::pack_reverse(n, first, buf);
}

void AtomVecPolyhedronKokkos::unpack_reverse(int n, int *list, double *buf)
{
  // CommKokkos's classic reverse path marks nothing modified when comm_f_only = 0: we do.
  atomKK->sync(Host, REVERSE_MASK);
  AtomVec::unpack_reverse(n, list, buf);
  atomKK->modified(Host, REVERSE_MASK);
}

int AtomVecPolyhedronKokkos::pack_border(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  atomKK->sync(Host, BORDER_MASK);
  return AtomVec::pack_border(n, list, buf, pbc_flag, pbc);
}

int AtomVecPolyhedronKokkos::pack_border_vel(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  atomKK->sync(Host, BORDER_VEL_MASK);
  return AtomVec::pack_border_vel(n, list, buf, pbc_flag, pbc);
}

void AtomVecPolyhedronKokkos::unpack_border(int n, int first, double *buf)
{
  while (first + n >= nmax) grow(0);
  atomKK->sync(Host, BORDER_MASK);
  AtomVec::unpack_border(n, first, buf);
  atomKK->modified(Host, BORDER_MASK);
}

void AtomVecPolyhedronKokkos::unpack_border_vel(int n, int first, double *buf)
{
  while (first + n >= nmax) grow(0);
  atomKK->sync(Host, BORDER_VEL_MASK);
  AtomVec::unpack_border_vel(n, first, buf);
  atomKK->modified(Host, BORDER_VEL_MASK);
}

int AtomVecPolyhedronKokkos::pack_exchange(int i, double *buf)
{
  atomKK->sync(Host, EXCHANGE_MASK);
  return AtomVec::pack_exchange(i, buf);
}

int AtomVecPolyhedronKokkos::unpack_exchange(double *buf)
{
  if (atom->nlocal == nmax) grow(0);
  atomKK->sync(Host, EXCHANGE_MASK);
  const int m = AtomVec::unpack_exchange(buf);
  atomKK->modified(Host, EXCHANGE_MASK);
  return m;
}

/* ---------------------------------------------------------------------------------------------
   restart, data file, create_atoms, property/atom: shared implementations on the host
   --------------------------------------------------------------------------------------------- */

int AtomVecPolyhedronKokkos::size_restart()
{
  return AtomVec::size_restart();
}

int AtomVecPolyhedronKokkos::pack_restart(int i, double *buf)
{
  atomKK->sync(Host, ALL_MASK);
  return AtomVec::pack_restart(i, buf);
}

int AtomVecPolyhedronKokkos::unpack_restart(double *buf)
{
  if (atom->nlocal == nmax) grow(0);
  atomKK->sync(Host, ALL_MASK);
  const int m = AtomVec::unpack_restart(buf);
  atomKK->modified(Host, ALL_MASK);
  return m;
}

void AtomVecPolyhedronKokkos::create_atom(int itype, double *coord)
{
  if (atom->nlocal == nmax) grow(0);
  atomKK->sync(Host, ALL_MASK);
  AtomVec::create_atom(itype, coord);    // calls create_atom_post
  atomKK->modified(Host, ALL_MASK);
}

void AtomVecPolyhedronKokkos::create_atom_post(int ilocal)
{
  init_new_atom(ilocal);
}

void AtomVecPolyhedronKokkos::data_atom(double *coord, imageint imagetmp, char **values)
{
  if (atom->nlocal == nmax) grow(0);
  atomKK->sync(Host, ALL_MASK);
  AtomVec::data_atom(coord, imagetmp, values);    // calls data_atom_post
  atomKK->modified(Host, ALL_MASK);
}

void AtomVecPolyhedronKokkos::data_atom_post(int ilocal)
{
  init_data_atom(ilocal);
}

void AtomVecPolyhedronKokkos::pack_data(double **buf)
{
  atomKK->sync(Host, ALL_MASK);
  AtomVec::pack_data(buf);
}

void AtomVecPolyhedronKokkos::data_vel(int m, char **values)
{
  atomKK->sync(Host, ALL_MASK);
  AtomVec::data_vel(m, values);
  atomKK->modified(Host, ALL_MASK);
}

void AtomVecPolyhedronKokkos::pack_vel(double **buf)
{
  atomKK->sync(Host, ALL_MASK);
  AtomVec::pack_vel(buf);
}

void AtomVecPolyhedronKokkos::write_vel(FILE *fp, int n, double **buf)
{
  AtomVec::write_vel(fp, n, buf);
}

int AtomVecPolyhedronKokkos::property_atom(char *name)
{
  return polyhedron_property_atom(name);
}

void AtomVecPolyhedronKokkos::pack_property_atom(int index, double *buf, int nvalues, int groupbit)
{
  atomKK->sync(Host, ALL_MASK);
  polyhedron_pack_property_atom(index, buf, nvalues, groupbit);
}

double AtomVecPolyhedronKokkos::memory_usage()
{
  return AtomVec::memory_usage();
}

/* ---------------------------------------------------------------------------------------------
   device communication
   --------------------------------------------------------------------------------------------- */

namespace {

template <class D, int VEL, int SELF>
void launch_pack_comm(int n, AtomKokkos *atomKK, AtomVecPolyhedronKokkos *avec,
                      const DAT::tdual_xfloat_2d &buf, const DAT::tdual_int_2d &list, int iswap,
                      int nfirst, int pbc_flag, int triclinic, int vremap, const Shift &s)
{
  if (!pbc_flag) {
    Kokkos::parallel_for(n, PackCommFunctor<D, 0, 0, VEL, 0, SELF>(atomKK, avec, buf, list, iswap, nfirst, s));
  } else if (!triclinic) {
    if (vremap)
      Kokkos::parallel_for(n, PackCommFunctor<D, 1, 0, VEL, 1, SELF>(atomKK, avec, buf, list, iswap, nfirst, s));
    else
      Kokkos::parallel_for(n, PackCommFunctor<D, 1, 0, VEL, 0, SELF>(atomKK, avec, buf, list, iswap, nfirst, s));
  } else {
    if (vremap)
      Kokkos::parallel_for(n, PackCommFunctor<D, 1, 1, VEL, 1, SELF>(atomKK, avec, buf, list, iswap, nfirst, s));
    else
      Kokkos::parallel_for(n, PackCommFunctor<D, 1, 1, VEL, 0, SELF>(atomKK, avec, buf, list, iswap, nfirst, s));
  }
}

}    // namespace

int AtomVecPolyhedronKokkos::pack_comm_kokkos(const int &n, const DAT::tdual_int_2d &list,
                                              const int &iswap, const DAT::tdual_xfloat_2d &buf,
                                              const int &pbc_flag, const int pbc[])
{
  const Shift s(domain, pbc, nullptr, 0);
  if (commKK->forward_comm_on_host) {
    atomKK->sync(Host, COMM_MASK);
    launch_pack_comm<LMPHostType, 0, 0>(n, atomKK, this, buf, list, iswap, 0, pbc_flag, domain->triclinic, 0, s);
  } else {
    atomKK->sync(Device, COMM_MASK);
    launch_pack_comm<LMPDeviceType, 0, 0>(n, atomKK, this, buf, list, iswap, 0, pbc_flag, domain->triclinic, 0, s);
  }
  return n * NCOMM;
}

int AtomVecPolyhedronKokkos::pack_comm_vel_kokkos(const int &n, const DAT::tdual_int_2d &list,
                                                  const int &iswap, const DAT::tdual_xfloat_2d &buf,
                                                  const int &pbc_flag, const int pbc[])
{
  const Shift s(domain, pbc, h_rate, deform_groupbit);
  const int vremap = deform_vremap;
  if (commKK->forward_comm_on_host) {
    atomKK->sync(Host, COMM_VEL_MASK | MASK_MASK);
    launch_pack_comm<LMPHostType, 1, 0>(n, atomKK, this, buf, list, iswap, 0, pbc_flag, domain->triclinic, vremap, s);
  } else {
    atomKK->sync(Device, COMM_VEL_MASK | MASK_MASK);
    launch_pack_comm<LMPDeviceType, 1, 0>(n, atomKK, this, buf, list, iswap, 0, pbc_flag, domain->triclinic, vremap, s);
  }
  return n * NCOMM_VEL;
}

int AtomVecPolyhedronKokkos::pack_comm_self(const int &n, const DAT::tdual_int_2d &list,
                                            const int &iswap, const int nfirst, const int &pbc_flag,
                                            const int pbc[])
{
  const Shift s(domain, pbc, nullptr, 0);
  if (commKK->forward_comm_on_host) {
    atomKK->sync(Host, COMM_MASK);
    launch_pack_comm<LMPHostType, 0, 1>(n, atomKK, this, DAT::tdual_xfloat_2d(), list, iswap, nfirst, pbc_flag, domain->triclinic, 0, s);
    atomKK->modified(Host, COMM_MASK);
  } else {
    atomKK->sync(Device, COMM_MASK);
    launch_pack_comm<LMPDeviceType, 0, 1>(n, atomKK, this, DAT::tdual_xfloat_2d(), list, iswap, nfirst, pbc_flag, domain->triclinic, 0, s);
    atomKK->modified(Device, COMM_MASK);
  }
  return n * NCOMM;
}

int AtomVecPolyhedronKokkos::pack_comm_self_fused(const int &n, const DAT::tdual_int_2d &list,
                                                  const DAT::tdual_int_1d &sendnum_scan,
                                                  const DAT::tdual_int_1d &firstrecv,
                                                  const DAT::tdual_int_1d &pbc_flag,
                                                  const DAT::tdual_int_2d &pbc,
                                                  const DAT::tdual_int_1d &g2l)
{
  if (commKK->forward_comm_on_host) {
    atomKK->sync(Host, COMM_MASK);
    if (domain->triclinic)
      Kokkos::parallel_for(n, PackCommSelfFusedFunctor<LMPHostType, 1>(atomKK, this, list, pbc, pbc_flag, firstrecv, sendnum_scan, g2l, domain));
    else
      Kokkos::parallel_for(n, PackCommSelfFusedFunctor<LMPHostType, 0>(atomKK, this, list, pbc, pbc_flag, firstrecv, sendnum_scan, g2l, domain));
    atomKK->modified(Host, COMM_MASK);
  } else {
    atomKK->sync(Device, COMM_MASK);
    if (domain->triclinic)
      Kokkos::parallel_for(n, PackCommSelfFusedFunctor<LMPDeviceType, 1>(atomKK, this, list, pbc, pbc_flag, firstrecv, sendnum_scan, g2l, domain));
    else
      Kokkos::parallel_for(n, PackCommSelfFusedFunctor<LMPDeviceType, 0>(atomKK, this, list, pbc, pbc_flag, firstrecv, sendnum_scan, g2l, domain));
    atomKK->modified(Device, COMM_MASK);
  }
  return n * NCOMM;
}

void AtomVecPolyhedronKokkos::unpack_comm_kokkos(const int &n, const int &first,
                                                 const DAT::tdual_xfloat_2d &buf)
{
  if (commKK->forward_comm_on_host) {
    atomKK->sync(Host, COMM_MASK);
    Kokkos::parallel_for(n, UnpackCommFunctor<LMPHostType, 0>(atomKK, this, buf, first));
    atomKK->modified(Host, COMM_MASK);
  } else {
    atomKK->sync(Device, COMM_MASK);
    Kokkos::parallel_for(n, UnpackCommFunctor<LMPDeviceType, 0>(atomKK, this, buf, first));
    atomKK->modified(Device, COMM_MASK);
  }
}

void AtomVecPolyhedronKokkos::unpack_comm_vel_kokkos(const int &n, const int &first,
                                                     const DAT::tdual_xfloat_2d &buf)
{
  if (commKK->forward_comm_on_host) {
    atomKK->sync(Host, COMM_VEL_MASK);
    Kokkos::parallel_for(n, UnpackCommFunctor<LMPHostType, 1>(atomKK, this, buf, first));
    atomKK->modified(Host, COMM_VEL_MASK);
  } else {
    atomKK->sync(Device, COMM_VEL_MASK);
    Kokkos::parallel_for(n, UnpackCommFunctor<LMPDeviceType, 1>(atomKK, this, buf, first));
    atomKK->modified(Device, COMM_VEL_MASK);
  }
}

namespace {

template <class D, int VEL>
void launch_pack_border(int n, AtomKokkos *atomKK, AtomVecPolyhedronKokkos *avec,
                        const DAT::tdual_xfloat_2d &buf, const DAT::tdual_int_2d &list, int iswap,
                        int pbc_flag, double dx, double dy, double dz, int vremap, const Shift &s)
{
  if (!pbc_flag)
    Kokkos::parallel_for(n, PackBorderFunctor<D, 0, VEL, 0>(atomKK, avec, buf, list, iswap, dx, dy, dz, s));
  else if (vremap)
    Kokkos::parallel_for(n, PackBorderFunctor<D, 1, VEL, 1>(atomKK, avec, buf, list, iswap, dx, dy, dz, s));
  else
    Kokkos::parallel_for(n, PackBorderFunctor<D, 1, VEL, 0>(atomKK, avec, buf, list, iswap, dx, dy, dz, s));
}

}    // namespace

int AtomVecPolyhedronKokkos::pack_border_kokkos(int n, DAT::tdual_int_2d k_sendlist,
                                                DAT::tdual_xfloat_2d buf, int iswap, int pbc_flag,
                                                int *pbc, ExecutionSpace space)
{
  double dx = 0.0, dy = 0.0, dz = 0.0;
  if (pbc_flag) {
    // triclinic: x is in lamda coords here, the shift is the image count itself
    dx = domain->triclinic ? pbc[0] : pbc[0] * domain->xprd;
    dy = domain->triclinic ? pbc[1] : pbc[1] * domain->yprd;
    dz = domain->triclinic ? pbc[2] : pbc[2] * domain->zprd;
  }
  const Shift s(domain, pbc, nullptr, 0);
  atomKK->sync(space, BORDER_MASK);
  if (space == Host)
    launch_pack_border<LMPHostType, 0>(n, atomKK, this, buf, k_sendlist, iswap, pbc_flag, dx, dy, dz, 0, s);
  else
    launch_pack_border<LMPDeviceType, 0>(n, atomKK, this, buf, k_sendlist, iswap, pbc_flag, dx, dy, dz, 0, s);
  return n * NBORDER;
}

int AtomVecPolyhedronKokkos::pack_border_vel_kokkos(int n, DAT::tdual_int_2d k_sendlist,
                                                    DAT::tdual_xfloat_2d buf, int iswap,
                                                    int pbc_flag, int *pbc, ExecutionSpace space)
{
  double dx = 0.0, dy = 0.0, dz = 0.0;
  if (pbc_flag) {
    dx = domain->triclinic ? pbc[0] : pbc[0] * domain->xprd;
    dy = domain->triclinic ? pbc[1] : pbc[1] * domain->yprd;
    dz = domain->triclinic ? pbc[2] : pbc[2] * domain->zprd;
  }
  const Shift s(domain, pbc, h_rate, deform_groupbit);
  atomKK->sync(space, BORDER_VEL_MASK);
  if (space == Host)
    launch_pack_border<LMPHostType, 1>(n, atomKK, this, buf, k_sendlist, iswap, pbc_flag, dx, dy, dz, deform_vremap, s);
  else
    launch_pack_border<LMPDeviceType, 1>(n, atomKK, this, buf, k_sendlist, iswap, pbc_flag, dx, dy, dz, deform_vremap, s);
  return n * NBORDER_VEL;
}

void AtomVecPolyhedronKokkos::unpack_border_kokkos(const int &n, const int &first,
                                                   const DAT::tdual_xfloat_2d &buf,
                                                   ExecutionSpace space)
{
  while (first + n >= nmax) grow(0);
  atomKK->sync(space, BORDER_MASK);
  if (space == Host)
    Kokkos::parallel_for(n, UnpackBorderFunctor<LMPHostType, 0>(atomKK, this, buf, first));
  else
    Kokkos::parallel_for(n, UnpackBorderFunctor<LMPDeviceType, 0>(atomKK, this, buf, first));
  atomKK->modified(space, BORDER_MASK);
}

void AtomVecPolyhedronKokkos::unpack_border_vel_kokkos(const int &n, const int &first,
                                                       const DAT::tdual_xfloat_2d &buf,
                                                       ExecutionSpace space)
{
  while (first + n >= nmax) grow(0);
  atomKK->sync(space, BORDER_VEL_MASK);
  if (space == Host)
    Kokkos::parallel_for(n, UnpackBorderFunctor<LMPHostType, 1>(atomKK, this, buf, first));
  else
    Kokkos::parallel_for(n, UnpackBorderFunctor<LMPDeviceType, 1>(atomKK, this, buf, first));
  atomKK->modified(space, BORDER_VEL_MASK);
}

int AtomVecPolyhedronKokkos::pack_exchange_kokkos(const int &nsend, DAT::tdual_xfloat_2d &k_buf,
                                                  DAT::tdual_int_1d k_sendlist,
                                                  DAT::tdual_int_1d k_copylist,
                                                  ExecutionSpace space, int /*dim*/, X_FLOAT /*lo*/,
                                                  X_FLOAT /*hi*/)
{
  const size_t cap = k_buf.view<LMPHostType>().extent(0) * k_buf.view<LMPHostType>().extent(1);
  if ((size_t) nsend * NEXCHANGE > cap) {
    const int newsize = nsend * (NEXCHANGE + 1) / k_buf.view<LMPHostType>().extent(1) + 1;
    k_buf.resize(newsize, k_buf.view<LMPHostType>().extent(1));
  }
  atomKK->sync(space, EXCHANGE_MASK);
  if (space == Host)
    Kokkos::parallel_for(nsend, PackExchangeFunctor<LMPHostType>(atomKK, this, k_buf, k_sendlist, k_copylist));
  else
    Kokkos::parallel_for(nsend, PackExchangeFunctor<LMPDeviceType>(atomKK, this, k_buf, k_sendlist, k_copylist));
  atomKK->modified(space, EXCHANGE_MASK);    // the copy list moved atoms into the holes
  return nsend * NEXCHANGE;
}

int AtomVecPolyhedronKokkos::unpack_exchange_kokkos(DAT::tdual_xfloat_2d &k_buf, int nrecv,
                                                    int nlocal, int dim, X_FLOAT lo, X_FLOAT hi,
                                                    ExecutionSpace space)
{
  const int nincoming = nrecv / NEXCHANGE;
  while (nlocal + nincoming >= nmax) grow(0);
  atomKK->sync(space, EXCHANGE_MASK);
  k_count.h_view(0) = nlocal;
  if (space == Host) {
    Kokkos::parallel_for(nincoming, UnpackExchangeFunctor<LMPHostType>(atomKK, this, k_buf, k_count, dim, lo, hi));
  } else {
    k_count.modify<LMPHostType>();
    k_count.sync<LMPDeviceType>();
    Kokkos::parallel_for(nincoming, UnpackExchangeFunctor<LMPDeviceType>(atomKK, this, k_buf, k_count, dim, lo, hi));
    k_count.modify<LMPDeviceType>();
    k_count.sync<LMPHostType>();
  }
  atomKK->modified(space, EXCHANGE_MASK);
  return k_count.h_view(0);
}

/* ---------------------------------------------------------------------------------------------
   sync / modified
   --------------------------------------------------------------------------------------------- */

namespace {
template <class DV> void sync_to(DV &dv, ExecutionSpace space)
{
  if (space == Device) dv.template sync<LMPDeviceType>();
  else dv.template sync<LMPHostType>();
}
template <class DV> void modify_on(DV &dv, ExecutionSpace space)
{
  if (space == Device) dv.template modify<LMPDeviceType>();
  else dv.template modify<LMPHostType>();
}
}    // namespace

void AtomVecPolyhedronKokkos::sync(ExecutionSpace space, unsigned int mask)
{
  if (mask & X_MASK) sync_to(atomKK->k_x, space);
  if (mask & V_MASK) sync_to(atomKK->k_v, space);
  if (mask & F_MASK) sync_to(atomKK->k_f, space);
  if (mask & TAG_MASK) sync_to(atomKK->k_tag, space);
  if (mask & TYPE_MASK) sync_to(atomKK->k_type, space);
  if (mask & MASK_MASK) sync_to(atomKK->k_mask, space);
  if (mask & IMAGE_MASK) sync_to(atomKK->k_image, space);
  if (mask & RADIUS_MASK) sync_to(atomKK->k_radius, space);
  if (mask & RMASS_MASK) sync_to(atomKK->k_rmass, space);
  if (mask & ANGMOM_MASK) sync_to(atomKK->k_angmom, space);
  if (mask & TORQUE_MASK) sync_to(atomKK->k_torque, space);
  if (mask & QUAT_MASK) sync_to(k_quat, space);
  if (mask & TEMPERATURE_MASK) sync_to(k_temperature, space);
  if (mask & HEATFLOW_MASK) sync_to(k_heatflow, space);
}

void AtomVecPolyhedronKokkos::modified(ExecutionSpace space, unsigned int mask)
{
  if (mask & X_MASK) modify_on(atomKK->k_x, space);
  if (mask & V_MASK) modify_on(atomKK->k_v, space);
  if (mask & F_MASK) modify_on(atomKK->k_f, space);
  if (mask & TAG_MASK) modify_on(atomKK->k_tag, space);
  if (mask & TYPE_MASK) modify_on(atomKK->k_type, space);
  if (mask & MASK_MASK) modify_on(atomKK->k_mask, space);
  if (mask & IMAGE_MASK) modify_on(atomKK->k_image, space);
  if (mask & RADIUS_MASK) modify_on(atomKK->k_radius, space);
  if (mask & RMASS_MASK) modify_on(atomKK->k_rmass, space);
  if (mask & ANGMOM_MASK) modify_on(atomKK->k_angmom, space);
  if (mask & TORQUE_MASK) modify_on(atomKK->k_torque, space);
  if (mask & QUAT_MASK) modify_on(k_quat, space);
  if (mask & TEMPERATURE_MASK) modify_on(k_temperature, space);
  if (mask & HEATFLOW_MASK) modify_on(k_heatflow, space);
}

void AtomVecPolyhedronKokkos::sync_overlapping_device(ExecutionSpace space, unsigned int mask)
{
  // Used by fixes that overlap host work with device transfers (fix langevin/kk etc.); a plain
  // sync is correct, only not overlapped.
  sync(space, mask);
}

void AtomVecPolyhedronKokkos::sync_host()
{
  atomKK->sync(Host, ALL_MASK);
}

void AtomVecPolyhedronKokkos::modified_host()
{
  atomKK->modified(Host, ALL_MASK);
}

/* ---------------------------------------------------------------------------------------------
   shape table on the device
   --------------------------------------------------------------------------------------------- */

void AtomVecPolyhedronKokkos::shapes_updated()
{
  refresh_device_shapes();
}

void AtomVecPolyhedronKokkos::refresh_device_shapes()
{
  const int ns = shapes.nshapes();
  const int nt = MAX(atom->ntypes, shapes.max_bound_type());
  k_shape = PolyhedronKK::tdual_shape("atom:polyhedron:shape", MAX(ns, 1));
  k_type_shape = DAT::tdual_int_1d("atom:polyhedron:type_shape", nt + 1);
  k_type_inertia = PolyhedronKK::tdual_double3("atom:polyhedron:type_inertia", nt + 1);
  k_type_mass = DAT::tdual_float_1d("atom:polyhedron:type_mass", nt + 1);
  for (int k = 0; k < ns; k++) k_shape.h_view(k) = shapes.entry(k + 1).shape;
  for (int t = 0; t <= nt; t++) {
    k_type_shape.h_view(t) = shapes.shape_index(t) - 1;
    double m = 0.0, r = 0.0, in[3] = {0.0, 0.0, 0.0};
    if (!shapes.mass_props(t, m, r, in)) m = 0.0, in[0] = in[1] = in[2] = 0.0;
    k_type_mass.h_view(t) = m;
    for (int d = 0; d < 3; d++) k_type_inertia.h_view(t, d) = in[d];
  }
  k_shape.modify<LMPHostType>();
  k_shape.sync<LMPDeviceType>();
  k_type_shape.modify<LMPHostType>();
  k_type_shape.sync<LMPDeviceType>();
  k_type_inertia.modify<LMPHostType>();
  k_type_inertia.sync<LMPDeviceType>();
  k_type_mass.modify<LMPHostType>();
  k_type_mass.sync<LMPDeviceType>();
  shapes_version++;
}
