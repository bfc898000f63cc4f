/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: bond style brittle, the contact law of bonded disks on a
   2D lattice (MODEL.md sections 1-2). Coefficients are E and nu (plane
   stress); kn and kt follow from eq. 1. Each bond keeps its reference
   length and angle; each disk its rotation angle (BrittleState).
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(brittle,BondBrittle);
// clang-format on
#else

#ifndef LMP_BOND_BRITTLE_H
#define LMP_BOND_BRITTLE_H

#include "brittle_host.h"
#include "bond.h"
#include "brittle_contact_law.h"
#include "brittle_face_contact.h"
#include "brittle_state.h"
#include "brittle_check_skip.h"
#include "brittle_tip_lines.h"

#include <array>
#include <vector>

namespace LAMMPS_NS {

class BondBrittle : public Bond {
 public:
  BondBrittle(class LAMMPS *);
  ~BondBrittle() override;
  // lmp's bond style brittle, also as a sub-style of bond_style hybrid; null if none
  static BondBrittle *of(class LAMMPS *lmp);
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double equilibrium_distance(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) BRITTLE_HOST_OVERRIDE;
  void read_restart_settings(FILE *) BRITTLE_HOST_OVERRIDE;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;
  void *extract(const char *, int &) BRITTLE_HOST_OVERRIDE;
  // re-create the per-atom state storage now, e.g. after read_restart
  // when no run follows (write_data noinit): restores its restart data
  void restore_state();
  // after read_restart when only write_data or write_restart follow (the
  // launcher's -r2data): the state, and the forces the file holds
  void restore_for_writing();
  // stop with an error when the two copies of a bond's state differ
  // (read_data cut a state row short)
  void check_state_rows();

  // elastic state of the bond i-j (i the smaller tag) kept in slot s of owner
  struct BondResponse {
    BrittleDEM::ContactKinematics k;
    BrittleDEM::ContactStiffness c;
    double l0;
    bool broken;
    bool open;    // broken and carrying no load: opening, or contact turned off
    bool face;    // broken, its contact along a crack-face normal (f)
    BrittleDEM::FaceKinematics f;
  };
  BondResponse response(int type, int i, int j, int owner, int s) const;

  // one bond of an owned disk k, seen from k (for the fracture criterion)
  struct DiskBond {
    int partner;       // local or ghost index of the partner's closest image
    int type;          // bond type
    double ex, ey;     // unit vector from k to the partner
    double angle;      // its direction
    double N, T;       // elastic normal (> 0 in tension) and tangential force
    double dn, dt;     // displacements of the contact law
    double h;          // thickness of the bond
    bool broken;
  };
  // bonds of owned atom k that have a reference state, evaluated now;
  // returns their count
  int disk_bonds(int k, DiskBond *out, int maxbonds);

  // keep every owned disk's bonds as seen in the force computation of every
  // step (costs a few stores per bond; off unless a fix asks)
  void request_samples() { request_samples(1); }
  // the same, at the steps that are multiples of every (and at every
  // force computation outside the time steps of a run: setup, run 0, minimize)
  void request_samples(int every);
  // owned atom k's bonds from the last sampled force computation, in the
  // order of the bond list; out stays valid until the fourth call after
  int sampled_bonds(int k, const DiskBond *&out) const;
  // the same, into out (at least sampled_count(k) entries)
  int sampled_bonds(int k, DiskBond *out) const
  {
    const int n = sample_count[k];
    const int *e = &sample_entries[(size_t) k * sample_stride];
    for (int q = 0; q < n; q++) out[q] = seen_in(bond_samples[e[q] >> 1], !(e[q] & 1));
    return n;
  }
  int sampled_count(int k) const { return sample_count[k]; }
  // fix brittle/break skip (brittle_check_skip.h): each bond's dn, dt and
  // direction at the last check, and how far the bonds have moved from
  // them by the last sampled step (D, of this weight w); the samples of the
  // sampled step before it are kept too (timing crossing reads its ratios)
  void track_changes(double weight)
  {
    tracking = 1;
    change_weight = weight;
  }
  // the samples of this step become the reference
  void set_change_reference();
  // the largest changes on this rank at this step; false: unknown (no
  // samples this step, or the bond list was rebuilt since the reference)
  bool changes_now(BrittleDEM::BondChange &out) const;
  bigint sample_step() const { return sample_steps[0]; }
  bigint previous_sample_step() const { return sample_steps[1]; }
  // exchange the samples of the last sampled step and of the one before
  void swap_sample_buffers();
  // whether the samples are taken at the multiples of every only (and outside a run's steps)
  bool samples_only_every(int every) const { return sample_every.size() == 1 && sample_every[0] == every; }
  BrittleDEM::ContactStiffness unit_stiffness_of(int type) const { return unit_stiffness[type]; }
  // the ideal lines of the pre-cracks' tips (brittle/crack), by cut bond,
  // the same on every rank: pairs track starts its tips from them; restart
  // and data files keep them (fix_brittle_state.h)
  BrittleTipLines &precrack_tips() { return precrack; }
  const BrittleTipLines &precrack_tips() const { return precrack; }
  // add flags to owned atom k's copy of the state of its bond to partner
  bool flag_bond(int k, tagint partner, int flags);
  // break owned atom k's copy of its bond to partner (closest image b) with
  // a frictionless contact along the crack-face normal (nx, ny)
  bool cut_face(int k, int b, double nx, double ny);

  // remove from the topology the broken bonds whose gap has opened beyond
  // DROP_GAP of their length, or whose partner is gone: a fragment may then
  // fly off without LAMMPS losing bond atoms. Call where ghosts are
  // current and the bond list is about to be rebuilt (pre_neighbor).
  static constexpr double DROP_GAP = 0.25;
  void drop_open_cracks();

  // critical time step of the bonds (brittle_timestep.h), the smallest on
  // any rank, and the disk that sets it
  struct TimestepEstimate {
    double dt;             // the bound; infinite without stiffness
    bool rotation;         // its mode is mostly the disks' spin
    tagint atom;           // the disk that sets it
    bigint other_bonds;    // bonds of other styles (hybrid), not in the bound
  };
  TimestepEstimate critical_timestep();
  // print the estimate, and warn when the time step exceeds the safety
  // fraction of it (bond_style keyword guard); called at the setup of a run
  void report_timestep();
  // energy the dampers have dissipated, counted from the first run after
  // a compute asked for it (compute brittle/energy); the same on all ranks
  // (the trapezoid rule of their power at the full steps, booked by fix
  // BRITTLE/DISSIPATION: start_dissipation at a run's setup,
  // book_dissipation at the end of each step; on every rank)
  void request_energy_accounting() { accounting = 1; }
  // the velocities of the step just booked changed (fix brittle/break
  // timing crossing): the next step's trapezoid starts from the dampers'
  // power at the new ones (on every rank)
  void refresh_damper_power();
  double dissipated_energy() const { return dissipated; }
  // the account as restart files keep it (data files, brittle_energy_data.h):
  // dissipated, the dampers' power at the last booked step, that step
  std::array<double, 3> dissipation_account() const { return {dissipated, damper_power, (double) booked_step}; }
  void restore_dissipation(const std::array<double, 3> &a)
  {
    dissipated = a[0];
    damper_power = a[1];
    booked_step = (bigint) a[2];
  }
  void start_dissipation();
  void book_dissipation();

  // thickness of a bond of this type and reference length: h, or l0 if unset
  double bond_thickness(int type, double l0) const
  {
    return thickness[type] > 0.0 ? thickness[type] : l0;
  }
  // eq. 1, which is linear in h
  BrittleDEM::ContactStiffness bond_stiffness(int type, double l0) const
  {
    const double h = bond_thickness(type, l0);
    return {unit_stiffness[type].kn * h, unit_stiffness[type].kt * h};
  }
  // the bond as the criterion sees it from disk k (k_first: k is the bond's
  // first atom); partner: the partner's index, kept as given
  DiskBond seen_from(int partner, int type, const BondResponse &r, bool k_first) const;

  double youngs_modulus(int type) const { return youngs[type]; }
  double poisson_ratio(int type) const { return poisson[type]; }

 protected:
  double *youngs, *poisson;    // E and nu per bond type
  double *thickness;           // h per type; <= 0: the bond's reference length
  double *damping;             // fraction of critical damping per type
  std::vector<BrittleDEM::ContactStiffness> unit_stiffness;    // kn, kt at h = 1, per type
  std::vector<double> tangential_ratio;                        // sqrt(kt / kn) per type
  int nslots;                  // state slots per atom asked for
  int any_damping;
  double max_length;           // longest reference length, for comm estimates
  BrittleTipLines precrack;    // the pre-cracks' tip lines
  double guard;                // safety fraction of the critical step; 0: no warning
  int overstep_error;          // 1: a step above the critical one stops the run (critical error)
  static constexpr int RESTART_FORMAT = -3;    // of write_restart_settings; the first had none
  int restart_format;          // the format of the restart file read (-2: no damper power)
  int accounting;              // 1: accumulate the dampers' work
  double dissipated;           // damping work on all bonds, accumulated
  double damper_power;         // the dampers' power at the full step booked_step
  bigint booked_step;          // -1: none yet
  // per owned atom, fx fy tz of the dampers in the last force computation
  std::vector<double> damper_loads;
  void add_damper_loads(const BrittleDEM::ContactLoads &L, int i, int j, int nlocal);
  double full_step_damper_power();
  BrittleState state;

  // the samples: one record per entry of the bond list, written once by
  // the force computation, seen from the first atom (the smaller ID); each
  // owned disk lists its records, as 2 * record + 1 where it is the second atom
  struct SampledBond {
    double ex, ey, angle, N, T, dn, dt, h;
    int first, second;    // local indices of the two atoms, first the smaller ID
    int type, broken;
  };
  int sampling;
  std::vector<int> sample_every;    // the intervals asked for; 1: every step
  int sample_stride;
  std::vector<SampledBond> bond_samples;
  std::vector<int> sample_entries;    // sample_stride per owned disk
  std::vector<int> sample_count;
  mutable std::vector<DiskBond> sample_view[4];    // sampled_bonds(k, out&): a ring of views
  mutable int sample_view_next;
  bool sample_this_step() const;
  // skip: the samples of the sampled step before the last (swap_sample_buffers),
  // the steps of both, and the reference each bond's changes are measured from
  struct SampleBuffer {
    int stride = 0;
    std::vector<SampledBond> bonds;
    std::vector<int> entries, count;
  } previous_samples;
  bigint sample_steps[2];    // of the samples, of previous_samples
  int tracking;
  double change_weight;
  std::vector<double> change_reference;    // dn, dt, angle per bond-list entry
  bigint change_reference_build;           // neighbor->ncalls it was taken at; -1: none
  BrittleDEM::BondChange change_now;
  bigint change_step;                      // of change_now; -1: none
  void keep_sample(int n, int i, int j, int nlocal, int type, const BondResponse &r);
  static DiskBond seen_in(const SampledBond &b, bool k_first)
  {
    DiskBond d;
    d.partner = k_first ? b.second : b.first;
    d.type = b.type;
    d.ex = k_first ? b.ex : -b.ex;
    d.ey = k_first ? b.ey : -b.ey;
    // the opposite direction, wrapped as wrap_angle() would (exact: Sterbenz)
    d.angle = k_first ? b.angle
                      : (b.angle > 0.0 ? b.angle + BrittleDEM::PI - 2.0 * BrittleDEM::PI
                                       : b.angle + BrittleDEM::PI);
    d.N = b.N;
    d.T = b.T;
    d.dn = b.dn;
    d.dt = b.dt;
    d.h = b.h;
    d.broken = b.broken;
    return d;
  }
  std::vector<int> slot_cache;    // the state slot of each bond-list entry; -1: look it up
  bigint slot_cache_build;        // the neighbor->ncalls it was made for
  // the normal damper of the last bond, reused while type, masses and kn repeat
  struct DamperMemo {
    int type;
    double mi, mj, kn, cn;
  } damper_memo;

  // what a bond reads of each of its disks: position, velocity, spin, rotation
  struct DiskNow {
    double x, y, vx, vy, w, theta;
  };
  DiskNow disk_now(int q) const;
  std::vector<DiskNow> disks_now;            // compute()'s copy, per owned and ghost disk
  std::vector<unsigned> ghost_gathered;      // the gather_epoch a ghost's copy was made at
  unsigned gather_epoch = 0;
  void gather_disks();
  const DiskNow &gathered(int q, int nlocal)
  {
    if (q >= nlocal && ghost_gathered[q] != gather_epoch) {
      disks_now[q] = disk_now(q);
      ghost_gathered[q] = gather_epoch;
    }
    return disks_now[q];
  }
  // response() and apply_loads(), inlined into compute() (defined in bond_brittle.cpp only)
  inline BondResponse respond(int type, const DiskNow &di, const DiskNow &dj, int owner, int s) const;
  inline void load(const BrittleDEM::ContactLoads &L, int i, int j, int nlocal, double ebond);
  void allocate();
  int state_slot(int i, int j);
  void collect_stale_slots();
  void tally(int i, int j, int nlocal, double ebond, double fx, double fy, double delx,
             double dely);
  void apply_loads(const BrittleDEM::ContactLoads &L, int i, int j, int nlocal, double ebond);
  // the normal damper 2 Z sqrt(m* kn) of a bond of this type between masses mi, mj
  double normal_damper(int type, double mi, double mj, double kn) const
  {
    return 2.0 * damping[type] * std::sqrt(mi * mj / (mi + mj) * kn);
  }
  // the loads of a closed face contact (count: keep the dampers' loads)
  void apply_face_contact(const BondResponse &b, int type, int i, int j, int nlocal, bool count);
  bool present_direction(int k, int m, double &ex, double &ey, double &l) const;
  void derive_type_constants(int t);
};

}    // namespace LAMMPS_NS

#endif
#endif
