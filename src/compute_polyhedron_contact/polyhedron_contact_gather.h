/* The particle-particle contacts of the current step, one row per contact over all MPI ranks, lower
   atom tag first: shared by compute polyhedron/contact, polyhedron/contact/atom and polyhedron/profile
   (one copy of the code, SPEC §5 "Statistics").

   Source (keyword `source`):
     pair  pair_style polyhedron/volume's contact list (extract("polyhedron/contacts")), valid only
           when it was filled on this step (cl->step == update->ntimestep);
     self  an occasional half size neighbour list of the owning compute (newton off) and
           pcore::overlap_pieces with the lower tag as body A;
     auto  (default) pair when it is current, else self.
   Compounds: one row per particle pair, A_c = sum |S_kl|, c volume-weighted (SPEC §5). The scalar
   surface area is |dA∩B| summed over piece pairs, A = the lower tag (as pair polyhedron/volume fills
   ContactRecord::surface_area).
   With newton off a contact with a ghost partner is seen by both ranks: it is kept on the rank that
   owns the lower tag. Heat flow (fix heat/polyhedron present): H (T_j - T_i) into the lower tag i. */
#ifndef POLYHEDRON_CONTACT_GATHER_H
#define POLYHEDRON_CONTACT_GATHER_H

#include "lmptype.h"
#include "pointers.h"
#include "polyhedron_contact_list.h"

#include <vector>

namespace LAMMPS_NS {

struct PolyhedronContactRow {
  int i, j;                // local indices: i = lower tag, j = partner; either may be a ghost (the
                           // pair style's newton-on list), never both
  tagint ti, tj;           // atom IDs, ti < tj
  double volume;           // V (summed over piece pairs)
  double area;             // A_c = sum |S_kl|
  double normal[3];        // unit normal from i to j
  double centroid[3];      // overlap centroid, absolute: x_i + (c - x_i), from the image of i the
                           // contact was computed with (may lie outside a periodic box)
  double theta_i, theta_j; // SPEC §5 contact angle (degrees) at either end
  double heatflow;         // H (T_j - T_i) into i, 0 without fix heat/polyhedron
  double surface_area;     // scalar area of dA∩B, A = the lower tag i
};

class PolyhedronContactGather : protected Pointers {
 public:
  enum Source { AUTO = 0, PAIR = 1, SELF = 2 };

  // `who` names the owning command in error messages ("compute polyhedron/contact")
  PolyhedronContactGather(class LAMMPS *, const char *who);

  // Parse `source auto|pair|self`; returns the number of arguments used (0: not this keyword).
  int parse_keyword(int narg, char **arg, int iarg);

  // From the owning compute's init(): checks shapes, finds fix heat/polyhedron, requests the
  // occasional neighbour list.
  void init(class Compute *owner, int instance, int groupbit);
  void init_list(class NeighList *ptr) { list = ptr; }

  // Rows of the current step with both atoms in groupbit, each contact once over all ranks.
  // Temperatures of ghosts must be current when heat flow is wanted (the compute forward-
  // communicates them first; has_heat() says whether it is needed).
  void gather(int groupbit, std::vector<PolyhedronContactRow> &rows);

  bool has_heat() const { return heat != nullptr; }
  int source_used() const { return used; }    // PAIR or SELF of the last gather

 private:
  const char *who;
  int source;
  int used;
  class NeighList *list;
  class AtomVecPolyhedron *avec;
  class FixHeatPolyhedron *heat;

  polyhedron::ContactList *current_pair_list();
  void gather_pair(polyhedron::ContactList *, int groupbit, std::vector<PolyhedronContactRow> &);
  void gather_self(int groupbit, std::vector<PolyhedronContactRow> &);
  void finish_row(PolyhedronContactRow &r, const double *dc_i);
};

}    // namespace LAMMPS_NS

#endif
