#include "pair_polyhedron_volume.h"

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "comm.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include "polyhedron_core/compound.h"
#include "polyhedron_core/contact_law.h"
#include "polyhedron_core/rigid.h"
#include "polyhedron_core/section_host.h"

#include <cmath>
#include <cstring>
#include <map>
#include <tuple>

using namespace LAMMPS_NS;

// One history fix per run (a fixed ID, so that read_restart after `clear` finds the fix's per-atom
// restart data again: instance numbers keep counting across `clear`).
static const char *const HISTORY_ID = "NEIGH_HISTORY_PV";
static const char *const DUMMY_ID = "NEIGH_HISTORY_PV_DUMMY";

namespace {
constexpr int kMaxPairs = pcore::kMaxPieces * pcore::kMaxPieces;
constexpr int H = pcore::kLawHistory;
constexpr int kC = pcore::kSeparationCacheDoubles;
constexpr int kW = pcore::kWarmCacheDoubles;

inline pcore::Vec3 v3(const double *a) { return pcore::Vec3{a[0], a[1], a[2]}; }
inline pcore::Quat q4(const double *a) { return pcore::Quat{a[0], a[1], a[2], a[3]}; }

// World angular velocity of a rigid body from its quaternion, world angular momentum and principal
// moments: omega = R(q) I^-1 R(q)^T L.
inline pcore::Vec3 world_omega(const double *q, const double *L, const double *inertia)
{
  double w[3];
  pcore::rigid_omega_world(q, L, inertia, w);
  return v3(w);
}

// Largest section areas, cached by shape content (the sampled search costs ~0.1 s per shape).
double cached_max_section(const pcore::Shape &s)
{
  static std::map<std::tuple<int, int, double, double, double, double>, double> cache;
  const auto key = std::make_tuple(s.kind, s.npieces, s.volume, s.radius, s.inertia.x, s.inertia.z);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  const double a = pcore::max_section_area(s);
  cache[key] = a;
  return a;
}
}    // namespace

/* ---------------------------------------------------------------------- */

PairPolyhedronVolume::PairPolyhedronVolume(LAMMPS *lmp) :
    Pair(lmp), omega_max(0.0), kmax(0.0), mmin(0.0), amax(0.0), energy_form(0), limit_damping(0),
    warm(1), warm_slots(0), any_polyhedral(1), kv(nullptr), rest(nullptr), mu(nullptr), ktr(nullptr), dt(0.0),
    dissipated(0.0), npiece_max(0), dnum(0),
    fix_dummy(nullptr), fix_history(nullptr), avec(nullptr)
{
  single_enable = 1;
  no_virial_fdotr_compute = 1;
  centroidstressflag = CENTROID_NOTAVAIL;
  finitecutflag = 1;
  restartinfo = 1;
  // the partner's copy of a history record is negated AND has its piece slots transposed
  nondefault_history_transfer = 1;
  single_extra = 6;
  svector = new double[6];
  // compute pair polyhedron/volume: [1] the rate at which the contacts take kinetic energy out (W; damping
  // and tangential forces, pcore::LawResult::power_loss), [2] its time integral since the style was defined,
  // [3] touching pairs served by their warm caches, [4] touching pairs (of the last evaluation)
  nextra = 4;
  pvector = new double[4];
  pvector[0] = pvector[1] = pvector[2] = pvector[3] = 0.0;
  comm_forward = 0;

  // placeholder so that the history fix keeps this place in the fix list (as the granular styles do)
  fix_dummy = (FixDummy *) modify->add_fix(fmt::format("{} all DUMMY", DUMMY_ID));
}

PairPolyhedronVolume::~PairPolyhedronVolume()
{
  if (copymode) return;
  delete[] svector;
  delete[] pvector;
  // the fix may be gone already: plugin unload deletes the instances of the plugin's fix styles
  // (the /kk history fix is one) before it replaces the pair style
  const char *id = fix_history ? HISTORY_ID : DUMMY_ID;
  if (modify->find_fix(id) >= 0) modify->delete_fix(id);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(kv);
    memory->destroy(rest);
    memory->destroy(mu);
    memory->destroy(ktr);
  }
}

// Motion of bodies a (A, the lower tag) and b at poses pa, pb for the contact law.
double PairPolyhedronVolume::aref_of(int t, int u) const
{
  return type_aref[t * (atom->ntypes + 1) + u];
}

pcore::LawBodies PairPolyhedronVolume::make_bodies(int a, int b, const pcore::Pose &pa,
                                                   const pcore::Pose &pb, const double *omega) const
{
  double **v = atom->v, **angmom = atom->angmom, **quat = avec->quat;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  pcore::LawBodies bodies;
  bodies.d = pb.x - pa.x;
  bodies.va = v3(v[a]);
  bodies.vb = v3(v[b]);
  bodies.wa = omega ? v3(&omega[3 * a]) : world_omega(quat[a], angmom[a], &inertia[3 * type[a]]);
  bodies.wb = omega ? v3(&omega[3 * b]) : world_omega(quat[b], angmom[b], &inertia[3 * type[b]]);
  bodies.mstar = rmass[a] * rmass[b] / (rmass[a] + rmass[b]);
  bodies.aref = aref_of(type[a], type[b]);
  return bodies;
}

void PairPolyhedronVolume::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(kv, n + 1, n + 1, "pair:kv");
  memory->create(rest, n + 1, n + 1, "pair:e");
  memory->create(mu, n + 1, n + 1, "pair:mu");
  memory->create(ktr, n + 1, n + 1, "pair:kt");
}

int PairPolyhedronVolume::npieces_of(int type) const
{
  const pcore::Shape *s = avec ? avec->shapes.shape_of_type(type) : nullptr;
  if (!s) return 1;
  return s->npieces > 0 ? s->npieces : 1;    // a sphere has npieces = 0 and one contact
}

/* ---------------------------------------------------------------------- */

void PairPolyhedronVolume::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  // setup (run start) evaluates forces at the positions of the last step again: do not advance
  // the tangential springs twice (as the granular styles do). dt = 0 there reproduces the stored
  // spring, i.e. the last step's force, instead of adding an increment that is then thrown away.
  const bool update_history = !update->setupflag;
  const double dt_law = update_history ? dt : 0.0;

  double **x = atom->x, **v = atom->v, **f = atom->f;
  double **angmom = atom->angmom, **torque = atom->torque, **quat = avec->quat;
  const double *rmass = atom->rmass, *radius = atom->radius;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int P = npiece_max;

  const int inum = list->inum;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firsthist = fix_history->firstvalue;

  // world angular velocities once per atom (owned and ghost), the same bits as per pair
  const int nall = nlocal + atom->nghost;
  if ((int) omega_world.size() < 3 * nall) omega_world.resize(3 * (nall + nall / 4 + 16));
  for (int k = 0; k < nall; k++)
    pcore::rigid_omega_world(quat[k], angmom[k], &inertia[3 * type[k]], &omega_world[3 * k]);
  // rotation matrices once per atom (each atom is in many pairs; spheres need none)
  if (any_polyhedral) {
    if ((int) rot_world.size() < nall) rot_world.resize(nall + nall / 4 + 16);
    for (int k = 0; k < nall; k++) rot_world[k] = pcore::quat_to_matrix(q4(quat[k]));
  }
  const double *omega = omega_world.data();

  records.clear();
  double power_loss = 0.0;
  long warm_hits = 0, touching = 0;    // each contact once over all ranks (counted_once), also with newton off
  pcore::PieceContact pc[kMaxPairs];
  pcore::SeparationCache sc[kMaxPairs];
  double hl[H];
  bool used[kMaxPairs];

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    int *touch = firsttouch[i];
    double *allhist = firsthist[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      double *hist = &allhist[dnum * jj];
      const double delx = x[i][0] - x[j][0], dely = x[i][1] - x[j][1], delz = x[i][2] - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum) {
        touch[jj] = 0;
        if (update_history) memset(hist, 0, sizeof(double) * dnum);
        else if (warm_slots) memset(&hist[P * P * (H + kC)], 0, sizeof(double) * kW);    // see below
        continue;
      }
      const int jtype = type[j];

      // body A = the lower tag (SPEC §5); list orientation is (i, j)
      const bool swap = tag[j] < tag[i];
      const int a = swap ? j : i, b = swap ? i : j;
      const pcore::Shape &sa = *avec->shapes.shape_of_type(type[a]);
      const pcore::Shape &sb = *avec->shapes.shape_of_type(type[b]);
      const pcore::Pose pa{v3(x[a]), q4(quat[a])}, pb{v3(x[b]), q4(quat[b])};
      // separation caches of the piece pairs (A, B orientation, after the law part of the history)
      double *hcache = &hist[P * P * H];
      for (int s = 0; s < P * P; s++) sc[s] = pcore::separation_cache_load(&hcache[kC * s]);
      int npc = 0;
      if (sa.kind == pcore::SHAPE_SPHERE)
        npc = pcore::overlap_pieces_cached(sa, pa, sb, pb, pc, kMaxPairs, sc, P);    // the exact lens, no caches
      else {
        pcore::ShapePairFrame fr;
        // false: the core's own bounding-sphere test says apart where the rsq test above did not (rounding)
        const bool near = pcore::shape_pair_frame(sa, pa, rot_world[a], sb, pb, fr);
        // A persistent neighbour that its separation caches still show apart: nothing to compute or
        // store (the caches stay as they are, and a cache shows a pair apart only after a step that
        // found it apart and zeroed its law history). Not in setup, where the warm caches are rebuilt.
        if (near && update_history && pcore::pieces_apart_by_cache(sa, sb, fr, sc, P)) {
          touch[jj] = 0;
          continue;
        }
        if (warm && warm_slots) {
          // warm caches: not trusted at a run's start (shapes may have been redefined since they were
          // written), rebuilt there and kept even in setup (a cache never changes a result)
          double *hwarm = &hcache[kC];
          pcore::WarmCache wc = update_history ? pcore::warm_cache_load(hwarm) : pcore::WarmCache{};
          if (near)
            npc = pcore::overlap_pieces_cached_frame<pcore::detail::kPathEdgeFirst, true>(
                sa, pa, sb, pb, fr, rot_world[a], pc, kMaxPairs, sc, P, &wc);
          pcore::warm_cache_store(wc, hwarm);
          if (polyhedron::counted_once(newton_pair, j, nlocal, tag[i], tag[j])) warm_hits += wc.hit;
        } else if (near)
          npc = pcore::overlap_pieces_cached_frame(sa, pa, sb, pb, fr, rot_world[a], pc, kMaxPairs, sc, P);
      }
      if (update_history)
        for (int s = 0; s < P * P; s++) pcore::separation_cache_store(sc[s], &hcache[kC * s]);

      if (npc == 0) {
        touch[jj] = 0;
        if (update_history) memset(hist, 0, sizeof(double) * P * P * H);    // the caches stay
        continue;
      }
      touch[jj] = 1;

      const pcore::LawBodies bodies = make_bodies(a, b, pa, pb, omega);
      const pcore::LawParams &law = law_params[itype][jtype];

      for (int s = 0; s < P * P; s++) used[s] = false;
      pcore::PairSum sum = pcore::pair_sum_zero();
      for (int m = 0; m < npc; m++) {
        const pcore::Contact &c = pc[m].c;
        // slot in list orientation: (piece of list-i) * P + (piece of list-j)
        const int slot = swap ? pc[m].l * P + pc[m].k : pc[m].k * P + pc[m].l;
        used[slot] = true;
        double *h = &hist[H * slot];
        const double sgn = swap ? -1.0 : 1.0;    // list orientation -> (A, B) orientation
        for (int k = 0; k < H; k++) hl[k] = sgn * h[k];
        const pcore::LawResult r = pcore::contact_law(c, bodies, law, dt_law, hl);
        if (update_history)
          for (int k = 0; k < H; k++) h[k] = sgn * hl[k];
        pcore::pair_sum_add(sum, c, r);
      }
      if (update_history)
        for (int s = 0; s < P * P; s++)
          if (!used[s]) memset(&hist[H * s], 0, sizeof(double) * H);

      // forces and torques in list orientation
      const pcore::Vec3 fj = swap ? sum.force_b * -1.0 : sum.force_b;
      const pcore::Vec3 ti = swap ? sum.torque_b : sum.torque_a, tj = swap ? sum.torque_a : sum.torque_b;
      f[i][0] -= fj.x;
      f[i][1] -= fj.y;
      f[i][2] -= fj.z;
      torque[i][0] += ti.x;
      torque[i][1] += ti.y;
      torque[i][2] += ti.z;
      if (newton_pair || j < nlocal) {
        f[j][0] += fj.x;
        f[j][1] += fj.y;
        f[j][2] += fj.z;
        torque[j][0] += tj.x;
        torque[j][1] += tj.y;
        torque[j][2] += tj.z;
      }
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton_pair, sum.energy, 0.0, -fj.x, -fj.y, -fj.z, delx, dely, delz);
      power_loss += polyhedron::pair_share(newton_pair, j, nlocal) * sum.power_loss;

      // one record per particle pair: i -> j normal, centroid relative to x_i
      polyhedron::ContactRecord rec;
      rec.i = i;
      rec.j = j;
      rec.volume = sum.volume;
      rec.area = sum.area;
      rec.surface_area = sum.surface_area;
      const pcore::Vec3 nab = pcore::pair_sum_normal(sum);
      const pcore::Vec3 nrm = swap ? nab * -1.0 : nab;
      const pcore::Vec3 dc = pcore::pair_sum_centroid(sum) + (pa.x - v3(x[i]));
      rec.normal[0] = nrm.x;
      rec.normal[1] = nrm.y;
      rec.normal[2] = nrm.z;
      rec.dc[0] = dc.x;
      rec.dc[1] = dc.y;
      rec.dc[2] = dc.z;
      rec.force[0] = fj.x;
      rec.force[1] = fj.y;
      rec.force[2] = fj.z;
      records.push_back(rec);
      if (polyhedron::counted_once(newton_pair, j, nlocal, tag[i], tag[j])) touching++;
    }
  }

  tally_dissipation(power_loss, update_history);
  pvector[2] = double(warm_hits);
  pvector[3] = double(touching);

  contacts.step = update->ntimestep;
  contacts.n = (int) records.size();
  contacts.newton = newton_pair;
  contacts.rec = records.empty() ? nullptr : records.data();
}

/* ----------------------------------------------------------------------
   pair_style polyhedron/volume [energy] [limit_damping]
------------------------------------------------------------------------- */

void PairPolyhedronVolume::settings(int narg, char **arg)
{
  if (!dynamic_cast<AtomVecPolyhedron *>(atom->avec))
    error->all(FLERR, "pair_style polyhedron/volume: atom style is '{}', not polyhedron; use 'atom_style "
               "polyhedron' (after plugin load polyhedronplugin.so)", atom->atom_style);
  energy_form = limit_damping = 0;
  warm = 1;
  for (int k = 0; k < narg; k++) {
    if (strcmp(arg[k], "energy") == 0) energy_form = 1;
    else if (strcmp(arg[k], "limit_damping") == 0) limit_damping = 1;
    else if (strcmp(arg[k], "warm") == 0) {
      const char *val = k + 1 < narg ? arg[++k] : "";
      if (strcmp(val, "yes") == 0) warm = 1;
      else if (strcmp(val, "no") == 0) warm = 0;
      else error->all(FLERR, "pair_style polyhedron/volume: keyword warm takes yes or no, not '{}'", val);
    } else
      error->all(FLERR, "pair_style polyhedron/volume: unknown keyword '{}'; valid keywords: energy, "
                 "limit_damping, warm yes|no", arg[k]);
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J kv KV e E mu MU [kt RATIO | nu NU]
------------------------------------------------------------------------- */

void PairPolyhedronVolume::coeff(int narg, char **arg)
{
  if (narg < 2)
    error->all(FLERR, "pair_coeff polyhedron/volume: expected 'pair_coeff I J kv KV e E mu MU [kt RATIO | "
               "nu NU]'");
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  double kv_one = -1.0, e_one = -1.0, mu_one = -1.0;
  double kt_one = pcore::tangential_ratio_from_poisson(pcore::kDefaultPoisson);
  bool have_kv = false, have_e = false, have_mu = false, have_kt = false;
  for (int k = 2; k < narg; k += 2) {
    const char *key = arg[k];
    const bool known = !strcmp(key, "kv") || !strcmp(key, "e") || !strcmp(key, "mu") ||
        !strcmp(key, "kt") || !strcmp(key, "nu");
    if (!known)
      error->all(FLERR, "pair_coeff polyhedron/volume: unknown keyword '{}'; valid keywords: kv, e, mu, kt, "
                 "nu", key);
    if (k + 1 >= narg)
      error->all(FLERR, "pair_coeff polyhedron/volume: keyword '{}' needs a value", key);
    const double val = utils::numeric(FLERR, arg[k + 1], false, lmp);
    if (!strcmp(key, "kv")) {
      if (!(val > 0.0))
        error->all(FLERR, "pair_coeff polyhedron/volume: kv must be positive, got {}", arg[k + 1]);
      kv_one = val, have_kv = true;
    } else if (!strcmp(key, "e")) {
      if (!(val > 0.0 && val <= 1.0))
        error->all(FLERR, "pair_coeff polyhedron/volume: e (restitution) must be in (0,1], got {}",
                   arg[k + 1]);
      e_one = val, have_e = true;
    } else if (!strcmp(key, "mu")) {
      if (!(val >= 0.0))
        error->all(FLERR, "pair_coeff polyhedron/volume: mu must be >= 0, got {}", arg[k + 1]);
      mu_one = val, have_mu = true;
    } else {
      if (have_kt)
        error->all(FLERR, "pair_coeff polyhedron/volume: give either 'kt RATIO' or 'nu NU', not both");
      have_kt = true;
      if (!strcmp(key, "kt")) {
        if (!(val >= 0.0))
          error->all(FLERR, "pair_coeff polyhedron/volume: kt (k_t/k_eff) must be >= 0, got {}", arg[k + 1]);
        kt_one = val;
      } else {
        if (!(val > -1.0 && val <= 0.5))
          error->all(FLERR, "pair_coeff polyhedron/volume: nu (Poisson's ratio) must be in (-1,0.5], got {}",
                     arg[k + 1]);
        kt_one = pcore::tangential_ratio_from_poisson(val);
      }
    }
  }
  if (!have_kv) error->all(FLERR, "pair_coeff polyhedron/volume: missing 'kv KV' (volumetric stiffness)");
  if (!have_e) error->all(FLERR, "pair_coeff polyhedron/volume: missing 'e E' (restitution)");
  if (!have_mu) error->all(FLERR, "pair_coeff polyhedron/volume: missing 'mu MU' (friction)");

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      kv[i][j] = kv_one;
      rest[i][j] = e_one;
      mu[i][j] = mu_one;
      ktr[i][j] = kt_one;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0)
    error->all(FLERR, "pair_coeff polyhedron/volume: type ranges '{}' '{}' select no pair I <= J", arg[0],
               arg[1]);
}

/* ---------------------------------------------------------------------- */

void PairPolyhedronVolume::init_style()
{
  avec = dynamic_cast<AtomVecPolyhedron *>(atom->avec);
  if (!avec)
    error->all(FLERR, "pair_style polyhedron/volume: atom style is '{}', not polyhedron; use 'atom_style "
               "polyhedron' (after plugin load polyhedronplugin.so)", atom->atom_style);
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "pair_style polyhedron/volume: ghost atoms need velocities and angular momenta; "
               "add 'comm_modify vel yes'");

  const int nt = atom->ntypes;
  inertia.assign(3 * (nt + 1), 0.0);
  type_volume.assign(nt + 1, 0.0);
  int pmax = 1;
  for (int t = 1; t <= nt; t++) {
    const pcore::Shape *s = avec->shapes.shape_of_type(t);
    if (!s)
      error->all(FLERR, "pair_style polyhedron/volume: atom type {} has no shape; bind it with "
                 "polyhedron/shape {} <builtin> volume V density RHO (or file PATH density RHO)", t, t);
    double m, r;
    avec->shapes.mass_props(t, m, r, &inertia[3 * t]);
    type_volume[t] = s->volume;
    pmax = MAX(pmax, npieces_of(t));
  }
  // once per type pair, not per contact (the /kk style copies this table to the device)
  type_aref.assign((nt + 1) * (nt + 1), 0.0);
  for (int t = 1; t <= nt; t++)
    for (int u = 1; u <= nt; u++) type_aref[t * (nt + 1) + u] = std::cbrt(type_volume[t] * type_volume[u]);
  any_polyhedral = 0;
  for (int t = 1; t <= nt; t++) any_polyhedral |= avec->shapes.shape_of_type(t)->kind != pcore::SHAPE_SPHERE;
  for (int t = 1; t <= nt; t++)
    for (int u = t; u <= nt; u++) {
      const pcore::Shape *s = avec->shapes.shape_of_type(t), *w = avec->shapes.shape_of_type(u);
      if (!pcore::supported_pair(s->kind, w->kind))
        error->all(FLERR, "pair_style polyhedron/volume: atom types {} ({}) and {} ({}) pair a sphere with a "
                   "polyhedron, which is not supported yet; give both types sphere shapes or both "
                   "polyhedral shapes", t, avec->shapes.entry(avec->shapes.shape_index(t)).name, u,
                   avec->shapes.entry(avec->shapes.shape_index(u)).name);
    }

  if (fix_history && pmax != npiece_max)
    error->all(FLERR, "pair_style polyhedron/volume: the largest number of shape pieces changed from {} to "
               "{} since the first run; the contact history cannot be resized: define the pair style "
               "again (pair_style polyhedron/volume ...) after changing shapes", npiece_max, pmax);
  npiece_max = pmax;
  // per piece pair: the law's history (list orientation), then the kernel's separation cache (A, B);
  // when every shape is convex (one piece pair) also its warm cache (A, B), whether warm is on or not,
  // so that the record's size never depends on a setting (a restart read by a deck that redefines the
  // pair style must find the same layout). Compounds keep none (15 values per piece pair).
  warm_slots = npiece_max == 1;
  dnum = npiece_max * npiece_max * (H + kC) + (warm_slots ? kW : 0);

  int irequest = neighbor->request(this, instance_me);
  neighbor->requests[irequest]->size = 1;
  neighbor->requests[irequest]->history = 1;

  dt = update->dt;

  if (fix_history == nullptr) {
    fix_history = (FixNeighHistory *) modify->replace_fix(
        DUMMY_ID, fmt::format("{} all {} {}", HISTORY_ID, history_fix_style(), dnum), 1);
    fix_history->pair = this;
  }
  const int ifix = modify->find_fix(HISTORY_ID);
  if (ifix < 0) error->all(FLERR, "pair_style polyhedron/volume: lost its history fix {}", HISTORY_ID);
  fix_history = (FixNeighHistory *) modify->fix[ifix];
}

double PairPolyhedronVolume::init_one(int i, int j)
{
  if (setflag[i][j] == 0) {
    // mixing (documented): kv harmonic mean, e, mu and the k_t ratio geometric means
    kv[i][j] = 2.0 * kv[i][i] * kv[j][j] / (kv[i][i] + kv[j][j]);
    rest[i][j] = std::sqrt(rest[i][i] * rest[j][j]);
    mu[i][j] = std::sqrt(mu[i][i] * mu[j][j]);
    ktr[i][j] = std::sqrt(ktr[i][i] * ktr[j][j]);
  }
  kv[j][i] = kv[i][j];
  rest[j][i] = rest[i][j];
  mu[j][i] = mu[i][j];
  ktr[j][i] = ktr[i][j];
  const int n = atom->ntypes + 1;
  if ((int) law_params.size() != n) law_params.assign(n, std::vector<pcore::LawParams>(n));
  pcore::LawParams &law = law_params[i][j];
  law.kv = kv[i][j];
  law.zeta = pcore::damping_ratio(rest[i][j]);
  law.mu = mu[i][j];
  law.kt_ratio = ktr[i][j];
  law.energy = energy_form;
  law.limit_damping = limit_damping;
  law_params[j][i] = law;
  const pcore::Shape *si = avec->shapes.shape_of_type(i), *sj = avec->shapes.shape_of_type(j);
  return (si ? si->radius : 0.0) + (sj ? sj->radius : 0.0);
}

/* ----------------------------------------------------------------------
   time-step check (SPEC §5): omega = sqrt(2 k_max / m_min), k_max from the largest section area
------------------------------------------------------------------------- */

void PairPolyhedronVolume::check_timestep()
{
  const int nt = atom->ntypes;
  kmax = 0.0;
  mmin = 0.0;
  amax = 0.0;
  std::vector<double> asec(nt + 1, 0.0), mass(nt + 1, 0.0);
  for (int t = 1; t <= nt; t++) {
    asec[t] = cached_max_section(*avec->shapes.shape_of_type(t));
    double r, in[3];
    avec->shapes.mass_props(t, mass[t], r, in);
    amax = MAX(amax, asec[t]);
    if (t == 1 || mass[t] < mmin) mmin = mass[t];
  }
  int ik = 1, jk = 1;
  for (int t = 1; t <= nt; t++)
    for (int u = t; u <= nt; u++) {
      pcore::LawParams p;
      p.kv = kv[t][u];
      p.energy = energy_form;
      const double k = pcore::law_stiffness(p, MIN(asec[t], asec[u]), aref_of(t, u));
      if (k > kmax) kmax = k, ik = t, jk = u;
    }
  omega_max = pcore::contact_omega(kmax, mmin);
  const double wdt = omega_max * update->dt;
  const std::string what = fmt::format(
      "omega = sqrt(2 k_max/m_min) = {:.6g} 1/time with k_max = {:.6g} (k_v {:.6g} of types {} {} times the "
      "largest section area {:.6g}, sampled) and m_min = {:.6g}", omega_max, kmax, kv[ik][jk], ik, jk,
      MIN(asec[ik], asec[jk]), mmin);
  if (wdt > pcore::kOmegaDtError)
    error->all(FLERR, "pair_style polyhedron/volume: timestep {:.6g} exceeds the stability limit 2/omega = "
               "{:.6g} ({}); reduce the timestep below {:.6g} (0.2/omega is recommended)", update->dt,
               2.0 / omega_max, what, 2.0 / omega_max, 0.2 / omega_max);
  if (wdt > pcore::kOmegaDtWarn && comm->me == 0)
    error->warning(FLERR, "pair_style polyhedron/volume: timestep {:.6g} exceeds 0.2/omega = {:.6g} ({}); "
                   "contacts are resolved with fewer than ~30 steps per period", update->dt,
                   0.2 / omega_max, what);
}

void PairPolyhedronVolume::setup()
{
  check_timestep();
}

/* ---------------------------------------------------------------------- */

void PairPolyhedronVolume::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        fwrite(&kv[i][j], sizeof(double), 1, fp);
        fwrite(&rest[i][j], sizeof(double), 1, fp);
        fwrite(&mu[i][j], sizeof(double), 1, fp);
        fwrite(&ktr[i][j], sizeof(double), 1, fp);
      }
    }
}

void PairPolyhedronVolume::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        if (me == 0) {
          utils::sfread(FLERR, &kv[i][j], sizeof(double), 1, fp, nullptr, error);
          utils::sfread(FLERR, &rest[i][j], sizeof(double), 1, fp, nullptr, error);
          utils::sfread(FLERR, &mu[i][j], sizeof(double), 1, fp, nullptr, error);
          utils::sfread(FLERR, &ktr[i][j], sizeof(double), 1, fp, nullptr, error);
        }
        MPI_Bcast(&kv[i][j], 1, MPI_DOUBLE, 0, world);
        MPI_Bcast(&rest[i][j], 1, MPI_DOUBLE, 0, world);
        MPI_Bcast(&mu[i][j], 1, MPI_DOUBLE, 0, world);
        MPI_Bcast(&ktr[i][j], 1, MPI_DOUBLE, 0, world);
      }
    }
}

// The contact history layout goes into the restart with limit_damping (bits 8+), so that a restart of
// another layout stops with a message instead of unpacking misaligned history values. Files before
// layout 2 hold 0 there. Layout 2: per piece pair kLawHistory values + a separation cache. Layout 3:
// the same + one warm cache when every shape is convex. Bit 4: warm.
static constexpr int kHistoryLayout = 3;

void PairPolyhedronVolume::write_restart_settings(FILE *fp)
{
  const int packed = limit_damping | (warm ? 16 : 0) | (kHistoryLayout << 8);
  fwrite(&energy_form, sizeof(int), 1, fp);
  fwrite(&packed, sizeof(int), 1, fp);
}

void PairPolyhedronVolume::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &energy_form, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &limit_damping, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(&energy_form, 1, MPI_INT, 0, world);
  MPI_Bcast(&limit_damping, 1, MPI_INT, 0, world);
  const int layout = limit_damping >> 8;
  warm = (limit_damping >> 4) & 1;
  limit_damping &= 1;
  if (layout != kHistoryLayout)
    error->all(FLERR, "pair_style polyhedron/volume: the restart file stores the contact history in layout "
               "{} (written by an older POLYHEDRON), this version reads layout {} (the law's history and a "
               "separation cache per piece pair, and a warm cache when every shape is convex); continue "
               "from a data file (write_data) or with the version that wrote it", layout, kHistoryLayout);
}

// pvector (compute pair): this rank's dissipation rate of the evaluation, and its time integral (the
// setup evaluation at a run's start adds nothing: it does not advance the springs either); compute()
// adds [2] the touching pairs served by their warm caches and [3] the touching pairs (both summed
// over ranks by compute pair)
void PairPolyhedronVolume::tally_dissipation(double power_loss, bool advance)
{
  if (advance) dissipated += dt * power_loss;
  pvector[0] = power_loss;
  pvector[1] = dissipated;
}

void PairPolyhedronVolume::reset_dt()
{
  dt = update->dt;
}

/* ----------------------------------------------------------------------
   one pair for compute pair/local: energy returned, fforce = |F|/r (so that pair/local's `force`
   is |F|), svector = V, A_c, normal i -> j (3), number of piece-pair contacts. The history is read
   (from i's or j's neighbour list), neither changed nor advanced (dt = 0: the last compute's spring).
------------------------------------------------------------------------- */

double PairPolyhedronVolume::single(int i, int j, int itype, int jtype, double rsq, double /*factor_coul*/,
                                    double /*factor_lj*/, double &fforce)
{
  fforce = 0.0;
  for (int m = 0; m < single_extra; m++) svector[m] = 0.0;
  double **x = atom->x, **v = atom->v, **angmom = atom->angmom, **quat = avec->quat;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  const tagint *tag = atom->tag;

  const bool swap = tag[j] < tag[i];
  const int a = swap ? j : i, b = swap ? i : j;
  const pcore::Shape &sa = *avec->shapes.shape_of_type(type[a]);
  const pcore::Shape &sb = *avec->shapes.shape_of_type(type[b]);
  const pcore::Pose pa{v3(x[a]), q4(quat[a])}, pb{v3(x[b]), q4(quat[b])};
  pcore::PieceContact pc[kMaxPairs];
  const int npc = pcore::overlap_pieces(sa, pa, sb, pb, pc, kMaxPairs);
  if (npc == 0) return 0.0;

  bool a_is_listj = false;
  const double *hist = single_history(i, j, a, a_is_listj);
  const int P = npiece_max;

  const pcore::LawBodies bodies = make_bodies(a, b, pa, pb);
  const pcore::LawParams &law = law_params[itype][jtype];

  pcore::Vec3 fb{0.0, 0.0, 0.0}, sarea{0.0, 0.0, 0.0};
  double eng = 0.0, vol = 0.0, area = 0.0;
  double hl[H];
  for (int m = 0; m < npc; m++) {
    const int slot = a_is_listj ? pc[m].l * P + pc[m].k : pc[m].k * P + pc[m].l;
    const double sgn = a_is_listj ? -1.0 : 1.0;
    for (int k = 0; k < H; k++) hl[k] = hist ? sgn * hist[H * slot + k] : 0.0;
    // dt = 0: the stored spring without a new increment, i.e. the force of the last compute()
    const pcore::LawResult r = pcore::contact_law(pc[m].c, bodies, law, 0.0, hl);
    fb += r.force_b;
    eng += r.energy;
    vol += pc[m].c.volume;
    area += pc[m].c.contact_area;
    sarea += pc[m].c.area_vector;
  }
  const pcore::Vec3 s_ij = swap ? sarea * -1.0 : sarea;
  const double sn = pcore::norm(s_ij);
  fforce = pcore::norm(fb) / std::sqrt(rsq);
  svector[0] = vol;
  svector[1] = area;
  svector[5] = npc;
  if (sn > 0.0) {
    svector[2] = s_ij.x / sn;
    svector[3] = s_ij.y / sn;
    svector[4] = s_ij.z / sn;
  }
  return eng;
}

// The pair's history record (nullptr: none) and whether body A (the lower tag, atom a) is list-j of
// the list that holds it: in i's list (list-i = i) or in j's (list-i = j).
const double *PairPolyhedronVolume::single_history(int i, int j, int a, bool &a_is_listj)
{
  a_is_listj = false;
  for (int pass = 0; pass < 2 && fix_history; pass++) {
    const int o = pass ? j : i, p = pass ? i : j;
    if (o >= atom->nlocal) continue;
    const int *jl = list->firstneigh[o];
    for (int jj = 0; jj < list->numneigh[o]; jj++)
      if ((jl[jj] & NEIGHMASK) == p) {
        a_is_listj = (a != o);
        return &fix_history->firstvalue[o][dnum * jj];
      }
  }
  return nullptr;
}

/* ----------------------------------------------------------------------
   hand a history record to the partner atom: the other side's view is the negation (F_t on the
   other atom, normal the other way) with the piece slots transposed
------------------------------------------------------------------------- */

void PairPolyhedronVolume::transfer_history(double *source, double *target)
{
  const int P = npiece_max;
  for (int k = 0; k < P; k++)
    for (int l = 0; l < P; l++) {
      const double *s = &source[H * (k * P + l)];
      double *t = &target[H * (l * P + k)];
      for (int m = 0; m < H; m++) t[m] = -s[m];
    }
  // the separation caches are in (lower tag, higher tag) orientation: the same for both atoms
  for (int m = P * P * H; m < dnum; m++) target[m] = source[m];
}

void *PairPolyhedronVolume::extract(const char *str, int &dim)
{
  if (strcmp(str, "polyhedron/contacts") == 0) {
    dim = 0;
    return (void *) &contacts;
  }
  dim = 2;
  if (strcmp(str, "kv") == 0) return (void *) kv;
  if (strcmp(str, "e") == 0) return (void *) rest;
  if (strcmp(str, "mu") == 0) return (void *) mu;
  if (strcmp(str, "kt") == 0) return (void *) ktr;
  dim = 0;
  if (strcmp(str, "energy") == 0) return (void *) &energy_form;
  return nullptr;
}

double PairPolyhedronVolume::memory_usage()
{
  return (double) records.capacity() * sizeof(polyhedron::ContactRecord);
}

double PairPolyhedronVolume::atom2cut(int i)
{
  return 2.0 * atom->radius[i];
}

double PairPolyhedronVolume::radii2cut(double r1, double r2)
{
  return r1 + r2;
}
