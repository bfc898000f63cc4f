/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: compute brittle/energy, the energy account of a bonded
   disk system, for thermo output:
     1 bond elastic energy (intact bonds and closed cracks)
     2 translational kinetic energy
     3 rotational kinetic energy of discs, I = m r^2 / 2
     4 energy dissipated by the bonds' damping (accumulated)
     5 elastic energy released by ruptures (accumulated, fix brittle/break)
     6 work done by the boundaries (accumulated, fix brittle/boundary)
     7 the integrator's term, -dt^2/8 sum (|f|^2/m + tau^2/I): velocity
       Verlet conserves 1 + 2 + 3 + 7 exactly for a linear lattice
   The scalar is 1 + 2 + 3 + 4 + 5 - 6 + 7, constant up to the contact
   law's nonlinearity and the dampers. The group is ignored: every term is
   of the whole system.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(brittle/energy,ComputeBrittleEnergy);
// clang-format on
#else

#ifndef LMP_COMPUTE_BRITTLE_ENERGY_H
#define LMP_COMPUTE_BRITTLE_ENERGY_H

#include "brittle_host.h"
#include "compute.h"

namespace LAMMPS_NS {

class ComputeBrittleEnergy : public BrittleHost::Compute {
 public:
  ComputeBrittleEnergy(class LAMMPS *, int, char **);
  ~ComputeBrittleEnergy() override;
  void init() override;
  double compute_scalar() override;
  void compute_vector() override;

 private:
  class BondBrittle *bond;
};

}    // namespace LAMMPS_NS

#endif
#endif
