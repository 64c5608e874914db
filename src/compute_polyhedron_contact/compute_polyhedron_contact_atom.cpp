#include "compute_polyhedron_contact_atom.h"

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "update.h"

using namespace LAMMPS_NS;

static const char *kWho = "compute polyhedron/contact/atom";

ComputePolyhedronContactAtom::ComputePolyhedronContactAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), gather(lmp, kWho), nmax(0), sums(nullptr)
{
  if (!dynamic_cast<AtomVecPolyhedron *>(atom->avec))
    error->all(FLERR, "{}: atom style is '{}', not polyhedron; use 'atom_style polyhedron' (after "
               "plugin load polyhedronplugin.so)", kWho, atom->atom_style);
  if (!atom->tag_enable) error->all(FLERR, "{}: needs atom IDs (atom_modify id yes)", kWho);
  int iarg = 3;
  while (iarg < narg) {
    const int used = gather.parse_keyword(narg, arg, iarg);
    if (!used) error->all(FLERR, "{}: unknown keyword '{}'; valid: source auto|pair|self", kWho, arg[iarg]);
    iarg += used;
  }
  peratom_flag = 1;
  size_peratom_cols = kCols;
  comm_forward = 1;    // temperatures of ghosts before the heat flow
  comm_reverse = kCols;
}

ComputePolyhedronContactAtom::~ComputePolyhedronContactAtom()
{
  memory->destroy(sums);
}

void ComputePolyhedronContactAtom::init()
{
  gather.init(this, instance_me, groupbit);
}

void ComputePolyhedronContactAtom::init_list(int, NeighList *ptr)
{
  gather.init_list(ptr);
}

void ComputePolyhedronContactAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(sums);
    memory->create(sums, nmax, kCols, "polyhedron/contact/atom:sums");
    array_atom = sums;
  }
  if (gather.has_heat()) comm->forward_comm_compute(this);
  gather.gather(groupbit, rows);
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < kCols; k++) sums[i][k] = 0.0;
  for (const PolyhedronContactRow &r : rows) {
    for (const int a : {r.i, r.j}) {
      sums[a][0] += 1.0;
      sums[a][1] += r.area;
      sums[a][2] += r.volume;
    }
    sums[r.i][3] += r.heatflow;
    sums[r.j][3] -= r.heatflow;    // Q_ji = -Q_ij
  }
  comm->reverse_comm_compute(this);
  array_atom = sums;
}

int ComputePolyhedronContactAtom::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  const double *t = AtomVecPolyhedron::find_scalar(atom, "temperature");
  for (int m = 0; m < n; m++) buf[m] = t[list[m]];
  return n;
}

void ComputePolyhedronContactAtom::unpack_forward_comm(int n, int first, double *buf)
{
  double *t = AtomVecPolyhedron::find_scalar(atom, "temperature");
  for (int m = 0; m < n; m++) t[first + m] = buf[m];
}

int ComputePolyhedronContactAtom::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < kCols; k++) buf[m++] = sums[i][k];
  return m;
}

void ComputePolyhedronContactAtom::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < kCols; k++) sums[list[i]][k] += buf[m++];
}

double ComputePolyhedronContactAtom::memory_usage()
{
  return (double) nmax * kCols * sizeof(double) + rows.capacity() * sizeof(PolyhedronContactRow);
}
