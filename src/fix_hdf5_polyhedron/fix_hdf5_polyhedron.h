/* fix ID group hdf5/polyhedron N file.h5 [contacts yes|no] [source auto|pair|self] [append auto|yes|no]
                                          [variables yes|no] [attributes KEY VALUE ...]

   Every N steps (and at the setup of a run on a multiple of N) writes the state of the group's
   particles and, with contacts yes, the contact network of compute polyhedron/contact (an internal
   instance ID_contact of that compute: one contact collector in the plugin) to ONE HDF5 file,
   /frames/<step, 9 digits>/..., each frame a group of fixed-size datasets. Under MPI every rank writes
   its own rows (offsets by MPI_Exscan, collective H5Dwrite through the MPI-IO driver): nothing is
   gathered to rank 0. Rows are in rank order, not sorted by ID.
   Crash safety: a frame's attribute `complete` is written last, then H5Fflush, then the XDMF sidecar
   (file.xmf, listing only complete frames) is rewritten through a temporary file and rename(2).
   Restart: append auto (default) re-opens the file when this fix was restored from a restart file,
   drops frames at or after the current step (and incomplete ones) and appends; otherwise the file is
   created anew. Layout and keywords: docs/styles/fix_hdf5_polyhedron.rst. */
#ifdef FIX_CLASS
// clang-format off
FixStyle(hdf5/polyhedron,FixHDF5Polyhedron);
// clang-format on
#else

#ifndef LMP_FIX_HDF5_POLYHEDRON_H
#define LMP_FIX_HDF5_POLYHEDRON_H

#include "fix.h"

#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class FixHDF5Polyhedron : public Fix {
 public:
  FixHDF5Polyhedron(class LAMMPS *, int, char **);
  ~FixHDF5Polyhedron() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 private:
  struct FrameInfo {
    bigint step;
    double time;
    bigint natoms, ncontacts;
  };

  std::string filename, xmfname;
  bool contacts;
  std::string source;
  int append_mode;    // 0 auto, 1 yes, 2 no
  bool store_variables;
  std::vector<std::pair<std::string, std::string>> user_attrs;
  std::string id_contact;
  class Compute *ccontact;
  bool restored;      // restart() was called: this fix continues a run from a restart file
  long long file;     // hid_t (HDF5's int64_t), -1 when closed
  std::vector<FrameInfo> frames;

  struct VarDef {
    std::string name, style, value;
    bool numeric;
    double number;
  };
  std::vector<VarDef> variable_definitions();
  void open_file();
  void create_file();
  void reopen_file();
  void write_header();
  void write_frame();
  void write_xdmf();
  double current_time() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
