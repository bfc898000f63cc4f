/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: fix brittle/break, the stress-intensity criterion of
   adjacent contacts (MODEL.md section 3) and bond rupture. Every N steps,
   every pair of adjacent intact bonds of every disk gives K_tt; where
   K_tt >= K_IC the more tensioned bond of the pair breaks. With skip (auto)
   a check that provably finds nothing is left out (brittle_check_skip.h).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(brittle/break,FixBrittleBreak);
// clang-format on
#else

#ifndef LMP_FIX_BRITTLE_BREAK_H
#define LMP_FIX_BRITTLE_BREAK_H

#include "bond_brittle.h"
#include "brittle_host.h"
#include "brittle_disk_pairs.h"
#include "brittle_state.h"
#include "brittle_tip_rule.h"
#include "fix.h"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixBrittleBreak : public Fix {
 public:
  FixBrittleBreak(class LAMMPS *, int, char **);
  ~FixBrittleBreak() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  void post_run() override;
  void pre_exchange() override;
  double compute_vector(int) override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  int pack_forward_comm(int, int *, double *, int, int *) BRITTLE_HOST_OVERRIDE;
  void unpack_forward_comm(int, int, double *) BRITTLE_HOST_OVERRIDE;
  BRITTLE_HOST_FORWARD_COMM
  double memory_usage() override;

  // a bond that reached the criterion in this check
  struct Rupture {
    tagint a, b;          // the bond's atom IDs, a < b
    double ratio;         // K_tt / K_IC
    double K;             // K_tt
    double xm, ym;        // bond midpoint
    tagint disk, other;   // the disk of the pair and the other bond's partner
    double released;      // elastic energy the bond loses by breaking
    // (no default member initializers: LAMMPS's in-tree build is C++11, where
    // they would stop brace initialisation; members left out are zero)
    bool tip;             // a crack tip's advance (pairs track): disk is the tip's third disk, other 0
    double line[4];       // its ideal line (BrittleTipTrack::Advance)
    double late;          // timing crossing: time since the ratio crossed 1 (0 under timing check)
  };
  // elastic energy released by the ruptures so far (the same on all ranks).
  // The bond energy of a step is tallied before that step's check, so the
  // bonds broken at the current step are not yet counted as released.
  double released_energy() const;
  // the account as restart files keep it (data files, brittle_energy_data.h)
  double released_account() const { return released_total; }
  void restore_released(double r)
  {
    released_total = r;
    stats[4] = r;
  }
  void write_restart(FILE *) override;
  void restart(char *) override;

  // the criterion's settings, for the quasi-static solver
  // the toughness the criterion compares K_tt with: alpha K_IC (alpha = 1
  // without lattice_factor), set at init
  double toughness(int type) const { return kic_eff[type]; }
  // K_IC itself, which pairs track's crack tips compare their K with
  double material_toughness(int type) const { return kic[type]; }
  // pairs track: the annulus of the tips' interaction integral, in d
  const BrittleDEM::TipDomainSize &tip_domain() const { return tip_size; }
  bool breaks_worst_only() const { return rule == WORST; }
  // pairs track's state in data files (FixBrittleState's section): whether
  // there is one, the tips' lines (6 doubles each), the reference positions
  bool keeps_track_state() const { return tips && reference_set; }
  bool tracks_tips() const { return tips != nullptr; }
  std::vector<double> track_lines() const;
  // pairs track: keep the ideal line of a tip's advance that brittle/quasistatic broke
  void keep_tip_line(tagint a, tagint b, const double line[4]);
  // the ideal lines the tips start from: the kept ones, and the pre-cracks' (brittle/crack)
  BrittleTipLines tip_lines() const;
  const double *reference_position(int i) const { return reference[i]; }
  // from a data file, before the first setup sets the reference
  void set_reference_position(int i, double x, double y);
  void restore_track_lines(const std::vector<double> &lines);
  // timing crossing's state in data files: the last check's step, each disk's ratios there
  bool keeps_crossing_state() const { return last_ratios != nullptr; }
  bigint last_check_step() const { return last_check; }
  const double *last_ratio_row(int i) const { return last_ratios[i]; }
  void set_last_ratio_row(int i, const double *row);
  void set_last_check(bigint step) { last_check = step; }
  BrittleDEM::PairSet pair_set() const { return pairs; }
  bool keeps_contact() const { return contact; }
  bool skips_checks() const { return skip != 0; }
  // skip's bound holds for the pairs of intact bonds and the tip pairs that read them
  bool skip_bound_applies() const { return pairs != BrittleDEM::PairSet::ANY && pairs != BrittleDEM::PairSet::TRACK; }
  // break these bonds now (the same list on every rank): flags, records,
  // counters and released energy, as a check that found them would
  void break_bonds(const std::vector<Rupture> &breaks);
  // the per-atom outputs of owned atom i: its largest K_tt/K_IC
  void set_ratio(int i, double ratio) { peratom[i][0] = ratio; }
  // the counters of intact and broken bonds and the damage, from the state
  void recount();

 private:
  enum Rule { ALL, WORST };
  enum FileMode { FILE_AUTO, FILE_NEW, FILE_CONTINUE };
  enum Timing { TIMING_UNSET, AT_CHECK, AT_CROSSING };
  double *kic;           // K_IC per bond type
  double *kic_eff;       // alpha K_IC per bond type, the criterion's threshold
  double factor_value;   // lattice_factor VALUE; 1: none; 0: auto (alpha of each type's nu)
  Rule rule;
  int contact;
  BrittleDEM::PairSet pairs;    // the pairs evaluated (keyword pairs)
  BrittleDEM::TipDomainSize tip_size;    // keyword tip_domain
  Timing timing;          // keyword timing: a bond breaks at the check, or at its crossing of K_IC
  FileMode file_mode;
  bool restarted;         // the fix's state came from a restart file
  bool lattice_checked;   // warn_about_lattice() has run
  std::string record_path;
  FILE *record;
  BondBrittle *bond;
  BrittleState state;
  double **peratom;      // max K_tt/K_IC of the disk's pairs, damage fraction
  // pairs track in a run: the tips (brittle_tip_track.h) and every disk's
  // reference position, set at the first setup
  std::unique_ptr<class BrittleTipTrack> tips;
  double **reference;
  bool reference_set;
  // timing crossing: each disk's bond ratios at the last check (brittle_crossing.h) and its step
  double **last_ratios;
  bigint last_check;
  double stats[6];       // intact, broken, broken in the last check, max K_tt/K_IC, released, checks skipped
  // keyword skip (brittle_check_skip.h): the bound of the last check, once there is one
  enum SkipKeyword { SKIP_NO, SKIP_YES, SKIP_AUTO };
  int skip_keyword;
  int skip;    // whether this run skips: yes, or auto where the bound applies (init, setup)
  bool skip_ready;
  BrittleDEM::CheckBound skip_bound;
  double change_weight;    // the c of the bound's measure of change
  bigint checks_skipped;
  bigint ratios_step;      // the step the outputs' ratios are of
  bigint decided_step;     // the last step whose check this fix made or left out
  double released_total;
  double released_before;    // released_total before the check of break_step
  bigint break_step;
  // a run that ends at a check that broke bonds (rebook_at_run_start): what
  // book_half_step took from their release, and their disks' sum of
  // |f|^2/m + tau^2/I at the check
  bool rebook_pending = false;
  double half_kick_booked = 0.0, force_sq_at_break = 0.0;
  std::vector<tagint> break_disks;

  // the pair constants of the last disk diameter and bond type a check used
  struct PairCache {
    BrittleDEM::PairConstants constants{};
    double inv_kic = 0.0, h = -1.0, d = -1.0;
    int type = -1;
    int version = 0;    // counts the recomputations (skip's growth follows them)
  };
  // what a pass over the disks does: CHECK breaks; SETUP does not; with skip,
  // RATIOS_OF keeps the ratios of the samples of an earlier step (timing
  // crossing), as the check left out there would have, and READ_ONLY sets
  // only the outputs of this step (a skipped step's, when they are read)
  enum class Pass { CHECK, SETUP, RATIOS_OF, READ_ONLY };
  void check(Pass pass, bigint step = -1);
  double check_disk(int k, const BondBrittle::DiskBond *bonds, int n, bool allow_break,
                    std::vector<Rupture> &mine, double *now, PairCache &cache,
                    BrittleDEM::DiskBound *bound);
  bool check_can_be_skipped();
  void keep_skipped_ratios(bigint step, bool previous);
  void add_tip_advances(std::vector<Rupture> &mine, double &top, bool allow_break);
  void book_tip_advances(std::vector<Rupture> &breaks);
  void set_reference();
  std::vector<Rupture> gather(const std::vector<Rupture> &mine);
  void apply(const std::vector<Rupture> &breaks);
  void book_half_step(std::vector<Rupture> &breaks);
  double force_sq_of(const std::vector<tagint> &disks) const;
  void rebook_at_run_start();
  void take_back_late_impulse(std::vector<Rupture> &breaks);
  // an owned end of a bond to break: the elastic loads it loses
  struct LostLoads {
    size_t q;    // the bond's index in the list
    int end, k;  // 0: atom a, 1: atom b; its local index
    double l, l0, N;    // length, reference length, the normal force that goes
    // a copy: sampled_bonds' views are a ring of 4, reused by later calls
    BondBrittle::DiskBond sample;
    BrittleDEM::ContactLoads loads;
  };
  std::vector<LostLoads> lost_loads(const std::vector<Rupture> &breaks);
  int peratom_restart_size() const;
  void open_record();
  void count_slots(int k, double *counts);
  bool broken_now(int k, tagint partner) const;
  void warn_about_lattice();
};

}    // namespace LAMMPS_NS

#endif
#endif
