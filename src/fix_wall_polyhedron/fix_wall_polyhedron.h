/* fix ID group wall/polyhedron [xlo X] [xhi X] [ylo Y] [yhi Y] [zlo Z] [zhi Z] kv KV e E mu MU
       [kt RATIO | nu NU] [energy] [limit_damping]
   Flat, fixed, axis-aligned walls for rigid polyhedral particles. Each wall is the solid halfspace
   outside its plane (zlo Z = the solid {z <= Z}), written as the core's {x : m.x <= h}. Geometry is
   pcore::overlap_pieces_halfspace (one contact per convex piece; spheres analytic), the force
   pcore::contact_law with the particle as body A and the wall as body B at rest. Tangential history:
   kLawHistory doubles per atom, wall and piece, carried by the fix through exchange and restart. */
#ifdef FIX_CLASS
// clang-format off
FixStyle(wall/polyhedron,FixWallPolyhedron);
// clang-format on
#else

#ifndef LMP_FIX_WALL_POLYHEDRON_H
#define LMP_FIX_WALL_POLYHEDRON_H

#include "fix.h"

#include "polyhedron_core/contact_law.h"
#include "polyhedron_core/shape.h"

#include <vector>

namespace LAMMPS_NS {

class FixWallPolyhedron : public Fix {
 public:
  FixWallPolyhedron(class LAMMPS *, int, char **);
  ~FixWallPolyhedron() override;
  int setmask() override;
  // restart records written by the other variant (CPU <-> /kk): adopted here, where the style name
  // is final (Modify sets a suffixed style after the constructor) and before Modify looks them up
  void post_constructor() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void reset_dt() override;
  double compute_scalar() override;    // elastic energy stored in the wall contacts (energy form)
  double compute_vector(int) override;    // per wall: fx fy fz on the particles, number touching
  double memory_usage() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  static constexpr int kMaxWalls = 6;
  static constexpr int kOut = 4;    // values per wall in the global vector

 protected:
  enum { XLO = 0, XHI, YLO, YHI, ZLO, ZHI };
  int nwall;
  int wallwhich[kMaxWalls];    // XLO..ZHI, in the order given
  int wall_edge[kMaxWalls];    // 1: EDGE (box boundary, resolved at init/setup)
  double wall_coord[kMaxWalls];
  pcore::LawParams law;
  double e_rest;
  int npmax;    // history slots per wall and atom (max pieces of a shape)
  int nhist;    // doubles of history per atom: nwall * npmax * kLawHistory
  double **history;
  double dt;

  // per type, from the shape table at init
  std::vector<double> type_aref, type_inertia;
  struct SectionCache {
    const pcore::Shape *shape = nullptr;
    double volume = 0.0, radius = 0.0, area = 0.0;    // largest section area of that shape
  };
  std::vector<SectionCache> section_cache;    // [type]

  double local_out[kMaxWalls * kOut + 1], all_out[kMaxWalls * kOut + 1];    // last: energy
  int out_reduced;

  class AtomVecPolyhedron *avec;

  void resolve_walls();
  void check_atoms_and_dt();
  // the force loop; fix wall/polyhedron/kk (fix_wall_polyhedron_kokkos/) runs it on the device
  virtual void wall_forces(int history_update);
};

}    // namespace LAMMPS_NS

#endif
#endif
