/* Entry point of polyhedronplugin.so: `plugin load polyhedronplugin.so` in a deck.
   Registers every style of the extension with this LAMMPS instance. The style sources know nothing
   of how they are registered, so the same files also build into LAMMPS as a package. */
#include "lammpsplugin.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "compute.h"
#include "dump.h"
#include "fix.h"
#include "pair.h"
#include "lammps.h"
#include "utils.h"
#include "version.h"

#include "plugin_registry.h"
#include "set_guard.h"
#include "polyhedron_version.h"

// The class declarations of every style (generated list of headers, see src/CMakeLists.txt).
#include "polyhedron_styles.h"

using namespace LAMMPS_NS;

namespace {

template <class T> AtomVec *atom_vec_creator(LAMMPS *lmp)
{
  return new T(lmp);
}

template <class T> Command *command_creator(LAMMPS *lmp)
{
  return new T(lmp);
}

template <class T> Fix *fix_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new T(lmp, argc, argv);
}

template <class T> Compute *compute_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new T(lmp, argc, argv);
}

template <class T> Dump *dump_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new T(lmp, argc, argv);
}

template <class T> Pair *pair_creator(LAMMPS *lmp)
{
  return new T(lmp);
}

}    // namespace

extern "C" void lammpsplugin_init(void *lmp_ptr, void *handle, void *regfunc_ptr)
{
  auto *lmp = static_cast<LAMMPS *>(lmp_ptr);
  auto regfunc = reinterpret_cast<lammpsplugin_regfunc>(regfunc_ptr);

  // Atom styles are not a plugin category in LAMMPS 29Sep2021; our AtomVec objects outlive
  // `plugin unload`/`clear`'s dlclose, so the library must stay mapped.
  if (polyhedron::pin_this_library().empty())
    lmp->error->all(FLERR, "plugin load polyhedronplugin.so: could not pin the library in memory "
                    "(dlopen RTLD_NODELETE failed); atom_style polyhedron would be unsafe");

  // Atom styles: inserted into Atom::avec_map (not a plugin category in this LAMMPS).
#define AtomStyle(key, Class)                                                                      \
  if (!polyhedron::register_atom_style(lmp, #key, &atom_vec_creator<Class>))                       \
    lmp->error->all(FLERR, "plugin load polyhedronplugin.so: an atom style named '" #key           \
                    "' that is not from this plugin already exists");
#define ATOM_CLASS
#include "polyhedron_styles.h"
#undef ATOM_CLASS
#undef AtomStyle
#define DumpStyle(key, Class)                                                                      \
  if (!polyhedron::register_dump_style(lmp, #key, &dump_creator<Class>))                           \
    lmp->error->all(FLERR, "plugin load polyhedronplugin.so: a dump style named '" #key            \
                    "' that is not from this plugin already exists");
#define DUMP_CLASS
#include "polyhedron_styles.h"
#undef DUMP_CLASS
#undef DumpStyle

  // set mass/density/diameter would contradict the shape table (SPEC 5, stack facts)
  polyhedron::install_set_guard(lmp);

  lammpsplugin_t plugin{};
  plugin.version = LAMMPS_VERSION;
  plugin.author = "POLYHEDRON developers";
  plugin.handle = handle;

  auto add = [&](const char *style, const char *name, const char *info, void *creator, bool v2) {
    plugin.style = style;
    plugin.name = name;
    plugin.info = info;
    if (v2) plugin.creator.v2 = (lammpsplugin_factory2 *) creator;
    else plugin.creator.v1 = (lammpsplugin_factory1 *) creator;
    (*regfunc)(&plugin, lmp);
  };
  // Every other style, from its header's LAMMPS style macro.
#define CommandStyle(key, Class) add("command", #key, #key " (POLYHEDRON)", (void *) &command_creator<Class>, false);
#define COMMAND_CLASS
#include "polyhedron_styles.h"
#undef COMMAND_CLASS
#undef CommandStyle
#define FixStyle(key, Class) add("fix", #key, "fix " #key " (POLYHEDRON)", (void *) &fix_creator<Class>, true);
#define FIX_CLASS
#include "polyhedron_styles.h"
#undef FIX_CLASS
#undef FixStyle
#define ComputeStyle(key, Class) add("compute", #key, "compute " #key " (POLYHEDRON)", (void *) &compute_creator<Class>, true);
#define COMPUTE_CLASS
#include "polyhedron_styles.h"
#undef COMPUTE_CLASS
#undef ComputeStyle
#define PairStyle(key, Class) add("pair", #key, "pair_style " #key " (POLYHEDRON)", (void *) &pair_creator<Class>, false);
#define PAIR_CLASS
#include "polyhedron_styles.h"
#undef PAIR_CLASS
#undef PairStyle
}
