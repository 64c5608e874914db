/* compute ID group polyhedron/contact/atom [source auto|pair|self]

   Per-atom array (for dump custom), 4 columns, over the contacts of compute polyhedron/contact (both
   atoms in the group, the same rows: PolyhedronContactGather):
     1 number of contacts  2 sum of contact areas A_c  3 sum of overlap volumes V
     4 heat flow into the atom, sum over its contacts of H (T_j - T_i) (0 without fix heat/polyhedron)
   Atoms outside the group get zeros. */
#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(polyhedron/contact/atom,ComputePolyhedronContactAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_POLYHEDRON_CONTACT_ATOM_H
#define LMP_COMPUTE_POLYHEDRON_CONTACT_ATOM_H

#include "compute.h"
#include "polyhedron_contact_gather.h"

#include <vector>

namespace LAMMPS_NS {

class ComputePolyhedronContactAtom : public Compute {
 public:
  ComputePolyhedronContactAtom(class LAMMPS *, int, char **);
  ~ComputePolyhedronContactAtom() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void compute_peratom() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  static constexpr int kCols = 4;

 protected:
  PolyhedronContactGather gather;
  std::vector<PolyhedronContactRow> rows;
  int nmax;
  double **sums;    // [nmax][kCols], local + ghost, reverse-communicated
};

}    // namespace LAMMPS_NS

#endif
#endif
