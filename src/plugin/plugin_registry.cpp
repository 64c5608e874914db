#include "plugin_registry.h"

#include "atom.h"
#include "lammps.h"
#include "output.h"

#include <dlfcn.h>

namespace polyhedron {

namespace {
// Insert name -> factory unless a style of that name exists that is not from a polyhedron plugin
// (a built-in style, or ours loaded from another path is fine to refresh).
template <class Map, class Factory> bool insert_style(Map *map, const std::string &name, Factory factory)
{
  auto it = map->find(name);
  if (it != map->end() && it->second != factory) {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void *>(it->second), &info) && info.dli_fname &&
        std::string(info.dli_fname).find("polyhedronplugin") == std::string::npos)
      return false;
  }
  (*map)[name] = factory;
  return true;
}
}    // namespace

bool register_atom_style(LAMMPS_NS::LAMMPS *lmp, const std::string &name, AtomVecFactory factory)
{
  return insert_style(lmp->atom->avec_map, name, factory);
}

bool register_dump_style(LAMMPS_NS::LAMMPS *lmp, const std::string &name, DumpFactory factory)
{
  return insert_style(lmp->output->dump_map, name, factory);
}

std::string this_library_path()
{
  Dl_info info{};
  if (!dladdr(reinterpret_cast<void *>(&this_library_path), &info) || !info.dli_fname) return {};
  return info.dli_fname;
}

std::string pin_this_library()
{
  const std::string path = this_library_path();
  if (path.empty()) return path;
  // RTLD_NOLOAD: only take another reference to the already-loaded object, marked NODELETE.
  void *handle = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL | RTLD_NOLOAD | RTLD_NODELETE);
  if (!handle) return {};
  return path;
}

}    // namespace polyhedron
