#include "fix_heat_polyhedron.h"

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"
#include "utils.h"

#include "polyhedron_contact_list.h"
#include "polyhedron_core/compound.h"
#include "polyhedron_core/heat_law.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

static const char cmd[] = "fix heat/polyhedron";
static const double kSteadyTol = 1e-12;    // relative residual of the steady solve (SPEC §5)

FixHeatPolyhedron::FixHeatPolyhedron(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), avec(nullptr), list(nullptr), alpha(-1.0), alpha_wall(-1.0), cp_all(-1.0),
    lambda_all(-1.0), nbound(0), frozen(0), dt_frozen(0.0), steady(0), check_mode(CHECK_ERROR),
    source_request(SRC_AUTO), use_pair(0), cut_own(0.0), links_newton(1), links_nbuild(-1),
    links_valid(false), stab_number(0.0), nrattlers(0.0), ncontacts(0.0), warned(0), comm_max(0)
{
  avec = dynamic_cast<AtomVecPolyhedron *>(atom->avec);
  if (!avec)
    error->all(FLERR, "{}: atom style is '{}', not polyhedron; use 'atom_style polyhedron' (after "
               "plugin load polyhedronplugin.so)", cmd, atom->atom_style);

  const int ntypes = atom->ntypes;
  nevery = 1;
  auto need = [&](int iarg, int n, const char *usage) {
    if (iarg + n >= narg) error->all(FLERR, "{}: keyword '{}' needs {}", cmd, arg[iarg], usage);
  };
  int iarg = 3;
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    if (kw == "cp" || kw == "lambda") {
      need(iarg, 1, "a value");
      const double v = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (kw == "cp") {
        if (!(v > 0.0)) error->all(FLERR, "{}: cp must be > 0, got {}", cmd, arg[iarg + 1]);
        cp_all = v;
        cp_type.clear();
      } else {
        if (!(v >= 0.0)) error->all(FLERR, "{}: lambda must be >= 0, got {}", cmd, arg[iarg + 1]);
        lambda_all = v;
        lambda_type.clear();
      }
      iarg += 2;
    } else if (kw == "cp/type" || kw == "lambda/type") {
      need(iarg, ntypes, fmt::format("one value per atom type ({})", ntypes).c_str());
      std::vector<double> vals(ntypes + 1, 0.0);
      for (int t = 1; t <= ntypes; t++) {
        const double v = utils::numeric(FLERR, arg[iarg + t], false, lmp);
        if (kw == "cp/type" && !(v > 0.0))
          error->all(FLERR, "{}: cp/type value for type {} must be > 0, got {}", cmd, t, arg[iarg + t]);
        if (kw == "lambda/type" && !(v >= 0.0))
          error->all(FLERR, "{}: lambda/type value for type {} must be >= 0, got {}", cmd, t,
                     arg[iarg + t]);
        vals[t] = v;
      }
      if (kw == "cp/type") cp_type = vals, cp_all = 0.0;
      else lambda_type = vals, lambda_all = 0.0;
      iarg += 1 + ntypes;
    } else if (kw == "alpha" || kw == "alpha_wall") {
      need(iarg, 1, "a value");
      const double v = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(v >= 0.0)) error->all(FLERR, "{}: {} must be >= 0, got {}", cmd, kw, arg[iarg + 1]);
      (kw == "alpha" ? alpha : alpha_wall) = v;
      iarg += 2;
    } else if (kw == "alpha/pair") {
      // per pair of types; applied over 'alpha' whatever the keyword order
      need(iarg, 3, "two atom types (ranges allowed) and a value");
      PairAlpha pa;
      utils::bounds(FLERR, arg[iarg + 1], 1, ntypes, pa.ilo, pa.ihi, error);
      utils::bounds(FLERR, arg[iarg + 2], 1, ntypes, pa.jlo, pa.jhi, error);
      if (pa.ilo > pa.ihi || pa.jlo > pa.jhi)
        error->all(FLERR, "{}: alpha/pair types '{} {}' are not valid ranges within 1-{}", cmd,
                   arg[iarg + 1], arg[iarg + 2], ntypes);
      pa.value = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      if (!(pa.value >= 0.0))
        error->all(FLERR, "{}: alpha/pair value must be >= 0, got {}", cmd, arg[iarg + 3]);
      pair_alpha_input.push_back(pa);
      iarg += 4;
    } else if (kw == "alpha_wall/type") {
      need(iarg, ntypes, fmt::format("one value per atom type ({})", ntypes).c_str());
      alpha_wall_type.assign(ntypes + 1, 0.0);
      for (int t = 1; t <= ntypes; t++) {
        alpha_wall_type[t] = utils::numeric(FLERR, arg[iarg + t], false, lmp);
        if (!(alpha_wall_type[t] >= 0.0))
          error->all(FLERR, "{}: alpha_wall/type value for type {} must be >= 0, got {}", cmd, t,
                     arg[iarg + t]);
      }
      iarg += 1 + ntypes;
    } else if (kw == "plate") {
      need(iarg, 3, "a side (xlo xhi ylo yhi zlo zhi), a position and a temperature");
      const std::string side = arg[iarg + 1];
      static const char *sides[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};
      int s = -1;
      for (int k = 0; k < 6; k++)
        if (side == sides[k]) s = k;
      if (s < 0)
        error->all(FLERR, "{}: plate side must be one of xlo xhi ylo yhi zlo zhi, got '{}'", cmd, side);
      Plate p;
      p.name = side;
      const double pos = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      p.temp = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      // a lo plate is the solid {x_d <= pos}, a hi plate {x_d >= pos}; m points out of it
      const double sgn = (s % 2 == 0) ? 1.0 : -1.0;
      double mv[3] = {0.0, 0.0, 0.0};
      mv[s / 2] = sgn;
      p.m = {mv[0], mv[1], mv[2]};
      p.h = sgn * pos;
      bound_kind.push_back(BOUND_PLATE);
      bound_index.push_back((int) plates.size());
      plates.push_back(p);
      iarg += 4;
    } else if (kw == "fixed") {
      need(iarg, 2, "a group ID and a temperature");
      FixedGroup g;
      g.name = arg[iarg + 1];
      g.igroup = group->find(arg[iarg + 1]);
      if (g.igroup < 0) error->all(FLERR, "{}: fixed group '{}' does not exist", cmd, g.name);
      g.bit = group->bitmask[g.igroup];
      g.temp = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      bound_kind.push_back(BOUND_FIXED);
      bound_index.push_back((int) fixed.size());
      fixed.push_back(g);
      iarg += 3;
    } else if (kw == "every") {
      need(iarg, 1, "a positive integer");
      nevery = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nevery <= 0) error->all(FLERR, "{}: every must be a positive integer, got {}", cmd, arg[iarg + 1]);
      iarg += 2;
    } else if (kw == "frozen") {
      need(iarg, 1, "the thermal time step DT_TH");
      dt_frozen = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(dt_frozen > 0.0))
        error->all(FLERR, "{}: frozen time step must be > 0, got {}", cmd, arg[iarg + 1]);
      frozen = 1;
      iarg += 2;
    } else if (kw == "steady") {
      steady = 1;
      iarg += 1;
    } else if (kw == "check") {
      need(iarg, 1, "warn, error or no");
      const std::string v = arg[iarg + 1];
      if (v == "no") check_mode = CHECK_NO;
      else if (v == "warn") check_mode = CHECK_WARN;
      else if (v == "error") check_mode = CHECK_ERROR;
      else error->all(FLERR, "{}: check must be warn, error or no, got '{}'", cmd, v);
      iarg += 2;
    } else if (kw == "contacts") {
      need(iarg, 1, "auto, pair or own");
      const std::string v = arg[iarg + 1];
      if (v == "auto") source_request = SRC_AUTO;
      else if (v == "pair") source_request = SRC_PAIR;
      else if (v == "own") source_request = SRC_OWN;
      else error->all(FLERR, "{}: contacts must be auto, pair or own, got '{}'", cmd, v);
      iarg += 2;
    } else {
      error->all(FLERR, "{}: unknown keyword '{}'", cmd, kw);
    }
  }
  if (cp_all < 0.0) error->all(FLERR, "{}: missing 'cp CP' (or 'cp/type ...')", cmd);
  if (lambda_all < 0.0) error->all(FLERR, "{}: missing 'lambda LAMBDA' (or 'lambda/type ...')", cmd);
  if (alpha < 0.0) error->all(FLERR, "{}: missing 'alpha ALPHA'", cmd);
  if (alpha_wall < 0.0) alpha_wall = alpha;
  alpha_pair.assign((ntypes + 1) * (ntypes + 1), alpha);
  for (const PairAlpha &pa : pair_alpha_input)
    for (int i = pa.ilo; i <= pa.ihi; i++)
      for (int j = pa.jlo; j <= pa.jhi; j++)
        alpha_pair[i * (ntypes + 1) + j] = alpha_pair[j * (ntypes + 1) + i] = pa.value;
  if (alpha_wall_type.empty()) alpha_wall_type.assign(ntypes + 1, alpha_wall);
  if (steady && !frozen)
    error->all(FLERR, "{}: steady needs a frozen packing: add 'frozen DT_TH'", cmd);

  nbound = (int) bound_kind.size();
  qflow.assign(nbound, 0.0);
  qcum.assign(nbound, 0.0);
  qlocal.assign(nbound > 0 ? nbound : 1, 0.0);
  // boundary index b of each fixed group / plate (the fix vector's order is the command line's)
  fixed_bound.assign(fixed.size(), 0);
  plate_bound.assign(plates.size(), 0);
  for (int b = 0; b < nbound; b++)
    (bound_kind[b] == BOUND_FIXED ? fixed_bound : plate_bound)[bound_index[b]] = b;

  scalar_flag = 1;
  extscalar = 1;
  vector_flag = 1;
  size_vector = 2 * nbound + 4;
  // flows, energy and their integrals are extensive; the stability number and counts are not
  extvector = -1;
  extlist = new int[size_vector];
  for (int k = 0; k < size_vector; k++) extlist[k] = (k <= 2 * nbound) ? 1 : 0;
  global_freq = 1;
  restart_global = 1;
  comm_forward = 2;
  comm_reverse = 2;
}

FixHeatPolyhedron::~FixHeatPolyhedron()
{
  delete[] extlist;
}

int FixHeatPolyhedron::setmask()
{
  return END_OF_STEP;
}

void FixHeatPolyhedron::init()
{
  avec = dynamic_cast<AtomVecPolyhedron *>(atom->avec);
  if (!avec) error->all(FLERR, "{}: atom style is no longer polyhedron", cmd);
  for (auto &g : fixed) {
    g.igroup = group->find(g.name.c_str());
    if (g.igroup < 0) error->all(FLERR, "{}: fixed group '{}' no longer exists", cmd, g.name);
    g.bit = group->bitmask[g.igroup];
  }

  // contact source: pair polyhedron/volume's contact list, or our own neighbour list
  Pair *pvol = force->pair_match("^polyhedron/volume", 0);
  if (source_request == SRC_PAIR && !pvol)
    error->all(FLERR, "{}: contacts pair needs pair_style polyhedron/volume", cmd);
  use_pair = (source_request != SRC_OWN && pvol) ? 1 : 0;
  links_valid = false;    // list: kept; neighbor->init calls init_list only when requests change
  warned = 0;
  if (!use_pair) {
    // size-based half list; its bins and stencil need the largest contact distance 2 R_max
    double rmax = 0.0;
    for (int t = 1; t <= atom->ntypes; t++) {
      const pcore::Shape *s = avec->shapes.shape_of_type(t);
      if (s) rmax = std::max(rmax, s->radius);
    }
    cut_own = 2.0 * rmax + neighbor->skin;
    const double cutghost = std::max(comm->cutghostuser, force->pair ? force->pair->cutforce + neighbor->skin : 0.0);
    if (cutghost < cut_own)
      error->all(FLERR, "{}: finds contacts itself (no pair polyhedron/volume) and needs ghost atoms out "
                 "to 2 R_max + skin = {}; the ghost cutoff is {}: add 'comm_modify cutoff {}' (or more)",
                 cmd, cut_own, cutghost, cut_own);
    int irequest = neighbor->request(this, instance_me);
    neighbor->requests[irequest]->pair = 0;
    neighbor->requests[irequest]->fix = 1;
    neighbor->requests[irequest]->size = 1;
    neighbor->requests[irequest]->cut = 1;
    neighbor->requests[irequest]->cutoff = cut_own;
  }
}

void FixHeatPolyhedron::init_list(int /*id*/, NeighList *ptr)
{
  list = ptr;
}

double FixHeatPolyhedron::dt_thermal() const
{
  return frozen ? dt_frozen : nevery * update->dt;
}

double FixHeatPolyhedron::lambda_of(int type) const
{
  return lambda_type.empty() ? lambda_all : lambda_type[type];
}

double FixHeatPolyhedron::cp_of(int type) const
{
  return cp_type.empty() ? cp_all : cp_type[type];
}

double FixHeatPolyhedron::conductance(int itype, int jtype, double area) const
{
  return pcore::contact_conductance(alpha_pair[itype * (atom->ntypes + 1) + jtype],
                                    pcore::pair_conductivity(lambda_of(itype), lambda_of(jtype)), area);
}

double FixHeatPolyhedron::heat_capacity(int i) const
{
  return atom->rmass[i] * cp_of(atom->type[i]);
}

int FixHeatPolyhedron::fixed_of(int mask) const
{
  for (int k = 0; k < (int) fixed.size(); k++)
    if (mask & fixed[k].bit) return k;
  return -1;
}

void FixHeatPolyhedron::grow_scratch()
{
  const size_t n = (size_t) std::max(atom->nmax, 1);
  if (sum_h.size() < n) {
    sum_h.resize(n);
    for (auto &w : work) w.resize(n);
  }
}

/* ---------------------------------------------------------------------- */

void FixHeatPolyhedron::forward(std::vector<double *> arrays)
{
  comm_arrays = std::move(arrays);
  comm->forward_comm_fix(this, (int) comm_arrays.size());
}

void FixHeatPolyhedron::reverse(std::vector<double *> arrays, int use_max)
{
  comm_arrays = std::move(arrays);
  comm_max = use_max;
  comm->reverse_comm_fix(this, (int) comm_arrays.size());
}

int FixHeatPolyhedron::pack_forward_comm(int n, int *lst, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  for (int k = 0; k < n; k++)
    for (double *a : comm_arrays) buf[m++] = a[lst[k]];
  return m;
}

void FixHeatPolyhedron::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (double *a : comm_arrays) a[i] = buf[m++];
}

int FixHeatPolyhedron::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (double *a : comm_arrays) buf[m++] = a[i];
  return m;
}

void FixHeatPolyhedron::unpack_reverse_comm(int n, int *lst, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++)
    for (double *a : comm_arrays) {
      const double v = buf[m++];
      double &t = a[lst[k]];
      t = comm_max ? std::max(t, v) : t + v;
    }
}

/* ---------------------------------------------------------------------- */

void FixHeatPolyhedron::apply_fixed_temperatures()
{
  double *temp = avec->temperature;
  const int *mask = atom->mask;
  int overlap = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    const int k = fixed_of(mask[i]);
    if (k < 0) continue;
    for (int l = k + 1; l < (int) fixed.size(); l++)
      if (mask[i] & fixed[l].bit) overlap = 1;
    temp[i] = fixed[k].temp;
  }
  int any;
  MPI_Allreduce(&overlap, &any, 1, MPI_INT, MPI_MAX, world);
  if (any) error->all(FLERR, "{}: an atom belongs to two fixed groups; give each atom one temperature", cmd);
}

void FixHeatPolyhedron::setup(int /*vflag*/)
{
  // every atom of the group needs a shape
  int bad = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && !avec->shapes.shape_of_type(atom->type[i])) bad = std::max(bad, atom->type[i]);
  int allbad;
  MPI_Allreduce(&bad, &allbad, 1, MPI_INT, MPI_MAX, world);
  if (allbad)
    error->all(FLERR, "{}: atom type {} (group {}) has no shape; bind it with polyhedron/shape", cmd, allbad,
               group->names[igroup]);

  apply_fixed_temperatures();
  forward({avec->temperature});
  links_valid = false;
  build_links();
  if (check_mode != CHECK_NO) check_stability();
  if (steady) steady_solve();
  heat_step(false);    // flows of the current temperatures, for output; T unchanged
}

void FixHeatPolyhedron::end_of_step()
{
  // moving particles (or the pair's list): contacts of this step; frozen: only after a re-neighbouring
  if (use_pair || !frozen || !links_valid || neighbor->lastcall != links_nbuild) {
    build_links();
    if (check_mode != CHECK_NO) check_stability();
  }
  heat_step(true);
}

/* ---------------------------------------------------------------------- */

void FixHeatPolyhedron::build_links()
{
  links.clear();
  if (use_pair) build_links_from_pair();
  else build_links_own();
  build_plate_links();
  // count each contact once: with newton off a contact with a ghost is listed by both ranks
  bigint n = 0, nall;
  const tagint *tag = atom->tag;
  for (const Link &l : links) n += polyhedron::counted_once(links_newton, l.j, atom->nlocal, tag[l.i], tag[l.j]);
  MPI_Allreduce(&n, &nall, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  ncontacts = (double) nall;
  links_nbuild = neighbor->lastcall;
  links_valid = true;
}

void FixHeatPolyhedron::build_links_from_pair()
{
  int dim = 0;
  auto *cl = (polyhedron::ContactList *) force->pair->extract("polyhedron/contacts", dim);
  if (!cl) error->all(FLERR, "{}: pair {} offers no contact list", cmd, force->pair_style);
  if (cl->step != update->ntimestep)
    error->all(FLERR, "{}: the contact list of pair {} is from step {}, not the current step {}", cmd,
               force->pair_style, cl->step, update->ntimestep);
  links_newton = cl->newton;
  const int *mask = atom->mask, *type = atom->type;
  for (int k = 0; k < cl->n; k++) {
    const polyhedron::ContactRecord &r = cl->rec[k];
    if (!(mask[r.i] & groupbit) || !(mask[r.j] & groupbit)) continue;
    const double h = conductance(type[r.i], type[r.j], r.area);
    if (h > 0.0) links.push_back({r.i, r.j, h});
  }
}

static inline pcore::Pose pose_of(const double *x, const double *q)
{
  pcore::Pose p;
  p.x = {x[0], x[1], x[2]};
  p.q = {q[0], q[1], q[2], q[3]};
  return p;
}

void FixHeatPolyhedron::build_links_own()
{
  if (!list) error->all(FLERR, "{}: no neighbour list (internal error)", cmd);
  links_newton = force->newton_pair;
  double **x = atom->x, **quat = avec->quat;
  const int *mask = atom->mask, *type = atom->type;
  const tagint *tag = atom->tag;
  const int inum = list->inum;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  pcore::PieceContact pc[pcore::kMaxPieces * pcore::kMaxPieces];
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    if (!(mask[i] & groupbit)) continue;
    const pcore::Shape *si = avec->shapes.shape_of_type(type[i]);
    const int *jlist = firstneigh[i];
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!(mask[j] & groupbit)) continue;
      const pcore::Shape *sj = avec->shapes.shape_of_type(type[j]);
      if (!si || !sj) continue;
      // determinism (SPEC §5): the lower atom tag is body A
      const bool swap = tag[j] < tag[i];
      const int a = swap ? j : i, b = swap ? i : j;
      const pcore::Shape &sa = swap ? *sj : *si, &sb = swap ? *si : *sj;
      if (!pcore::supported_pair(sa.kind, sb.kind)) {
        const double dx = x[a][0] - x[b][0], dy = x[a][1] - x[b][1], dz = x[a][2] - x[b][2];
        const double rs = sa.radius + sb.radius;
        if (dx * dx + dy * dy + dz * dz <= rs * rs)
          error->one(FLERR, "{}: atoms {} and {} are a sphere and a polyhedron, a pair the contact "
                     "kernel does not support yet", cmd, tag[a], tag[b]);
        continue;
      }
      const int n = pcore::overlap_pieces(sa, pose_of(x[a], quat[a]), sb, pose_of(x[b], quat[b]), pc,
                                          pcore::kMaxPieces * pcore::kMaxPieces);
      if (n <= 0) continue;
      double area = 0.0;    // compounds (SPEC §5): A_c = sum over piece pairs of |S_kl|
      for (int k = 0; k < n; k++) area += pc[k].c.contact_area;
      const double h = conductance(type[i], type[j], area);
      if (h > 0.0) links.push_back({i, j, h});
    }
  }
}

void FixHeatPolyhedron::build_plate_links()
{
  plinks.clear();
  if (plates.empty()) return;
  double **x = atom->x, **quat = avec->quat;
  const int *mask = atom->mask, *type = atom->type;
  pcore::PieceContact pc[pcore::kMaxPieces];
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const pcore::Shape *s = avec->shapes.shape_of_type(type[i]);
    if (!s) continue;
    const pcore::Pose pose = pose_of(x[i], quat[i]);
    for (int p = 0; p < (int) plates.size(); p++) {
      const Plate &pl = plates[p];
      if (pcore::dot(pl.m, pose.x) - pl.h > s->radius) continue;    // cheap: bounding sphere clear
      const int n = pcore::overlap_pieces_halfspace(*s, pose, pl.m, pl.h, pc, pcore::kMaxPieces);
      double area = 0.0;    // section area A_w (sum over pieces)
      for (int k = 0; k < n; k++) area += pc[k].c.contact_area;
      const double h = pcore::contact_conductance(alpha_wall_type[type[i]], lambda_of(type[i]), area);
      if (h > 0.0) plinks.push_back({i, p, h});
    }
  }
}

/* ---------------------------------------------------------------------- */

// SPEC §5: D_i = sum_j H_ij / C_i over a free particle's contacts (fixed neighbours and plates
// included); dt_th <= 1/max D is stable and monotone, up to 2/max D stable, above unstable.
void FixHeatPolyhedron::check_stability()
{
  grow_scratch();
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  double *sh = sum_h.data();
  for (int i = 0; i < nall; i++) sh[i] = 0.0;
  for (const Link &l : links) {
    sh[l.i] += l.h;
    if (links_newton || l.j < nlocal) sh[l.j] += l.h;
  }
  if (links_newton) reverse({sh});
  for (const PlateLink &l : plinks) sh[l.i] += l.h;

  const int *mask = atom->mask;
  double dmax = 0.0;
  tagint tmax = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!is_free(mask[i])) continue;
    const double d = sh[i] / heat_capacity(i);
    if (pcore::larger_diffusivity(d, atom->tag[i], dmax, tmax)) dmax = d, tmax = atom->tag[i];
  }
  report_stability(dmax, tmax);
}

// The stability number and the check's message from each rank's largest D (and its lowest atom tag).
void FixHeatPolyhedron::report_stability(double dmax, tagint tmax)
{
  double dall;
  MPI_Allreduce(&dmax, &dall, 1, MPI_DOUBLE, MPI_MAX, world);
  bigint tme = (dmax == dall && dall > 0.0) ? (bigint) tmax : MAXBIGINT, tall;
  MPI_Allreduce(&tme, &tall, 1, MPI_LMP_BIGINT, MPI_MIN, world);

  const double dt = dt_thermal();
  stab_number = dt * dall;
  if (check_mode == CHECK_NO || dall <= 0.0) return;
  const std::string what = frozen ? "frozen DT_TH" : "every N (dt_th = N * timestep)";
  if (stab_number > 2.0) {
    const std::string msg = fmt::format(
        "{}: thermal time step {} exceeds the explicit stability limit 2/max D = {} (max D = sum_j H_ij / "
        "(m c_p) = {} 1/s at atom {}; 1/max D = {} is stable and monotone); reduce {}",
        cmd, dt, 2.0 / dall, dall, tall, 1.0 / dall, what);
    if (check_mode == CHECK_ERROR) error->all(FLERR, msg);
    if (comm->me == 0 && !(warned & 2)) error->warning(FLERR, msg);
    warned |= 2;
  } else if (stab_number > 1.0) {
    if (comm->me == 0 && !(warned & 1))
      error->warning(FLERR, "{}: thermal time step {} is above 1/max D = {} (max D = {} 1/s at atom {}): "
                     "stable up to 2/max D = {} but temperatures may oscillate; reduce {}",
                     cmd, dt, 1.0 / dall, dall, tall, 2.0 / dall, what);
    warned |= 1;
  }
}

// One evaluation of all contact and plate heat flows from the current temperatures; with update_t
// the explicit step T += dt_th Q / C of the free particles follows (fixed ones keep their T).
void FixHeatPolyhedron::heat_step(bool update_t)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  double *temp = avec->temperature, *hf = avec->heatflow;
  const int *mask = atom->mask;
  for (int i = 0; i < nall; i++) hf[i] = 0.0;

  std::vector<double> &qloc = qlocal;
  for (double &q : qloc) q = 0.0;

  for (const Link &l : links) {
    const double dq = pcore::heat_flow(l.h, temp[l.i], temp[l.j]);    // into i
    const bool own_j = links_newton || l.j < nlocal;
    hf[l.i] += dq;
    if (own_j) hf[l.j] -= dq;
    if (fixed.empty()) continue;
    // Q_b = sum_{i in b, j not in b} H_ij (T_i - T_j): heat into the bed through fixed group b
    const int fi = fixed_of(mask[l.i]), fj = fixed_of(mask[l.j]);
    if (fi == fj) continue;
    if (fi >= 0) qloc[fixed_bound[fi]] -= dq;
    if (fj >= 0 && own_j) qloc[fixed_bound[fj]] += dq;
  }
  if (links_newton) {
    reverse({hf});
    for (int i = nlocal; i < nall; i++) hf[i] = 0.0;    // so LAMMPS' own reverse comm adds nothing twice
  }
  for (const PlateLink &l : plinks) {
    const double dq = pcore::heat_flow(l.h, temp[l.i], plates[l.p].temp);
    hf[l.i] += dq;
    qloc[plate_bound[l.p]] += dq;
  }

  const double dt = dt_thermal();
  if (update_t) {
    for (int i = 0; i < nlocal; i++)
      if (is_free(mask[i])) temp[i] = pcore::temperature_step(temp[i], hf[i], dt, heat_capacity(i));
    forward({temp});    // temperature is not in the atom style's per-step forward comm
  }
  reduce_boundary_flows(update_t);
}

// The boundary flows of all ranks (qlocal -> qflow) and, after a step, their time integrals.
void FixHeatPolyhedron::reduce_boundary_flows(bool update_t)
{
  if (nbound > 0) MPI_Allreduce(qlocal.data(), qflow.data(), nbound, MPI_DOUBLE, MPI_SUM, world);
  if (update_t)
    for (int b = 0; b < nbound; b++) qcum[b] += dt_thermal() * qflow[b];
}

/* ---------------------------------------------------------------------- */

// Steady state of the conductance network (SPEC §5): K T = b over the free particles connected to a
// boundary, Jacobi-preconditioned CG across ranks (relative residual <= 1e-12). Connectivity by label
// propagation over the contacts; unconnected free particles (rattlers) keep their T.
void FixHeatPolyhedron::steady_solve()
{
  grow_scratch();
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const int *mask = atom->mask;
  double *temp = avec->temperature;
  double *conn = work[0].data(), *diag = work[1].data(), *rhs = work[2].data();
  double *p = work[3].data(), *y = work[4].data(), *r = work[5].data();
  const bool newton = links_newton;

  // connectivity: boundary particles seed the label, it spreads over contacts until nothing changes
  for (int i = 0; i < nall; i++) conn[i] = 0.0;
  for (int i = 0; i < nlocal; i++)
    if ((mask[i] & groupbit) && fixed_of(mask[i]) >= 0) conn[i] = 1.0;
  for (const PlateLink &l : plinks) conn[l.i] = 1.0;
  forward({conn});
  bigint nconn_prev = -1;
  int rounds = 0;
  while (true) {
    bool changed = true;
    while (changed) {
      changed = false;
      for (const Link &l : links)
        if (conn[l.i] != conn[l.j]) {
          conn[l.i] = conn[l.j] = 1.0;
          changed = true;
        }
    }
    if (newton) reverse({conn}, 1);
    forward({conn});
    bigint nc = 0, ncall;
    for (int i = 0; i < nlocal; i++) nc += conn[i] > 0.0;
    MPI_Allreduce(&nc, &ncall, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    ++rounds;
    if (ncall == nconn_prev) break;
    nconn_prev = ncall;
  }
  // conn becomes the unknown flag U: free and connected
  bigint nu = 0, nrat = 0;
  for (int i = 0; i < nall; i++) {
    const bool u = is_free(mask[i]) && conn[i] > 0.0;
    if (i < nlocal && is_free(mask[i])) (u ? nu : nrat) += 1;
    conn[i] = u ? 1.0 : 0.0;
  }
  const double *unk = conn;
  bigint cnt[2] = {nu, nrat}, cntall[2];
  MPI_Allreduce(cnt, cntall, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  nrattlers = (double) cntall[1];

  // diagonal (sum of all conductances) and right-hand side (fixed neighbours, plates)
  for (int i = 0; i < nall; i++) diag[i] = rhs[i] = 0.0;
  for (const Link &l : links) {
    const bool own_j = newton || l.j < nlocal;
    diag[l.i] += l.h;
    if (own_j) diag[l.j] += l.h;
    if (unk[l.i] > 0.0 && !(unk[l.j] > 0.0)) rhs[l.i] += l.h * temp[l.j];
    if (unk[l.j] > 0.0 && !(unk[l.i] > 0.0) && own_j) rhs[l.j] += l.h * temp[l.i];
  }
  if (newton) reverse({diag, rhs});
  for (const PlateLink &l : plinks) {
    diag[l.i] += l.h;
    rhs[l.i] += l.h * plates[l.p].temp;
  }

  // y = K v over the unknowns (v given on owned atoms, zero elsewhere)
  auto apply = [&](double *v, double *out) {
    forward({v});
    for (int i = 0; i < nall; i++) out[i] = 0.0;
    for (const Link &l : links) {
      if (unk[l.i] > 0.0) out[l.i] -= l.h * v[l.j];
      if (unk[l.j] > 0.0 && (newton || l.j < nlocal)) out[l.j] -= l.h * v[l.i];
    }
    if (newton) reverse({out});
    for (int i = 0; i < nlocal; i++)
      if (unk[i] > 0.0) out[i] += diag[i] * v[i];
  };
  auto dot2 = [&](const double *a, const double *b, const double *c, const double *d, double res[2]) {
    double loc[2] = {0.0, 0.0};
    for (int i = 0; i < nlocal; i++)
      if (unk[i] > 0.0) {
        loc[0] += a[i] * b[i];
        if (c) loc[1] += c[i] * d[i];
      }
    MPI_Allreduce(loc, res, 2, MPI_DOUBLE, MPI_SUM, world);
  };
  std::vector<double> zbuf(nlocal > 0 ? nlocal : 1), invd(nlocal > 0 ? nlocal : 1, 0.0);
  double *z = zbuf.data();
  for (int i = 0; i < nlocal; i++)
    if (unk[i] > 0.0) invd[i] = 1.0 / diag[i];

  double bb[2];
  dot2(rhs, rhs, nullptr, nullptr, bb);
  const double bnorm = std::sqrt(bb[0]);
  long long iters = 0;
  const long long maxit = 10 * (long long) cntall[0] + 1000;
  double relres = 0.0;
  if (cntall[0] > 0 && bnorm == 0.0) {
    for (int i = 0; i < nlocal; i++)
      if (unk[i] > 0.0) temp[i] = 0.0;    // all boundaries at 0: the solution is 0
  } else if (cntall[0] > 0) {
    // restarted CG: the recursive residual is re-anchored to the true residual b - K T
    for (int restart = 0; restart < 5; restart++) {
      for (int i = 0; i < nall; i++) p[i] = (i < nlocal && unk[i] > 0.0) ? temp[i] : 0.0;
      apply(p, y);
      for (int i = 0; i < nlocal; i++) r[i] = unk[i] > 0.0 ? rhs[i] - y[i] : 0.0;
      for (int i = 0; i < nlocal; i++) z[i] = r[i] * invd[i];
      double s[2];
      dot2(r, r, r, z, s);
      relres = std::sqrt(s[0]) / bnorm;
      if (relres <= kSteadyTol) break;
      double rz = s[1];
      for (int i = 0; i < nall; i++) p[i] = i < nlocal ? z[i] : 0.0;
      while (iters < maxit) {
        apply(p, y);
        double pq[2];
        dot2(p, y, nullptr, nullptr, pq);
        if (!(pq[0] > 0.0)) break;
        const double a = rz / pq[0];
        for (int i = 0; i < nlocal; i++)
          if (unk[i] > 0.0) {
            temp[i] += a * p[i];
            r[i] -= a * y[i];
            z[i] = r[i] * invd[i];
          }
        ++iters;
        dot2(r, r, r, z, s);
        if (std::sqrt(s[0]) <= 0.1 * kSteadyTol * bnorm) break;
        const double beta = s[1] / rz;
        rz = s[1];
        for (int i = 0; i < nlocal; i++) p[i] = z[i] + beta * p[i];
        for (int i = nlocal; i < nall; i++) p[i] = 0.0;
      }
    }
    if (relres > kSteadyTol)
      error->all(FLERR, "{}: steady solve did not converge: relative residual {} after {} CG iterations", cmd,
                 relres, iters);
  }
  forward({temp});
  if (comm->me == 0)
    utils::logmesg(lmp, "{}: steady state of {} connected free particles ({} rattlers unconnected to any "
                   "boundary keep their temperature): {} CG iterations, relative residual {:.3g}, "
                   "{} connectivity rounds\n", cmd, cntall[0], cntall[1], iters, relres, rounds);
}

/* ---------------------------------------------------------------------- */

double FixHeatPolyhedron::total_energy()
{
  const double *temp = avec->temperature;
  const int *mask = atom->mask;
  double e = 0.0, all = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) e += heat_capacity(i) * temp[i];
  MPI_Allreduce(&e, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

double FixHeatPolyhedron::compute_scalar()
{
  return total_energy();
}

// Layout: [0, nbound) heat flow into the bed through each boundary (plates and fixed groups in the
// order of the command line); nbound: thermal energy sum m c_p T; nbound+1 .. 2 nbound: time integral
// of each boundary's heat flow since the fix was defined; 2 nbound+1: dt_th * max D (stability number);
// 2 nbound+2: rattlers of the last steady solve; 2 nbound+3: conducting particle-particle contacts.
double FixHeatPolyhedron::compute_vector(int n)
{
  if (n < nbound) return qflow[n];
  if (n == nbound) return total_energy();
  if (n <= 2 * nbound) return qcum[n - nbound - 1];
  if (n == 2 * nbound + 1) return stab_number;
  if (n == 2 * nbound + 2) return nrattlers;
  return ncontacts;
}

void FixHeatPolyhedron::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  std::vector<double> buf(1 + nbound);
  buf[0] = nbound;
  for (int b = 0; b < nbound; b++) buf[1 + b] = qcum[b];
  const int size = (int) (buf.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(buf.data(), sizeof(double), buf.size(), fp);
}

void FixHeatPolyhedron::restart(char *buf)
{
  const double *d = (const double *) buf;
  const int n = (int) d[0];
  if (n != nbound) {
    if (comm->me == 0)
      error->warning(FLERR, "{}: the restart file has {} boundaries, this fix {}: the boundary heat integrals "
                     "restart at 0", cmd, n, nbound);
    return;
  }
  for (int b = 0; b < nbound; b++) qcum[b] = d[1 + b];
}
