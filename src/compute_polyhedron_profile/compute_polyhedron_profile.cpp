#include "compute_polyhedron_profile.h"

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "update.h"
#include "utils.h"

#include "polyhedron_core/compound.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

static const char *kWho = "compute polyhedron/profile";
static const char *kUsage = "usage: compute ID group polyhedron/profile x|y|z DELTA [origin O] "
                            "[bounds LO HI] [source auto|pair|self]";

ComputePolyhedronProfile::ComputePolyhedronProfile(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), gather(lmp, kWho), dim(2), delta(0.0), origin(0.0), lo(0.0), hi(0.0),
    nslice(0), kfirst(0), profile(nullptr), avec(nullptr)
{
  avec = dynamic_cast<AtomVecPolyhedron *>(atom->avec);
  if (!avec)
    error->all(FLERR, "{}: atom style is '{}', not polyhedron; use 'atom_style polyhedron' (after "
               "plugin load polyhedronplugin.so)", kWho, atom->atom_style);
  if (!atom->tag_enable) error->all(FLERR, "{}: needs atom IDs (atom_modify id yes)", kWho);
  if (narg < 5) error->all(FLERR, "{}: missing arguments; {}", kWho, kUsage);
  if (strcmp(arg[3], "x") == 0) dim = 0;
  else if (strcmp(arg[3], "y") == 0) dim = 1;
  else if (strcmp(arg[3], "z") == 0) dim = 2;
  else error->all(FLERR, "{}: unknown dimension '{}'; use x, y or z", kWho, arg[3]);
  delta = utils::numeric(FLERR, arg[4], false, lmp);
  if (!(delta > 0.0)) error->all(FLERR, "{}: slice thickness DELTA must be > 0, got {}", kWho, arg[4]);
  if (domain->triclinic) error->all(FLERR, "{}: triclinic boxes are not supported", kWho);
  if (domain->dimension == 2 && dim == 2) error->all(FLERR, "{}: dimension z in a 2d simulation", kWho);

  lo = domain->boxlo[dim];
  hi = domain->boxhi[dim];
  bool have_origin = false;
  int iarg = 5;
  while (iarg < narg) {
    if (const int used = gather.parse_keyword(narg, arg, iarg)) {
      iarg += used;
    } else if (strcmp(arg[iarg], "origin") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "{}: 'origin' needs a value; {}", kWho, kUsage);
      origin = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      have_origin = true;
      iarg += 2;
    } else if (strcmp(arg[iarg], "bounds") == 0) {
      if (iarg + 3 > narg) error->all(FLERR, "{}: 'bounds' needs LO HI; {}", kWho, kUsage);
      lo = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      hi = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      iarg += 3;
    } else {
      error->all(FLERR, "{}: unknown keyword '{}'; {}", kWho, arg[iarg], kUsage);
    }
  }
  if (!(hi > lo)) error->all(FLERR, "{}: bounds LO HI need LO < HI, got {} {}", kWho, lo, hi);
  if (!have_origin) origin = lo;

  // slices k = kfirst .. kfirst + nslice - 1 of the grid origin + k delta that meet [lo, hi)
  kfirst = (long) std::floor((lo - origin) / delta);
  long klast = (long) std::ceil((hi - origin) / delta) - 1;
  if (origin + (klast + 1) * delta < hi) klast++;
  if (origin + kfirst * delta > lo) kfirst--;
  while (origin + (kfirst + 1) * delta <= lo) kfirst++;     // drop a slice that ends at lo
  while (klast > kfirst && origin + klast * delta >= hi) klast--;
  const long n = klast - kfirst + 1;
  if (n < 1 || n > 10000000)
    error->all(FLERR, "{}: {} slices of thickness {} between {} and {}; choose a larger DELTA", kWho, n,
               delta, lo, hi);
  nslice = (int) n;
  edge.resize(nslice + 1);
  for (int k = 0; k <= nslice; k++) edge[k] = std::min(hi, std::max(lo, origin + (kfirst + k) * delta));

  array_flag = 1;
  size_array_rows = nslice;
  size_array_cols = kCols;
  extarray = 0;
  memory->create(profile, nslice, kCols, "polyhedron/profile:array");
  array = profile;
}

ComputePolyhedronProfile::~ComputePolyhedronProfile()
{
  memory->destroy(profile);
}

void ComputePolyhedronProfile::init()
{
  avec = dynamic_cast<AtomVecPolyhedron *>(atom->avec);
  if (!avec) error->all(FLERR, "{}: atom style is no longer polyhedron", kWho);
  gather.init(this, instance_me, groupbit);
}

void ComputePolyhedronProfile::init_list(int, NeighList *ptr)
{
  gather.init_list(ptr);
}

double ComputePolyhedronProfile::wrap(double s) const
{
  if (!domain->periodicity[dim]) return s;
  const double blo = domain->boxlo[dim], prd = domain->prd[dim];
  s -= std::floor((s - blo) / prd) * prd;
  if (s >= blo + prd) s -= prd;    // round-off of the line above
  return s;
}

int ComputePolyhedronProfile::slice_of(double s) const
{
  if (!(s >= lo && s < hi)) return -1;
  int k = (int) (std::floor((s - origin) / delta) - kfirst);
  if (k < 0) k = 0;
  if (k >= nslice) k = nslice - 1;
  // the grid formula can disagree with the clipped edges by one ulp: trust the edges
  while (k > 0 && s < edge[k]) k--;
  while (k < nslice - 1 && s >= edge[k + 1]) k++;
  return k;
}

void ComputePolyhedronProfile::compute_array()
{
  invoked_array = update->ntimestep;
  gather.gather(groupbit, rows);

  // per slice: solid volume, T * volume, contact area sum, contacts, particles
  std::vector<double> loc(5 * nslice, 0.0), all(5 * nslice);
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask, *type = atom->type;
  double **x = atom->x, **quat = avec->quat;
  const double *temp = avec->temperature;
  pcore::Vec3 m = {0.0, 0.0, 0.0};
  (dim == 0 ? m.x : dim == 1 ? m.y : m.z) = 1.0;
  const bool periodic = domain->periodicity[dim];
  const double prd = domain->prd[dim];
  std::vector<double> below(nslice + 1);

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const pcore::Shape *sh = avec->shapes.shape_of_type(type[i]);
    if (!sh) continue;
    const int kc = slice_of(wrap(x[i][dim]));
    if (kc >= 0) loc[5 * kc + 4] += 1.0;
    // the particle and, along a periodic DIM, its images one period away
    const double s0 = wrap(x[i][dim]);
    for (int img = -1; img <= 1; img++) {
      if (img != 0 && !periodic) continue;
      pcore::Pose p;
      p.x = {x[i][0], x[i][1], x[i][2]};
      (dim == 0 ? p.x.x : dim == 1 ? p.x.y : p.x.z) = s0 + img * prd;
      p.q = {quat[i][0], quat[i][1], quat[i][2], quat[i][3]};
      const double s = s0 + img * prd;
      if (s + sh->radius <= lo || s - sh->radius >= hi) continue;
      // V(P ∩ {x_dim <= edge}) once per edge; a slab is the difference of its two edges
      int k0 = 0, k1 = nslice;
      while (k0 < nslice && edge[k0 + 1] <= s - sh->radius) k0++;
      while (k1 > k0 && edge[k1 - 1] >= s + sh->radius) k1--;
      for (int k = k0; k <= k1; k++) below[k] = pcore::overlap_volume_below(*sh, p, m, edge[k]);
      for (int k = k0; k < k1; k++) {
        const double v = below[k + 1] - below[k];
        loc[5 * k + 0] += v;
        loc[5 * k + 1] += v * temp[i];
      }
    }
  }
  for (const PolyhedronContactRow &r : rows) {
    const int k = slice_of(wrap(r.centroid[dim]));
    if (k < 0) continue;
    loc[5 * k + 2] += r.area;
    loc[5 * k + 3] += 1.0;
  }
  MPI_Allreduce(loc.data(), all.data(), 5 * nslice, MPI_DOUBLE, MPI_SUM, world);

  double cross = 1.0;
  for (int d = 0; d < domain->dimension; d++)
    if (d != dim) cross *= domain->prd[d];
  for (int k = 0; k < nslice; k++) {
    const double *a = &all[5 * k];
    const double thick = edge[k + 1] - edge[k];
    profile[k][0] = 0.5 * (edge[k] + edge[k + 1]);
    profile[k][1] = a[0] / (cross * thick);
    profile[k][2] = a[0] > 0.0 ? a[1] / a[0] : 0.0;
    profile[k][3] = a[3] > 0.0 ? a[2] / a[3] : 0.0;
    profile[k][4] = a[3];
    profile[k][5] = a[4];
  }
}

double ComputePolyhedronProfile::memory_usage()
{
  return (double) nslice * kCols * sizeof(double) + rows.capacity() * sizeof(PolyhedronContactRow);
}
