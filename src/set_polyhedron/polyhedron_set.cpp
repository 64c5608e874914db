#include "polyhedron_set.h"

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "utils.h"

#include "polyhedron_core/random.h"
#include "polyhedron_core/vec.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;

static const char *kUsage = "usage: polyhedron/set <group> quat w x y z | quat/random SEED | temperature T";

static double number(Error *error, const char *key, const char *s)
{
  char *end = nullptr;
  const double v = strtod(s, &end);
  if (end == s || *end != '\0' || !std::isfinite(v))
    error->all(FLERR, "polyhedron/set: {} value '{}' is not a finite number", key, s);
  return v;
}

void PolyhedronSet::command(int narg, char **arg)
{
  auto *avec = dynamic_cast<AtomVecPolyhedron *>(atom->avec);
  if (!avec)
    error->all(FLERR, "polyhedron/set: atom style is '{}', not polyhedron; use 'atom_style polyhedron' "
               "(after plugin load polyhedronplugin.so)", atom->atom_style);
  if (!domain->box_exist)
    error->all(FLERR, "polyhedron/set: no simulation box yet; issue it after create_box/read_data");
  if (narg < 2) error->all(FLERR, "polyhedron/set: missing arguments; {}", kUsage);
  const int igroup = group->find(arg[0]);
  if (igroup < 0)
    error->all(FLERR, "polyhedron/set: group '{}' does not exist; define it with the group command",
               arg[0]);
  const int groupbit = group->bitmask[igroup];
  if (atom->tag_enable == 0 && narg > 1)
    for (int i = 1; i < narg; i++)
      if (strcmp(arg[i], "quat/random") == 0)
        error->all(FLERR, "polyhedron/set: quat/random needs atom IDs (atom_modify id yes)");

  avec->sync_host();    // atom_style polyhedron/kk: the host copy is written below
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  double **quat = avec->quat;
  double *temperature = avec->temperature;

  int iarg = 1;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "quat") {
      if (iarg + 5 > narg) error->all(FLERR, "polyhedron/set: 'quat' needs 4 values w x y z");
      double q[4];
      for (int k = 0; k < 4; k++) q[k] = number(error, "quat", arg[iarg + 1 + k]);
      if (!pcore::normalise_in_place(q))
        error->all(FLERR, "polyhedron/set: quat 0 0 0 0 is not a rotation; give w x y z with a "
                   "non-zero norm (1 0 0 0 is the body frame)");
      for (int i = 0; i < nlocal; i++)
        if (mask[i] & groupbit)
          for (int k = 0; k < 4; k++) quat[i][k] = q[k];
      iarg += 5;
    } else if (key == "quat/random") {
      if (iarg + 2 > narg) error->all(FLERR, "polyhedron/set: 'quat/random' needs a SEED");
      char *end = nullptr;
      const long long seed = strtoll(arg[iarg + 1], &end, 10);
      if (end == arg[iarg + 1] || *end != '\0' || seed <= 0)
        error->all(FLERR, "polyhedron/set: quat/random SEED must be a positive integer, got '{}'",
                   arg[iarg + 1]);
      for (int i = 0; i < nlocal; i++)
        if (mask[i] & groupbit) {
          const pcore::Quat q =
              pcore::random_quat_for_tag((std::uint64_t) seed, (std::uint64_t) tag[i]);
          quat[i][0] = q.w;
          quat[i][1] = q.x;
          quat[i][2] = q.y;
          quat[i][3] = q.z;
        }
      iarg += 2;
    } else if (key == "temperature") {
      if (iarg + 2 > narg) error->all(FLERR, "polyhedron/set: 'temperature' needs a value T");
      const double t = number(error, "temperature", arg[iarg + 1]);
      for (int i = 0; i < nlocal; i++)
        if (mask[i] & groupbit) temperature[i] = t;
      iarg += 2;
    } else {
      error->all(FLERR, "polyhedron/set: unknown keyword '{}'; {}", key, kUsage);
    }
  }

  bigint n = 0, nme = 0;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) nme++;
  MPI_Allreduce(&nme, &n, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (comm->me == 0) utils::logmesg(lmp, "polyhedron/set: {} atom(s) of group {} set\n", n, arg[0]);
  avec->modified_host();
}
