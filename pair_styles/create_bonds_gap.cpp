/* ----------------------------------------------------------------------
   runwaydem - bonded discrete elements for runway penetration, on LAMMPS
   create_bonds/gap (doc/create_bonds_gap.md)

   Bond I-J when  r_IJ - (R_I + R_J) <= g * d_IJ,  d_IJ = R_I + R_J
   (the mean diameter of the pair), so the criterion scales with the
   particle sizes of a graded packing; `create_bonds many` only knows r_IJ.

   unlock yes: afterwards every sphere of the groups shrinks by half the
   largest overlap delta_IJ = R_I + R_J - r_IJ it has with another sphere
   of the groups (by all of it against a sphere outside them), so that no
   pair overlaps: R_I' + R_J' <= R_I + R_J - delta_IJ = r_IJ. The overlaps
   are the compaction's (soft packing springs); left in place, each would
   push with the contact law's stiffness the moment its bond breaks.
------------------------------------------------------------------------- */

#include "create_bonds_gap.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair.h"
#include "special.h"

#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

static inline int sbmask(int j)
{
  return j >> SBBITS & 3;
}

// centre distance of I and J, computed in the same order (lower tag first)
// on every rank, so that a pair split across ranks gets the same answer
static double pair_distance(double **x, const tagint *tag, int i, int j)
{
  const int a = tag[i] < tag[j] ? i : j, b = a == i ? j : i;
  const double delx = x[a][0] - x[b][0];
  const double dely = x[a][1] - x[b][1];
  const double delz = x[a][2] - x[b][2];
  return sqrt(delx * delx + dely * dely + delz * delz);
}

/* ---------------------------------------------------------------------- */

CreateBondsGap::CreateBondsGap(LAMMPS *lmp) :
    Command(lmp), group1bit(0), group2bit(0), btype(0), gapfrac(0.0)
{
}

/* ----------------------------------------------------------------------
   create_bonds/gap group1 group2 btype g [map itype jtype btype] ... [special yes/no]
------------------------------------------------------------------------- */

void CreateBondsGap::command(int narg, char **arg)
{
  if (domain->box_exist == 0) error->all(FLERR, "create_bonds/gap command before simulation box is defined");
  if (atom->molecular != Atom::MOLECULAR)
    error->all(FLERR, "create_bonds/gap needs a molecular atom style with bonds (e.g. bpm/sphere)");
  if (!atom->radius_flag) error->all(FLERR, "create_bonds/gap needs per-atom radius (atom style bpm/sphere)");
  if (narg < 4) error->all(FLERR, "Illegal create_bonds/gap command: expected group1 group2 btype gap");

  const int igroup = group->find(arg[0]);
  if (igroup == -1) error->all(FLERR, "create_bonds/gap: cannot find group ID '{}'", arg[0]);
  group1bit = group->bitmask[igroup];
  const int jgroup = group->find(arg[1]);
  if (jgroup == -1) error->all(FLERR, "create_bonds/gap: cannot find group ID '{}'", arg[1]);
  group2bit = group->bitmask[jgroup];

  btype = utils::inumeric(FLERR, arg[2], false, lmp);
  if (btype <= 0 || btype > atom->nbondtypes)
    error->all(FLERR, "create_bonds/gap: bond type {} is out of range 1-{}", btype, atom->nbondtypes);
  gapfrac = utils::numeric(FLERR, arg[3], false, lmp);
  if (gapfrac < 0.0 || gapfrac > 1.0)
    error->all(FLERR, "create_bonds/gap: gap fraction {} must be in [0, 1]", gapfrac);

  int specialflag = 1, unlockflag = 0;
  // (itype <= jtype) -> bond type; local, so an ERROR below frees it (LAMMPS
  // does not delete a command object whose command() threw)
  std::map<std::pair<int, int>, int> typemap;
  int iarg = 4;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "map") == 0) {
      if (iarg + 4 > narg) error->all(FLERR, "create_bonds/gap: map needs itype jtype btype");
      int it = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      int jt = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      const int bt = utils::inumeric(FLERR, arg[iarg + 3], false, lmp);
      if (it <= 0 || it > atom->ntypes)
        error->all(FLERR, "create_bonds/gap: map atom type {} is out of range 1-{}", it, atom->ntypes);
      if (jt <= 0 || jt > atom->ntypes)
        error->all(FLERR, "create_bonds/gap: map atom type {} is out of range 1-{}", jt, atom->ntypes);
      if (bt <= 0 || bt > atom->nbondtypes)
        error->all(FLERR, "create_bonds/gap: map bond type {} is out of range 1-{}", bt, atom->nbondtypes);
      if (it > jt) std::swap(it, jt);
      typemap[{it, jt}] = bt;
      iarg += 4;
    } else if (strcmp(arg[iarg], "unlock") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "create_bonds/gap: unlock needs yes or no");
      unlockflag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "special") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "create_bonds/gap: special needs yes or no");
      specialflag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else
      error->all(FLERR, "create_bonds/gap: unknown keyword '{}'", arg[iarg]);
  }

  if (force->special_lj[1] != 0.0)
    error->all(FLERR, "create_bonds/gap requires special_bonds lj 1-2 weight 0.0 (as BPM styles do)");
  if (force->pair == nullptr) error->all(FLERR, "create_bonds/gap requires a pair style be defined");

  // largest radius, hence the largest bonding distance (1 + g) (R_I + R_J)
  double maxrad = 0.0;
  for (int i = 0; i < atom->nlocal; i++) maxrad = MAX(maxrad, atom->radius[i]);
  double maxall;
  MPI_Allreduce(&maxrad, &maxall, 1, MPI_DOUBLE, MPI_MAX, world);
  const double rcut = (1.0 + gapfrac) * 2.0 * maxall;

  if ((domain->xperiodic && rcut > domain->xprd) || (domain->yperiodic && rcut > domain->yprd) ||
      (domain->dimension == 3 && domain->zperiodic && rcut > domain->zprd))
    error->all(FLERR,
               "create_bonds/gap: bonding distance {} (largest diameter x (1 + gap)) exceeds a "
               "periodic box length",
               rcut);

  // a user ghost cutoff many orders above the box makes LAMMPS's neighbor
  // binning overflow (a segfault in NBinStandard::bin_atoms, also with stock
  // styles): refuse it here, where this command builds a neighbor list
  const double extent = MAX(domain->xprd, MAX(domain->yprd, domain->zprd));
  if (comm->cutghostuser > 1e6 * (extent + rcut))
    error->all(FLERR,
               "create_bonds/gap: comm_modify cutoff {} is more than 1e6 times the box size {}; LAMMPS's "
               "neighbor bins would overflow",
               comm->cutghostuser, extent);

  // a box orders of magnitude larger than the particles' reach (a typo in a
  // region) makes LAMMPS bin all of it at the neighbor cutoff: gigabytes and
  // minutes before anything happens. Half-cutoff bins per rank, as LAMMPS's
  // default binning; refuse more than 2e8 (about 1 GB of bin arrays)
  {
    double cut = rcut + neighbor->skin;
    if (force->pair) cut = MAX(cut, force->pair->cutforce + neighbor->skin);
    const double bin = 0.5 * cut;
    const double nbins = (domain->xprd / bin + 1.0) * (domain->yprd / bin + 1.0) *
        (domain->dimension == 3 ? domain->zprd / bin + 1.0 : 1.0) / comm->nprocs;
    if (nbins > 2e8)
      error->all(FLERR,
                 "create_bonds/gap: the box {:.6g} x {:.6g} x {:.6g} needs about {:.3g} neighbor bins of {:.3g} "
                 "per rank (more than 2e8); make the box fit the particles or use more ranks",
                 domain->xprd, domain->yprd, domain->zprd, nbins, bin);
  }

  const bigint nbonds_previous = atom->nbonds;

  // the ghost shell must reach the bonding distance: widen it for this command only
  const double cutghost_saved = comm->cutghostuser;
  comm->cutghostuser = MAX(cutghost_saved, rcut + neighbor->skin);
  auto req = neighbor->add_request(this, "create_bonds/gap", NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL);
  req->set_cutoff(rcut + neighbor->skin);
  lmp->init();

  if (domain->triclinic) domain->x2lamda(atom->nlocal);
  domain->pbc();
  domain->reset_box();
  comm->setup();
  if (neighbor->style) neighbor->setup_bins();
  comm->exchange();
  comm->borders();
  if (domain->triclinic) domain->lamda2x(atom->nlocal + atom->nghost);
  neighbor->build(1);
  auto list = neighbor->find_list(this);
  neighbor->build_one(list);

  tagint *tag = atom->tag;
  int *mask = atom->mask;
  int *type = atom->type;
  double **x = atom->x;
  double *radius = atom->radius;
  int *num_bond = atom->num_bond;
  int **bond_type = atom->bond_type;
  tagint **bond_atom = atom->bond_atom;
  const int newton_bond = force->newton_bond;
  const int nlocal = atom->nlocal;

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj];
      const int special = sbmask(j);
      j &= NEIGHMASK;
      if (special) continue;    // already bonded (1-2 neighbour)
      if (tag[i] == tag[j]) continue;
      const int ok = ((mask[i] & group1bit) && (mask[j] & group2bit)) ||
          ((mask[i] & group2bit) && (mask[j] & group1bit));
      if (!ok) continue;

      const double r = pair_distance(x, tag, i, j);
      const double dmean = radius[i] + radius[j];
      if (r - dmean > gapfrac * dmean) continue;

      int bt = btype;
      if (!typemap.empty()) {
        const auto it = typemap.find({MIN(type[i], type[j]), MAX(type[i], type[j])});
        if (it != typemap.end()) bt = it->second;
      }

      if (!newton_bond || tag[i] < tag[j]) {
        if (num_bond[i] == atom->bond_per_atom)
          error->one(FLERR,
                     "create_bonds/gap: atom {} exceeded the bonds-per-atom limit of {}; raise "
                     "extra/bond/per/atom",
                     tag[i], atom->bond_per_atom);
        bond_type[i][num_bond[i]] = bt;
        bond_atom[i][num_bond[i]] = tag[j];
        num_bond[i]++;
      }
    }
  }
  if (unlockflag) unlock(list);
  comm->cutghostuser = cutghost_saved;
  neighbor->init();

  bigint nbonds = 0;
  for (int i = 0; i < nlocal; i++) nbonds += num_bond[i];
  MPI_Allreduce(&nbonds, &atom->nbonds, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (!newton_bond) atom->nbonds /= 2;
  const bigint nadd = atom->nbonds - nbonds_previous;

  // mean coordination number of the atoms in the two groups
  bigint ncount = 0, nbond_of_group = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & (group1bit | group2bit))) continue;
    ncount++;
    nbond_of_group += num_bond[i];
  }
  bigint all[2], mine[2] = {ncount, nbond_of_group};
  MPI_Allreduce(mine, all, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  // with newton_bond on, each bond is stored once: count its two ends
  const double coord = all[0] ? (newton_bond ? 2.0 : 1.0) * (double) all[1] / (double) all[0] : 0.0;

  if (comm->me == 0)
    utils::logmesg(lmp,
                   "create_bonds/gap: added {} bonds (gap <= {} x mean diameter), new total = {}, "
                   "mean coordination number = {:.4f}\n",
                   nadd, gapfrac, atom->nbonds, coord);

  if (specialflag) {
    Special special(lmp);
    special.build();
  }
}

/* ----------------------------------------------------------------------
   unlock: shrink each sphere of the groups so that no pair overlaps.
   The full list gives every owned sphere all its neighbours (owned and
   ghost), so each rank computes its own spheres' largest overlap from the
   radii before any is changed; the ghosts get the new radii at the next
   setup (comm->borders). Masses are kept: the bulk density stays, the
   sphere density rises by (R / R')^3.
------------------------------------------------------------------------- */

void CreateBondsGap::unlock(NeighList *list)
{
  const int groupbits = group1bit | group2bit;
  tagint *tag = atom->tag;
  int *mask = atom->mask;
  double **x = atom->x;
  double *radius = atom->radius;
  const int nlocal = atom->nlocal;

  std::vector<double> shrink(nlocal, 0.0);
  double maxrel = 0.0;    // largest overlap / (R_I + R_J)
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if (!(mask[i] & groupbits)) continue;
    int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (tag[i] == tag[j]) continue;
      const double dsum = radius[i] + radius[j];
      const double delta = dsum - pair_distance(x, tag, i, j);
      if (delta <= 0.0) continue;
      maxrel = MAX(maxrel, delta / dsum);
      // both shrink (both in the groups): half each; else i takes all of it
      const double need = (mask[j] & groupbits) ? 0.5 * delta : delta;
      shrink[i] = MAX(shrink[i], need);
    }
  }

  double vol_before = 0.0, vol_after = 0.0, maxshrink = 0.0;
  bigint nshrunk = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbits)) continue;
    const double r = radius[i];
    if (shrink[i] >= r)
      error->one(FLERR,
                 "create_bonds/gap unlock: atom {} would shrink by {} m, its whole radius {} m (overlaps this deep "
                 "are not a packing)",
                 tag[i], shrink[i], r);
    vol_before += r * r * r;
    if (shrink[i] > 0.0) {
      radius[i] = r - shrink[i];
      nshrunk++;
      maxshrink = MAX(maxshrink, shrink[i] / r);
    }
    vol_after += radius[i] * radius[i] * radius[i];
  }
  double vsum[2] = {vol_before, vol_after}, vall[2];
  MPI_Allreduce(vsum, vall, 2, MPI_DOUBLE, MPI_SUM, world);
  double mx[2] = {maxrel, maxshrink}, mxall[2];
  MPI_Allreduce(mx, mxall, 2, MPI_DOUBLE, MPI_MAX, world);
  bigint nall;
  MPI_Allreduce(&nshrunk, &nall, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "create_bonds/gap: unlock: {} spheres shrunk (largest overlap {:.4g} of the pair's "
                   "R_I + R_J, largest shrink {:.4g} of a radius), solid volume of the groups {:+.4g}%\n",
                   nall, mxall[0], mxall[1], vall[0] > 0.0 ? 100.0 * (vall[1] / vall[0] - 1.0) : 0.0);
}
