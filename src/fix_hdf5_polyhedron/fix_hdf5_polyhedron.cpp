#include "fix_hdf5_polyhedron.h"

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "info.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include "polyhedron_core/shape_serial_host.h"

#include <hdf5.h>

#include <cstdio>
#include <cstring>
#include <ctime>
#include <map>

#ifndef POLYHEDRON_VERSION
#define POLYHEDRON_VERSION "unknown"
#endif
#ifndef POLYHEDRON_GIT
#define POLYHEDRON_GIT "unknown"
#endif

using namespace LAMMPS_NS;
using namespace FixConst;

static const char *kWho = "fix hdf5/polyhedron";
static const char *kFormat = "polyhedron-hdf5";
static const int kFormatVersion = 1;

// Columns of compute polyhedron/contact's local array (docs/styles/compute_polyhedron_contact.rst)
enum { C_I = 0, C_J, C_VOL, C_AREA, C_NX, C_CX = 7, C_THI = 10, C_THJ, C_HEAT, C_SURF, C_NCOLS };

namespace {

// Every rank makes the same HDF5 calls (metadata operations are collective under MPI-IO); each one
// writes `n` rows starting at row `off` of a dataset of `tot` rows x `ncols` columns.
struct H5Writer {
  Error *error;
  hid_t dxpl;

  void check(herr_t rc, const char *what, const std::string &name) const
  {
    if (rc < 0) error->one(FLERR, "{}: HDF5 failed to {} '{}'", kWho, what, name);
  }
  hid_t checked(hid_t id, const char *what, const std::string &name) const
  {
    if (id < 0) error->one(FLERR, "{}: HDF5 failed to {} '{}'", kWho, what, name);
    return id;
  }

  void rows(hid_t loc, const std::string &name, hid_t memtype, hid_t filetype, const void *buf,
            int ncols, hsize_t n, hsize_t off, hsize_t tot) const
  {
    const int rank = ncols > 1 ? 2 : 1;
    hsize_t dims[2] = {tot, (hsize_t) ncols};
    hid_t fs = H5Screate_simple(rank, dims, nullptr);
    hid_t ds = checked(H5Dcreate2(loc, name.c_str(), filetype, fs, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                       "create dataset", name);
    if (tot > 0) {
      hsize_t start[2] = {off, 0}, count[2] = {n, (hsize_t) ncols}, one[2] = {1, (hsize_t) ncols};
      hid_t ms;
      if (n > 0) {
        H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, nullptr, count, nullptr);
        ms = H5Screate_simple(rank, count, nullptr);
      } else {    // a rank without rows still takes part in the collective write
        H5Sselect_none(fs);
        ms = H5Screate_simple(rank, one, nullptr);
        H5Sselect_none(ms);
      }
      check(H5Dwrite(ds, memtype, ms, fs, dxpl, buf), "write dataset", name);
      H5Sclose(ms);
    }
    H5Dclose(ds);
    H5Sclose(fs);
  }

  // small global data, identical on every rank: rank 0 writes it
  void global(hid_t loc, const std::string &name, hid_t memtype, hid_t filetype, const void *buf,
              int ncols, hsize_t tot, int me) const
  {
    rows(loc, name, memtype, filetype, buf, ncols, me == 0 ? tot : 0, 0, tot);
  }

  void string_data(hid_t loc, const std::string &name, const std::string &s, int me) const
  {
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, s.empty() ? 1 : s.size());
    H5Tset_strpad(t, H5T_STR_NULLPAD);
    const std::string buf = s.empty() ? std::string(1, '\0') : s;
    rows(loc, name, t, t, buf.data(), 1, me == 0 ? 1 : 0, 0, 1);
    H5Tclose(t);
  }

  void attr(hid_t loc, const std::string &name, hid_t type, const void *buf, hsize_t n) const
  {
    hid_t sp = n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
    hid_t a = checked(H5Acreate2(loc, name.c_str(), type, sp, H5P_DEFAULT, H5P_DEFAULT),
                      "create attribute", name);
    check(H5Awrite(a, type, buf), "write attribute", name);
    H5Aclose(a);
    H5Sclose(sp);
  }
  void attr(hid_t loc, const std::string &name, double v) const { attr(loc, name, H5T_NATIVE_DOUBLE, &v, 1); }
  void attr(hid_t loc, const std::string &name, long long v) const { attr(loc, name, H5T_NATIVE_LLONG, &v, 1); }
  void attr(hid_t loc, const std::string &name, const std::string &s) const
  {
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, s.empty() ? 1 : s.size());
    H5Tset_strpad(t, H5T_STR_NULLPAD);
    const std::string buf = s.empty() ? std::string(1, '\0') : s;
    attr(loc, name, t, buf.data(), 1);
    H5Tclose(t);
  }
};

// First row of this rank in a dataset of all ranks' rows, in rank order; and the total.
void row_offsets(long long nme, long long &off, long long &tot, MPI_Comm world, int me)
{
  off = 0;
#ifndef MPI_STUBS    // LAMMPS's MPI stubs (the GPU build) have no MPI_Exscan: one rank, offset 0
  MPI_Exscan(&nme, &off, 1, MPI_LONG_LONG, MPI_SUM, world);
#endif
  if (me == 0) off = 0;    // MPI_Exscan leaves rank 0's result undefined
  MPI_Allreduce(&nme, &tot, 1, MPI_LONG_LONG, MPI_SUM, world);
}

std::string frame_name(bigint step)
{
  return fmt::format("{:09d}", step);
}

std::string basename_of(const std::string &path)
{
  const size_t k = path.find_last_of('/');
  return k == std::string::npos ? path : path.substr(k + 1);
}

}    // namespace

FixHDF5Polyhedron::FixHDF5Polyhedron(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), contacts(true), source("auto"), append_mode(0), store_variables(true),
    ccontact(nullptr), restored(false), file(-1)
{
  if (!dynamic_cast<AtomVecPolyhedron *>(atom->avec))
    error->all(FLERR, "{}: atom style is '{}', not polyhedron; use 'atom_style polyhedron' (after "
               "plugin load polyhedronplugin.so)", kWho, atom->atom_style);
  if (!atom->tag_enable) error->all(FLERR, "{}: needs atom IDs (atom_modify id yes)", kWho);
  if (narg < 5) error->all(FLERR, "{}: needs N and a file name: fix ID group hdf5/polyhedron N file.h5", kWho);
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery <= 0) error->all(FLERR, "{}: N must be > 0, got {}", kWho, nevery);
  filename = arg[4];
  const size_t dot = filename.rfind('.');
  const size_t slash = filename.rfind('/');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  xmfname = (has_ext ? filename.substr(0, dot) : filename) + ".xmf";

  auto yesno = [&](int iarg, const char *key) {
    if (iarg + 2 > narg) error->all(FLERR, "{}: '{}' needs yes or no", kWho, key);
    const std::string v = arg[iarg + 1];
    if (v != "yes" && v != "no") error->all(FLERR, "{}: {} must be yes or no, got '{}'", kWho, key, v);
    return v == "yes";
  };
  auto is_keyword = [](const char *s) {
    for (const char *k : {"contacts", "source", "append", "variables", "attributes"})
      if (strcmp(s, k) == 0) return true;
    return false;
  };
  int iarg = 5;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "contacts") == 0) {
      contacts = yesno(iarg, "contacts");
      iarg += 2;
    } else if (strcmp(arg[iarg], "variables") == 0) {
      store_variables = yesno(iarg, "variables");
      iarg += 2;
    } else if (strcmp(arg[iarg], "source") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "{}: 'source' needs auto, pair or self", kWho);
      source = arg[iarg + 1];
      if (source != "auto" && source != "pair" && source != "self")
        error->all(FLERR, "{}: unknown source '{}'; use auto, pair or self", kWho, source);
      iarg += 2;
    } else if (strcmp(arg[iarg], "append") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "{}: 'append' needs auto, yes or no", kWho);
      const std::string v = arg[iarg + 1];
      if (v == "auto") append_mode = 0;
      else if (v == "yes") append_mode = 1;
      else if (v == "no") append_mode = 2;
      else error->all(FLERR, "{}: append must be auto, yes or no, got '{}'", kWho, v);
      iarg += 2;
    } else if (strcmp(arg[iarg], "attributes") == 0) {
      iarg++;
      int npairs = 0;
      while (iarg < narg && !is_keyword(arg[iarg])) {
        if (iarg + 2 > narg)
          error->all(FLERR, "{}: attributes: key '{}' has no value", kWho, arg[iarg]);
        for (const auto &kv : user_attrs)
          if (kv.first == arg[iarg]) error->all(FLERR, "{}: attributes: key '{}' given twice", kWho, arg[iarg]);
        user_attrs.emplace_back(arg[iarg], arg[iarg + 1]);
        iarg += 2;
        npairs++;
      }
      if (!npairs) error->all(FLERR, "{}: 'attributes' needs KEY VALUE pairs", kWho);
    } else {
      error->all(FLERR, "{}: unknown keyword '{}'; valid: contacts yes|no, source auto|pair|self, "
                 "append auto|yes|no, variables yes|no, attributes KEY VALUE ...", kWho, arg[iarg]);
    }
  }
#ifndef H5_HAVE_PARALLEL
  if (comm->nprocs > 1)
    error->all(FLERR, "{}: this plugin was built with a serial HDF5: run on one MPI rank", kWho);
#endif

  restart_global = 1;
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 0;

  if (contacts) {
    id_contact = std::string(id) + "_contact";
    modify->add_compute(fmt::format("{} {} polyhedron/contact source {}", id_contact,
                                    group->names[igroup], source));
  }
}

FixHDF5Polyhedron::~FixHDF5Polyhedron()
{
  if (file >= 0) H5Fclose((hid_t) file);
  if (!id_contact.empty() && modify && modify->find_compute(id_contact) >= 0)
    modify->delete_compute(id_contact);
}

int FixHDF5Polyhedron::setmask()
{
  return END_OF_STEP;
}

void FixHDF5Polyhedron::init()
{
  ccontact = nullptr;
  if (contacts) {
    const int ic = modify->find_compute(id_contact);
    if (ic < 0) error->all(FLERR, "{}: its compute {} was deleted", kWho, id_contact);
    ccontact = modify->compute[ic];
  }
}

void FixHDF5Polyhedron::setup(int)
{
  if (file < 0) open_file();
  // one frame per step: a second run starting where the last one wrote does not repeat it
  if (update->ntimestep % nevery == 0 && (frames.empty() || frames.back().step != update->ntimestep))
    write_frame();
}

void FixHDF5Polyhedron::end_of_step()
{
  if (frames.empty() || frames.back().step != update->ntimestep) write_frame();
}

double FixHDF5Polyhedron::current_time() const
{
  return update->atime + (double) (update->ntimestep - update->atimestep) * update->dt;
}

void FixHDF5Polyhedron::open_file()
{
  bool exists = false;
  if (comm->me == 0) {
    FILE *fp = fopen(filename.c_str(), "rb");
    if (fp) {
      exists = true;
      fclose(fp);
    }
  }
  int e = exists ? 1 : 0;
  MPI_Bcast(&e, 1, MPI_INT, 0, world);
  const bool append = e && (append_mode == 1 || (append_mode == 0 && restored));
  if (append) reopen_file();
  else create_file();
}

static hid_t file_access(MPI_Comm world)
{
  hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
#ifdef H5_HAVE_PARALLEL
  H5Pset_fapl_mpio(fapl, world, MPI_INFO_NULL);
#else
  (void) world;
#endif
  return fapl;
}

void FixHDF5Polyhedron::create_file()
{
  hid_t fapl = file_access(world);
  file = H5Fcreate(filename.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (file < 0) error->all(FLERR, "{}: cannot create HDF5 file '{}'", kWho, filename);
  frames.clear();
  write_header();
  H5Fflush((hid_t) file, H5F_SCOPE_GLOBAL);
  write_xdmf();
  if (comm->me == 0) utils::logmesg(lmp, "{}: writing {} (new file) and {}\n", kWho, filename, xmfname);
}

// Continue an existing file: keep the complete frames before the current step, drop the rest.
void FixHDF5Polyhedron::reopen_file()
{
  hid_t fapl = file_access(world);
  file = H5Fopen(filename.c_str(), H5F_ACC_RDWR, fapl);
  H5Pclose(fapl);
  if (file < 0)
    error->all(FLERR, "{}: cannot open '{}' to append (use append no to start a new file)", kWho, filename);
  const hid_t f = (hid_t) file;
  if (H5Aexists(f, "format") <= 0)
    error->all(FLERR, "{}: '{}' is not a file of this fix (no 'format' attribute); use append no", kWho,
               filename);
  frames.clear();
  hid_t g = H5Gopen2(f, "frames", H5P_DEFAULT);
  if (g < 0) error->all(FLERR, "{}: '{}' has no /frames group", kWho, filename);
  H5G_info_t info;
  H5Gget_info(g, &info);
  std::vector<std::string> names;
  for (hsize_t k = 0; k < info.nlinks; k++) {
    char buf[64];
    H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, buf, sizeof buf, H5P_DEFAULT);
    names.emplace_back(buf);
  }
  int dropped = 0;
  for (const std::string &nm : names) {
    hid_t fr = H5Gopen2(g, nm.c_str(), H5P_DEFAULT);
    bool keep = fr >= 0 && H5Aexists(fr, "complete") > 0;
    FrameInfo fi{0, 0.0, 0, 0};
    if (keep) {
      long long v;
      double t;
      hid_t a = H5Aopen(fr, "step", H5P_DEFAULT);
      H5Aread(a, H5T_NATIVE_LLONG, &v);
      H5Aclose(a);
      fi.step = v;
      a = H5Aopen(fr, "time", H5P_DEFAULT);
      H5Aread(a, H5T_NATIVE_DOUBLE, &t);
      H5Aclose(a);
      fi.time = t;
      a = H5Aopen(fr, "natoms", H5P_DEFAULT);
      H5Aread(a, H5T_NATIVE_LLONG, &v);
      H5Aclose(a);
      fi.natoms = v;
      a = H5Aopen(fr, "ncontacts", H5P_DEFAULT);
      H5Aread(a, H5T_NATIVE_LLONG, &v);
      H5Aclose(a);
      fi.ncontacts = v;
      keep = fi.step < update->ntimestep;
    }
    if (fr >= 0) H5Gclose(fr);
    if (keep) {
      frames.push_back(fi);
    } else {
      H5Ldelete(g, nm.c_str(), H5P_DEFAULT);
      dropped++;
    }
  }
  H5Gclose(g);
  // record the restart in the file (appended runs may use other decks)
  hid_t gp = H5Gopen2(f, "parameters", H5P_DEFAULT);
  if (gp >= 0) {
    H5Writer w{error, H5P_DEFAULT};
    int k = 1;
    while (H5Aexists(gp, fmt::format("appended_at_step_{}", k).c_str()) > 0) k++;
    w.attr(gp, fmt::format("appended_at_step_{}", k), (long long) update->ntimestep);
    H5Gclose(gp);
  }
  H5Fflush(f, H5F_SCOPE_GLOBAL);
  write_xdmf();
  if (comm->me == 0)
    utils::logmesg(lmp, "{}: appending to {} ({} frames kept, {} at or after step {} or incomplete dropped)\n",
                   kWho, filename, frames.size(), dropped, update->ntimestep);
}

// All LAMMPS variables, without evaluating any formula (an equal-style variable may not be
// evaluable at this point, and a failed evaluation would leave it flagged as circular): string-like
// styles give their current value (Variable::retrieve reads it, evaluates nothing), the others
// their definition as `info variables` prints it (an equal-style formula), a number when the
// definition is one. Same on all
// ranks (rank 0 reads, broadcasts).
std::vector<FixHDF5Polyhedron::VarDef> FixHDF5Polyhedron::variable_definitions()
{
  std::string text;
  if (comm->me == 0) {
    const std::string tmp = filename + ".variables.tmp";
    std::vector<std::string> args = {"variables", "out", "overwrite", tmp};
    std::vector<char *> argv;
    for (auto &a : args) argv.push_back(&a[0]);
    Info info(lmp);
    info.command((int) argv.size(), argv.data());
    FILE *fp = fopen(tmp.c_str(), "r");
    if (fp) {
      char buf[4096];
      size_t n;
      while ((n = fread(buf, 1, sizeof buf, fp)) > 0) text.append(buf, n);
      fclose(fp);
    }
    remove(tmp.c_str());
  }
  int len = (int) text.size();
  MPI_Bcast(&len, 1, MPI_INT, 0, world);
  text.resize(len);
  MPI_Bcast(&text[0], len, MPI_CHAR, 0, world);

  static const char *stringlike[] = {"index", "loop", "world", "universe", "uloop", "string", "getenv", "file"};
  std::vector<VarDef> out;
  Variable *var = input->variable;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    const std::string line = text.substr(pos, eol - pos);
    pos = eol + 1;
    // Variable[  3]: alpha,            style = equal,            def = 0.86
    if (line.compare(0, 9, "Variable[") != 0) continue;
    const size_t c1 = line.find("]: "), k1 = line.find(", ", c1), s1 = line.find("style = ", k1);
    const size_t k2 = line.find(",", s1), d1 = line.find("def =", k2);
    if (c1 == std::string::npos || k1 == std::string::npos || s1 == std::string::npos ||
        k2 == std::string::npos || d1 == std::string::npos)
      continue;
    VarDef v;
    v.name = utils::trim(line.substr(c1 + 3, k1 - c1 - 3));
    v.style = utils::trim(line.substr(s1 + 8, k2 - s1 - 8));
    v.value = utils::trim(line.substr(d1 + 5));
    bool is_string = false;
    for (const char *st : stringlike) is_string |= v.style == st;
    if (is_string && var->find(v.name.c_str()) >= 0) {
      const char *cur = var->retrieve(v.name.c_str());
      if (cur) v.value = cur;
    }
    if (v.style == "equal") {    // info prints the formula and the buffer of its last value
      const size_t sp = v.value.rfind(' ');
      if (sp != std::string::npos) v.value = utils::trim(v.value.substr(0, sp));
    }
    char *end = nullptr;
    v.number = strtod(v.value.c_str(), &end);
    v.numeric = !v.value.empty() && end && *end == '\0' && (v.style == "equal" || v.style == "internal");
    out.push_back(v);
  }
  return out;
}

// File attributes, /shapes and /parameters: written once, when the file is created.
void FixHDF5Polyhedron::write_header()
{
  const hid_t f = (hid_t) file;
  const int me = comm->me;
  H5Writer w{error, H5P_DEFAULT};
#ifdef H5_HAVE_PARALLEL
  hid_t dxpl = H5Pcreate(H5P_DATASET_XFER);
  H5Pset_dxpl_mpio(dxpl, H5FD_MPIO_COLLECTIVE);
  w.dxpl = dxpl;
#endif
  w.attr(f, "format", std::string(kFormat));
  w.attr(f, "format_version", (long long) kFormatVersion);
  w.attr(f, "units", std::string(update->unit_style));
  w.attr(f, "lammps_version", std::string(lmp->version));
  w.attr(f, "lammps_version_id", (long long) lmp->num_ver);
  w.attr(f, "plugin_version", std::string(POLYHEDRON_VERSION));
  w.attr(f, "plugin_git", std::string(POLYHEDRON_GIT));
  {
    unsigned maj, min, rel;
    H5get_libversion(&maj, &min, &rel);
    w.attr(f, "hdf5_version", fmt::format("{}.{}.{}", maj, min, rel));
  }
  w.attr(f, "atom_style", std::string(atom->atom_style));
  w.attr(f, "fix_id", std::string(id));
  w.attr(f, "group", std::string(group->names[igroup]));
  w.attr(f, "nevery", (long long) nevery);
  w.attr(f, "timestep", update->dt);
  w.attr(f, "dimension", (long long) domain->dimension);
  const long long per[3] = {domain->xperiodic, domain->yperiodic, domain->zperiodic};
  w.attr(f, "periodic", H5T_NATIVE_LLONG, per, 3);
  w.attr(f, "nprocs", (long long) comm->nprocs);
  w.attr(f, "created_at_step", (long long) update->ntimestep);
  w.attr(f, "contacts", std::string(contacts ? "yes" : "no"));
  w.attr(f, "position", std::string("x: wrapped (in the box, as LAMMPS stores it); image: periodic image "
                                    "flags; unwrapped = x + image * (boxhi - boxlo)"));
  w.attr(f, "quaternion", std::string("w x y z, body (principal frame) -> world"));
  w.attr(f, "heatflow", std::string("per atom: heat flow into the atom at the frame's step (fix "
                                    "heat/polyhedron); per contact: H (T_j - T_i) into i"));
  {
    std::time_t now = std::time(nullptr);
    char buf[64];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    MPI_Bcast(buf, sizeof buf, MPI_CHAR, 0, world);    // one value for all ranks
    w.attr(f, "created", std::string(buf));
  }

  // shapes: name, volume, bounding radius, serialised shape, vertex lists per piece, type binding
  auto *avec = dynamic_cast<AtomVecPolyhedron *>(atom->avec);
  const polyhedron::ShapeTable &tab = avec->shapes;
  hid_t gs = H5Gcreate2(f, "shapes", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  w.attr(gs, "nshapes", (long long) tab.nshapes());
  for (int k = 1; k <= tab.nshapes(); k++) {
    const auto &e = tab.entry(k);
    const pcore::Shape &s = e.shape;
    hid_t g = H5Gcreate2(gs, std::to_string(k).c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    w.attr(g, "name", e.name);
    w.attr(g, "kind", std::string(s.kind == pcore::SHAPE_SPHERE ? "sphere"
                                  : s.kind == pcore::SHAPE_COMPOUND ? "compound" : "convex"));
    w.attr(g, "volume", s.volume);
    w.attr(g, "radius", s.radius);
    w.attr(g, "surface_area", s.surface_area);
    if (s.kind == pcore::SHAPE_SPHERE) w.attr(g, "sphere_radius", s.sphere_radius);
    w.attr(g, "npieces", (long long) s.npieces);
    w.string_data(g, "serialised", pcore::serialise_shape(s), me);
    for (int p = 0; p < s.npieces; p++) {
      const pcore::Convex &c = s.piece[p];
      std::vector<double> v(3 * c.nv);
      for (int i = 0; i < c.nv; i++) {
        v[3 * i] = c.v[i].x;
        v[3 * i + 1] = c.v[i].y;
        v[3 * i + 2] = c.v[i].z;
      }
      w.global(g, fmt::format("piece{}_vertices", p), H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, v.data(), 3, c.nv, me);
    }
    H5Gclose(g);
  }
  const int ntypes = atom->ntypes;
  std::vector<long long> tshape(ntypes);
  std::vector<double> tdens(ntypes);
  for (int t = 1; t <= ntypes; t++) {
    tshape[t - 1] = tab.shape_index(t);
    tdens[t - 1] = tab.density(t);
  }
  w.global(gs, "type_shape", H5T_NATIVE_LLONG, H5T_STD_I64LE, tshape.data(), 1, ntypes, me);
  w.global(gs, "type_density", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, tdens.data(), 1, ntypes, me);
  H5Gclose(gs);

  // parameters: the deck's `attributes` pairs and the LAMMPS variables at creation
  hid_t gp = H5Gcreate2(f, "parameters", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  for (const auto &kv : user_attrs) w.attr(gp, kv.first, kv.second);
  if (store_variables) {
    hid_t gv = H5Gcreate2(gp, "variables", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    hid_t gst = H5Gcreate2(gp, "variable_styles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    for (const auto &v : variable_definitions()) {
      w.attr(gst, v.name, v.style);
      if (v.numeric) w.attr(gv, v.name, v.number);
      else w.attr(gv, v.name, v.value);
    }
    H5Gclose(gst);
    H5Gclose(gv);
  }
  H5Gclose(gp);
  H5Gclose(H5Gcreate2(f, "frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
#ifdef H5_HAVE_PARALLEL
  H5Pclose(dxpl);
#endif
}

void FixHDF5Polyhedron::write_frame()
{
  const hid_t f = (hid_t) file;
  H5Writer w{error, H5P_DEFAULT};
#ifdef H5_HAVE_PARALLEL
  hid_t dxpl = H5Pcreate(H5P_DATASET_XFER);
  H5Pset_dxpl_mpio(dxpl, H5FD_MPIO_COLLECTIVE);
  w.dxpl = dxpl;
#endif
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  const int *type = atom->type;
  const imageint *image = atom->image;
  double **x = atom->x, **v = atom->v, **angmom = atom->angmom;
  double **quat = AtomVecPolyhedron::find_quat(atom);
  const double *temp = AtomVecPolyhedron::find_scalar(atom, "temperature");
  const double *hflow = AtomVecPolyhedron::find_scalar(atom, "heatflow");

  std::vector<long long> ids, img;
  std::vector<int> types;
  std::vector<double> xs, qs, vs, ls, ts, hs;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    ids.push_back(tag[i]);
    types.push_back(type[i]);
    img.push_back((image[i] & IMGMASK) - IMGMAX);
    img.push_back((image[i] >> IMGBITS & IMGMASK) - IMGMAX);
    img.push_back((image[i] >> IMG2BITS) - IMGMAX);
    for (int k = 0; k < 3; k++) {
      xs.push_back(x[i][k]);
      vs.push_back(v[i][k]);
      ls.push_back(angmom[i][k]);
    }
    for (int k = 0; k < 4; k++) qs.push_back(quat[i][k]);
    ts.push_back(temp[i]);
    hs.push_back(hflow[i]);
  }
  const long long nme = (long long) ids.size();
  long long off = 0, tot = 0;
  row_offsets(nme, off, tot, world, comm->me);

  const std::string path = "frames/" + frame_name(update->ntimestep);
  if (H5Lexists(f, path.c_str(), H5P_DEFAULT) > 0) H5Ldelete(f, path.c_str(), H5P_DEFAULT);
  hid_t g = w.checked(H5Gcreate2(f, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create group", path);
  w.rows(g, "id", H5T_NATIVE_LLONG, H5T_STD_I64LE, ids.data(), 1, nme, off, tot);
  w.rows(g, "type", H5T_NATIVE_INT, H5T_STD_I32LE, types.data(), 1, nme, off, tot);
  w.rows(g, "x", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, xs.data(), 3, nme, off, tot);
  w.rows(g, "image", H5T_NATIVE_LLONG, H5T_STD_I32LE, img.data(), 3, nme, off, tot);
  w.rows(g, "quat", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, qs.data(), 4, nme, off, tot);
  w.rows(g, "v", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, vs.data(), 3, nme, off, tot);
  w.rows(g, "angmom", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, ls.data(), 3, nme, off, tot);
  w.rows(g, "temperature", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, ts.data(), 1, nme, off, tot);
  w.rows(g, "heatflow", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, hs.data(), 1, nme, off, tot);

  long long ctot = 0;
  if (ccontact) {
    // compute polyhedron/contact: each contact once over all ranks, on the rank owning the lower ID
    ccontact->compute_local();
    const int nc = ccontact->size_local_rows;
    double **a = ccontact->array_local;
    std::vector<long long> ci(nc), cj(nc);
    std::vector<double> vol(nc), area(nc), nrm(3 * nc), cen(3 * nc), thi(nc), thj(nc), heat(nc), surf(nc);
    for (int m = 0; m < nc; m++) {
      ci[m] = (long long) a[m][C_I];
      cj[m] = (long long) a[m][C_J];
      vol[m] = a[m][C_VOL];
      area[m] = a[m][C_AREA];
      for (int k = 0; k < 3; k++) {
        nrm[3 * m + k] = a[m][C_NX + k];
        cen[3 * m + k] = a[m][C_CX + k];
      }
      thi[m] = a[m][C_THI];
      thj[m] = a[m][C_THJ];
      heat[m] = a[m][C_HEAT];
      surf[m] = a[m][C_SURF];
    }
    const long long cme = nc;
    long long coff = 0;
    row_offsets(cme, coff, ctot, world, comm->me);
    hid_t gc = H5Gcreate2(g, "contacts", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    w.rows(gc, "i", H5T_NATIVE_LLONG, H5T_STD_I64LE, ci.data(), 1, cme, coff, ctot);
    w.rows(gc, "j", H5T_NATIVE_LLONG, H5T_STD_I64LE, cj.data(), 1, cme, coff, ctot);
    w.rows(gc, "volume", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, vol.data(), 1, cme, coff, ctot);
    w.rows(gc, "area", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, area.data(), 1, cme, coff, ctot);
    w.rows(gc, "normal", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, nrm.data(), 3, cme, coff, ctot);
    w.rows(gc, "centroid", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, cen.data(), 3, cme, coff, ctot);
    w.rows(gc, "theta_i", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, thi.data(), 1, cme, coff, ctot);
    w.rows(gc, "theta_j", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, thj.data(), 1, cme, coff, ctot);
    w.rows(gc, "heatflow", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, heat.data(), 1, cme, coff, ctot);
    w.rows(gc, "surface_area", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, surf.data(), 1, cme, coff, ctot);
    H5Gclose(gc);
  }

  FrameInfo fi{update->ntimestep, current_time(), tot, ctot};
  w.attr(g, "step", (long long) fi.step);
  w.attr(g, "time", fi.time);
  w.attr(g, "natoms", (long long) tot);
  w.attr(g, "ncontacts", (long long) ctot);
  const double box[6] = {domain->boxlo[0], domain->boxlo[1], domain->boxlo[2],
                         domain->boxhi[0], domain->boxhi[1], domain->boxhi[2]};
  w.attr(g, "box", H5T_NATIVE_DOUBLE, box, 6);
  // written last: a frame without it (a crash while writing) is ignored and dropped on append
  w.attr(g, "complete", (long long) 1);
  H5Gclose(g);
#ifdef H5_HAVE_PARALLEL
  H5Pclose(dxpl);
#endif
  if (H5Fflush(f, H5F_SCOPE_GLOBAL) < 0) error->all(FLERR, "{}: HDF5 flush of '{}' failed", kWho, filename);
  frames.push_back(fi);
  write_xdmf();
}

// The sidecar lists the complete frames only; rewritten after every frame through a temporary file
// and rename(2), so a reader never sees a half-written XML.
void FixHDF5Polyhedron::write_xdmf()
{
  if (comm->me != 0) return;
  const std::string h5 = basename_of(filename);
  auto item = [&](const std::string &fr, const char *name, bigint n, int ncols, const char *ntype, int prec) {
    const std::string dims = ncols > 1 ? fmt::format("{} {}", n, ncols) : fmt::format("{}", n);
    return fmt::format("<DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" Format=\"HDF\">"
                       "{}:/frames/{}/{}</DataItem>", dims, ntype, prec, h5, fr, name);
  };
  auto attribute = [&](const std::string &fr, const char *name, const char *atype, bigint n, int ncols,
                       const char *ntype, int prec) {
    return fmt::format("        <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n          {}\n"
                       "        </Attribute>\n", basename_of(name), atype, item(fr, name, n, ncols, ntype, prec));
  };
  // one uniform grid of a frame: time, n vertices placed at the 3-column dataset `where`
  auto grid_head = [&](const char *kind, const std::string &fr, double time, bigint n, const char *where) {
    return fmt::format("      <Grid Name=\"{}_{}\" GridType=\"Uniform\">\n"
                       "        <Time Value=\"{:.17g}\"/>\n"
                       "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\"/>\n"
                       "        <Geometry GeometryType=\"XYZ\">\n          {}\n        </Geometry>\n",
                       kind, fr, time, n, item(fr, where, n, 3, "Float", 8));
  };
  std::string s = "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
                  "<Xdmf Version=\"2.0\">\n  <Domain>\n";
  s += "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const FrameInfo &fi : frames) {
    if (fi.natoms == 0) continue;    // XDMF readers reject zero-size grids
    const std::string fr = frame_name(fi.step);
    const bigint n = fi.natoms;
    s += grid_head("particles", fr, fi.time, n, "x");
    s += attribute(fr, "id", "Scalar", n, 1, "Int", 8);
    s += attribute(fr, "type", "Scalar", n, 1, "Int", 4);
    s += attribute(fr, "image", "Vector", n, 3, "Int", 4);
    s += attribute(fr, "v", "Vector", n, 3, "Float", 8);
    s += attribute(fr, "angmom", "Vector", n, 3, "Float", 8);
    s += attribute(fr, "quat", "Matrix", n, 4, "Float", 8);
    s += attribute(fr, "temperature", "Scalar", n, 1, "Float", 8);
    s += attribute(fr, "heatflow", "Scalar", n, 1, "Float", 8);
    s += "      </Grid>\n";
  }
  s += "    </Grid>\n";
  if (contacts) {
    s += "    <Grid Name=\"contacts\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const FrameInfo &fi : frames) {
      if (fi.ncontacts == 0) continue;
      const std::string fr = frame_name(fi.step);
      const bigint n = fi.ncontacts;
      s += grid_head("contacts", fr, fi.time, n, "contacts/centroid");
      s += attribute(fr, "contacts/i", "Scalar", n, 1, "Int", 8);
      s += attribute(fr, "contacts/j", "Scalar", n, 1, "Int", 8);
      s += attribute(fr, "contacts/volume", "Scalar", n, 1, "Float", 8);
      s += attribute(fr, "contacts/area", "Scalar", n, 1, "Float", 8);
      s += attribute(fr, "contacts/normal", "Vector", n, 3, "Float", 8);
      s += attribute(fr, "contacts/heatflow", "Scalar", n, 1, "Float", 8);
      s += attribute(fr, "contacts/surface_area", "Scalar", n, 1, "Float", 8);
      s += "      </Grid>\n";
    }
    s += "    </Grid>\n";
  }
  s += "  </Domain>\n</Xdmf>\n";
  const std::string tmp = xmfname + ".tmp";
  FILE *fp = fopen(tmp.c_str(), "w");
  if (!fp) error->one(FLERR, "{}: cannot write '{}': {}", kWho, tmp, utils::getsyserror());
  const bool ok = fwrite(s.data(), 1, s.size(), fp) == s.size();
  if (fclose(fp) != 0 || !ok || rename(tmp.c_str(), xmfname.c_str()) != 0)
    error->one(FLERR, "{}: cannot write '{}': {}", kWho, xmfname, utils::getsyserror());
}

double FixHDF5Polyhedron::compute_vector(int n)
{
  if (n == 0) return (double) frames.size();
  if (frames.empty()) return 0.0;
  return n == 1 ? (double) frames.back().natoms : (double) frames.back().ncontacts;
}

// Only a marker: a fix restored from a restart file appends to its file (append auto).
void FixHDF5Polyhedron::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const double buf[2] = {(double) kFormatVersion, (double) frames.size()};
  const int size = (int) sizeof(buf);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(buf, sizeof(double), 2, fp);
}

void FixHDF5Polyhedron::restart(char *)
{
  restored = true;
}
