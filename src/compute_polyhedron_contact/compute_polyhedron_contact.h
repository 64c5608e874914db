/* compute ID group polyhedron/contact [source auto|pair|self] [rattler K]

   Local array, one row per particle-particle contact with both atoms in the group (each contact once
   over all MPI ranks, lower atom tag first), 14 columns:
     1 i  2 j (atom IDs, i < j)  3 volume  4 area (A_c = |S|, compounds sum |S_kl|)
     5-7 nx ny nz (unit normal from i to j)  8-10 cx cy cz (overlap centroid, unwrapped from x_i)
     11 theta_i  12 theta_j (SPEC §5 contact angle at either end, degrees)
     13 heatflow (H (T_j - T_i) into i; 0 without fix heat/polyhedron)  14 surface_area (scalar)
   Global vector (SPEC §5 "Statistics"), 12 values:
     1 N_c  2 Z = 2 N_c / N  3 Z without rattlers  4 mean A_c  5 isotropy = lambda_min / lambda_max of
     F = sum A_c n n / sum A_c  6-11 F_xx F_yy F_zz F_xy F_xz F_yz  12 source of the contacts used
     (1 = the pair style's list, 2 = the compute's own neighbour list)
   Rattlers: removed iteratively while they have fewer than K (default 2) contacts with non-rattlers. */
#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(polyhedron/contact,ComputePolyhedronContact);
// clang-format on
#else

#ifndef LMP_COMPUTE_POLYHEDRON_CONTACT_H
#define LMP_COMPUTE_POLYHEDRON_CONTACT_H

#include "compute.h"
#include "polyhedron_contact_gather.h"

#include <vector>

namespace LAMMPS_NS {

class ComputePolyhedronContact : public Compute {
 public:
  ComputePolyhedronContact(class LAMMPS *, int, char **);
  ~ComputePolyhedronContact() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void compute_local() override;
  void compute_vector() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  static constexpr int kCols = 14;
  static constexpr int kStats = 12;

 protected:
  PolyhedronContactGather gather;
  std::vector<PolyhedronContactRow> rows;
  int rattler_min;
  int nmax_local;
  double **alocal;
  std::vector<double> cbuf;    // per-atom (local + ghost) buffer of the forward/reverse comm
  int comm_mode;               // 0: temperature (forward), 1: cbuf (forward and reverse)

  void refresh();
  double rattler_free_coordination();
};

}    // namespace LAMMPS_NS

#endif
#endif
