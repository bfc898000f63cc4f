/* ----------------------------------------------------------------------
   BRITTLE-DEM: the lattice state's fix and data-file section (see
   fix_brittle_state.h)
------------------------------------------------------------------------- */

#include "fix_brittle_state.h"

#include "atom.h"
#include "bond_brittle.h"
#include "brittle_state.h"
#include "comm.h"
#include "error.h"
#include "fix_brittle_continue.h"
#include "fmt/format.h"
#include "modify.h"
#include "update.h"

#include <cctype>
#include <cerrno>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace LAMMPS_NS;

namespace {

Fix *create_state_fix(LAMMPS *lmp, int narg, char **arg)
{
  return new FixBrittleState(lmp, narg, arg);
}

// the whitespace-separated numbers of one line, each read whole or refused
class Numbers {
 public:
  explicit Numbers(const char *line) : p(line) {}
  bool next(long long &v)
  {
    char *end;
    errno = 0;
    v = std::strtoll(p, &end, 10);
    return advance(end);
  }
  bool next(double &v)
  {
    char *end;
    errno = 0;
    v = std::strtod(p, &end);
    return advance(end);
  }
  bool at_end()
  {
    while (std::isspace((unsigned char) *p)) p++;
    return *p == '\0';
  }

 private:
  const char *p;
  bool advance(char *end)
  {
    const bool ok = end != p && errno == 0 && (*end == '\0' || std::isspace((unsigned char) *end));
    p = end;
    return ok;
  }
};

bool zero_bits(double v)
{
  uint64_t bits;
  std::memcpy(&bits, &v, sizeof(bits));
  return bits == 0;
}

}    // namespace

void FixBrittleState::add(LAMMPS *lmp, const std::string &command)
{
  // fix property/atom's name, for the exception that lets it exist before
  // the box, and for the restart files that name it
  auto &styles = *lmp->modify->fix_map;
  const auto stock = styles["property/atom"];
  styles["property/atom"] = &create_state_fix;
  lmp->modify->add_fix(command, 0);
  styles["property/atom"] = stock;
}

std::string FixBrittleState::read_command()
{
  return fmt::format("read_data FILE fix {} {} {}", BrittleState::FIX_ID, SECTION, SECTION);
}

FixBrittleState *FixBrittleState::of(LAMMPS *lmp)
{
  const int ifix = lmp->modify->find_fix(BrittleState::FIX_ID);
  return ifix >= 0 ? dynamic_cast<FixBrittleState *>(lmp->modify->fix[ifix]) : nullptr;
}

FixBrittleState::FixBrittleState(LAMMPS *lmp, int narg, char **arg) :
    FixPropertyAtom(lmp, narg, arg), announced_lines(-1), announced_slots(0), writes_forces(false),
    written_digest(0), file_has_forces(false), file_digest(0), lines_read(0)
{
  wd_header = 1;
  restart_global = 1;    // the pre-cracks' tip lines
}

const BrittleTipLines &FixBrittleState::precrack_tips() const
{
  static const BrittleTipLines none;
  const BondBrittle *bond = BondBrittle::of(lmp);
  return bond ? bond->precrack_tips() : none;
}

// the bond style's pre-crack tip lines (fix property/atom has no global
// restart data): the count, then 6 doubles each
void FixBrittleState::write_restart(FILE *fp)
{
  std::vector<double> v = precrack_tips().packed();
  v.insert(v.begin(), (double) (v.size() / 6));
  if (comm->me != 0) return;
  const int size = (int) (v.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(v.data(), sizeof(double), v.size(), fp);
}

void FixBrittleState::restart(char *buf)
{
  BondBrittle *bond = BondBrittle::of(lmp);
  if (!bond) return;
  double n = 0.0;
  std::memcpy(&n, buf, sizeof(double));
  std::vector<double> v(6 * (size_t) n);
  std::memcpy(v.data(), buf + sizeof(double), v.size() * sizeof(double));
  bond->precrack_tips().unpack(v.data(), (int) n);
}

int FixBrittleState::slots() const
{
  return (values_peratom - 2) / 6;
}

bool FixBrittleState::ours(const char *keyword) const
{
  return std::strcmp(keyword, SECTION) == 0;
}

/* ----------------------------------------------------------------------
   header line "N BRITTLE_BONDS lines, S slots per atom: read with ...";
   no '#' (read_data drops comments) and none of read_data's own header
   words, so a read_data that does not pass it here stops at it, showing it
------------------------------------------------------------------------- */

void FixBrittleState::write_data_header(FILE *fp, int)
{
  break_data.capture(modify, precrack_tips());
  energy_data.capture(lmp);
  const bigint extra = break_data.extra_lines(atom->natoms) + energy_data.extra_lines();
  fmt::print(fp, "{} {} lines, {} slots per atom: read with '{}'\n",
             1 + atom->natoms * (1 + slots()) + extra, SECTION, slots(), read_command());
}

void FixBrittleState::read_data_header(char *line)
{
  int64_t lines = -1;
  int nslots = 0;
  const std::string format = std::string(" %" SCNd64 " ") + SECTION + " lines, %d slots";
  if (std::sscanf(line, format.c_str(), &lines, &nslots) != 2 || lines < 0 || nslots < 1)
    error->all(FLERR, "Bond brittle: cannot read the data file's header line '{}': expected "
                      "'N {} lines, S slots per atom'",
               utils::trim(line), SECTION);
  if (nslots > slots())
    error->all(FLERR, "Bond brittle: the data file's {} section holds {} state slots per atom, "
                      "bond_style brittle here has {}: use 'bond_style brittle slots {}' before "
                      "read_data",
               SECTION, nslots, slots(), nslots);
  announced_lines = lines;
  announced_slots = nslots;
  lines_read = 0;
  lines_of_atom.clear();
}

bigint FixBrittleState::read_data_skip_lines(char *keyword)
{
  if (!ours(keyword)) return FixPropertyAtom::read_data_skip_lines(keyword);
  if (announced_lines < 0)
    error->all(FLERR, "Bond brittle: the data file has a {} section, but read_data did not "
                      "pass its header line to fix {}: use '{}'",
               SECTION, BrittleState::FIX_ID, read_command());
  return announced_lines;
}

void FixBrittleState::read_data_section(char *keyword, int n, char *buf, tagint id_offset)
{
  if (!ours(keyword)) {
    FixPropertyAtom::read_data_section(keyword, n, buf, id_offset);
    return;
  }
  const bool mapped = atom->map_style != Atom::MAP_NONE;
  if (!mapped) {
    atom->map_init();
    atom->map_set();
  }
  BrittleState state;
  state.bind(lmp);
  for (int k = 0; k < n; k++) {
    char *next = std::strchr(buf, '\n');
    if (next) *next = '\0';
    if (std::strncmp(buf, "forces", 6) == 0) read_forces_line(buf);
    else if (!break_data.read_global(buf, error, SECTION) && !energy_data.read_global(buf, error, SECTION))
      read_line(buf, id_offset, state);
    buf = next ? next + 1 : buf + std::strlen(buf);
  }
  lines_read += n;
  if (lines_read == announced_lines) {
    check_complete();
    if (BondBrittle *bond = BondBrittle::of(lmp)) break_data.hand_over_precrack(bond->precrack_tips());
    energy_data.hand_over_bond(lmp);
  }
  if (!mapped) {
    atom->map_delete();
    atom->map_style = Atom::MAP_NONE;
  }
}

// every rank reads every line (all hold the whole chunk), so a bad line
// stops all ranks alike; the owner of the atom keeps its values
void FixBrittleState::read_line(char *line, tagint id_offset, BrittleState &state)
{
  Numbers in(line);
  long long id = 0, s = -1, partner = 0, flags = 0;
  double theta = 0.0, l0 = 0.0, a0 = 0.0;
  std::array<double, 6> f = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  bool ok = in.next(id) && in.next(s) && (s >= 0 || break_data.values_of(s) > 0);
  double extra[BrittleBreakData::VALUES];
  if (ok && s < 0) {
    for (int c = 0; c < break_data.values_of(s) && ok; c++) ok = in.next(extra[c]);
  } else if (ok && s == 0) {
    ok = in.next(theta);
    for (int c = 0; c < 6 && ok && file_has_forces; c++) ok = in.next(f[c]);
  } else if (ok) {
    // an empty slot is "atom-ID slot 0"
    ok = in.next(partner);
    if (ok && !in.at_end()) ok = in.next(flags) && in.next(l0) && in.next(a0);
    else if (ok) ok = partner == 0;
  }
  if (!ok || !in.at_end() || flags < INT32_MIN || flags > INT32_MAX || partner > INT32_MAX ||
      partner < BrittleState::GONE_PARTNER)
    error->all(FLERR, "Bond brittle: line '{}' of the data file's {} section is none of "
                      "'atom-ID 0 theta{}', 'atom-ID slot 0', 'atom-ID slot partner-ID flags l0 a0'{}",
               utils::trim(line), SECTION, file_has_forces ? " fx fy fz tx ty tz" : "",
               break_data.row_forms());
  const long long tag = id + id_offset;
  if (tag <= 0 || tag > atom->map_tag_max)
    error->all(FLERR, "Bond brittle: atom ID {} in the data file's {} section is not an atom of "
                      "the data file", tag, SECTION);
  if (s > announced_slots)
    error->all(FLERR, "Bond brittle: line '{}' of the data file's {} section names slot {}, "
                      "beyond the {} slots of its header line",
               utils::trim(line), SECTION, s, announced_slots);
  const int i = atom->map((tagint) tag);
  if (i < 0 || i >= atom->nlocal) return;
  lines_of_atom[(tagint) tag]++;
  if (s < 0) {
    break_data.keep_row((tagint) tag, s, extra);
    return;
  }
  if (s == 0) {
    state.set_theta(i, theta);
    if (file_has_forces) read_forces[(tagint) tag] = f;
    return;
  }
  if (partner > 0) partner += id_offset;    // GONE_PARTNER (< 0) names no atom
  state.set_slot(i, (int) s - 1, (tagint) partner, (int) flags, l0, a0);
}

// every atom of the section has its angle line and one line per slot: a
// header that announces too few lines would leave the last ones unread
// (read_data takes the next one for a section name, and at the end of the
// file drops it)
void FixBrittleState::check_complete()
{
  const int want = 1 + announced_slots + break_data.rows_per_atom_read();
  tagint bad[2] = {0, 0};
  for (const auto &a : lines_of_atom)
    if (a.second != want && a.first > bad[0]) {
      bad[0] = a.first;
      bad[1] = a.second;
    }
  bigint mine = (bigint) lines_of_atom.size(), atoms = 0;
  lines_of_atom.clear();
  MPI_Allreduce(&mine, &atoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  tagint any[2];
  MPI_Allreduce(bad, any, 2, MPI_LMP_TAGINT, MPI_MAX, world);
  // the forces line, fix brittle/break's, the energy accounts
  const bigint global = 1 + break_data.global_lines_read() + energy_data.global_lines_read();
  const bigint expected = (announced_lines - global) / want;
  if (any[0] || atoms != expected || (announced_lines - global) % want)
    error->all(FLERR, "Bond brittle: the data file's {} section is incomplete or its header "
                      "line wrong: {} lines for {} slots per atom should describe {} atoms with "
                      "{} lines each, but {} atoms have lines{}",
               SECTION, announced_lines, announced_slots, expected, want, atoms,
               any[0] ? fmt::format(" (atom {} has {})", any[0], any[1]) : std::string());
}

// "forces yes DIGEST": the theta lines carry the forces of the state whose
// digest (fix brittle/continue) is DIGEST; "forces no": they carry none
void FixBrittleState::read_forces_line(char *line)
{
  char word[8] = "";
  unsigned long long d = 0;
  const int got = std::sscanf(line, "forces %7s %llu", word, &d);
  if (got >= 1 && std::strcmp(word, "no") == 0) {
    file_has_forces = false;
  } else if (got == 2 && std::strcmp(word, "yes") == 0) {
    file_has_forces = true;
    file_digest = d;
  } else {
    error->all(FLERR, "Bond brittle: line '{}' of the data file's {} section is neither "
                      "'forces yes DIGEST' nor 'forces no'",
               utils::trim(line), SECTION);
  }
  read_forces.clear();
  // the section's first line: no fix brittle/break state unless its lines
  // follow (read_data reads the header twice, the sections once, so not there)
  break_data.reset();
  energy_data.reset();
}

void FixBrittleState::hand_over_forces(FixBrittleContinue *to)
{
  if (!file_has_forces) return;    // alike on every rank
  file_has_forces = false;
  bigint missing = 0, all = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    const auto it = read_forces.find(atom->tag[i]);
    if (it == read_forces.end()) missing++;
    else to->set_forces(i, it->second.data());
  }
  read_forces.clear();
  MPI_Allreduce(&missing, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all == 0) to->arm_from_data(file_digest);
  else if (comm->me == 0)
    utils::logmesg(lmp, "Bond brittle: the data file's forces are not put back: {} atoms "
                        "moved to other ranks since read_data (the run starts from forces "
                        "computed at setup)\n", all);
}

/* ---------------------------------------------------------------------- */

void FixBrittleState::write_data_section_size(int, int &nx, int &ny)
{
  break_data.capture(modify, precrack_tips());
  energy_data.capture(lmp);
  nx = atom->nlocal * (1 + slots() + break_data.rows_per_atom());
  ny = COLUMNS;
  // (every rank calls this) the forces of the last step, if they are the state's
  const int ifix = modify->find_fix(FixBrittleContinue::FIX_ID);
  auto *from = ifix >= 0 ? dynamic_cast<FixBrittleContinue *>(modify->fix[ifix]) : nullptr;
  writes_forces = from && from->forces_current();
  written_digest = writes_forces ? from->digest() : 0;
}

void FixBrittleState::write_data_section_pack(int, double **buf)
{
  BrittleState state;
  state.bind(lmp);
  FixBrittleContinue *forces = nullptr;
  if (writes_forces)
    forces = dynamic_cast<FixBrittleContinue *>(modify->fix[modify->find_fix(FixBrittleContinue::FIX_ID)]);
  int r = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    const double id = ubuf(atom->tag[i]).d;
    double *row = buf[r++];
    row[0] = id;
    row[1] = ubuf(0).d;
    row[2] = state.theta(i);
    for (int c = 0; c < 6; c++) row[3 + c] = writes_forces ? forces->forces_of(i)[c] : 0.0;
    row[9] = 0.0;
    r += break_data.pack(i, id, buf + r);
    for (int s = 0; s < state.nslots; s++) {
      row = buf[r++];
      row[0] = id;
      row[1] = ubuf(s + 1).d;
      row[2] = ubuf(state.partner(i, s)).d;
      row[3] = ubuf(state.flags(i, s)).d;
      row[4] = state.l0(i, s);
      row[5] = state.a0(i, s);
      row[6] = row[7] = row[8] = row[9] = 0.0;
    }
  }
}

void FixBrittleState::write_data_section_keyword(int, FILE *fp)
{
  fmt::print(fp,
             "\n{} # forces yes|no [digest] | [global lines: doc/bond_brittle.rst] | "
             "atom-ID 0 theta [fx fy fz tx ty tz] | [atom-ID -1 X Y | atom-ID -2|-3 (partner ratio)x4] | "
             "atom-ID slot partner-ID flags l0 a0 (slot 1-{})\n\n",
             SECTION, slots());
}

void FixBrittleState::write_data_section(int, FILE *fp, int n, double **buf, int index)
{
  if (index == 1) {    // rank 0's rows come first
    if (writes_forces) fmt::print(fp, "forces yes {}\n", written_digest);
    else fmt::print(fp, "forces no\n");
    break_data.write_global(fp);
    energy_data.write_global(fp);
  }
  for (int k = 0; k < n; k++) {
    const double *row = buf[k];
    const tagint id = (tagint) ubuf(row[0]).i;
    const int s = (int) ubuf(row[1]).i;
    if (s < 0) {
      BrittleBreakData::write_row(fp, id, s, row + 2);
      continue;
    }
    if (s == 0 && writes_forces) {
      fmt::print(fp, "{} 0 {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", id, row[2],
                 row[3], row[4], row[5], row[6], row[7], row[8]);
      continue;
    }
    if (s == 0) {
      fmt::print(fp, "{} 0 {:.17g}\n", id, row[2]);
      continue;
    }
    const tagint partner = (tagint) ubuf(row[2]).i;
    const int flags = (int) ubuf(row[3]).i;
    if (partner == 0 && flags == 0 && zero_bits(row[4]) && zero_bits(row[5]))
      fmt::print(fp, "{} {} 0\n", id, s);
    else
      fmt::print(fp, "{} {} {} {} {:.17g} {:.17g}\n", id, s, partner, flags, row[4], row[5]);
  }
}
