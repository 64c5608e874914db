/* compute ID group polyhedron/profile DIM DELTA [origin O] [bounds LO HI] [source auto|pair|self]

   Global array, one row per slice {O + k DELTA <= x_DIM < O + (k+1) DELTA} clipped to [LO, HI)
   (defaults: LO HI = the box along DIM when the compute is defined, O = LO), 6 columns (SPEC §1.5, §5):
     1 slice centre  2 solid volume fraction sum_i vol(P_i ∩ slab) / (A_box * thickness), exact clipping
     3 mean temperature weighted by vol(P_i ∩ slab)  4 mean contact area of the contacts whose centroid
     lies in the slice  5 number of those contacts  6 number of particles with centroid in the slice.
   Periodic DIM: particles and contact centroids are wrapped; parts of a particle across the boundary
   count in the slices at the other side. Contacts come from the same code as compute
   polyhedron/contact (PolyhedronContactGather). */
#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(polyhedron/profile,ComputePolyhedronProfile);
// clang-format on
#else

#ifndef LMP_COMPUTE_POLYHEDRON_PROFILE_H
#define LMP_COMPUTE_POLYHEDRON_PROFILE_H

#include "compute.h"
#include "polyhedron_contact_gather.h"

#include <vector>

namespace LAMMPS_NS {

class ComputePolyhedronProfile : public Compute {
 public:
  ComputePolyhedronProfile(class LAMMPS *, int, char **);
  ~ComputePolyhedronProfile() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void compute_array() override;
  double memory_usage() override;

  static constexpr int kCols = 6;

 protected:
  PolyhedronContactGather gather;
  std::vector<PolyhedronContactRow> rows;
  int dim;
  double delta, origin, lo, hi;
  int nslice;
  long kfirst;                 // slice index (in units of delta from origin) of row 0
  std::vector<double> edge;    // nslice + 1 slice edges, clipped to [lo, hi]
  double **profile;
  class AtomVecPolyhedron *avec;

  int slice_of(double s) const;    // row of coordinate s, -1 outside [lo, hi)
  double wrap(double s) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
