#include "compute_polyhedron_contact.h"

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "comm.h"
#include "error.h"
#include "group.h"
#include "memory.h"
#include "update.h"
#include "utils.h"

#include "polyhedron_core/mass_host.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;

static const char *kWho = "compute polyhedron/contact";

ComputePolyhedronContact::ComputePolyhedronContact(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), gather(lmp, kWho), rattler_min(2), nmax_local(0), alocal(nullptr),
    comm_mode(0)
{
  if (!dynamic_cast<AtomVecPolyhedron *>(atom->avec))
    error->all(FLERR, "{}: atom style is '{}', not polyhedron; use 'atom_style polyhedron' (after "
               "plugin load polyhedronplugin.so)", kWho, atom->atom_style);
  if (!atom->tag_enable) error->all(FLERR, "{}: needs atom IDs (atom_modify id yes)", kWho);
  int iarg = 3;
  while (iarg < narg) {
    if (const int used = gather.parse_keyword(narg, arg, iarg)) {
      iarg += used;
    } else if (strcmp(arg[iarg], "rattler") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "{}: 'rattler' needs a contact count K", kWho);
      rattler_min = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (rattler_min < 0) error->all(FLERR, "{}: rattler K must be >= 0, got {}", kWho, rattler_min);
      iarg += 2;
    } else {
      error->all(FLERR, "{}: unknown keyword '{}'; valid: source auto|pair|self, rattler K", kWho,
                 arg[iarg]);
    }
  }
  local_flag = 1;
  size_local_rows = 0;
  size_local_cols = kCols;
  vector_flag = 1;
  size_vector = kStats;
  extvector = 0;
  vector = new double[kStats];
  for (int k = 0; k < kStats; k++) vector[k] = 0.0;
  comm_forward = 1;
  comm_reverse = 1;
}

ComputePolyhedronContact::~ComputePolyhedronContact()
{
  delete[] vector;
  memory->destroy(alocal);
}

void ComputePolyhedronContact::init()
{
  gather.init(this, instance_me, groupbit);
}

void ComputePolyhedronContact::init_list(int, NeighList *ptr)
{
  gather.init_list(ptr);
}

// Contacts of this step; ghost temperatures refreshed first when heat flow is reported.
void ComputePolyhedronContact::refresh()
{
  if (gather.has_heat()) {
    comm_mode = 0;
    comm->forward_comm_compute(this);
  }
  gather.gather(groupbit, rows);
}

void ComputePolyhedronContact::compute_local()
{
  invoked_local = update->ntimestep;
  refresh();
  const int n = (int) rows.size();
  if (n > nmax_local) {
    nmax_local = std::max(n, 2 * nmax_local);
    memory->destroy(alocal);
    memory->create(alocal, nmax_local, kCols, "polyhedron/contact:array_local");
  }
  for (int m = 0; m < n; m++) {
    const PolyhedronContactRow &r = rows[m];
    double *a = alocal[m];
    a[0] = (double) r.ti;
    a[1] = (double) r.tj;
    a[2] = r.volume;
    a[3] = r.area;
    for (int k = 0; k < 3; k++) {
      a[4 + k] = r.normal[k];
      a[7 + k] = r.centroid[k];
    }
    a[10] = r.theta_i;
    a[11] = r.theta_j;
    a[12] = r.heatflow;
    a[13] = r.surface_area;
  }
  size_local_rows = n;
  array_local = alocal;
}

void ComputePolyhedronContact::compute_vector()
{
  invoked_vector = update->ntimestep;
  refresh();
  // local sums: N_c, sum A_c, sum A_c n n (xx yy zz xy xz yz), group atoms
  double loc[9] = {0.0}, all[9];
  for (const PolyhedronContactRow &r : rows) {
    const double a = r.area, *n = r.normal;
    loc[0] += 1.0;
    loc[1] += a;
    loc[2] += a * n[0] * n[0];
    loc[3] += a * n[1] * n[1];
    loc[4] += a * n[2] * n[2];
    loc[5] += a * n[0] * n[1];
    loc[6] += a * n[0] * n[2];
    loc[7] += a * n[1] * n[2];
  }
  MPI_Allreduce(loc, all, 8, MPI_DOUBLE, MPI_SUM, world);
  const double natoms = (double) group->count(igroup);
  const double nc = all[0], suma = all[1];
  double f[6] = {0.0};
  if (suma > 0.0)
    for (int k = 0; k < 6; k++) f[k] = all[2 + k] / suma;
  double iso = 0.0;
  if (suma > 0.0) {
    const double F[3][3] = {{f[0], f[3], f[4]}, {f[3], f[1], f[5]}, {f[4], f[5], f[2]}};
    double val[3], vec[3][3];
    pcore::jacobi_eigen(F, val, vec);
    const double lmin = std::min({val[0], val[1], val[2]}), lmax = std::max({val[0], val[1], val[2]});
    iso = lmax > 0.0 ? std::max(lmin, 0.0) / lmax : 0.0;
  }
  vector[0] = nc;
  vector[1] = natoms > 0.0 ? 2.0 * nc / natoms : 0.0;
  vector[2] = rattler_free_coordination();
  vector[3] = nc > 0.0 ? suma / nc : 0.0;
  vector[4] = iso;
  for (int k = 0; k < 6; k++) vector[5 + k] = f[k];
  vector[11] = gather.source_used() == PolyhedronContactGather::PAIR ? 1.0 : 2.0;
}

// Z without rattlers: particles with fewer than rattler_min contacts are removed, with their
// contacts, until none is left (the k-core of the contact network, as in packing studies).
// Z' = 2 N_c' / N', N_c' = contacts between the remaining particles, N' their number.
double ComputePolyhedronContact::rattler_free_coordination()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const int *mask = atom->mask;
  std::vector<char> active(nall, 0);
  for (int i = 0; i < nall; i++) active[i] = (mask[i] & groupbit) ? 1 : 0;
  comm_mode = 1;
  cbuf.assign(atom->nmax, 0.0);
  while (true) {
    std::fill(cbuf.begin(), cbuf.end(), 0.0);
    for (const PolyhedronContactRow &r : rows)
      if (active[r.i] && active[r.j]) {
        cbuf[r.i] += 1.0;
        cbuf[r.j] += 1.0;
      }
    comm->reverse_comm_compute(this);
    int changed = 0, any = 0;
    for (int i = 0; i < nlocal; i++)
      if (active[i] && cbuf[i] < rattler_min) {
        active[i] = 0;
        changed = 1;
      }
    MPI_Allreduce(&changed, &any, 1, MPI_INT, MPI_MAX, world);
    if (!any) break;
    for (int i = 0; i < nall; i++) cbuf[i] = active[i];
    comm->forward_comm_compute(this);
    for (int i = nlocal; i < nall; i++) active[i] = cbuf[i] > 0.5 ? 1 : 0;
  }
  double loc[2] = {0.0, 0.0}, all[2];
  for (int i = 0; i < nlocal; i++) loc[0] += active[i];
  for (const PolyhedronContactRow &r : rows)
    if (active[r.i] && active[r.j]) loc[1] += 1.0;
  MPI_Allreduce(loc, all, 2, MPI_DOUBLE, MPI_SUM, world);
  return all[0] > 0.0 ? 2.0 * all[1] / all[0] : 0.0;
}

int ComputePolyhedronContact::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  const double *src = comm_mode == 0 ? AtomVecPolyhedron::find_scalar(atom, "temperature") : cbuf.data();
  for (int m = 0; m < n; m++) buf[m] = src[list[m]];
  return n;
}

void ComputePolyhedronContact::unpack_forward_comm(int n, int first, double *buf)
{
  double *dst = comm_mode == 0 ? AtomVecPolyhedron::find_scalar(atom, "temperature") : cbuf.data();
  for (int m = 0; m < n; m++) dst[first + m] = buf[m];
}

int ComputePolyhedronContact::pack_reverse_comm(int n, int first, double *buf)
{
  for (int m = 0; m < n; m++) buf[m] = cbuf[first + m];
  return n;
}

void ComputePolyhedronContact::unpack_reverse_comm(int n, int *list, double *buf)
{
  for (int m = 0; m < n; m++) cbuf[list[m]] += buf[m];
}

double ComputePolyhedronContact::memory_usage()
{
  return (double) nmax_local * kCols * sizeof(double) + rows.capacity() * sizeof(PolyhedronContactRow) +
         cbuf.capacity() * sizeof(double);
}
