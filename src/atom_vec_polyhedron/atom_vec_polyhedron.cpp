#include "atom_vec_polyhedron.h"

#include "atom.h"
#include "error.h"
#include "lammps.h"
#include "memory.h"
#include "utils.h"

#include "polyhedron_core/vec.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {
// Where Atom's peratom entries for our fields point once no polyhedron style owns them: Atom keeps
// entries for the life of the run, so they must never dangle into a deleted AtomVec.
double **orphan_quat = nullptr;
double *orphan_scalar = nullptr;
}    // namespace

/* ---------------------------------------------------------------------------------------------
   AtomVecPolyhedron: the shared, storage-independent part of both atom styles
   --------------------------------------------------------------------------------------------- */

AtomVecPolyhedron::AtomVecPolyhedron(LAMMPS *lmp, AtomVec *self_) :
    quat(nullptr), temperature(nullptr), heatflow(nullptr), plmp(lmp), self(self_)
{
}

void AtomVecPolyhedron::setup_polyhedron_fields()
{
  Atom *atom = plmp->atom;
  self->molecular = Atom::ATOMIC;
  self->mass_type = AtomVec::PER_ATOM;
  atom->radius_flag = atom->rmass_flag = atom->angmom_flag = atom->torque_flag = 1;

  register_field("quat", &quat, Atom::DOUBLE, 4, 0);
  register_field("temperature", &temperature, Atom::DOUBLE, 0, 0);
  register_field("heatflow", &heatflow, Atom::DOUBLE, 0, 1);    // per-thread, reverse-communicated

  // Ghosts need x and quat every step (contact geometry); angmom with comm_modify vel yes.
  self->fields_grow = (char *) "radius rmass angmom torque quat temperature heatflow";
  self->fields_copy = (char *) "radius rmass angmom quat temperature";
  self->fields_comm = (char *) "quat";
  self->fields_comm_vel = (char *) "quat angmom";
  self->fields_reverse = (char *) "torque heatflow";
  self->fields_border = (char *) "radius rmass quat temperature";
  self->fields_border_vel = (char *) "radius rmass quat temperature angmom";
  self->fields_exchange = (char *) "radius rmass angmom quat temperature";
  self->fields_restart = (char *) "radius rmass angmom quat temperature";
  self->fields_create = (char *) "radius rmass angmom quat temperature";
  // data file Atoms line: id type x y z quatw quati quatj quatk temperature
  self->fields_data_atom = (char *) "id type x quat temperature";
  // data file Velocities line: id vx vy vz Lx Ly Lz
  self->fields_data_vel = (char *) "id v angmom";
}

void AtomVecPolyhedron::orphan_polyhedron_fields()
{
  Atom *atom = plmp->atom;
  for (int i = 0; i < atom->nperatom; i++) {
    auto &p = atom->peratom[i];
    if (p.address == &quat) p.address = &orphan_quat;
    if (p.address == &temperature || p.address == &heatflow) p.address = &orphan_scalar;
  }
}

void AtomVecPolyhedron::parse_shape_args(int narg, char **arg)
{
  const std::string err = shapes.from_args(narg, arg);
  if (!err.empty())
    plmp->error->all(FLERR, "atom_style polyhedron: {} (arguments after 'polyhedron' are the shape "
                     "table that polyhedron/shape writes into restart files; give shapes with "
                     "polyhedron/shape)", err);
  shapes_updated();
}

void AtomVecPolyhedron::shapes_changed()
{
  for (int i = 0; i < self->nargcopy; i++) delete[] self->argcopy[i];
  delete[] self->argcopy;
  const std::vector<std::string> args = shapes.to_args();
  self->nargcopy = (int) args.size();
  self->argcopy = self->nargcopy ? new char *[self->nargcopy] : nullptr;
  for (int i = 0; i < self->nargcopy; i++) self->argcopy[i] = utils::strdup(args[i]);
  sync_host();
  for (int i = 0; i < plmp->atom->nlocal; i++) set_from_shape(i);
  modified_host();
  shapes_updated();
}

void AtomVecPolyhedron::set_from_shape(int i)
{
  Atom *atom = plmp->atom;
  double mass, rad, inertia[3];
  if (shapes.mass_props(atom->type[i], mass, rad, inertia)) {
    atom->rmass[i] = mass;
    atom->radius[i] = rad;
  }
}

void AtomVecPolyhedron::register_field(const char *name, void *address, int datatype, int cols,
                                       int threadflag)
{
  Atom *atom = plmp->atom;
  for (int i = 0; i < atom->nperatom; i++) {
    if (strcmp(atom->peratom[i].name, name) == 0) {
      if (atom->peratom[i].datatype != datatype || atom->peratom[i].cols != cols)
        plmp->error->all(FLERR, "atom_style polyhedron: per-atom array '{}' already exists with "
                         "another layout; use atom_style polyhedron in a fresh LAMMPS instance or "
                         "after clear", name);
      atom->peratom[i].address = address;
      atom->peratom[i].threadflag = threadflag;
      return;
    }
  }
  atom->add_peratom(name, address, datatype, cols, threadflag);
}

void AtomVecPolyhedron::init_new_atom(int ilocal)
{
  // Until a shape binds the type (polyhedron/shape), a particle is a unit-mass point at rest.
  Atom *atom = plmp->atom;
  atom->radius[ilocal] = 0.0;
  atom->rmass[ilocal] = 1.0;
  quat[ilocal][0] = 1.0;
  quat[ilocal][1] = quat[ilocal][2] = quat[ilocal][3] = 0.0;
  temperature[ilocal] = 0.0;
  heatflow[ilocal] = 0.0;
  set_from_shape(ilocal);
}

void AtomVecPolyhedron::init_data_atom(int ilocal)
{
  Atom *atom = plmp->atom;
  double *q = quat[ilocal];
  if (!pcore::normalise_in_place(q))
    plmp->error->one(FLERR, "Invalid quaternion (zero or not finite) in Atoms section of data file: "
                     "atom_style polyhedron expects id type x y z quatw quati quatj quatk temperature");
  heatflow[ilocal] = 0.0;
  atom->radius[ilocal] = 0.0;
  atom->rmass[ilocal] = 1.0;
  set_from_shape(ilocal);
}

// compute property/atom parses quatw..quatk itself (ellipsoid/body only), so ours have other names.
int AtomVecPolyhedron::polyhedron_property_atom(const char *name) const
{
  if (strcmp(name, "pquatw") == 0) return 0;
  if (strcmp(name, "pquati") == 0) return 1;
  if (strcmp(name, "pquatj") == 0) return 2;
  if (strcmp(name, "pquatk") == 0) return 3;
  if (strcmp(name, "temperature") == 0) return 4;
  if (strcmp(name, "heatflow") == 0) return 5;
  if (strcmp(name, "shape") == 0) return 6;    // 1-based shape index of the atom's type, 0 = none
  return -1;
}

void AtomVecPolyhedron::polyhedron_pack_property_atom(int index, double *buf, int nvalues,
                                                      int groupbit) const
{
  const Atom *atom = plmp->atom;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  int n = 0;
  for (int i = 0; i < nlocal; i++, n += nvalues) {
    if (!(mask[i] & groupbit)) {
      buf[n] = 0.0;
      continue;
    }
    if (index <= 3) buf[n] = quat[i][index];
    else if (index == 4) buf[n] = temperature[i];
    else if (index == 5) buf[n] = heatflow[i];
    else buf[n] = shapes.shape_index(atom->type[i]);
  }
}

double **AtomVecPolyhedron::find_quat(Atom *atom)
{
  auto *avec = dynamic_cast<AtomVecPolyhedron *>(atom->avec);
  return avec ? avec->quat : nullptr;
}

double *AtomVecPolyhedron::find_scalar(Atom *atom, const char *name)
{
  auto *avec = dynamic_cast<AtomVecPolyhedron *>(atom->avec);
  if (!avec) return nullptr;
  if (strcmp(name, "temperature") == 0) return avec->temperature;
  if (strcmp(name, "heatflow") == 0) return avec->heatflow;
  return nullptr;
}

/* ---------------------------------------------------------------------------------------------
   AtomVecPolyhedronCPU: atom_style polyhedron, storage by the generic AtomVec (memory->grow)
   --------------------------------------------------------------------------------------------- */

AtomVecPolyhedronCPU::AtomVecPolyhedronCPU(LAMMPS *lmp) : AtomVec(lmp), AtomVecPolyhedron(lmp, this)
{
  setup_polyhedron_fields();
  setup_fields();
}

AtomVecPolyhedronCPU::~AtomVecPolyhedronCPU()
{
  // Free our arrays here and re-point Atom's entries: AtomVec's destructor and later lookups by name
  // must not reach into this object once it is gone.
  memory->destroy(quat);
  memory->destroy(temperature);
  memory->destroy(heatflow);
  orphan_polyhedron_fields();
}

void AtomVecPolyhedronCPU::process_args(int narg, char **arg)
{
  parse_shape_args(narg, arg);
}

void AtomVecPolyhedronCPU::create_atom_post(int ilocal)
{
  init_new_atom(ilocal);
}

void AtomVecPolyhedronCPU::data_atom_post(int ilocal)
{
  init_data_atom(ilocal);
}

int AtomVecPolyhedronCPU::property_atom(char *name)
{
  return polyhedron_property_atom(name);
}

void AtomVecPolyhedronCPU::pack_property_atom(int index, double *buf, int nvalues, int groupbit)
{
  polyhedron_pack_property_atom(index, buf, nvalues, groupbit);
}
