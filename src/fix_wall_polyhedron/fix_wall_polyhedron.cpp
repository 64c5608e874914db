#include "fix_wall_polyhedron.h"

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "utils.h"

#include "polyhedron_core/compound.h"
#include "polyhedron_core/rigid.h"
#include "polyhedron_core/section_host.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

static const char *const kWallName[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};

namespace {
// Modify's stored per-atom restart entries are protected; a member pointer taken in a derived class
// reads them from any Modify (legal access, no cast of the object).
struct RestartEntries : Modify {
  static int Modify::*count() { return &RestartEntries::nfix_restart_peratom; }
  static char **Modify::*ids() { return &RestartEntries::id_restart_peratom; }
  static char **Modify::*styles() { return &RestartEntries::style_restart_peratom; }
};

// Restarts between fix wall/polyhedron and wall/polyhedron/kk (and /kk/device, /kk/host): LAMMPS gives a
// fix its per-atom restart data only when the stored fix ID AND style match. The variants store the
// same records (pack_restart of this class), so a stored entry of this ID written by another variant
// is renamed to this fix's style (from post_constructor(): Modify::add_fix sets a suffixed style only
// after the constructor, and looks for the restart entries after post_constructor()).
void adopt_restart_of_variants(Modify *modify, const char *id, const char *style)
{
  const int n = modify->*RestartEntries::count();
  char **ids = modify->*RestartEntries::ids();
  char **styles = modify->*RestartEntries::styles();
  for (int i = 0; i < n; i++) {
    if (strcmp(ids[i], id) != 0 || strcmp(styles[i], style) == 0) continue;
    bool variant = false;    // (utils::strmatch has no groups)
    for (const char *v : {"wall/polyhedron", "wall/polyhedron/kk", "wall/polyhedron/kk/device", "wall/polyhedron/kk/host"})
      variant |= strcmp(styles[i], v) == 0;
    if (!variant) continue;
    delete[] styles[i];
    styles[i] = utils::strdup(style);
  }
}
}    // namespace

/* ---------------------------------------------------------------------- */

void FixWallPolyhedron::post_constructor()
{
  adopt_restart_of_variants(modify, id, style);
}

/* ---------------------------------------------------------------------- */

FixWallPolyhedron::FixWallPolyhedron(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), nwall(0), e_rest(0.0), npmax(1), nhist(0), history(nullptr), dt(0.0),
    out_reduced(0), avec(nullptr)
{
  avec = dynamic_cast<AtomVecPolyhedron *>(atom->avec);
  if (!avec)
    error->all(FLERR, "fix wall/polyhedron: atom style is '{}', not polyhedron; use 'atom_style "
               "polyhedron' (after plugin load polyhedronplugin.so)", atom->atom_style);

  law.kv = law.zeta = law.mu = 0.0;
  law.kt_ratio = pcore::tangential_ratio_from_poisson(pcore::kDefaultPoisson);
  law.energy = law.limit_damping = 0;
  bool have_kv = false, have_e = false, have_mu = false, have_kt = false;
  int seen[6] = {0, 0, 0, 0, 0, 0};

  int iarg = 3;
  while (iarg < narg) {
    const char *key = arg[iarg];
    int which = -1;
    for (int k = 0; k < 6; k++)
      if (strcmp(key, kWallName[k]) == 0) which = k;
    auto need = [&](int n) {
      if (iarg + n >= narg)
        error->all(FLERR, "fix wall/polyhedron: keyword '{}' needs {} value(s)", key, n);
    };
    if (which >= 0) {
      need(1);
      if (seen[which]) error->all(FLERR, "fix wall/polyhedron: wall '{}' given twice", key);
      seen[which] = 1;
      wallwhich[nwall] = which;
      if (strcmp(arg[iarg + 1], "EDGE") == 0) {
        wall_edge[nwall] = 1;
        wall_coord[nwall] = 0.0;
      } else {
        wall_edge[nwall] = 0;
        wall_coord[nwall] = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      }
      nwall++;
      iarg += 2;
    } else if (strcmp(key, "kv") == 0) {
      need(1);
      law.kv = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(law.kv > 0.0)) error->all(FLERR, "fix wall/polyhedron: kv must be > 0, got {}", arg[iarg + 1]);
      have_kv = true;
      iarg += 2;
    } else if (strcmp(key, "e") == 0) {
      need(1);
      e_rest = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(e_rest > 0.0 && e_rest <= 1.0))
        error->all(FLERR, "fix wall/polyhedron: e (restitution) must be in (0,1], got {}", arg[iarg + 1]);
      have_e = true;
      iarg += 2;
    } else if (strcmp(key, "mu") == 0) {
      need(1);
      law.mu = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(law.mu >= 0.0)) error->all(FLERR, "fix wall/polyhedron: mu must be >= 0, got {}", arg[iarg + 1]);
      have_mu = true;
      iarg += 2;
    } else if (strcmp(key, "kt") == 0 || strcmp(key, "nu") == 0) {
      need(1);
      if (have_kt) error->all(FLERR, "fix wall/polyhedron: give one of 'kt RATIO' or 'nu NU', not both");
      const double val = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (key[0] == 'k') {
        if (!(val >= 0.0)) error->all(FLERR, "fix wall/polyhedron: kt must be >= 0, got {}", arg[iarg + 1]);
        law.kt_ratio = val;
      } else {
        if (!(val > -1.0 && val <= 0.5))
          error->all(FLERR, "fix wall/polyhedron: nu (Poisson's ratio) must be in (-1,0.5], got {}", arg[iarg + 1]);
        law.kt_ratio = pcore::tangential_ratio_from_poisson(val);
      }
      have_kt = true;
      iarg += 2;
    } else if (strcmp(key, "energy") == 0) {
      law.energy = 1;
      iarg += 1;
    } else if (strcmp(key, "limit_damping") == 0) {
      law.limit_damping = 1;
      iarg += 1;
    } else {
      error->all(FLERR, "fix wall/polyhedron: unknown keyword '{}'; expected xlo/xhi/ylo/yhi/zlo/zhi, kv, "
                 "e, mu, kt, nu, energy or limit_damping", key);
    }
  }
  if (nwall == 0)
    error->all(FLERR, "fix wall/polyhedron: no wall given; name at least one of xlo xhi ylo yhi zlo zhi");
  if (!have_kv) error->all(FLERR, "fix wall/polyhedron: missing 'kv KV' (volumetric stiffness)");
  if (!have_e) error->all(FLERR, "fix wall/polyhedron: missing 'e E' (restitution coefficient)");
  if (!have_mu) error->all(FLERR, "fix wall/polyhedron: missing 'mu MU' (friction coefficient)");
  law.zeta = pcore::damping_ratio(e_rest);

  for (int w = 0; w < nwall; w++) {
    const int dim = wallwhich[w] / 2;
    if (domain->periodicity[dim])
      error->all(FLERR, "fix wall/polyhedron: wall '{}' is in a periodic dimension; use boundary f or s "
                 "along {}", kWallName[wallwhich[w]], "xyz"[dim]);
    if (dim == 2 && domain->dimension == 2)
      error->all(FLERR, "fix wall/polyhedron: wall '{}' in a 2d simulation", kWallName[wallwhich[w]]);
  }

  // history slots per wall: the most pieces of any shape bound now (a shape bound later with more
  // pieces is caught in init)
  npmax = 1;
  bool any = false;
  for (int t = 1; t <= atom->ntypes; t++) {
    const pcore::Shape *s = avec->shapes.shape_of_type(t);
    if (!s) continue;
    any = true;
    npmax = s->npieces > npmax ? s->npieces : npmax;
  }
  if (!any) npmax = pcore::kMaxPieces;
  nhist = nwall * npmax * pcore::kLawHistory;

  scalar_flag = 1;
  extscalar = 1;
  vector_flag = 1;
  size_vector = kOut * nwall;
  extvector = 1;
  global_freq = 1;
  energy_global_flag = 1;
  restart_peratom = 1;
  maxexchange = nhist;
  dynamic_group_allow = 1;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
  for (int k = 0; k <= kMaxWalls * kOut; k++) local_out[k] = all_out[k] = 0.0;
}

FixWallPolyhedron::~FixWallPolyhedron()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(history);
}

int FixWallPolyhedron::setmask()
{
  return POST_FORCE;
}

void FixWallPolyhedron::resolve_walls()
{
  for (int w = 0; w < nwall; w++) {
    if (!wall_edge[w]) continue;
    const int dim = wallwhich[w] / 2;
    wall_coord[w] = (wallwhich[w] % 2 == 0) ? domain->boxlo[dim] : domain->boxhi[dim];
  }
}

void FixWallPolyhedron::init()
{
  avec = dynamic_cast<AtomVecPolyhedron *>(atom->avec);
  if (!avec) error->all(FLERR, "fix wall/polyhedron: atom style is no longer polyhedron");
  dt = update->dt;
  resolve_walls();
  const int nt = atom->ntypes;
  type_aref.assign(nt + 1, 0.0);
  type_inertia.assign(3 * (nt + 1), 0.0);
  for (int t = 1; t <= nt; t++) {
    const pcore::Shape *s = avec->shapes.shape_of_type(t);
    if (!s) continue;
    type_aref[t] = std::pow(s->volume, 2.0 / 3.0);
    double m, r;
    avec->shapes.mass_props(t, m, r, &type_inertia[3 * t]);
  }
  check_atoms_and_dt();
}

// Every atom of the group needs a shape with at most npmax pieces; the time step must resolve the
// stiffest wall contact (SPEC §5): omega = sqrt(2 k_max/m_min), warn above 0.2/omega, error above 2/omega.
void FixWallPolyhedron::check_atoms_and_dt()
{
  const int nt = atom->ntypes;
  std::vector<int> used(nt + 1, 0), used_all(nt + 1, 0);
  const int *mask = atom->mask, *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) used[type[i]] = 1;
  MPI_Allreduce(used.data(), used_all.data(), nt + 1, MPI_INT, MPI_MAX, world);

  double kmax = 0.0, mmin = 0.0;
  int tk = 0;
  for (int t = 1; t <= nt; t++) {
    if (!used_all[t]) continue;
    const pcore::Shape *s = avec->shapes.shape_of_type(t);
    if (!s)
      error->all(FLERR, "fix wall/polyhedron: atom type {} (group {}) has no shape; bind it with "
                 "polyhedron/shape {} <builtin> volume V density RHO (or file PATH density RHO)",
                 t, group->names[igroup], t);
    if (s->npieces > npmax)
      error->all(FLERR, "fix wall/polyhedron: atom type {} has a shape of {} pieces, but fix {} was "
                 "defined for at most {}; define the fix after polyhedron/shape", t, s->npieces, id, npmax);
    double m, r, in[3];
    avec->shapes.mass_props(t, m, r, in);
    // the sampled section search costs ~1e5 clips: keep it per type while the type's shape is the same
    if ((int) section_cache.size() <= t) section_cache.resize(t + 1);
    SectionCache &sc = section_cache[t];
    if (sc.shape != s || sc.volume != s->volume || sc.radius != s->radius) {
      sc.shape = s;
      sc.volume = s->volume;
      sc.radius = s->radius;
      sc.area = pcore::max_section_area(*s);
    }
    const double k = pcore::law_stiffness(law, sc.area, type_aref[t]);
    if (k > kmax) kmax = k, tk = t;
    if (mmin == 0.0 || m < mmin) mmin = m;
  }
  if (kmax > 0.0 && mmin > 0.0) {
    const double omega = pcore::contact_omega(kmax, mmin);
    if (dt * omega > pcore::kOmegaDtError)
      error->all(FLERR, "fix wall/polyhedron: timestep {} is above the stability limit 2/omega = {:.6g} of "
                 "fix {} (omega = sqrt(2 k_max/m_min), k_max = {:.6g} from the largest section of type {}, "
                 "m_min = {:.6g}); use timestep <= {:.6g}", dt, 2.0 / omega, id, kmax, tk, mmin, 0.2 / omega);
    if (dt * omega > pcore::kOmegaDtWarn && comm->me == 0)
      error->warning(FLERR, "fix wall/polyhedron: timestep {} is above 0.2/omega = {:.6g} of fix {} "
                     "(omega = sqrt(2 k_max/m_min) = {:.6g}): wall contacts are poorly resolved",
                     dt, 0.2 / omega, id, omega);
  }
}

void FixWallPolyhedron::setup(int /*vflag*/)
{
  resolve_walls();
  // setup forces only: no history increment (as fix wall/gran), so a restarted run continues exactly
  wall_forces(0);
}

void FixWallPolyhedron::post_force(int /*vflag*/)
{
  wall_forces(1);
}

void FixWallPolyhedron::reset_dt()
{
  dt = update->dt;
}

void FixWallPolyhedron::wall_forces(int history_update)
{
  double **x = atom->x, **v = atom->v, **f = atom->f;
  double **angmom = atom->angmom, **torque = atom->torque, **quat = avec->quat;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask, *type = atom->type;
  const int nlocal = atom->nlocal;
  const double mtr[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

  for (int k = 0; k <= kMaxWalls * kOut; k++) local_out[k] = 0.0;
  out_reduced = 0;

  pcore::LawBodies b;
  b.vb = b.wb = pcore::Vec3{0.0, 0.0, 0.0};
  double scratch[pcore::kLawHistory];

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const pcore::Shape *s = avec->shapes.shape_of_type(type[i]);
    if (!s) continue;
    const pcore::Pose pose{pcore::Vec3{x[i][0], x[i][1], x[i][2]},
                           pcore::Quat{quat[i][0], quat[i][1], quat[i][2], quat[i][3]}};
    bool have_motion = false;
    for (int w = 0; w < nwall; w++) {
      const int ww = wallwhich[w];
      const pcore::Vec3 m{mtr[ww][0], mtr[ww][1], mtr[ww][2]};
      const double h = (ww % 2 == 0) ? wall_coord[w] : -wall_coord[w];
      double *hw = &history[i][w * npmax * pcore::kLawHistory];
      pcore::PieceContact pc[pcore::kMaxPieces];
      int n = 0;
      if (pcore::dot(m, pose.x) - h < s->radius) n = pcore::overlap_pieces_halfspace(*s, pose, m, h, pc, npmax);
      int touched = 0;
      for (int c = 0; c < n; c++) {
        if (!have_motion) {
          // world angular velocity from angmom, principal moments and quat
          double wworld[3];
          pcore::rigid_omega_world(quat[i], angmom[i], &type_inertia[3 * type[i]], wworld);
          b.va = pcore::Vec3{v[i][0], v[i][1], v[i][2]};
          b.wa = pcore::Vec3{wworld[0], wworld[1], wworld[2]};
          b.mstar = rmass[i];
          b.aref = type_aref[type[i]];
          b.d = pcore::Vec3{0.0, 0.0, 0.0};    // unused: the wall is at rest and gets no torque
          have_motion = true;
        }
        const int k = pc[c].k;
        touched |= 1 << k;
        double *hk = &hw[k * pcore::kLawHistory];
        double *hp = hk;
        if (!history_update) {
          for (int q = 0; q < pcore::kLawHistory; q++) scratch[q] = hk[q];
          hp = scratch;
        }
        const pcore::LawResult r = pcore::contact_law(pc[c].c, b, law, dt, hp);
        f[i][0] -= r.force_b.x;
        f[i][1] -= r.force_b.y;
        f[i][2] -= r.force_b.z;
        torque[i][0] += r.torque_a.x;
        torque[i][1] += r.torque_a.y;
        torque[i][2] += r.torque_a.z;
        local_out[kOut * w + 0] -= r.force_b.x;
        local_out[kOut * w + 1] -= r.force_b.y;
        local_out[kOut * w + 2] -= r.force_b.z;
        local_out[kMaxWalls * kOut] += r.energy;
      }
      if (touched) local_out[kOut * w + 3] += 1.0;
      // pieces out of contact lose their history (SPEC §5)
      if (history_update)
        for (int k = 0; k < npmax; k++)
          if (!((touched >> k) & 1))
            for (int q = 0; q < pcore::kLawHistory; q++) hw[k * pcore::kLawHistory + q] = 0.0;
    }
  }
}

double FixWallPolyhedron::compute_scalar()
{
  if (!out_reduced) {
    MPI_Allreduce(local_out, all_out, kMaxWalls * kOut + 1, MPI_DOUBLE, MPI_SUM, world);
    out_reduced = 1;
  }
  return all_out[kMaxWalls * kOut];
}

double FixWallPolyhedron::compute_vector(int n)
{
  if (!out_reduced) {
    MPI_Allreduce(local_out, all_out, kMaxWalls * kOut + 1, MPI_DOUBLE, MPI_SUM, world);
    out_reduced = 1;
  }
  return all_out[n];
}

double FixWallPolyhedron::memory_usage()
{
  return (double) atom->nmax * nhist * sizeof(double);
}

/* per-atom history: grow, copy, exchange, restart (as fix wall/gran) ----------- */

void FixWallPolyhedron::grow_arrays(int nmax)
{
  memory->grow(history, nmax, nhist, "wall/polyhedron:history");
}

void FixWallPolyhedron::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int m = 0; m < nhist; m++) history[j][m] = history[i][m];
}

void FixWallPolyhedron::set_arrays(int i)
{
  for (int m = 0; m < nhist; m++) history[i][m] = 0.0;
}

int FixWallPolyhedron::pack_exchange(int i, double *buf)
{
  for (int m = 0; m < nhist; m++) buf[m] = history[i][m];
  return nhist;
}

int FixWallPolyhedron::unpack_exchange(int nlocal, double *buf)
{
  for (int m = 0; m < nhist; m++) history[nlocal][m] = buf[m];
  return nhist;
}

int FixWallPolyhedron::pack_restart(int i, double *buf)
{
  // buf[0] = count including itself, the convention every fix's unpack_restart skips by
  buf[0] = nhist + 1;
  for (int m = 0; m < nhist; m++) buf[m + 1] = history[i][m];
  return nhist + 1;
}

void FixWallPolyhedron::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  const int nstored = static_cast<int>(extra[nlocal][m]) - 1;
  m++;
  if (nstored != nhist)
    error->one(FLERR, "fix wall/polyhedron: restart holds {} history values per atom for fix {}, this fix "
               "needs {}; define it with the same walls as when the restart was written", nstored, id, nhist);
  for (int k = 0; k < nhist; k++) history[nlocal][k] = extra[nlocal][m++];
}

int FixWallPolyhedron::size_restart(int /*nlocal*/)
{
  return nhist + 1;
}

int FixWallPolyhedron::maxsize_restart()
{
  return nhist + 1;
}
