#include "fix_nve_polyhedron.h"

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "update.h"
#include "utils.h"

#include "polyhedron_core/rigid.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

FixNVEPolyhedron::FixNVEPolyhedron(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), dtv(0.0), dtf(0.0), avec(nullptr)
{
  if (narg != 3)
    error->all(FLERR, "fix nve/polyhedron: takes no arguments after the group (got '{}'); usage: fix "
               "ID group nve/polyhedron", arg[3]);
  avec = dynamic_cast<AtomVecPolyhedron *>(atom->avec);
  if (!avec)
    error->all(FLERR, "fix nve/polyhedron: atom style is '{}', not polyhedron; use 'atom_style "
               "polyhedron' (after plugin load polyhedronplugin.so)", atom->atom_style);
  time_integrate = 1;
  dynamic_group_allow = 1;
  scalar_flag = 1;
  global_freq = 1;
  extscalar = 1;
}

int FixNVEPolyhedron::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE;
}

void FixNVEPolyhedron::init()
{
  avec = dynamic_cast<AtomVecPolyhedron *>(atom->avec);
  if (!avec) error->all(FLERR, "fix nve/polyhedron: atom style is no longer polyhedron");
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;

  for (int i = 0; i < modify->nfix; i++)
    if (utils::strmatch(modify->fix[i]->style, "^pour"))
      error->all(FLERR, "fix nve/polyhedron: fix {} (style {}) inserts spheres with its own radius and "
                 "density, which atom_style polyhedron cannot take (mass, radius and inertia come "
                 "from polyhedron/shape); remove it and insert particles with create_atoms",
                 modify->fix[i]->id, modify->fix[i]->style);

  inertia.assign(3 * (atom->ntypes + 1), 0.0);
  for (int t = 1; t <= atom->ntypes; t++) {
    double m, r;
    avec->shapes.mass_props(t, m, r, &inertia[3 * t]);
  }
  check_atoms();
}

// Every atom of the group needs a shape, and its mass and radius must be those of the shape:
// `set mass/density/diameter` and `fix pour` change them behind the shape table's back.
void FixNVEPolyhedron::check_atoms()
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask, *type = atom->type;
  const double *rmass = atom->rmass, *radius = atom->radius;
  tagint bad[2] = {0, 0};    // first atom without shape, first with mismatching mass/radius
  int badtype[2] = {0, 0};
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double m, r, in[3];
    if (!avec->shapes.mass_props(type[i], m, r, in)) {
      if (!bad[0]) bad[0] = atom->tag[i], badtype[0] = type[i];
    } else if (rmass[i] != m || radius[i] != r) {
      if (!bad[1]) bad[1] = atom->tag[i], badtype[1] = type[i];
    }
  }
  int flag[2] = {bad[0] || badtype[0], bad[1] || badtype[1]}, any[2];
  MPI_Allreduce(flag, any, 2, MPI_INT, MPI_MAX, world);
  int tall[2];
  MPI_Allreduce(badtype, tall, 2, MPI_INT, MPI_MAX, world);
  if (any[0])
    error->all(FLERR, "fix nve/polyhedron: atom type {} (group {}) has no shape; bind it with "
               "polyhedron/shape {} <builtin> volume V density RHO (or file PATH density RHO)",
               tall[0], group->names[igroup], tall[0]);
  if (any[1])
    error->all(FLERR, "fix nve/polyhedron: atoms of type {} have a mass or radius that differs from "
               "their shape's (set mass/density/diameter, fix adapt or fix pour changed them); mass, radius "
               "and inertia come from polyhedron/shape: give the density there instead", tall[1]);
}

void FixNVEPolyhedron::initial_integrate(int /*vflag*/)
{
  double **x = atom->x, **v = atom->v, **f = atom->f;
  double **angmom = atom->angmom, **torque = atom->torque, **quat = avec->quat;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask, *type = atom->type;
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    pcore::rigid_half_kick(dtf, rmass[i], v[i], f[i], angmom[i], torque[i]);
    pcore::rigid_drift(dtv, x[i], v[i]);
    pcore::rigid_free_rotate(quat[i], angmom[i], &inertia[3 * type[i]], dtv);
  }
}

void FixNVEPolyhedron::final_integrate()
{
  double **v = atom->v, **f = atom->f, **angmom = atom->angmom, **torque = atom->torque;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;

  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) pcore::rigid_half_kick(dtf, rmass[i], v[i], f[i], angmom[i], torque[i]);
}

void FixNVEPolyhedron::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
}

double FixNVEPolyhedron::compute_scalar()
{
  double **angmom = atom->angmom, **quat = avec->quat;
  const int *mask = atom->mask, *type = atom->type;
  double e = 0.0, all = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double m, r, in[3];
    if (avec->shapes.mass_props(type[i], m, r, in)) e += pcore::rigid_kinetic_energy(quat[i], angmom[i], in);
  }
  MPI_Allreduce(&e, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}
