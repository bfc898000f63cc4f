// fix brittle/break ... timing crossing against an exact answer. Three
// disks on an equilateral triangle, moving radially outwards at v0: the
// breathing mode u(t) = v0/w sin(w t), w^2 = 3 kn / m, stretches the three
// bonds equally, and K_tt is linear in the stretch. Where K_tt reaches K_IC
// (at u_c) a disk loses both its bonds and flies off at the speed it had
// then, v0 cos(w t*). Checked every N steps, a bond found late keeps
// pulling the disk back (until the half kick after the check): the speed
// is off by O(N dt) under timing check and, with the impulse after the
// interpolated crossing taken back, by O((N dt)^2) under timing crossing
// (the largest error over crossings at several places in an interval).
// The energy account still closes (the take-back is booked as released).
#include "lammps_session.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace {
constexpr double PI = 3.14159265358979323846;
constexpr double E = 1.0e4, NU = 1.0 / 7.0, V0 = 0.01, DT = 1.0e-4;

std::string num(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

double omega()
{
  const double kn = E / (std::sqrt(3.0) * (1.0 - NU));    // h = d = 1, m = 1
  return std::sqrt(3.0 * kn);
}

// the breathing triangle; its check every `every` steps with toughness kic
void triangle(LammpsSession &s, double kic, int every, const std::string &timing)
{
  const double r0 = 1.0 / std::sqrt(3.0);
  std::string atoms, velocities;
  for (int q = 0; q < 3; q++) {
    const double a = PI / 2.0 + 2.0 * PI * q / 3.0, c = std::cos(a), sn = std::sin(a);
    atoms += "create_atoms 1 single " + num(r0 * c) + " " + num(r0 * sn) + " 0\n";
    velocities += "group d" + std::to_string(q + 1) + " id " + std::to_string(q + 1) + "\nvelocity d" +
        std::to_string(q + 1) + " set " + num(V0 * c) + " " + num(V0 * sn) + " 0\n";
  }
  s.cmd("units lj\ndimension 2\nboundary f f p\natom_style hybrid sphere bond\nnewton on off\n"
        "comm_modify vel yes\nregion box block -3 3 -3 3 -0.5 0.5\n"
        "create_box 1 box bond/types 1 extra/bond/per/atom 6\n" + atoms +
        "set type 1 diameter 1.0\nset type 1 density/disc " + num(4.0 / PI) + "\n"
        "mass * 1.0\npair_style zero 1.5\npair_coeff * *\nspecial_bonds lj 0 1 1 coul 0 1 1\n"
        "bond_style brittle\nbond_coeff 1 " + num(E) + " " + num(NU) + "\n"
        "create_bonds single/bond 1 1 2\ncreate_bonds single/bond 1 2 3\n"
        "create_bonds single/bond 1 1 3\n" + velocities +
        "fix nve all nve/sphere disc\nfix 2d all enforce2d\ntimestep " + num(DT) + "\n"
        "fix break all brittle/break " + std::to_string(every) + " kic " + num(kic) + " timing " +
        timing + "\ncompute E all brittle/energy\n"
        // the speed of the disks that lost both bonds (damage 1)
        "variable free atom (F_break[2]>0.999)*sqrt(vx*vx+vy*vy)\n"
        "compute free all reduce max v_free\nvariable vfree equal c_free\n"
        "variable E equal c_E\nvariable kmax equal f_break[4]\nvariable broken equal f_break[2]\n"
        "variable dn equal sqrt((x[2]-x[1])^2+(y[2]-y[1])^2)-1.0\n"
        "thermo_style custom step c_E f_break[2] f_break[4] c_free\nthermo 1600");
}

struct Flight {
  double speed, broken, balance;
};

Flight fly(double kic, int every, const std::string &timing)
{
  LammpsSession s;
  triangle(s, kic, every, timing);
  s.cmd("run 0");
  const double e0 = s.equal_variable("E");
  s.cmd("run 1600");    // w t = 19: the crossing is at w t* = 0.8
  return {s.equal_variable("vfree"), s.equal_variable("broken"), s.equal_variable("E") / e0 - 1.0};
}
}    // namespace

TEST(CrossingTime, FlightSpeedAfterRuptureConvergesAtSecondOrder)
{
  const double w = omega();
  // K_tt per unit stretch, from a run that cannot break (kic huge) stopped
  // inside the first quarter period
  double k_per_dn;
  {
    LammpsSession s;
    triangle(s, 1.0e6, 1, "check");
    s.cmd("run 50");
    k_per_dn = s.equal_variable("kmax") * 1.0e6 / s.equal_variable("dn");
  }
  std::printf("breathing triangle: w %.8g, K_tt per unit stretch %.10g\n", w, k_per_dn);
  // the largest error over crossings at four places within a check interval
  const int everys[3] = {4, 8, 16};
  const double fractions[4] = {0.2, 0.4, 0.6, 0.8};
  const char *timings[2] = {"check", "crossing"};
  double worst[2][3];
  for (int t = 0; t < 2; t++)
    for (int q = 0; q < 3; q++) {
      const int n = everys[q];
      const double interval = n * DT;
      worst[t][q] = 0.0;
      for (double fraction : fractions) {
        // the crossing near w t = 0.8, at this fraction of a check interval
        const double tc = (std::round(0.8 / (w * interval) - fraction) + fraction) * interval;
        const double uc = V0 / w * std::sin(w * tc), exact = V0 * std::cos(w * tc);
        const double kic = k_per_dn * std::sqrt(3.0) * uc;    // bonds stretch by sqrt3 u
        const Flight f = fly(kic, n, timings[t]);
        const double err = f.speed / exact - 1.0;
        worst[t][q] = std::max(worst[t][q], std::fabs(err));
        std::printf("timing %-8s every %2d (N dt w = %.4f): crossing at w t = %.6f, flight speed "
                    "%.10g (exact %.10g), error %+.3e, %g bonds broken, energy balance %+.2e\n",
                    timings[t], n, interval * w, w * tc, f.speed, exact, err, f.broken, f.balance);
        EXPECT_GE(f.broken, 2.0);
        // the account closes either way: the take-back is booked as released energy
        EXPECT_LT(std::fabs(f.balance), 1.0e-9);
      }
    }
  for (int t = 0; t < 2; t++) {
    const double p1 = std::log2(worst[t][1] / worst[t][0]), p2 = std::log2(worst[t][2] / worst[t][1]);
    std::printf("timing %-8s: largest errors %.3e %.3e %.3e, orders %.3f %.3f\n", timings[t], worst[t][0],
                worst[t][1], worst[t][2], p1, p2);
    const double expected = t == 0 ? 1.0 : 2.0;
    EXPECT_NEAR(p1, expected, 0.3);
    EXPECT_NEAR(p2, expected, 0.3);
  }
  for (int q = 0; q < 3; q++) EXPECT_LT(worst[1][q], 0.1 * worst[0][q]);
}
