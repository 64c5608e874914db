/* pair_style polyhedron/volume [energy] [limit_damping] [warm yes|no]
   pair_coeff I J kv KV e E mu MU [kt RATIO | nu NU]

   Overlap-volume contact model of rigid polyhedral particles (SPEC §1.3, §5). Geometry:
   pcore::overlap_pieces (one contact per piece pair of compounds); force: pcore::contact_law.
   The style only moves data: neighbour list in (size + history, as the granular styles), per-pair
   kinematics out of atom->v, angmom and quat, forces and torques back, and the contacts of the
   step into a polyhedron::ContactList (extract("polyhedron/contacts")) for heat and statistics.

   History (fix NEIGH_HISTORY_PV<n>, pcore::kLawHistory doubles per piece pair, P*P slots per
   neighbour): stored in NEIGHBOUR-LIST orientation (F_t = force on list-j, n_old from list-i to
   list-j, slot (piece of list-i)*P + (piece of list-j)), so the neighbour fix's hand-over to the
   partner atom (negate + transpose: transfer_history) keeps it valid. The law always sees body
   A = the lower atom tag (SPEC §5 determinism), so the style negates and transposes on the fly
   when list-j has the lower tag. When every shape is convex the record ends with a pcore::WarmCache
   (A, B orientation): with warm (default yes) the classification of a touching pair, reused while the
   motion since then cannot have changed it (overlap_warm.h; the same bits, cheaper). */
#ifdef PAIR_CLASS
// clang-format off
PairStyle(polyhedron/volume,PairPolyhedronVolume);
// clang-format on
#else

#ifndef LMP_PAIR_POLYHEDRON_VOLUME_H
#define LMP_PAIR_POLYHEDRON_VOLUME_H

#include "pair.h"
#include "polyhedron_contact_list.h"

#include "polyhedron_core/contact_law.h"
#include "polyhedron_core/shape.h"

#include <vector>

namespace LAMMPS_NS {

class PairPolyhedronVolume : public Pair {
 public:
  PairPolyhedronVolume(class LAMMPS *);
  ~PairPolyhedronVolume() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  void setup() override;    // time-step check (needs the mixed coefficients)
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void reset_dt() override;
  double single(int, int, int, int, double, double, double, double &) override;
  void transfer_history(double *, double *) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;
  double atom2cut(int) override;
  double radii2cut(double, double) override;

  // Largest time step check numbers of the last init (for output and tests)
  double omega_max, kmax, mmin, amax;

 protected:
  int energy_form, limit_damping;
  int warm;                            // use the warm caches (setting; the /kk style carries them only)
  int warm_slots;                      // the history has a warm cache (every shape convex)
  int any_polyhedral;                  // some atom type has a polyhedral shape (not only spheres)
  double **kv, **rest, **mu, **ktr;    // per type pair; rest = restitution e
  double dt;
  double dissipated;                   // this rank's share of the energy the contacts took out (J)
  void tally_dissipation(double power_loss, bool advance);
  int npiece_max;                      // P: slots per neighbour = P*P
  int dnum;                            // history doubles per neighbour
  class FixDummy *fix_dummy;
  class FixNeighHistory *fix_history;
  class AtomVecPolyhedron *avec;
  std::vector<double> inertia;         // [3*type + k] principal moments of an atom of that type
  std::vector<double> type_volume;     // [type] shape volume
  std::vector<double> type_aref;       // [t * (ntypes + 1) + u] A_ref = (V_t V_u)^(1/3) of the law
  double aref_of(int t, int u) const;
  std::vector<polyhedron::ContactRecord> records;
  polyhedron::ContactList contacts;

  std::vector<std::vector<pcore::LawParams>> law_params;    // [itype][jtype], from init_one

  // Hooks of the /kk variant (pair_polyhedron_volume_kokkos/): the style of the history fix, and
  // where single() finds a pair's history record and in which orientation.
  virtual const char *history_fix_style() const { return "NEIGH_HISTORY"; }
  virtual const double *single_history(int i, int j, int a, bool &a_is_listj);

  void allocate();
  // omega (optional): world angular velocities of all atoms, 3 per atom (compute() fills them once per
  // evaluation: an atom is in ~8 touching pairs of a dense bed); else computed here
  pcore::LawBodies make_bodies(int a, int b, const pcore::Pose &pa, const pcore::Pose &pb,
                               const double *omega = nullptr) const;
  std::vector<double> omega_world;
  std::vector<pcore::Mat3> rot_world;    // per atom: quat_to_matrix(quat), once per step (each atom is in many pairs)
  void check_timestep();
  int npieces_of(int type) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
