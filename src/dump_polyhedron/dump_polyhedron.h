/* dump polyhedron: text snapshots for OVITO/ParaView with the standard orientation column names.
   ITEM: ATOMS id type x y z quatw quati quatj quatk shape temperature
   (OVITO maps quatw..quatk to the particle orientation; `shape` is the 1-based shape index of the
   type). Dump styles are not a plugin category in LAMMPS 29Sep2021: the plugin inserts this one into
   Output::dump_map at load time, as it does for the atom style. */
#ifdef DUMP_CLASS
// clang-format off
DumpStyle(polyhedron,DumpPolyhedron);
// clang-format on
#else

#ifndef LMP_DUMP_POLYHEDRON_H
#define LMP_DUMP_POLYHEDRON_H

#include "dump.h"

namespace LAMMPS_NS {

class DumpPolyhedron : public Dump {
 public:
  DumpPolyhedron(class LAMMPS *, int, char **);

 protected:
  void init_style() override;
  void write_header(bigint) override;
  void pack(tagint *) override;
  void write_data(int, double *) override;

 private:
  class AtomVecPolyhedron *avec;
};

}    // namespace LAMMPS_NS

#endif
#endif
