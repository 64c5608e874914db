#include "set_guard.h"

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "command.h"
#include "error.h"
#include "input.h"
#include "lammps.h"

#include <cstring>
#include <memory>

using namespace LAMMPS_NS;

namespace {

Input::CommandCreator original_set = nullptr;    // LAMMPS's own creator (same in every instance)

class SetGuard : public Command {
 public:
  SetGuard(LAMMPS *lmp) : Command(lmp) {}
  void command(int narg, char **arg) override
  {
    auto *avec = dynamic_cast<AtomVecPolyhedron *>(atom->avec);
    if (avec)
      for (int i = 2; i < narg; i++)
        if (!strcmp(arg[i], "mass") || !strcmp(arg[i], "density") || !strcmp(arg[i], "density/disc") ||
            !strcmp(arg[i], "diameter"))
          error->all(FLERR, "set: keyword '{}' cannot be used with atom_style polyhedron: mass, radius "
                     "and inertia come from the shape; give the density with polyhedron/shape "
                     "<types> <shape> volume V density RHO", arg[i]);
    std::unique_ptr<Command> cmd(original_set(lmp));
    cmd->command(narg, arg);
    if (avec && avec == dynamic_cast<AtomVecPolyhedron *>(atom->avec)) {
      avec->sync_host();    // atom_style polyhedron/kk: host copy
      for (int i = 0; i < atom->nlocal; i++) avec->set_from_shape(i);
      avec->modified_host();
    }
  }
};

Command *set_guard_creator(LAMMPS *lmp)
{
  return new SetGuard(lmp);
}

}    // namespace

namespace polyhedron {

void install_set_guard(LAMMPS *lmp)
{
  auto *map = lmp->input->command_map;
  auto it = map->find("set");
  if (it == map->end() || it->second == &set_guard_creator) return;
  original_set = it->second;
  it->second = &set_guard_creator;
}

}    // namespace polyhedron
