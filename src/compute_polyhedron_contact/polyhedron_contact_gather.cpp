#include "polyhedron_contact_gather.h"

#include "atom.h"
#include "atom_vec_polyhedron.h"
#include "comm.h"
#include "compute.h"
#include "error.h"
#include "fix_heat_polyhedron.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"

#include "polyhedron_core/compound.h"
#include "polyhedron_core/heat_law.h"


#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

PolyhedronContactGather::PolyhedronContactGather(LAMMPS *lmp, const char *who_) :
    Pointers(lmp), who(who_), source(AUTO), used(SELF), list(nullptr), avec(nullptr), heat(nullptr)
{
}

int PolyhedronContactGather::parse_keyword(int narg, char **arg, int iarg)
{
  if (strcmp(arg[iarg], "source") != 0) return 0;
  if (iarg + 2 > narg) error->all(FLERR, "{}: 'source' needs a value: auto, pair or self", who);
  const char *v = arg[iarg + 1];
  if (strcmp(v, "auto") == 0) source = AUTO;
  else if (strcmp(v, "pair") == 0) source = PAIR;
  else if (strcmp(v, "self") == 0) source = SELF;
  else error->all(FLERR, "{}: unknown source '{}'; use auto, pair or self", who, v);
  return 2;
}

void PolyhedronContactGather::init(Compute *owner, int instance, int groupbit)
{
  avec = dynamic_cast<AtomVecPolyhedron *>(atom->avec);
  if (!avec) error->all(FLERR, "{}: atom style is no longer polyhedron", who);

  // every group atom needs a shape (its type bound with polyhedron/shape)
  int badtype = 0, all = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && !avec->shapes.shape_of_type(atom->type[i])) badtype = atom->type[i];
  MPI_Allreduce(&badtype, &all, 1, MPI_INT, MPI_MAX, world);
  if (all)
    error->all(FLERR, "{}: atom type {} (group {}) has no shape; bind it with polyhedron/shape {} "
               "<builtin> volume V density RHO", who, all, group->names[owner->igroup], all);

  heat = nullptr;
  // fix heat/polyhedron or one of its accelerated variants (heat/polyhedron/kk derives from it)
  for (int i = 0; i < modify->nfix && !heat; i++) heat = dynamic_cast<FixHeatPolyhedron *>(modify->fix[i]);

  if (source == PAIR) {
    int dim = 0;
    if (!force->pair || !force->pair->extract("polyhedron/contacts", dim))
      error->all(FLERR, "{}: source pair needs pair_style polyhedron/volume (no contact list found); "
                 "use source self or auto", who);
    return;
  }

  // Own list: bounding-sphere candidates within r_i + r_j + skin; custom cutoff so that it works
  // without a pair style. The ghost shell must cover it (comm_modify cutoff without a pair).
  double rmax = 0.0;
  for (int t = 1; t <= atom->ntypes; t++) {
    const pcore::Shape *s = avec->shapes.shape_of_type(t);
    if (s) rmax = std::max(rmax, s->radius);
  }
  const double cut = 2.0 * rmax + neighbor->skin;
  // neighbor->cutneighmax is not set yet when computes are initialised (it is after Modify::init);
  // the pair style's cutoff is (Force::init runs first), as fix heat/polyhedron reads it too
  const double cutghost =
      std::max(comm->cutghostuser, force->pair ? force->pair->cutforce + neighbor->skin : 0.0);
  if (cut > cutghost)
    error->all(FLERR, "{}: contact search distance {} (2 x largest bounding radius + skin) exceeds "
               "the ghost atom cutoff {}; add 'comm_modify cutoff {}' (or define pair_style "
               "polyhedron/volume)", who, cut, cutghost, cut);
  const int irequest = neighbor->request(owner, instance);
  NeighRequest *rq = neighbor->requests[irequest];
  rq->pair = 0;
  rq->compute = 1;
  rq->half = 1;
  rq->size = 1;
  rq->occasional = 1;
  rq->newton = 2;    // newton off: the lower-tag rule below picks each contact once
  rq->cut = 1;
  rq->cutoff = cut;
}

polyhedron::ContactList *PolyhedronContactGather::current_pair_list()
{
  if (source == SELF || !force->pair) return nullptr;
  int dim = 0;
  auto *cl = static_cast<polyhedron::ContactList *>(force->pair->extract("polyhedron/contacts", dim));
  if (cl && cl->step == update->ntimestep) return cl;
  if (source == PAIR)
    error->all(FLERR, "{}: source pair: the pair style's contact list is from step {}, not the current "
               "step {} (evaluate the compute during a run, or use source auto/self)", who,
               cl ? cl->step : -1, update->ntimestep);
  return nullptr;
}

void PolyhedronContactGather::gather(int groupbit, std::vector<PolyhedronContactRow> &rows)
{
  rows.clear();
  polyhedron::ContactList *cl = current_pair_list();
  if (cl) {
    used = PAIR;
    gather_pair(cl, groupbit, rows);
  } else {
    if (!list) error->all(FLERR, "{}: no neighbour list (internal: init was not called)", who);
    used = SELF;
    gather_self(groupbit, rows);
  }
}

// Angles and heat flow of a row whose i, j, normal, area and volume are set; dc_i = c - x_i.
void PolyhedronContactGather::finish_row(PolyhedronContactRow &r, const double *dc_i)
{
  double **x = atom->x;
  const pcore::Vec3 up = {0.0, 0.0, 1.0};
  const pcore::Vec3 di = {dc_i[0], dc_i[1], dc_i[2]};
  const pcore::Vec3 dj = {x[r.i][0] - x[r.j][0] + dc_i[0], x[r.i][1] - x[r.j][1] + dc_i[1],
                          x[r.i][2] - x[r.j][2] + dc_i[2]};
  for (int k = 0; k < 3; k++) r.centroid[k] = x[r.i][k] + dc_i[k];
  r.theta_i = pcore::contact_angle_deg(di, up);
  r.theta_j = pcore::contact_angle_deg(dj, up);
  r.heatflow = 0.0;
  // the heat fix conducts only between atoms of its own group
  const int *mask = atom->mask;
  if (heat && (mask[r.i] & heat->groupbit) && (mask[r.j] & heat->groupbit)) {
    const double h = heat->conductance(atom->type[r.i], atom->type[r.j], r.area);
    r.heatflow = pcore::heat_flow(h, avec->temperature[r.i], avec->temperature[r.j]);
  }
}

void PolyhedronContactGather::gather_pair(polyhedron::ContactList *cl, int groupbit,
                                          std::vector<PolyhedronContactRow> &rows)
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  double **x = atom->x;
  for (int m = 0; m < cl->n; m++) {
    const polyhedron::ContactRecord &c = cl->rec[m];
    if (!(mask[c.i] & groupbit) || !(mask[c.j] & groupbit)) continue;
    if (!(c.volume > 0.0)) continue;
    if (tag[c.i] == tag[c.j]) continue;    // own periodic image: not a contact between two particles
    const bool flip = tag[c.j] < tag[c.i];
    // newton off: a contact with a ghost partner is on both ranks; the lower tag's owner keeps it
    if (!cl->newton && c.j >= nlocal && flip) continue;
    PolyhedronContactRow r;
    r.i = flip ? c.j : c.i;
    r.j = flip ? c.i : c.j;
    r.ti = tag[r.i];
    r.tj = tag[r.j];
    r.volume = c.volume;
    r.area = c.area;
    r.surface_area = c.surface_area;
    double dc[3];
    for (int k = 0; k < 3; k++) {
      r.normal[k] = flip ? -c.normal[k] : c.normal[k];
      // c - x_lower, through the same (possibly ghost) image the pair used
      dc[k] = flip ? (x[c.i][k] - x[c.j][k]) + c.dc[k] : c.dc[k];
    }
    finish_row(r, dc);
    rows.push_back(r);
  }
}

void PolyhedronContactGather::gather_self(int groupbit, std::vector<PolyhedronContactRow> &rows)
{
  neighbor->build_one(list);
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask, *type = atom->type;
  const tagint *tag = atom->tag;
  double **x = atom->x, **quat = avec->quat;
  const int inum = list->inum;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  constexpr int kMaxPC = pcore::kMaxPieces * pcore::kMaxPieces;
  pcore::PieceContact pc[kMaxPC];

  auto pose_of = [&](int i) {
    pcore::Pose p;
    p.x = {x[i][0], x[i][1], x[i][2]};
    p.q = {quat[i][0], quat[i][1], quat[i][2], quat[i][3]};
    return p;
  };

  for (int ii = 0; ii < inum; ii++) {
    const int i0 = ilist[ii];
    if (!(mask[i0] & groupbit)) continue;
    const int *jlist = firstneigh[i0];
    for (int jj = 0; jj < numneigh[i0]; jj++) {
      const int j0 = jlist[jj] & NEIGHMASK;
      if (!(mask[j0] & groupbit)) continue;
      if (tag[i0] == tag[j0]) continue;
      const bool flip = tag[j0] < tag[i0];
      if (j0 >= nlocal && flip) continue;    // newton-off list: the lower tag's owner keeps it
      const int a = flip ? j0 : i0, b = flip ? i0 : j0;
      const pcore::Shape *sa = avec->shapes.shape_of_type(type[a]);
      const pcore::Shape *sb = avec->shapes.shape_of_type(type[b]);
      if (!sa || !sb) continue;
      if (!pcore::supported_pair(sa->kind, sb->kind))
        error->one(FLERR, "{}: atoms {} and {} are a sphere and a polyhedron; sphere x polyhedron "
                   "contacts are not supported", who, tag[a], tag[b]);
      const pcore::Pose pa = pose_of(a), pb = pose_of(b);
      const int n = pcore::overlap_pieces(*sa, pa, *sb, pb, pc, kMaxPC);
      if (n == 0) continue;
      const pcore::Contact s = pcore::contact_sum(pc, n);
      if (!(s.volume > 0.0)) continue;
      PolyhedronContactRow r;
      r.i = a;
      r.j = b;
      r.ti = tag[a];
      r.tj = tag[b];
      r.volume = s.volume;
      r.area = 0.0;
      for (int k = 0; k < n; k++) r.area += pc[k].c.contact_area;
      r.normal[0] = s.normal.x;
      r.normal[1] = s.normal.y;
      r.normal[2] = s.normal.z;
      // scalar area of dA∩B, A = the lower tag (what pair polyhedron/volume records)
      r.surface_area = s.surface_area;
      const double dc[3] = {s.centroid.x, s.centroid.y, s.centroid.z};
      finish_row(r, dc);
      rows.push_back(r);
    }
  }
}
