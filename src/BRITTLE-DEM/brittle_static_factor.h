/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: sparse Cholesky factorisation of a symmetric positive
   definite stiffness, for the quasi-static solver (brittle_static_system.h).
   CHOLMOD's supernodal factorisation through Eigen when the build found
   it (BRITTLE_DEM_CHOLMOD), else Eigen's own SimplicialLDLT. Either way
   it reports where a factorisation breaks down (a pivot <= 0, or one so
   small against the largest that the matrix is singular to round-off),
   as the row of the matrix, so the caller can name the degree of freedom.
------------------------------------------------------------------------- */

#ifndef BRITTLE_STATIC_FACTOR_H
#define BRITTLE_STATIC_FACTOR_H

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <memory>

namespace BrittleDEM {

class StaticFactor {
 public:
  using Sparse = Eigen::SparseMatrix<double>;
  StaticFactor();
  ~StaticFactor();
  StaticFactor(const StaticFactor &) = delete;
  StaticFactor &operator=(const StaticFactor &) = delete;

  // factorise A (its lower triangle is read); returns -1 on success, a row
  // of A where the factorisation broke down, or -2 when A is singular to
  // round-off at a row the library does not tell
  long factorize(const Sparse &A);
  // A^{-1} B for the last factorised A
  Eigen::MatrixXd solve(const Eigen::MatrixXd &B) const;
  // which library factorises
  static const char *name();
  // nonzeros of the factor (memory: 8 bytes each, plus indices)
  double factor_nonzeros() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl;
};

}    // namespace BrittleDEM

#endif
