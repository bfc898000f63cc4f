/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: reading the words of a data-file section's global lines
   ("WORD [ID] v1 .. vn"), for brittle_break_data and brittle_energy_data.
   No LAMMPS types.
------------------------------------------------------------------------- */

#ifndef BRITTLE_DATA_LINE_H
#define BRITTLE_DATA_LINE_H

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

namespace BrittleDEM {

// whether the line's first word is word
inline bool starts_with(const char *line, const char *word)
{
  const size_t n = std::strlen(word);
  return std::strncmp(line, word, n) == 0 && (line[n] == ' ' || line[n] == '\t' || line[n] == '\0');
}

// past the word at p and the blanks after it
inline const char *after_word(const char *p)
{
  while (*p && !std::isspace((unsigned char) *p)) p++;
  while (std::isspace((unsigned char) *p)) p++;
  return p;
}

// exactly n numbers from p to the line's end, each read whole
inline bool numbers_to_end(const char *p, double *v, int n)
{
  for (int k = 0; k < n; k++) {
    char *end;
    errno = 0;
    v[k] = std::strtod(p, &end);
    if (end == p || errno != 0) return false;
    p = end;
  }
  while (std::isspace((unsigned char) *p)) p++;
  return *p == '\0';
}

// "WORD v1 .. vn"
inline bool numbers_after(const char *line, double *v, int n)
{
  return numbers_to_end(after_word(line), v, n);
}

// "WORD ID v1 .. vn"
inline bool id_and_numbers(const char *line, std::string &id, double *v, int n)
{
  const char *p = after_word(line);
  const char *start = p;
  while (*p && !std::isspace((unsigned char) *p)) p++;
  if (p == start) return false;
  id.assign(start, p);
  return numbers_to_end(p, v, n);
}

}    // namespace BrittleDEM

#endif
