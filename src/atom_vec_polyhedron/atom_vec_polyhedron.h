/* atom_style polyhedron: rigid polyhedral particles.
   Per atom: x, v, f, rmass, radius (bounding radius, for neighbour lists), quat (body -> world),
   angmom, torque, temperature, heatflow. The shape comes from the atom type (polyhedron/shape), so a
   particle costs a quaternion and a type, not a vertex list. quat, temperature and heatflow are not
   Atom members in LAMMPS 29Sep2021: they are registered here with Atom::add_peratom() so the generic
   AtomVec field machinery communicates, restarts and reads/writes them like any other field.

   Two AtomVec classes implement the style: AtomVecPolyhedronCPU (here, `atom_style polyhedron`) and
   AtomVecPolyhedronKokkos (src/atom_vec_polyhedron_kokkos/, `atom_style polyhedron/kk`). Both derive
   from AtomVecPolyhedron, which is NOT an AtomVec: it is the one implementation of everything that is
   not field storage (shape table, its restart serialisation, field lists, data-file format,
   property/atom). Styles find either with dynamic_cast<AtomVecPolyhedron *>(atom->avec) (a cross-cast
   from the AtomVec) or with find_quat/find_scalar. */
#ifdef ATOM_CLASS
// clang-format off
AtomStyle(polyhedron,AtomVecPolyhedronCPU);
// clang-format on
#else

#ifndef LMP_ATOM_VEC_POLYHEDRON_H
#define LMP_ATOM_VEC_POLYHEDRON_H

#include "atom_vec.h"
#include "shape_table.h"

namespace LAMMPS_NS {

class AtomVecPolyhedron {
 public:
  virtual ~AtomVecPolyhedron() = default;

  // The arrays this style adds to Atom (host copies; see sync_host for the Kokkos style).
  double **quat;           // [nmax][4] w, i, j, k
  double *temperature;     // K (or the deck's units)
  double *heatflow;        // accumulated heat flow this step, reverse-communicated

  // Find an atom style's added per-atom array by name (nullptr when the style is not polyhedron).
  static double **find_quat(class Atom *);
  static double *find_scalar(class Atom *, const char *name);

  // Shapes bound to atom types (polyhedron/shape), one copy per rank.
  polyhedron::ShapeTable shapes;
  // After the table changed: rewrite argcopy from it and give the local atoms of bound types their
  // shape's radius and mass (on the host; the Kokkos style syncs around it and refreshes its device
  // copy of the table).
  void shapes_changed();
  // radius and rmass of local atom i from its type's shape (no-op for an unbound type); host data
  void set_from_shape(int i);

  // For commands that read or write per-atom data outside a run (polyhedron/shape, polyhedron/set,
  // set): bring every field to the host, and after writing, mark the host copy as the newest.
  // No-ops for the CPU style.
  virtual void sync_host() {}
  virtual void modified_host() {}

 protected:
  AtomVecPolyhedron(class LAMMPS *lmp, AtomVec *self);

  // ---- shared implementation, called by both AtomVec classes
  // register quat/temperature/heatflow with Atom and set self's fields_* lists
  void setup_polyhedron_fields();
  // point Atom's entries for our fields at static storage (the arrays are gone after this)
  void orphan_polyhedron_fields();
  void parse_shape_args(int narg, char **arg);    // atom_style arguments = serialised shape table
  void init_new_atom(int i);                      // create_atom_post
  void init_data_atom(int i);                     // data_atom_post
  int polyhedron_property_atom(const char *name) const;
  void polyhedron_pack_property_atom(int index, double *buf, int nvalues, int groupbit) const;
  // hook after shapes_changed() or parse_shape_args() changed the table
  virtual void shapes_updated() {}

  class LAMMPS *plmp;
  AtomVec *self;

 private:
  void register_field(const char *name, void *address, int datatype, int cols, int threadflag);
};

class AtomVecPolyhedronCPU : public AtomVec, public AtomVecPolyhedron {
 public:
  AtomVecPolyhedronCPU(class LAMMPS *);
  ~AtomVecPolyhedronCPU() override;

  void process_args(int, char **) override;
  void grow_pointers() override {}
  void create_atom_post(int) override;
  void data_atom_post(int) override;
  int property_atom(char *) override;
  void pack_property_atom(int, double *, int, int) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
