// examples/elastic: the free patch under uniaxial tension returns the
// input E and nu, in reduced and SI units, at both lattice angles of the
// hand-built deck, and built by brittle/lattice (build command) at three
// angles: 0 and pi/6 (LAMMPS's rectangular cells) and 0.3 (the primitive
// cell). At a general angle the held bands are d deep and, holding two
// levels of disks in y, resist the lateral contraction near them: the
// patch is made 80 d tall so that the gauge is 20 d (a width) away.
#include "lammps_session.h"

#include "input.h"
#include "lammps.h"

#include <gtest/gtest.h>
#include <cmath>
#include <string>

namespace {
struct Case {
  const char *units, *phi, *material;
  const char *build = "manual", *H = "40";
};

class ElasticExample : public ::testing::TestWithParam<Case> {};
}    // namespace

TEST_P(ElasticExample, MeasuresTheInputModuli)
{
  const Case c = GetParam();
  LammpsSession s;
  const std::string dir = BRITTLE_SOURCE_DIR;
  s.cmd(std::string("variable units index ") + c.units + "\nvariable phi index " + c.phi +
        "\nvariable material index " + c.material + "\nvariable potdir index " + dir +
        "/potentials\nvariable build index " + c.build + "\nvariable H index " + c.H);
  s.lmp->input->file((dir + "/examples/elastic/in.elastic").c_str());
  const double E = s.equal_variable("E"), nu = s.equal_variable("nu");
  const double Em = s.equal_variable("E_meas"), num = s.equal_variable("nu_meas");
  std::printf("examples/elastic build %s units %s phi %s %s H %s: E error %+.3f%%, nu %.5f vs "
              "%.5f (%+.2f%%)\n", c.build, c.units, c.phi, c.material, c.H, 100 * (Em / E - 1), num,
              nu, 100 * (num / nu - 1));
  EXPECT_NEAR(Em / E, 1.0, 0.01);
  EXPECT_NEAR(num / nu, 1.0, 0.01);
}

INSTANTIATE_TEST_SUITE_P(UnitsAndAngles, ElasticExample,
                         ::testing::Values(Case{"lj", "0", "none"}, Case{"lj", "PI/6", "none"},
                                           Case{"si", "0", "soda-lime-glass"},
                                           Case{"si", "PI/6", "westerly-granite"}));
INSTANTIATE_TEST_SUITE_P(LatticeCommand, ElasticExample,
                         ::testing::Values(Case{"lj", "0", "none", "command", "40"},
                                           Case{"si", "PI/6", "westerly-granite", "command", "40"},
                                           Case{"lj", "0.3", "none", "command", "80"}));
