/* POLYHEDRON plugin: registration helpers that LAMMPS's plugin API lacks.
   LAMMPS 29Sep2021 plugins can register pair, fix, compute, command ... styles but not atom styles.
   Atom::avec_map is public, so atom styles are inserted there directly; since `clear` rebuilds Atom
   (a fresh avec_map) and unloads plugins, `plugin load` must run again after `clear` and re-inserts. */
#ifndef POLYHEDRON_PLUGIN_REGISTRY_H
#define POLYHEDRON_PLUGIN_REGISTRY_H

#include <string>

namespace LAMMPS_NS {
class LAMMPS;
class AtomVec;
class Dump;
}    // namespace LAMMPS_NS

namespace polyhedron {

using AtomVecFactory = LAMMPS_NS::AtomVec *(*) (LAMMPS_NS::LAMMPS *);

// Insert (or refresh) an atom style in this LAMMPS instance's Atom::avec_map.
// Returns false when a style of that name that is not ours already exists (it is then left alone).
bool register_atom_style(LAMMPS_NS::LAMMPS *lmp, const std::string &name, AtomVecFactory factory);

// The same for dump styles (Output::dump_map; not a plugin category in LAMMPS 29Sep2021 either).
using DumpFactory = LAMMPS_NS::Dump *(*) (LAMMPS_NS::LAMMPS *, int, char **);
bool register_dump_style(LAMMPS_NS::LAMMPS *lmp, const std::string &name, DumpFactory factory);

// Keep this shared object mapped for the life of the process (dlopen RTLD_NODELETE on ourselves):
// `clear` dlclose()s plugins while atom-style objects created from our code may still be referenced.
// Returns the path of the loaded library (empty if it cannot be found).
std::string pin_this_library();

// Path of this library as the dynamic loader resolved it.
std::string this_library_path();

}    // namespace polyhedron

#endif
