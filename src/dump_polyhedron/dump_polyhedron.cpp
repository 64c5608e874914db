#include "dump_polyhedron.h"

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "domain.h"
#include "error.h"
#include "update.h"
#include "utils.h"

using namespace LAMMPS_NS;

namespace {
constexpr int kColumns = 11;    // id type x y z quatw quati quatj quatk shape temperature
}

DumpPolyhedron::DumpPolyhedron(LAMMPS *lmp, int narg, char **arg) : Dump(lmp, narg, arg), avec(nullptr)
{
  if (narg != 5)
    error->all(FLERR, "dump polyhedron: takes no arguments after the file name (got {}); usage: dump ID "
               "group polyhedron N file", narg - 5);
  if (binary || multiproc > 1)
    error->all(FLERR, "dump polyhedron: writes text files only (no .bin, no %% files in this version)");
  size_one = kColumns;
  sort_flag = 1;    // sorted by atom ID, so frames diff cleanly
  sortcol = 0;
}

void DumpPolyhedron::init_style()
{
  avec = dynamic_cast<AtomVecPolyhedron *>(atom->avec);
  if (!avec)
    error->all(FLERR, "dump polyhedron: atom style is '{}', not polyhedron", atom->atom_style);
  delete[] format;
  format = utils::strdup(format_line_user ? std::string(format_line_user) + "\n"
                                          : std::string(TAGINT_FORMAT " %d %.10g %.10g %.10g %.10g "
                                                        "%.10g %.10g %.10g %d %.10g\n"));
  domain->boundary_string(boundstr);
  if (multifile == 0) openfile();
}

void DumpPolyhedron::write_header(bigint ndump)
{
  if (me != 0 && !multiproc) return;
  if (unit_flag && !unit_count) {
    ++unit_count;
    fmt::print(fp, "ITEM: UNITS\n{}\n", update->unit_style);
  }
  if (time_flag) fmt::print(fp, "ITEM: TIME\n{:.16g}\n", compute_time());
  fmt::print(fp, "ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\n", update->ntimestep, ndump);
  if (domain->triclinic)
    error->all(FLERR, "dump polyhedron: triclinic boxes are not supported");
  fmt::print(fp, "ITEM: BOX BOUNDS {}\n{:>1.16e} {:>1.16e}\n{:>1.16e} {:>1.16e}\n{:>1.16e} {:>1.16e}\n",
             boundstr, boxxlo, boxxhi, boxylo, boxyhi, boxzlo, boxzhi);
  fmt::print(fp, "ITEM: ATOMS id type x y z quatw quati quatj quatk shape temperature\n");
}

void DumpPolyhedron::pack(tagint *ids)
{
  const tagint *tag = atom->tag;
  const int *type = atom->type;
  const int *mask = atom->mask;
  double **x = atom->x;
  double **quat = avec->quat;
  const double *temperature = avec->temperature;
  int m = 0, n = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    buf[m++] = tag[i];
    buf[m++] = type[i];
    for (int k = 0; k < 3; k++) buf[m++] = x[i][k];
    for (int k = 0; k < 4; k++) buf[m++] = quat[i][k];
    buf[m++] = avec->shapes.shape_index(type[i]);
    buf[m++] = temperature[i];
    if (ids) ids[n++] = tag[i];
  }
}

void DumpPolyhedron::write_data(int n, double *mybuf)
{
  for (int i = 0, m = 0; i < n; i++, m += size_one)
    fprintf(fp, format, static_cast<tagint>(mybuf[m]), static_cast<int>(mybuf[m + 1]), mybuf[m + 2],
            mybuf[m + 3], mybuf[m + 4], mybuf[m + 5], mybuf[m + 6], mybuf[m + 7], mybuf[m + 8],
            static_cast<int>(mybuf[m + 9]), mybuf[m + 10]);
}
