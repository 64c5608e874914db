/* fix ID group heat/polyhedron: contact conduction between polyhedral particles (SPEC §1.4, §5).
   Q_ij = H_ij (T_j - T_i), H_ij = alpha lambda_ij sqrt(A_c) (pcore::contact_conductance), explicit
   update T += dt_th sum_j Q_ij / (m c_p) (pcore::temperature_step). Contacts come from pair
   polyhedron/volume's contact list when that pair style is defined, otherwise from the fix's own
   size-based neighbour list and pcore::overlap_pieces (lower atom tag as body A). Boundaries:
   conducting plates (half-spaces at fixed T) and groups of particles held at fixed T. Options:
   subcycling (every N), a frozen packing with its own thermal step, and a direct steady-state solve
   (Jacobi-preconditioned CG over the conductance network, across MPI ranks). */
#ifdef FIX_CLASS
// clang-format off
FixStyle(heat/polyhedron,FixHeatPolyhedron);
// clang-format on
#else

#ifndef LMP_FIX_HEAT_POLYHEDRON_H
#define LMP_FIX_HEAT_POLYHEDRON_H

#include "fix.h"

#include "polyhedron_core/vec.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixHeatPolyhedron : public Fix {
 public:
  FixHeatPolyhedron(class LAMMPS *, int, char **);
  ~FixHeatPolyhedron() override;
  int setmask() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void setup(int) override;
  void end_of_step() override;

  double compute_scalar() override;    // total thermal energy sum m c_p T of the group
  double compute_vector(int) override;

  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

  void write_restart(FILE *) override;
  void restart(char *) override;

  // Conductance of a contact of area `area` between atoms of types itype and jtype:
  // alpha * harmonic_mean(lambda_i, lambda_j) * sqrt(area). For other styles (compute polyhedron/contact).
  double conductance(int itype, int jtype, double area) const;
  // Heat capacity m c_p of local atom i.
  double heat_capacity(int i) const;

 protected:
  struct Plate {
    std::string name;    // xlo ... zhi
    pcore::Vec3 m;       // the plate is the solid half-space {x : m.x <= h}
    double h, temp;
  };
  struct FixedGroup {
    std::string name;
    int igroup, bit;
    double temp;
  };
  struct Link {    // a conducting particle pair: i owned, j owned or ghost
    int i, j;
    double h;
  };
  struct PlateLink {    // an owned particle touching plate p
    int i, p;
    double h;
  };
  enum { BOUND_PLATE = 0, BOUND_FIXED = 1 };
  enum { SRC_AUTO = 0, SRC_PAIR = 1, SRC_OWN = 2 };
  enum { CHECK_NO = 0, CHECK_WARN = 1, CHECK_ERROR = 2 };

  class AtomVecPolyhedron *avec;
  class NeighList *list;
  double alpha, alpha_wall;
  struct PairAlpha {
    int ilo, ihi, jlo, jhi;
    double value;
  };
  std::vector<PairAlpha> pair_alpha_input;    // alpha/pair keywords, in order
  std::vector<double> alpha_pair;             // [i*(ntypes+1)+j] particle-particle alpha
  std::vector<double> alpha_wall_type;        // [type] particle-plate alpha
  double cp_all, lambda_all;
  std::vector<double> cp_type, lambda_type;    // per type (index 1..ntypes), empty = uniform
  std::vector<Plate> plates;
  std::vector<FixedGroup> fixed;
  std::vector<int> bound_kind, bound_index;    // boundary b: a plate or a fixed group, in input order
  int nbound;
  int frozen;
  double dt_frozen;
  int steady;
  int check_mode;
  int source_request, use_pair;
  double cut_own;    // custom neighbour cutoff of the own list: 2 R_max + skin

  std::vector<Link> links;
  std::vector<PlateLink> plinks;
  int links_newton;            // 1: every link once over all ranks (ghost ends reverse-communicated)
  bigint links_nbuild;         // neighbor->lastcall when the links were built (frozen mode)
  bool links_valid;

  std::vector<double> qflow;    // heat flow into the bed through each boundary (last evaluation)
  std::vector<double> qcum;     // time integral of qflow since the fix was defined (restart state)
  std::vector<double> qlocal;   // this rank's share of qflow (scratch of heat_step)
  std::vector<int> fixed_bound, plate_bound;    // boundary index of each fixed group / plate
  double stab_number;           // dt_th * max D
  double nrattlers;             // free particles not connected to a boundary (last steady solve)
  double ncontacts;             // conducting particle pairs (global)
  int warned;

  // communication of a few per-atom double arrays (local + ghost)
  std::vector<double *> comm_arrays;
  int comm_max;    // reverse: 0 sum, 1 max
  void forward(std::vector<double *> arrays);
  void reverse(std::vector<double *> arrays, int use_max = 0);

  // scratch per-atom arrays, sized to atom->nmax
  std::vector<double> sum_h, work[6];
  void grow_scratch();

  double dt_thermal() const;
  double lambda_of(int type) const;
  double cp_of(int type) const;
  int fixed_of(int mask) const;    // index of the fixed group of an atom, -1 when free
  bool is_free(int mask) const { return (mask & groupbit) && fixed_of(mask) < 0; }

  // virtual: heat/polyhedron/kk keeps the links and marches on the Kokkos device, and wraps the host
  // paths (fixed temperatures, steady solve, energy) in host syncs
  virtual void apply_fixed_temperatures();
  virtual void build_links();
  void build_links_from_pair();
  void build_links_own();
  void build_plate_links();
  virtual void check_stability();
  void report_stability(double dmax, tagint tmax);
  virtual void heat_step(bool update_t);
  void reduce_boundary_flows(bool update_t);
  virtual void steady_solve();
  virtual double total_energy();
};

}    // namespace LAMMPS_NS

#endif
#endif
