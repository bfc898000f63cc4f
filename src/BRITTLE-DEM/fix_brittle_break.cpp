/* ----------------------------------------------------------------------
   BRITTLE-DEM: fix brittle/break (see fix_brittle_break.h)
------------------------------------------------------------------------- */

#include "fix_brittle_break.h"

#include "atom.h"
#include "bond_brittle.h"
#include "brittle_contact_law.h"
#include "brittle_check_skip.h"
#include "brittle_crossing.h"
#include "brittle_disk_pairs.h"
#include "brittle_lattice_factor.h"
#include "brittle_pair_criterion.h"
#include "brittle_state.h"
#include "brittle_timestep.h"
#include "brittle_tip_track.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_brittle_continue.h"
#include "fix_brittle_state.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "output.h"
#include "update.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unordered_map>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace BrittleDEM;

namespace {
constexpr int PACK = 15;    // doubles per rupture in the all-gather
// pairs track: a bond strain above this at the first setup means a loaded lattice
constexpr double LOADED_STRAIN = 1.0e-8;

// the loads that broken bonds' ends lose, summed per owned disk (in the order
// the disks first come), each end's times weight(end); entry: the disk's
// first end's entry(end)
struct DiskLoads {
  int k, entry;
  double fx, fy, torque;
};

template <class Ends, class Weight, class Entry>
std::vector<DiskLoads> summed_per_disk(const Ends &ends, Weight weight, Entry entry)
{
  std::vector<DiskLoads> out;
  std::unordered_map<int, size_t> at;
  for (const auto &e : ends) {
    const auto found = at.emplace(e.k, out.size());
    if (found.second) out.push_back({e.k, entry(e), 0.0, 0.0, 0.0});
    DiskLoads &d = out[found.first->second];
    const double w = weight(e);
    d.fx += w * e.loads.fx;
    d.fy += w * e.loads.fy;
    d.torque += w * e.loads.torque;
  }
  return out;
}
BondSample sample(const BondBrittle::DiskBond &b)
{
  return {b.ex, b.ey, b.N, b.T, b.dn, b.dt};
}
// owned disk k's sample of its intact bond to partner (nullptr if none)
const BondBrittle::DiskBond *intact_sample(const BondBrittle *bond, const tagint *tag, int k, tagint partner)
{
  const BondBrittle::DiskBond *bonds;
  const int n = bond->sampled_bonds(k, bonds);
  for (int m = 0; m < n; m++)
    if (tag[bonds[m].partner] == partner && !bonds[m].broken) return &bonds[m];
  return nullptr;
}
}    // namespace

/* ----------------------------------------------------------------------
   fix ID group brittle/break N kic K [kic/type T K] [lattice_factor none|auto|A] [rule all|worst]
       [contact yes|no] [pairs intact|any|tip|track] [tip_domain R_IN R_OUT] [tip_integral straight|kinked|kinked/t]
       [timing auto|crossing|check]
       [skip auto|no|yes] [file FILE] [file/mode auto|new|continue]
------------------------------------------------------------------------- */

FixBrittleBreak::FixBrittleBreak(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), kic(nullptr), kic_eff(nullptr), factor_value(0.0), rule(ALL), contact(1), pairs(PairSet::TIP),
    timing(TIMING_UNSET), file_mode(FILE_AUTO), restarted(false), lattice_checked(false), record(nullptr), bond(nullptr),
    peratom(nullptr), reference(nullptr), reference_set(false), last_ratios(nullptr), last_check(-1), skip_keyword(SKIP_AUTO), skip(0), skip_ready(false), change_weight(1.0), checks_skipped(0), ratios_step(-1), decided_step(-1),
    released_total(0.0), released_before(0.0), break_step(-1)
{
  if (narg < 6)
    error->all(FLERR, "Illegal fix brittle/break command: expected "
                      "'fix ID group brittle/break N kic K [keyword value ...]'");
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery < 1) BrittleHost::all(error, FLERR, "Fix brittle/break: N = {} must be >= 1", nevery);

  const int ntypes = atom->nbondtypes;
  if (ntypes < 1) error->all(FLERR, "Fix brittle/break: the system has no bond types");
  memory->create(kic, ntypes + 1, "brittle/break:kic");
  memory->create(kic_eff, ntypes + 1, "brittle/break:kic_eff");
  for (int t = 0; t <= ntypes; t++) kic[t] = kic_eff[t] = -1.0;

  const char *file = nullptr;
  int iarg = 4;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    auto need = [&](int n) {
      if (iarg + n >= narg) BrittleHost::all(error, FLERR, "Fix brittle/break: keyword {} needs {} value(s)", key, n);
    };
    // the keyword's yes (1) or no (0)
    auto yes_no = [&]() -> int {
      if (strcmp(arg[iarg + 1], "yes") == 0) return 1;
      if (strcmp(arg[iarg + 1], "no") != 0)
        BrittleHost::all(error, FLERR, "Fix brittle/break: {} must be yes or no, got {}", key, arg[iarg + 1]);
      return 0;
    };
    if (key == "kic") {
      need(1);
      const double v = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(v > 0.0) || !std::isfinite(v))
        BrittleHost::all(error, FLERR, "Fix brittle/break: kic = {} must be finite and > 0", arg[iarg + 1]);
      for (int t = 1; t <= ntypes; t++) kic[t] = v;
      iarg += 2;
    } else if (key == "kic/type") {
      need(2);
      int lo, hi;
      utils::bounds(FLERR, arg[iarg + 1], 1, ntypes, lo, hi, error);
      const double v = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(v > 0.0) || !std::isfinite(v))
        BrittleHost::all(error, FLERR, "Fix brittle/break: kic/type value {} must be finite and > 0", arg[iarg + 2]);
      for (int t = lo; t <= hi; t++) kic[t] = v;
      iarg += 3;
    } else if (key == "lattice_factor") {
      need(1);
      if (strcmp(arg[iarg + 1], "none") == 0) factor_value = 1.0;
      else if (strcmp(arg[iarg + 1], "auto") == 0) factor_value = 0.0;
      else {
        factor_value = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        if (!(factor_value > 0.0 && factor_value <= 2.0))
          BrittleHost::all(error, FLERR, "Fix brittle/break: lattice_factor {} must be none, auto or a value in "
                            "(0, 2]", arg[iarg + 1]);
      }
      iarg += 2;
    } else if (key == "rule") {
      need(1);
      if (strcmp(arg[iarg + 1], "all") == 0) rule = ALL;
      else if (strcmp(arg[iarg + 1], "worst") == 0) rule = WORST;
      else BrittleHost::all(error, FLERR, "Fix brittle/break: rule must be all or worst, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "contact") {
      need(1);
      contact = yes_no();
      iarg += 2;
    } else if (key == "pairs") {
      need(1);
      if (strcmp(arg[iarg + 1], "intact") == 0) pairs = PairSet::INTACT;
      else if (strcmp(arg[iarg + 1], "any") == 0) pairs = PairSet::ANY;
      else if (strcmp(arg[iarg + 1], "tip") == 0) pairs = PairSet::TIP;
      else if (strcmp(arg[iarg + 1], "track") == 0) pairs = PairSet::TRACK;
      else
        BrittleHost::all(error, FLERR, "Fix brittle/break: pairs must be intact, any, tip or track, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "tip_domain") {
      need(2);
      tip_size.r_in = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      tip_size.r_out = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (tip_size.r_in <= 0.0 || tip_size.r_out <= tip_size.r_in)
        BrittleHost::all(error, FLERR, "Fix brittle/break: tip_domain needs 0 < r_in < r_out (in disk diameters), got {} {}",
                   arg[iarg + 1], arg[iarg + 2]);
      iarg += 3;
    } else if (key == "tip_integral") {
      need(1);
      const std::string v = arg[iarg + 1];
      if (v != "straight" && v != "kinked" && v != "kinked/t")
        BrittleHost::all(error, FLERR, "Fix brittle/break: tip_integral must be straight, kinked or kinked/t, got {}", v);
      tip_size.kinked = v != "straight";
      tip_size.t_term = v == "kinked/t";
      iarg += 2;
    } else if (key == "timing") {
      need(1);
      if (strcmp(arg[iarg + 1], "check") == 0) timing = AT_CHECK;
      else if (strcmp(arg[iarg + 1], "crossing") == 0) timing = AT_CROSSING;
      else if (strcmp(arg[iarg + 1], "auto") == 0) timing = TIMING_UNSET;
      else BrittleHost::all(error, FLERR, "Fix brittle/break: timing must be auto, crossing or check, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "skip") {
      need(1);
      if (strcmp(arg[iarg + 1], "auto") == 0) skip_keyword = SKIP_AUTO;
      else if (strcmp(arg[iarg + 1], "yes") == 0) skip_keyword = SKIP_YES;
      else if (strcmp(arg[iarg + 1], "no") == 0) skip_keyword = SKIP_NO;
      else BrittleHost::all(error, FLERR, "Fix brittle/break: skip must be auto, yes or no, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "file") {
      need(1);
      file = arg[iarg + 1];
      iarg += 2;
    } else if (key == "file/mode") {
      need(1);
      if (strcmp(arg[iarg + 1], "auto") == 0) file_mode = FILE_AUTO;
      else if (strcmp(arg[iarg + 1], "new") == 0) file_mode = FILE_NEW;
      else if (strcmp(arg[iarg + 1], "continue") == 0) file_mode = FILE_CONTINUE;
      else
        BrittleHost::all(error, FLERR, "Fix brittle/break: file/mode must be auto, new or continue, got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else
      BrittleHost::all(error, FLERR, "Fix brittle/break: unknown keyword {}", key);
  }
  for (int t = 1; t <= ntypes; t++)
    if (kic[t] <= 0.0)
      BrittleHost::all(error, FLERR, "Fix brittle/break: no K_IC for bond type {}: use kic or kic/type", t);
  // rule worst breaks one bond per check, whenever the others crossed: it
  // keeps the check's timing
  if (timing == TIMING_UNSET) timing = rule == ALL ? AT_CROSSING : AT_CHECK;
  if (timing == AT_CROSSING && rule == WORST)
    error->all(FLERR, "Fix brittle/break: timing crossing needs rule all (rule worst breaks one bond per "
                      "check, however long ago the others crossed K_IC): use timing check");

  // skip's bound reads the pairs of intact bonds (brittle_check_skip.h)
  if (skip_keyword == SKIP_YES && !skip_bound_applies())
    error->all(FLERR, "Fix brittle/break: skip yes needs pairs intact or tip (the bound that proves a check "
                      "finds nothing holds for the pairs of intact bonds and the tip pairs that read them)");
  // auto: so far as this fix alone decides (init settles the rest)
  skip = skip_keyword == SKIP_YES || (skip_keyword == SKIP_AUTO && skip_bound_applies());
  if (file && strcmp(file, "none") != 0) record_path = file;    // decks may pass -var through
  vector_flag = 1;
  size_vector = 6;
  restart_global = 1;
  global_freq = nevery;
  extvector = 0;
  peratom_flag = 1;
  size_peratom_cols = 2;
  peratom_freq = nevery;
  if (pairs == PairSet::TRACK) tips.reset(new BrittleTipTrack(lmp, tip_size));
  restart_peratom = (tips || timing == AT_CROSSING) ? 1 : 0;
  grow_arrays(atom->nmax);
  atom->add_callback(BrittleHost::GROW);
  if (restart_peratom) atom->add_callback(BrittleHost::RESTART);
  for (int i = 0; i < atom->nmax; i++) {
    peratom[i][0] = peratom[i][1] = 0.0;
    if (last_ratios) std::fill(last_ratios[i], last_ratios[i] + CROSSING_COLUMNS, 0.0);
  }
  for (double &s : stats) s = 0.0;
}

FixBrittleBreak::~FixBrittleBreak()
{
  atom->delete_callback(id, BrittleHost::GROW);
  if (restart_peratom) atom->delete_callback(id, BrittleHost::RESTART);
  memory->destroy(reference);
  memory->destroy(last_ratios);
  memory->destroy(kic);
  memory->destroy(kic_eff);
  memory->destroy(peratom);
  if (record) fclose(record);
}

int FixBrittleBreak::setmask()
{
  // skip under timing crossing: the ratios of a skipped check before the
  // atoms are reordered (pre_exchange)
  return END_OF_STEP | (skip && timing == AT_CROSSING ? PRE_EXCHANGE : 0);
}

void FixBrittleBreak::init()
{
  bond = BondBrittle::of(lmp);
  if (!bond) error->all(FLERR, "Fix brittle/break requires bond_style brittle");
  bond->request_samples(nevery);    // the criterion reads the bonds of the force computation of its steps
  // skip auto: the bound holds for the pairs of intact bonds and tip pairs
  // (as yes), and skips where no other fix brittle/break checks these bonds
  if (skip_keyword == SKIP_AUTO) {
    int breaking = 0;
    for (int f = 0; f < modify->nfix; f++) breaking += dynamic_cast<FixBrittleBreak *>(modify->fix[f]) != nullptr;
    skip = skip_bound_applies() && breaking == 1;
  }
  if (skip) {
    // the bond style keeps one reference of the bonds' changes: one skipping fix
    for (int f = 0; f < modify->nfix; f++) {
      auto *other = dynamic_cast<FixBrittleBreak *>(modify->fix[f]);
      if (other && other != this && other->skips_checks())
        BrittleHost::all(error, FLERR, "Fix brittle/break {}: skip yes in one fix brittle/break only (fix {} "
                                       "skips too): the bound's reference of the bonds is the bond style's", id,
                         other->id);
    }
    // D weighs dt as the growth of type 1's pairs does (any weight is a bound)
    const ContactStiffness unit = bond->unit_stiffness_of(1);
    const PairConstants c = pair_constants(1.0, 1.0, bond->youngs_modulus(1), bond->poisson_ratio(1));
    change_weight = change_weight_of(c, unit.kn, unit.kt);
    bond->track_changes(change_weight);
  }
  // the criterion: K_tt / alpha >= K_IC, alpha of the lattice (MODEL.md 6)
  for (int t = 1; t <= atom->nbondtypes; t++) {
    const double alpha = factor_value > 0.0 ? factor_value : lattice_factor(bond->poisson_ratio(t));
    kic_eff[t] = alpha * kic[t];
  }
  if (!record_path.empty() && !record && comm->me == 0) open_record();
  if (tips) {
    // ghosts out to where the tips read the lattice, and their data each check
    state.bind(lmp);
    comm_forward = BrittleTipTrack::comm_size(state.nslots);
    double dmax = 0.0, all = 0.0;
    for (int i = 0; i < atom->nlocal; i++) dmax = std::max(dmax, 2.0 * atom->radius[i]);
    MPI_Allreduce(&dmax, &all, 1, MPI_DOUBLE, MPI_MAX, world);
    const double need = tips->ghost_cutoff(all);
    if (comm->cutghostuser < need) {
      if (comm->me == 0)
        utils::logmesg(lmp, "Fix brittle/break: pairs track reads the lattice up to {:.6g} from a tip: "
                            "comm cutoff raised from {:.6g} to {:.6g}\n", need, comm->cutghostuser, need);
      comm->cutghostuser = need;
    }
  }
}

/* ----------------------------------------------------------------------
   the rupture file, opened at the first init, once restart() has told
   whether this run continues one from a restart file. Continuing keeps
   the records up to the present step (those beyond it belong to the run
   past the checkpoint, e.g. one that was killed) and appends to them.
------------------------------------------------------------------------- */

void FixBrittleBreak::open_record()
{
  const char *name = record_path.c_str();
  const bool keep = file_mode == FILE_CONTINUE || (file_mode == FILE_AUTO && restarted);
  long kept = 0, dropped = 0;
  if (keep) {
    if (FILE *old = fopen(name, "r")) {
      const std::string tmp = record_path + ".tmp";
      FILE *out = fopen(tmp.c_str(), "w");
      if (!out) BrittleHost::one(error, FLERR, "Fix brittle/break: cannot write {}", tmp);
      char line[1024];
      while (fgets(line, sizeof(line), old)) {
        const bool comment = line[0] == '#';
        if (!comment && std::strtoll(line, nullptr, 10) > update->ntimestep) {
          dropped++;
          continue;
        }
        kept += !comment;
        fputs(line, out);
      }
      fclose(old);
      fclose(out);
      if (std::rename(tmp.c_str(), name) != 0)
        BrittleHost::one(error, FLERR, "Fix brittle/break: cannot replace rupture file {}", name);
      record = fopen(name, "a");
    }
  }
  if (!record) {
    record = fopen(name, "w");
    if (record)
      fputs("# BRITTLE-DEM ruptures: step id1 id2 xmid ymid K_tt K_tt/K_IC disk other\n"
            "# disk: the disk of the pair that reached K_IC; other: the partner of its other bond\n",
            record);
  }
  if (!record) BrittleHost::one(error, FLERR, "Fix brittle/break: cannot open rupture file {}", name);
  if (keep)
    utils::logmesg(lmp, "Fix brittle/break: rupture file {} continued at step {}: {} records "
                        "kept, {} later ones dropped\n", name, update->ntimestep, kept, dropped);
}

// outputs at the start of a run, without breaking
void FixBrittleBreak::setup(int)
{
  if (FixBrittleState *store = FixBrittleState::of(lmp)) {
    // a data file's pairs track and timing crossing state, if it had them
    if (!restarted && !(tips && reference_set)) store->hand_over_break(this);
    // its released energy for this fix ID, at the first run after read_data
    double released_read;
    if (store->take_released(id, released_read)) restore_released(released_read);
  }
  if (tips && !reference_set) set_reference();
  if (tips) {
    // a pre-crack's tips start from its ends (brittle/crack)
    tips->add_missing_lines(bond->precrack_tips());
    tips->invalidate();
  }
  // skip's ratios of a skipped step (timing crossing) come from the bond's
  // samples of the step before: they must be this fix's steps
  if (skip && timing == AT_CROSSING && !bond->samples_only_every(nevery)) {
    if (skip_keyword == SKIP_AUTO) skip = 0;
    else
      error->all(FLERR, "Fix brittle/break: skip yes with timing crossing needs the bonds sampled at this fix's "
                        "steps only, but another fix brittle/break checks at another interval: give them the "
                        "same N, or use timing check");
  }
  rebook_at_run_start();
  skip_ready = false;    // until this check sets the bound
  check(Pass::SETUP);
  if (!lattice_checked) warn_about_lattice();    // once: the pre-crack is in by then
  lattice_checked = true;
}

/* ----------------------------------------------------------------------
   counts of owned disk k's bonds from the state, which keeps the bonds
   dropped from the topology (once each, on the smaller ID): broken, or
   intact if they still act (delete_bonds turns bonds off: type <= 0)
------------------------------------------------------------------------- */

void FixBrittleBreak::count_slots(int k, double *counts)
{
  const tagint me = atom->tag[k];
  const int nbond = atom->num_bond[k];
  const int *type = atom->bond_type[k];
  bool any_off = false;
  for (int m = 0; m < nbond; m++) any_off |= type[m] <= 0;
  int nbonds = 0, nbroken = 0, mine[2] = {0, 0};
  for (int q = 0; q < state.nslots; q++) {
    const tagint p = state.partner(k, q);
    if (p == 0) continue;
    const int broken = (state.flags(k, q) & BrittleState::BROKEN) ? 1 : 0;
    bool off = false;
    if (any_off && !broken)
      for (int m = 0; m < nbond; m++)
        if (atom->bond_atom[k][m] == p) off = type[m] <= 0;
    if (off) continue;    // neither intact nor broken: the user turned it off
    nbonds++;
    nbroken += broken;
    mine[broken] += me < p || p == BrittleState::GONE_PARTNER;    // each bond once
  }
  counts[0] += mine[0];    // whole numbers: the same sums in any order
  counts[1] += mine[1];
  if (nbonds > 0) peratom[k][1] = (double) nbroken / nbonds;
}

// whether owned disk k's copy of its bond to partner is broken now: another
// fix brittle/break may have broken it since the forces were sampled
bool FixBrittleBreak::broken_now(int k, tagint partner) const
{
  const int s = state.find(k, partner);
  return s >= 0 && (state.flags(k, s) & BrittleState::BROKEN);
}

/* ----------------------------------------------------------------------
   lattices the criterion cannot serve, told at setup: bonds in no pair of
   adjacent bonds at either end (a disk with one bond, a chain) never
   break; more than 6 bonds, or two bonds pointing the same way, mean
   overlapping or duplicate atoms
------------------------------------------------------------------------- */

void FixBrittleBreak::warn_about_lattice()
{
  const tagint *tag = atom->tag;
  std::vector<tagint> lonely;    // (disk, partner): the bond is in no pair at this disk
  long crowded = 0, overlapping = 0;
  tagint crowded_id = 0, overlap_id = 0;
  int most = 0;
  for (int k = 0; k < atom->nlocal; k++) {
    if (!(atom->mask[k] & groupbit)) continue;
    const BondBrittle::DiskBond *bonds;
    const int n = bond->sampled_bonds(k, bonds);
    if (n > 6) {
      crowded++;
      crowded_id = tag[k];
      most = std::max(most, n);
    }
    int order[MAX_DISK_BONDS];
    const int nb = sort_by_angle(bonds, n, order);
    for (int q = 0; q < nb && nb > 1; q++)
      if (gap_between(bonds[order[q]], bonds[order[(q + 1) % nb]]) < 0.5 * ADJACENT_TOLERANCE) {
        overlapping++;
        overlap_id = tag[k];
      }
    bool paired[MAX_DISK_BONDS] = {false};
    for_each_pair(bonds, n, pairs, [&](int q) { return tag[bonds[q].partner]; },
                  [&](int i, int j, int, int) { paired[i] = paired[j] = true; });
    for (int q = 0; q < std::min(n, MAX_DISK_BONDS); q++)
      if (!paired[q] && !bonds[q].broken) {
        lonely.push_back(tag[k]);
        lonely.push_back(tag[bonds[q].partner]);
      }
  }
  // a bond never breaks if it is in no pair at both of its ends
  const int nmine = (int) lonely.size();
  std::vector<int> sizes(comm->nprocs), offsets(comm->nprocs, 0);
  MPI_Allgather(&nmine, 1, MPI_INT, sizes.data(), 1, MPI_INT, world);
  for (int p = 1; p < comm->nprocs; p++) offsets[p] = offsets[p - 1] + sizes[p - 1];
  std::vector<tagint> all(offsets.back() + sizes.back());
  MPI_Allgatherv(lonely.data(), nmine, MPI_LMP_TAGINT, all.data(), sizes.data(), offsets.data(),
                 MPI_LMP_TAGINT, world);
  std::vector<std::pair<tagint, tagint>> ends;
  for (size_t q = 0; q < all.size(); q += 2) ends.emplace_back(all[q], all[q + 1]);
  std::sort(ends.begin(), ends.end());
  bigint never = 0;
  std::pair<tagint, tagint> example{0, 0};
  for (const auto &e : ends)
    if (e.first < e.second && std::binary_search(ends.begin(), ends.end(), std::make_pair(e.second, e.first))) {
      if (!never) example = e;
      never++;
    }

  double mine[3] = {(double) crowded, (double) overlapping, (double) most}, sum[3];
  MPI_Allreduce(mine, sum, 2, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&mine[2], &sum[2], 1, MPI_DOUBLE, MPI_MAX, world);
  tagint ids[2] = {crowded_id, overlap_id}, top[2];
  MPI_Allreduce(ids, top, 2, MPI_LMP_TAGINT, MPI_MAX, world);
  if (comm->me != 0) return;
  if (never)
    BrittleHost::warning(error, FLERR, 
                   "Fix brittle/break: {} bonds (e.g. {}-{}) are in no pair of adjacent bonds (60 "
                   "degrees apart) at either end, so the criterion never breaks them: a disk with "
                   "a single bond, a chain, or a dangling disk",
                   never, example.first, example.second);
  if (sum[0] > 0)
    BrittleHost::warning(error, FLERR, 
                   "Fix brittle/break: {} disks (e.g. {}) have more than 6 bonds (up to {}): the "
                   "criterion assumes the hexagonal lattice's 6 neighbours; are atoms overlapping "
                   "or duplicated?",
                   (bigint) sum[0], top[0], (int) sum[2]);
  if (sum[1] > 0)
    BrittleHost::warning(error, FLERR, 
                   "Fix brittle/break: {} pairs of bonds of a disk (e.g. disk {}) point the same "
                   "way (within {:.0f} degrees): overlapping or duplicate atoms",
                   (bigint) sum[1], top[1], 0.5 * ADJACENT_TOLERANCE * 180.0 / PI);
}

void FixBrittleBreak::end_of_step()
{
  decided_step = update->ntimestep;
  if (skip && skip_ready) {
    if (check_can_be_skipped()) {
      checks_skipped++;
      stats[2] = 0.0;
      stats[5] = (double) checks_skipped;
      return;
    }
    // the check before this one was left out: its ratios, as it would have kept them
    if (timing == AT_CROSSING) keep_skipped_ratios(update->ntimestep - nevery, true);
  }
  check(Pass::CHECK);
}

// how much skip saved, told at the end of each run
void FixBrittleBreak::post_run()
{
  if (skip && update->nsteps > 0 && comm->me == 0)
    utils::logmesg(lmp, "Fix brittle/break {}: skip left out {} checks so far (each provably finding no bond at K_IC)\n",
                   id, checks_skipped);
}

/* ----------------------------------------------------------------------
   skip (brittle_check_skip.h): whether this step's check provably finds
   nothing. Not at a step with output, whose thermo and dumps read the
   ratios; not once the bond list was rebuilt since the last check.
------------------------------------------------------------------------- */

bool FixBrittleBreak::check_can_be_skipped()
{
  BondChange change;
  double mine[3] = {0.0, 0.0, 0.0}, all[3];
  if (bond->changes_now(change)) {
    mine[0] = change.d;
    mine[1] = change.angle;
  } else {
    mine[2] = 1.0;
  }
  if (output->next == update->ntimestep) mine[2] = 1.0;
  MPI_Allreduce(mine, all, 3, MPI_DOUBLE, MPI_MAX, world);
  if (all[2] > 0.0) return false;
  change.d = all[0];
  change.angle = all[1];
  return skip_is_safe(skip_bound, change);
}

// timing crossing: the ratios of the skipped check at step (of this run, or
// its first step, whose samples are the setup's: a run continued from a step
// whose check was left out), from the samples of that step (the previous
// ones, or the last ones), unless a check has kept later ones
void FixBrittleBreak::keep_skipped_ratios(bigint step, bool previous)
{
  if (step < update->firststep || last_check >= step) return;
  const bigint have = previous ? bond->previous_sample_step() : bond->sample_step();
  if (have != step)
    BrittleHost::all(error, FLERR, "Fix brittle/break: skip yes lost the samples of step {} that timing crossing "
                     "needs (samples of step {}): please report this", step, have);
  if (previous) bond->swap_sample_buffers();
  check(Pass::RATIOS_OF, step);
  if (previous) bond->swap_sample_buffers();
}

// before atoms move between ranks or are sorted: a skipped check's ratios
// while the samples still match the atoms (skip with timing crossing)
void FixBrittleBreak::pre_exchange()
{
  if (!skip || !skip_ready || timing != AT_CROSSING) return;
  const bigint step = bond->sample_step();
  if (step < update->ntimestep && step % nevery == 0) keep_skipped_ratios(step, false);
}

/* ----------------------------------------------------------------------
   the pairs of owned disk k, its n sampled bonds: their largest ratio;
   the bonds over the limit (allow_break) go to mine, and, if now is
   given, each bond's largest ratio of the pairs it is in to now[]
------------------------------------------------------------------------- */

double FixBrittleBreak::check_disk(int k, const BondBrittle::DiskBond *bonds, int n, bool allow_break,
                                   std::vector<Rupture> &mine, double *now, PairCache &cache,
                                   DiskBound *bound)
{
  const tagint *tag = atom->tag;
  double **x = atom->x;
  auto tag_of = [&](int q) { return tag[bonds[q].partner]; };
  auto sample_of = [&](int q) { return sample(bonds[q]); };
  const double d = 2.0 * atom->radius[k];
  // the pair constants of the last disk diameter and bond type, reused while they hold
  auto constants_of = [&](int ci) -> const PairConstants & {
    const BondBrittle::DiskBond &c = bonds[ci];
    if (c.type != cache.type || c.h != cache.h || d != cache.d) {
      cache.constants = pair_constants(d, c.h, bond->youngs_modulus(c.type), bond->poisson_ratio(c.type));
      cache.inv_kic = 1.0 / kic_eff[c.type];
      cache.type = c.type;
      cache.h = c.h;
      cache.d = d;
      cache.version++;
    }
    return cache.constants;
  };
  double disk_max = 0.0;    // the largest ratio of the disk's pairs, kept in a register
  // skip: the range of the disk's bond stiffnesses, for the bound's growth,
  // which is computed again only when the pair constants change
  double kn_lo = 1e300, kn_hi = 0.0, kt_lo = 1e300, kt_hi = 0.0;
  PairGrowth growth{0.0, 0.0};
  int growth_version = -1;
  if (bound)
    for (int q = 0; q < n; q++) {
      const ContactStiffness unit = bond->unit_stiffness_of(bonds[q].type);
      kn_lo = std::min(kn_lo, unit.kn * bonds[q].h);
      kn_hi = std::max(kn_hi, unit.kn * bonds[q].h);
      kt_lo = std::min(kt_lo, unit.kt * bonds[q].h);
      kt_hi = std::max(kt_hi, unit.kt * bonds[q].h);
    }
  for_each_pair_stress(bonds, n, pairs, tag_of, sample_of, constants_of, [&](int i, int j, int ci, int oi,
                                                                            const PairStress &p) {
    if (tips && tips->entered(k, bonds[i].partner, bonds[j].partner)) return;
    const BondBrittle::DiskBond &c = bonds[ci], &o = bonds[oi];
    constants_of(ci);    // inv_kic of this pair's bond type
    const double ratio = p.K_tt * cache.inv_kic;
    disk_max = std::max(disk_max, ratio);
    if (bound) {
      const double scale = cache.constants.k_factor * cache.inv_kic;
      if (bonds[i].broken || bonds[j].broken) bound->add_tip(p, scale);
      else {
        if (growth_version != cache.version) {
          growth = pair_growth(cache.constants, kn_lo, kn_hi, kt_lo, kt_hi, change_weight);
          growth_version = cache.version;
        }
        bound->add_intact(p, scale, growth);
      }
    }
    if (now) {
      now[i] = std::max(now[i], ratio);
      now[j] = std::max(now[j], ratio);
    }
    if (allow_break && ratio >= 1.0 && !broken_now(k, tag[c.partner])) {
      const tagint ta = tag[k], tb = tag[c.partner];
      const double released = rupture_release(c.N, c.T, c.dn, c.dt);
      mine.push_back({std::min(ta, tb), std::max(ta, tb), ratio, p.K_tt,
                      0.5 * (x[k][0] + x[c.partner][0]), 0.5 * (x[k][1] + x[c.partner][1]),
                      tag[k], tag[o.partner], released, false, {0.0, 0.0, 0.0, 0.0}, 0.0});
    }
  });
  return disk_max;
}

/* ----------------------------------------------------------------------
   evaluate every pair of adjacent intact bonds of every disk in the group
------------------------------------------------------------------------- */

void FixBrittleBreak::check(Pass pass, bigint step)
{
  const bool allow_break = pass == Pass::CHECK;
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;

  state.bind(lmp);
  std::vector<Rupture> mine;
  PairCache cache;
  double counts[3] = {0.0, 0.0, 0.0};    // intact, broken, max ratio
  // pairs track: the tips first; the disks near one, and the pairs of a
  // triangle a crack has entered, are theirs (as in brittle/quasistatic)
  if (tips) tips->prepare(this, state, reference);
  // timing crossing: each bond's ratio now (the largest of the pairs it is in
  // at the disk) against the last check's gives its crossing time. A check
  // keeps its ratios unless this step was checked before; a setup's check
  // only when none are known, so that a setup between checks (after a
  // restart or a data file, or a second run) leaves the last check's and the
  // run continues as if unsplit
  const bool at_crossing = timing == AT_CROSSING;
  const bool retro = pass == Pass::RATIOS_OF;
  const bool keep = at_crossing && pass != Pass::READ_ONLY &&
      (retro || (allow_break ? last_check != update->ntimestep : last_check < 0));
  // skip: the bound this check leaves for the steps after it
  const bool bound_now = skip && (pass == Pass::CHECK || pass == Pass::SETUP);
  CheckBound bound;
  const bigint since = last_check >= 0 && update->ntimestep > last_check ? update->ntimestep - last_check : 0;
  const double interval = (double) std::min<bigint>(since, nevery) * update->dt;
  double now_ratio[MAX_DISK_BONDS], partners[MAX_DISK_BONDS];
  for (int k = 0; k < nlocal; k++) {
    peratom[k][0] = peratom[k][1] = 0.0;
    count_slots(k, counts);
    const BondBrittle::DiskBond *bonds;
    const int n = bond->sampled_bonds(k, bonds);
    if (!(mask[k] & groupbit) || n < 2 || (tips && tips->near_tip(k))) {
      if (keep) keep_ratios(last_ratios[k], partners, now_ratio, 0);
      continue;
    }
    const int nb = std::min(n, MAX_DISK_BONDS);
    if (at_crossing) std::fill(now_ratio, now_ratio + nb, -1.0);
    const size_t first_rupture = mine.size();
    DiskBound disk_bound;
    const double disk_max = check_disk(k, bonds, n, allow_break, mine, at_crossing ? now_ratio : nullptr, cache,
                                       bound_now ? &disk_bound : nullptr);
    if (bound_now) {
      bound.budget = std::min(bound.budget, disk_bound.budget());
      bound.margin = std::min(bound.margin, adjacency_margin(bonds, n));
    }
    if (at_crossing) {
      // the time since each rupture's bond crossed 1, from its ratios now and at the last check
      for (size_t q = first_rupture; q < mine.size(); q++) {
        const tagint partner = mine[q].a == tag[k] ? mine[q].b : mine[q].a;
        int b = 0;
        while (b < nb && tag[bonds[b].partner] != partner) b++;
        if (b < nb) mine[q].late = late_fraction(last_ratio(last_ratios[k], (double) partner), now_ratio[b]) * interval;
      }
      if (keep) {
        for (int q = 0; q < nb; q++) partners[q] = (double) tag[bonds[q].partner];
        keep_ratios(last_ratios[k], partners, now_ratio, nb);
      }
    }
    peratom[k][0] = disk_max;
    counts[2] = std::max(counts[2], disk_max);
  }

  if (tips) add_tip_advances(mine, counts[2], allow_break);

  double all[3];
  MPI_Allreduce(counts, all, 2, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&counts[2], &all[2], 1, MPI_DOUBLE, MPI_MAX, world);

  std::vector<Rupture> breaks = allow_break ? gather(mine) : std::vector<Rupture>();
  if (tips) book_tip_advances(breaks);
  if (at_crossing) take_back_late_impulse(breaks);
  book_half_step(breaks);
  if (!breaks.empty()) {
    break_disks.clear();
    for (const Rupture &r : breaks) break_disks.insert(break_disks.end(), {r.a, r.b});
    force_sq_at_break = force_sq_of(break_disks);
    rebook_pending = true;
  }
  apply(breaks);
  const double nbreak = (double) breaks.size();
  stats[0] = all[0] - nbreak;
  stats[1] = all[1] + nbreak;
  stats[2] = nbreak;
  stats[3] = all[2];
  if (!breaks.empty()) {
    released_before = released_total;
    break_step = update->ntimestep;
  }
  for (const Rupture &r : breaks) released_total += r.released;
  stats[4] = released_total;
  stats[5] = (double) checks_skipped;
  if (keep) last_check = retro ? step : update->ntimestep;
  ratios_step = retro ? step : update->ntimestep;
  if (bound_now) {
    double mine_b[2] = {bound.budget, bound.margin}, all_b[2];
    MPI_Allreduce(mine_b, all_b, 2, MPI_DOUBLE, MPI_MIN, world);
    skip_bound = {all_b[0], all_b[1]};
    bond->set_change_reference();
    skip_ready = true;
  }
}

/* ----------------------------------------------------------------------
   pairs track: the tips this rank owns whose K_eq reaches K_IC (no
   lattice factor: a tip reads K itself) break their exit bond
------------------------------------------------------------------------- */

void FixBrittleBreak::add_tip_advances(std::vector<Rupture> &mine, double &top, bool allow_break)
{
  for (const BrittleTipTrack::Advance &a : tips->tips()) {
    const double ratio = a.K_eq / kic[a.type];
    top = std::max(top, ratio);
    if (!allow_break || ratio < 1.0) continue;
    Rupture r{a.a, a.b, ratio, a.K_eq, a.xm, a.ym, a.opposite, 0, 0.0, true,
              {a.line[0], a.line[1], a.line[2], a.line[3]}, 0.0};
    mine.push_back(r);
  }
}

// the energy a tip's exit bond releases, from the sample of the rank that
// owns its first atom; the lines of the advances kept (on every rank)
void FixBrittleBreak::book_tip_advances(std::vector<Rupture> &breaks)
{
  std::vector<double> mine(breaks.size(), 0.0), all(breaks.size(), 0.0);
  for (size_t q = 0; q < breaks.size(); q++) {
    const Rupture &r = breaks[q];
    const int ia = atom->map(r.a);
    if (!r.tip || ia < 0 || ia >= atom->nlocal) continue;
    if (const BondBrittle::DiskBond *d = intact_sample(bond, atom->tag, ia, r.b)) mine[q] = rupture_release(d->N, d->T, d->dn, d->dt);
  }
  MPI_Allreduce(mine.data(), all.data(), (int) breaks.size(), MPI_DOUBLE, MPI_SUM, world);
  for (size_t q = 0; q < breaks.size(); q++) {
    if (!breaks[q].tip) continue;
    breaks[q].released = all[q];
    tips->keep_line(breaks[q].a, breaks[q].b, breaks[q].line);
  }
}

std::vector<double> FixBrittleBreak::track_lines() const
{
  return tips ? tips->kept_lines() : std::vector<double>();
}

void FixBrittleBreak::keep_tip_line(tagint a, tagint b, const double line[4])
{
  if (tips) tips->keep_line(a, b, line);
}

BrittleTipLines FixBrittleBreak::tip_lines() const
{
  BrittleTipLines all;
  if (tips) all = tips->kept();
  if (const BondBrittle *b = bond ? bond : BondBrittle::of(lmp)) all.add_missing(b->precrack_tips());
  return all;
}

void FixBrittleBreak::set_reference_position(int i, double x, double y)
{
  reference[i][0] = x;
  reference[i][1] = y;
}

void FixBrittleBreak::set_last_ratio_row(int i, const double *row)
{
  std::copy(row, row + CROSSING_COLUMNS, last_ratios[i]);
}

void FixBrittleBreak::restore_track_lines(const std::vector<double> &lines)
{
  tips->restore_lines(lines.data(), (int) (lines.size() / 6));
  reference_set = true;
}

// pairs track: the disks' unwrapped positions now are the lattice at rest.
// Told if its bonds are strained: a loaded lattice (e.g. read from a data
// file, which does not keep the reference) would hide its load from the tips.
void FixBrittleBreak::set_reference()
{
  double strain = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    double xu[3];
    domain->unmap(atom->x[i], atom->image[i], xu);
    reference[i][0] = xu[0];
    reference[i][1] = xu[1];
    const BondBrittle::DiskBond *bonds;
    const int n = bond->sampled_bonds(i, bonds);
    for (int m = 0; m < n; m++)
      if (!bonds[m].broken) strain = std::max(strain, std::fabs(bonds[m].dn) / (2.0 * atom->radius[i]));
  }
  reference_set = true;
  double most = 0.0;
  MPI_Allreduce(&strain, &most, 1, MPI_DOUBLE, MPI_MAX, world);
  if (most > LOADED_STRAIN && comm->me == 0)
    BrittleHost::warning(error, FLERR, "Fix brittle/break: pairs track takes the positions at this first setup as the "
                          "lattice at rest, but its bonds are strained (largest normal strain {:.3g}), so the "
                          "tips will not see that load. Start from the unloaded lattice, or continue a loaded "
                          "run from a restart or data file written under pairs track", most);
}

void FixBrittleBreak::break_bonds(const std::vector<Rupture> &breaks)
{
  if (!bond) init();
  state.bind(lmp);
  apply(breaks);
  rebook_pending = false;    // no half kick follows these: nothing to rebook
  if (!breaks.empty()) {
    released_before = released_total;
    break_step = update->ntimestep;
  }
  for (const Rupture &r : breaks) released_total += r.released;
  stats[2] = (double) breaks.size();
  stats[4] = released_total;
  recount();
}

void FixBrittleBreak::recount()
{
  state.bind(lmp);
  double counts[2] = {0.0, 0.0}, all[2];
  for (int k = 0; k < atom->nlocal; k++) count_slots(k, counts);
  MPI_Allreduce(counts, all, 2, MPI_DOUBLE, MPI_SUM, world);
  stats[0] = all[0];
  stats[1] = all[1];
}

/* ----------------------------------------------------------------------
   every rank gets the same list of bonds to break, in the same order,
   whatever the decomposition: gathered, sorted by atom IDs, one entry
   per bond (its largest ratio), cut to the worst one for rule worst
------------------------------------------------------------------------- */

std::vector<FixBrittleBreak::Rupture> FixBrittleBreak::gather(const std::vector<Rupture> &mine)
{
  std::vector<double> send;
  send.reserve(mine.size() * PACK);
  for (const Rupture &r : mine)
    send.insert(send.end(), {(double) r.a, (double) r.b, r.ratio, r.K, r.xm, r.ym, (double) r.disk,
                             (double) r.other, r.released, r.tip ? 1.0 : 0.0, r.line[0], r.line[1],
                             r.line[2], r.line[3], r.late});
  const int nsend = (int) send.size();
  std::vector<int> sizes(comm->nprocs), offsets(comm->nprocs, 0);
  MPI_Allgather(&nsend, 1, MPI_INT, sizes.data(), 1, MPI_INT, world);
  for (int p = 1; p < comm->nprocs; p++) offsets[p] = offsets[p - 1] + sizes[p - 1];
  const int total = offsets.back() + sizes.back();
  if (total == 0) return {};
  std::vector<double> recv(total);
  MPI_Allgatherv(send.data(), nsend, MPI_DOUBLE, recv.data(), sizes.data(), offsets.data(),
                 MPI_DOUBLE, world);

  std::vector<Rupture> all;
  for (int q = 0; q < total; q += PACK) {
    const double *v = &recv[q];
    Rupture r{(tagint) v[0], (tagint) v[1], v[2], v[3], v[4], v[5], (tagint) v[6], (tagint) v[7], v[8],
              v[9] != 0.0, {v[10], v[11], v[12], v[13]}, v[14]};
    all.push_back(r);
  }
  // by bond, then the largest ratio first, then the smaller disk ID
  std::sort(all.begin(), all.end(), [](const Rupture &p, const Rupture &q) {
    if (p.a != q.a) return p.a < q.a;
    if (p.b != q.b) return p.b < q.b;
    if (p.ratio != q.ratio) return p.ratio > q.ratio;
    return p.disk < q.disk;
  });
  // one per bond; a tip's line stays with it whichever finding is kept
  // (brittle/quasistatic keeps the line of a tip's exit however it breaks)
  // and the earliest crossing of any of its findings
  std::vector<Rupture> once;
  for (const Rupture &r : all) {
    if (once.empty() || once.back().a != r.a || once.back().b != r.b) {
      once.push_back(r);
      continue;
    }
    if (r.tip && !once.back().tip) {
      std::copy(r.line, r.line + 4, once.back().line);
      once.back().tip = true;
    }
    once.back().late = std::max(once.back().late, r.late);
  }
  all.swap(once);
  if (rule == WORST) {
    // the largest ratio; ties to the smallest bond IDs (the list is sorted by them)
    auto worst = all.begin();
    for (auto it = all.begin(); it != all.end(); ++it)
      if (it->ratio > worst->ratio) worst = it;
    all = {*worst};
  }
  return all;
}

void FixBrittleBreak::apply(const std::vector<Rupture> &breaks)
{
  const int flags = BrittleState::BROKEN | (contact ? 0 : BrittleState::NO_CONTACT);
  const int nlocal = atom->nlocal;
  for (const Rupture &r : breaks) {
    const int ia = atom->map(r.a), ib = atom->map(r.b);
    if (ia >= 0 && ia < nlocal) bond->flag_bond(ia, r.b, flags);
    if (ib >= 0 && ib < nlocal) bond->flag_bond(ib, r.a, flags);
    if (record)
      fprintf(record, BIGINT_FORMAT " " TAGINT_FORMAT " " TAGINT_FORMAT " %.10g %.10g %.10g %.10g " TAGINT_FORMAT " " TAGINT_FORMAT "\n",
              update->ntimestep, r.a, r.b, r.xm, r.ym, r.K, r.ratio, r.disk, r.other);
  }
  if (record && !breaks.empty()) fflush(record);
}

/* ----------------------------------------------------------------------
   a bond broken at the end of step n still acts in the half kick that
   starts step n + 1 (velocity Verlet kicks with the forces of step n): its
   elastic forces stop at t_n + dt/2, not at t_n. It releases what the
   modified energy that velocity Verlet conserves (compute brittle/energy,
   its 7th term) loses with it: the energy it holds at t_n less
   dt/2 (F . v + tau w) + (dt/2)^2 (f . F / m + tau_f tau / I) per disk,
   F and tau the elastic loads of the disk's broken bonds together (a disk
   that loses several bonds in one check gets one kick), f and tau_f its
   whole force and torque, v, w its full-step velocity and spin: exact for
   a linear lattice. The owner of each disk books it, in an entry of
   its own (the linear part on each bond's end, the square on the disk's
   first), so the sums are the same on any decomposition.
------------------------------------------------------------------------- */

// the elastic loads each owned end of the bonds to break loses, in the
// list's order: a broken bond keeps its normal contact in compression
std::vector<FixBrittleBreak::LostLoads> FixBrittleBreak::lost_loads(const std::vector<Rupture> &breaks)
{
  const tagint *tag = atom->tag;
  std::vector<LostLoads> ends;
  for (size_t q = 0; q < breaks.size(); q++)
    for (int end = 0; end < 2; end++) {
      const tagint me = end ? breaks[q].b : breaks[q].a, other = end ? breaks[q].a : breaks[q].b;
      const int k = atom->map(me);
      if (k < 0 || k >= atom->nlocal) continue;
      const int s = state.find(k, other);
      const BondBrittle::DiskBond *sampled = s >= 0 ? intact_sample(bond, tag, k, other) : nullptr;
      if (!sampled) continue;
      const BondBrittle::DiskBond &d = *sampled;
      const double l0 = state.l0(k, s), l = l0 + d.dn;
      const double N = d.dn > 0.0 ? d.N : 0.0;
      ends.push_back({q, end, k, l, l0, N, d, contact_loads({l, d.ex, d.ey, 0.0, d.dn, d.dt}, l0, N, d.T)});
    }
  return ends;
}

void FixBrittleBreak::book_half_step(std::vector<Rupture> &breaks)
{
  half_kick_booked = 0.0;
  if (breaks.empty() || !atom->omega_flag || !atom->rmass_flag || !atom->radius_flag) return;
  double **v = atom->v, **omega = atom->omega;
  const double half_dt = 0.5 * update->dt;
  std::vector<double> mine(2 * breaks.size(), 0.0), all(2 * breaks.size());
  const std::vector<LostLoads> lost = lost_loads(breaks);
  auto entry_of = [](const LostLoads &e) { return (int) (2 * e.q + e.end); };
  for (const LostLoads &e : lost) {
    const BondBrittle::DiskBond &d = e.sample;
    const int k = e.k;
    mine[entry_of(e)] = half_dt * end_power(d.ex, d.ey, e.l, e.l0, e.N, d.T, v[k][0], v[k][1], omega[k][2]);
  }
  // one kick per disk, of all the loads it lost
  const std::vector<DiskLoads> kicks = summed_per_disk(lost, [](const LostLoads &) { return 1.0; }, entry_of);
  double **f = atom->f, **torque = atom->torque;
  for (const DiskLoads &c : kicks) {
    const double m = atom->rmass[c.k], inertia = disc_inertia(m, atom->radius[c.k]);
    const int k = c.k;
    mine[c.entry] += half_dt * half_dt *
        ((f[k][0] * c.fx + f[k][1] * c.fy) / m + (torque ? torque[k][2] * c.torque / inertia : 0.0));
  }
  MPI_Allreduce(mine.data(), all.data(), (int) all.size(), MPI_DOUBLE, MPI_SUM, world);
  for (size_t q = 0; q < breaks.size(); q++) {
    breaks[q].released -= all[2 * q] + all[2 * q + 1];
    half_kick_booked += all[2 * q] + all[2 * q + 1];
  }
}

// (on every rank) the sum over the owned disks among 'disks' (atom IDs,
// each counted once) of |f|^2/m + tau^2/I: their part of the modified
// energy's term (compute brittle/energy's 7th) without its -dt^2/8
double FixBrittleBreak::force_sq_of(const std::vector<tagint> &disks) const
{
  if (!atom->rmass_flag || !atom->radius_flag) return 0.0;
  std::vector<int> seen;
  double mine = 0.0, all = 0.0;
  double **f = atom->f, **torque = atom->torque;
  for (tagint id : disks) {
    const int k = atom->map(id);
    if (k < 0 || k >= atom->nlocal || std::find(seen.begin(), seen.end(), k) != seen.end()) continue;
    seen.push_back(k);
    mine += force_square(f[k], torque ? torque[k] : nullptr, atom->rmass[k], atom->radius[k]);
  }
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ----------------------------------------------------------------------
   a run that ended at a check that broke bonds: its ruptures were booked
   for the half kick with their forces that starts the next step
   (book_half_step), but the next run's setup computed the forces without
   them (LAMMPS recomputes them; only a restart or data file continued by
   fix BRITTLE/CONTINUE puts the checkpointed ones back). So that half kick
   does not come: the rupture releases what the account loses at this
   setup instead, the bond's energy and the change of the modified energy
   velocity Verlet conserves (its -dt^2/8 sum |f|^2/m + tau^2/I, over the
   disks whose forces changed).
------------------------------------------------------------------------- */

void FixBrittleBreak::rebook_at_run_start()
{
  if (!rebook_pending || break_step != update->ntimestep) return;
  rebook_pending = false;
  if (FixBrittleContinue::continues_restart(lmp)) return;
  const double dt = update->dt;
  released_total += half_kick_booked + 0.125 * dt * dt * (force_sq_of(break_disks) - force_sq_at_break);
  break_step = -1;    // counted from now: no half kick with the bonds' forces follows
  stats[4] = released_total;
}

/* ----------------------------------------------------------------------
   timing crossing: a bond found over K_IC a time `late` after its ratio
   crossed 1 gave its disks the impulse of its elastic loads over that
   time, and gives them that of the next half kick (velocity Verlet kicks
   with the forces of this step): late + dt/2 of its loads that the model
   (rupture at the crossing) does not give. They are taken back from the
   disks' velocities and spins, here at the check. The kinetic energy this
   changes was work the bond did after its rupture, so its rupture
   releases it too (book_half_step then books the half kick as it comes,
   and the dampers' account their power at the new velocities).
   The owner of each disk books the change in the entry of the disk's
   first broken bond, so the sums are the same on any decomposition.
   Positions differ from the model's by O(late^2).
------------------------------------------------------------------------- */

void FixBrittleBreak::take_back_late_impulse(std::vector<Rupture> &breaks)
{
  if (breaks.empty() || !atom->omega_flag || !atom->rmass_flag || !atom->radius_flag) return;
  // the dampers' trapezoid up to this step ends at the velocities the kick
  // gave, whether fix BRITTLE/DISSIPATION comes before this fix or after it
  bond->book_dissipation();
  // per owned disk, the impulse its late bonds' loads gave: taken back
  const std::vector<DiskLoads> impulses = summed_per_disk(
      lost_loads(breaks), [&](const LostLoads &e) { return -(breaks[e.q].late + 0.5 * update->dt); },
      [](const LostLoads &e) { return (int) e.q; });
  std::vector<double> mine(breaks.size(), 0.0), all(breaks.size());
  double **v = atom->v, **omega = atom->omega;
  for (const DiskLoads &p : impulses) {
    const int k = p.k;
    const double m = atom->rmass[k], inertia = disc_inertia(m, atom->radius[k]);
    const double dvx = p.fx / m, dvy = p.fy / m, dw = p.torque / inertia;
    mine[p.entry] += m * (v[k][0] * dvx + v[k][1] * dvy + 0.5 * (dvx * dvx + dvy * dvy)) +
        inertia * (omega[k][2] * dw + 0.5 * dw * dw);
    v[k][0] += dvx;
    v[k][1] += dvy;
    omega[k][2] += dw;
  }
  MPI_Allreduce(mine.data(), all.data(), (int) all.size(), MPI_DOUBLE, MPI_SUM, world);
  for (size_t q = 0; q < breaks.size(); q++) breaks[q].released -= all[q];
  // the dampers' kick after the check starts from the new velocities
  bond->refresh_damper_power();
}

/* ---------------------------------------------------------------------- */

double FixBrittleBreak::released_energy() const
{
  return update->ntimestep == break_step ? released_before : released_total;
}

// the released energy continues across restarts, under pairs track whether
// the reference is set and the tips' lines, under timing crossing the step
// of the last check: released, then the count of the doubles that follow
// (earlier versions wrote released only)
// (called on every rank; only rank 0 holds the file)
void FixBrittleBreak::write_restart(FILE *fp)
{
  std::vector<double> v{released_total, 0.0};
  if (tips) {
    const std::vector<double> lines = tips->kept_lines();
    v.push_back(reference_set ? 1.0 : 0.0);
    v.push_back((double) (lines.size() / 6));
    v.insert(v.end(), lines.begin(), lines.end());
  }
  if (timing == AT_CROSSING) v.push_back((double) last_check);
  v[1] = (double) (v.size() - 2);
  if (comm->me != 0) return;
  const int size = (int) (v.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(v.data(), sizeof(double), v.size(), fp);
}

void FixBrittleBreak::restart(char *buf)
{
  restarted = true;
  double v[4];
  std::memcpy(v, buf, sizeof(double));
  released_total = v[0];
  stats[4] = released_total;
  std::memcpy(v, buf, 2 * sizeof(double));
  const int count = (int) v[1];    // 0 in files of earlier versions
  int track = 0;                   // doubles of the pairs track state
  if (tips) {
    if (count < 2)
      error->all(FLERR, "Fix brittle/break: the restart file has no pairs track state (reference "
                        "positions, tip lines): it was written with another pairs setting");
    std::memcpy(v, buf, 4 * sizeof(double));
    reference_set = v[2] != 0.0;
    const int nlines = (int) v[3];
    track = 2 + 6 * nlines;
    if (count < track) error->all(FLERR, "Fix brittle/break: damaged pairs track state in the restart file");
    std::vector<double> lines(6 * (size_t) nlines);
    std::memcpy(lines.data(), buf + 4 * sizeof(double), lines.size() * sizeof(double));
    tips->restore_lines(lines.data(), nlines);
  }
  // timing crossing: the last check's step, if the file has it (else the
  // first check has no crossing to interpolate)
  if (timing == AT_CROSSING && count == track + 1) {
    std::memcpy(v, buf + (2 + track) * sizeof(double), sizeof(double));
    last_check = (bigint) v[0];
  }
}

double FixBrittleBreak::compute_vector(int n)
{
  // skip: the largest ratio of a step whose check was left out, when it is
  // read after that (on every rank, as LAMMPS reads fix outputs)
  if (n == 3 && skip && decided_step == update->ntimestep && ratios_step != update->ntimestep &&
      bond->sample_step() == update->ntimestep)
    check(Pass::READ_ONLY);
  return stats[n];
}

void FixBrittleBreak::grow_arrays(int nmax)
{
  memory->grow(peratom, nmax, 2, "brittle/break:peratom");
  array_atom = peratom;
  if (tips) memory->grow(reference, nmax, 2, "brittle/break:reference");
  if (timing == AT_CROSSING) memory->grow(last_ratios, nmax, CROSSING_COLUMNS, "brittle/break:last_ratios");
}

void FixBrittleBreak::copy_arrays(int i, int j, int)
{
  peratom[j][0] = peratom[i][0];
  peratom[j][1] = peratom[i][1];
  if (tips) {
    reference[j][0] = reference[i][0];
    reference[j][1] = reference[i][1];
  }
  if (last_ratios) std::copy(last_ratios[i], last_ratios[i] + CROSSING_COLUMNS, last_ratios[j]);
}

// the reference positions (pairs track) and the last ratios (timing
// crossing) travel with their atoms, in that order
int FixBrittleBreak::pack_exchange(int i, double *buf)
{
  int m = 0;
  if (tips) {
    buf[m++] = reference[i][0];
    buf[m++] = reference[i][1];
  }
  if (last_ratios)
    for (int q = 0; q < CROSSING_COLUMNS; q++) buf[m++] = last_ratios[i][q];
  return m;
}

int FixBrittleBreak::unpack_exchange(int i, double *buf)
{
  int m = 0;
  if (tips) {
    reference[i][0] = buf[m++];
    reference[i][1] = buf[m++];
  }
  if (last_ratios)
    for (int q = 0; q < CROSSING_COLUMNS; q++) last_ratios[i][q] = buf[m++];
  return m;
}

int FixBrittleBreak::peratom_restart_size() const
{
  return 1 + (tips ? 2 : 0) + (last_ratios ? CROSSING_COLUMNS : 0);
}

int FixBrittleBreak::pack_restart(int i, double *buf)
{
  int m = 0;
  buf[m++] = peratom_restart_size();
  if (tips) {
    buf[m++] = reference[i][0];
    buf[m++] = reference[i][1];
  }
  if (last_ratios)
    for (int q = 0; q < CROSSING_COLUMNS; q++) buf[m++] = last_ratios[i][q];
  return m;
}

// a file of another setting (e.g. pairs track without timing crossing)
// holds what it held: the rest starts empty
void FixBrittleBreak::unpack_restart(int i, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int q = 0; q < nth; q++) m += static_cast<int>(extra[i][m]);
  const int size = static_cast<int>(extra[i][m]);
  int r = m + 1;
  if (tips && size >= 3) {
    reference[i][0] = extra[i][r++];
    reference[i][1] = extra[i][r++];
  }
  if (last_ratios) {
    const bool kept = size - (r - m) >= CROSSING_COLUMNS;
    for (int q = 0; q < CROSSING_COLUMNS; q++) last_ratios[i][q] = kept ? extra[i][r + q] : 0.0;
  }
}

int FixBrittleBreak::size_restart(int)
{
  return peratom_restart_size();
}

int FixBrittleBreak::maxsize_restart()
{
  return peratom_restart_size();
}

int FixBrittleBreak::pack_forward_comm(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  return tips ? tips->pack_forward(n, list, buf, pbc_flag, pbc) : 0;
}

void FixBrittleBreak::unpack_forward_comm(int n, int first, double *buf)
{
  if (tips) tips->unpack_forward(n, first, buf);
}

double FixBrittleBreak::memory_usage()
{
  return (2.0 + (tips ? 2.0 : 0.0) + (last_ratios ? CROSSING_COLUMNS : 0.0)) * atom->nmax * sizeof(double);
}
