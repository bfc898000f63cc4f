/* ----------------------------------------------------------------------
   BRITTLE-DEM: fix brittle/break's state in data files (see
   brittle_break_data.h)
------------------------------------------------------------------------- */

#include "brittle_break_data.h"

#include "brittle_data_line.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_brittle_break.h"
#include "fmt/format.h"
#include "modify.h"
#include "utils.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>

using namespace LAMMPS_NS;
using BrittleDEM::CROSSING_COLUMNS;
using BrittleDEM::numbers_after;
using BrittleDEM::starts_with;

namespace {

constexpr int REFERENCE = -1, RATIOS_A = -2, RATIOS_B = -3;    // row kinds
constexpr int HALF = CROSSING_COLUMNS / 2;                       // ratio values per row

// "HEADER N": how many WORD lines follow
bigint line_count(const char *line, const char *header, Error *error, const char *section)
{
  double n = -1.0;
  if (!numbers_after(line, &n, 1) || n < 0.0 || n != (double) (bigint) n)
    error->all(FLERR, "Bond brittle: line '{}' of the data file's {} section is not '{} N'", utils::trim(line),
               section, header);
  return (bigint) n;
}

// "WORD A B l0 l1 l2 l3", one of the 'count' after a "HEADER N" line (count < 0: none came)
void tip_line(const char *line, const char *word, const char *header, bigint count, std::vector<double> &to,
              Error *error, const char *section)
{
  double v[6];
  if (count < 0 || !numbers_after(line, v, 6) || v[0] < 1.0 || v[1] < 1.0 || (bigint) to.size() / 6 >= count)
    error->all(FLERR, "Bond brittle: line '{}' of the data file's {} section is not '{} A B l0 l1 l2 l3' after a "
                      "'{} N' line (N of them)",
               utils::trim(line), section, word, header);
  to.insert(to.end(), v, v + 6);
}

// "HEADER N" and N lines "WORD A B l0 l1 l2 l3"
void write_tip_lines(FILE *fp, const char *header, const char *word, const std::vector<double> &v)
{
  fmt::print(fp, "{} {}\n", header, v.size() / 6);
  for (size_t q = 0; q < v.size(); q += 6)
    fmt::print(fp, "{} {} {} {:.17g} {:.17g} {:.17g} {:.17g}\n", word, (tagint) v[q], (tagint) v[q + 1], v[q + 2],
               v[q + 3], v[q + 4], v[q + 5]);
}

}    // namespace

void BrittleBreakData::capture(Modify *modify, const BrittleTipLines &precrack)
{
  pretips = precrack.packed();
  source = nullptr;
  for (int f = 0; f < modify->nfix && !source; f++) {
    auto *b = dynamic_cast<FixBrittleBreak *>(modify->fix[f]);
    if (b && (b->keeps_track_state() || b->keeps_crossing_state())) source = b;
  }
  track = source && source->keeps_track_state();
  crossing = source && source->keeps_crossing_state();
  lines = track ? source->track_lines() : std::vector<double>();
  last_check = crossing ? source->last_check_step() : -1;
}

bigint BrittleBreakData::extra_lines(bigint natoms) const
{
  return (track ? 1 + (bigint) lines.size() / 6 : 0) + (crossing ? 1 : 0) +
      (pretips.empty() ? 0 : 1 + (bigint) pretips.size() / 6) + natoms * rows_per_atom();
}

int BrittleBreakData::rows_per_atom() const
{
  return (track ? 1 : 0) + (crossing ? 2 : 0);
}

int BrittleBreakData::pack(int i, double id, double **buf) const
{
  int r = 0;
  auto row = [&](int kind) {
    double *b = buf[r++];
    b[0] = id;
    b[1] = ubuf(kind).d;
    for (int c = 0; c < VALUES; c++) b[2 + c] = 0.0;
    return b + 2;
  };
  if (track) {
    double *v = row(REFERENCE);
    v[0] = source->reference_position(i)[0];
    v[1] = source->reference_position(i)[1];
  }
  if (crossing) {
    const double *ratio = source->last_ratio_row(i);
    std::memcpy(row(RATIOS_A), ratio, HALF * sizeof(double));
    std::memcpy(row(RATIOS_B), ratio + HALF, HALF * sizeof(double));
  }
  return r;
}

void BrittleBreakData::write_global(FILE *fp) const
{
  if (track) write_tip_lines(fp, "track", "tipline", lines);
  if (crossing) fmt::print(fp, "crossing {}\n", last_check);
  if (!pretips.empty()) write_tip_lines(fp, "pretips", "pretip", pretips);
}

void BrittleBreakData::write_row(FILE *fp, tagint id, int kind, const double *v)
{
  if (kind == REFERENCE) {
    fmt::print(fp, "{} {} {:.17g} {:.17g}\n", id, kind, v[0], v[1]);
    return;
  }
  fmt::print(fp, "{} {}", id, kind);
  for (int c = 0; c < HALF; c++) fmt::print(fp, " {:.17g}", v[c]);
  fmt::print(fp, "\n");
}

void BrittleBreakData::reset()
{
  file_track = file_crossing = false;
  file_lines = 0;
  file_last_check = -1;
  file_pretips = -1;
  read_lines.clear();
  read_pretips.clear();
  reference.clear();
  ratios.clear();
}

bool BrittleBreakData::read_global(const char *line, Error *error, const char *section)
{
  if (starts_with(line, "track")) {
    file_track = true;
    file_lines = line_count(line, "track", error, section);
    read_lines.clear();
    return true;
  }
  if (starts_with(line, "tipline")) {
    tip_line(line, "tipline", "track", file_track ? file_lines : -1, read_lines, error, section);
    return true;
  }
  if (starts_with(line, "pretips")) {
    file_pretips = line_count(line, "pretips", error, section);
    read_pretips.clear();
    return true;
  }
  if (starts_with(line, "pretip")) {
    tip_line(line, "pretip", "pretips", file_pretips, read_pretips, error, section);
    return true;
  }
  if (starts_with(line, "crossing")) {
    double step = 0.0;
    if (!numbers_after(line, &step, 1) || step != (double) (bigint) step)
      error->all(FLERR, "Bond brittle: line '{}' of the data file's {} section is not 'crossing STEP'",
                 utils::trim(line), section);
    file_crossing = true;
    file_last_check = (bigint) step;
    return true;
  }
  return false;
}

int BrittleBreakData::values_of(long long kind) const
{
  if (kind == REFERENCE) return file_track ? 2 : 0;
  if (kind == RATIOS_A || kind == RATIOS_B) return file_crossing ? HALF : 0;
  return 0;
}

void BrittleBreakData::keep_row(tagint tag, long long kind, const double *v)
{
  if (kind == REFERENCE) {
    reference[tag] = {v[0], v[1]};
    return;
  }
  auto &row = ratios[tag];
  std::memcpy(row.data() + (kind == RATIOS_A ? 0 : HALF), v, HALF * sizeof(double));
}

int BrittleBreakData::rows_per_atom_read() const
{
  return (file_track ? 1 : 0) + (file_crossing ? 2 : 0);
}

bigint BrittleBreakData::global_lines_read() const
{
  return (file_track ? 1 + file_lines : 0) + (file_crossing ? 1 : 0) + (file_pretips >= 0 ? 1 + file_pretips : 0);
}

std::string BrittleBreakData::row_forms() const
{
  std::string s;
  if (file_track) s += ", 'atom-ID -1 X Y'";
  if (file_crossing) s += ", 'atom-ID -2|-3 partner-ID ratio (x4)'";
  return s;
}

void BrittleBreakData::hand_over(FixBrittleBreak *to, LAMMPS *lmp)
{
  Atom *atom = lmp->atom;
  const bool want_track = file_track && to->tracks_tips(), want_crossing = file_crossing && to->keeps_crossing_state();
  bigint missing = 0, all = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((want_track && !reference.count(atom->tag[i])) || (want_crossing && !ratios.count(atom->tag[i])))
      missing++;
  MPI_Allreduce(&missing, &all, 1, MPI_LMP_BIGINT, MPI_SUM, lmp->world);
  if (all == 0) {
    for (int i = 0; i < atom->nlocal; i++) {
      if (want_track) to->set_reference_position(i, reference[atom->tag[i]][0], reference[atom->tag[i]][1]);
      if (want_crossing) to->set_last_ratio_row(i, ratios[atom->tag[i]].data());
    }
    if (want_track) to->restore_track_lines(read_lines);
    if (want_crossing) to->set_last_check(file_last_check);
  } else if ((want_track || want_crossing) && lmp->comm->me == 0) {
    utils::logmesg(lmp, "Bond brittle: the data file's fix brittle/break state is not put back: {} atoms "
                        "moved to other ranks since read_data (pairs track takes the positions at this "
                        "setup as the lattice at rest; timing crossing has no last ratios)\n", all);
  }
  reset();
}

void BrittleBreakData::hand_over_precrack(BrittleTipLines &to) const
{
  if (file_pretips >= 0) to.unpack(read_pretips.data(), (int) (read_pretips.size() / 6));
}
