/* The contacts pair_style polyhedron/volume found in its last compute(), one record per particle
   pair (compound piece pairs summed as SPEC §5 says: A_c = sum |S_kl|, c volume-weighted). fix
   heat/polyhedron and compute polyhedron/contact read it instead of computing the geometry again:
     auto *cl = (polyhedron::ContactList *) force->pair->extract("polyhedron/contacts", dim);
   Valid only when cl->step == update->ntimestep. Plain data: no LAMMPS types. */
#ifndef POLYHEDRON_CONTACT_LIST_H
#define POLYHEDRON_CONTACT_LIST_H

#include "polyhedron_core/config.h"

namespace polyhedron {

// A contact of owned atom i with atom j (owned when j < nlocal) counts once over all ranks when the
// list holds each contact once (newton) or j is owned, or else on the rank of the lower tag.
PCORE_FN bool counted_once(int newton, int j, int nlocal, long long tag_i, long long tag_j)
{
  return newton || j < nlocal || tag_i < tag_j;
}

// This rank's share of a global per-pair tally (LAMMPS's ev_tally rule): 1 when the pair is evaluated
// once over all ranks (newton or j owned), 1/2 when both ranks evaluate it (newton off, j a ghost).
PCORE_FN double pair_share(int newton, int j, int nlocal)
{
  return (newton || j < nlocal) ? 1.0 : 0.5;
}

struct ContactRecord {
  int i, j;              // local atom indices: i owned, j owned or ghost (the neighbour-list order)
  double volume;         // overlap volume V (summed over piece pairs)
  double area;           // contact area A_c = |S| (sum of |S_kl| over piece pairs)
  double surface_area;   // scalar area of dA inside B, A = the lower-tag body (summed over piece pairs)
  double normal[3];      // unit normal from i to j
  double dc[3];          // overlap centroid relative to x_i (world axes)
  double force[3];       // total contact force on j exerted by i
};

struct ContactList {
  long long step = -1;   // update->ntimestep of the compute() that filled it
  int n = 0;
  // 1: every contact once over all ranks (j may be a ghost: anything added to j must be reverse-
  //    communicated); 0 (newton_pair off): a contact with a ghost j is listed by both ranks, each
  //    updating only its own atom
  int newton = 1;
  ContactRecord *rec = nullptr;
};

}    // namespace polyhedron

#endif
