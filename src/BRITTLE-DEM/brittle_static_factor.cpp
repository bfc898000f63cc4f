/* ----------------------------------------------------------------------
   BRITTLE-DEM: sparse Cholesky factorisation (see brittle_static_factor.h)
------------------------------------------------------------------------- */

#include "brittle_static_factor.h"

#include <cmath>

#ifdef BRITTLE_DEM_CHOLMOD
#include <Eigen/CholmodSupport>
#else
#include <Eigen/SparseCholesky>
#endif

using namespace BrittleDEM;

namespace {
// a pivot this small against the largest one is a zero: the matrix is
// singular to round-off (a mechanism the caller did not remove)
constexpr double SINGULAR_PIVOT = 1e-12;
}    // namespace

#ifdef BRITTLE_DEM_CHOLMOD

// Eigen's CHOLMOD wrapper keeps the factor protected: this opens it for
// the breakdown column and the pivots' spread
class CholmodFactor : public Eigen::CholmodSupernodalLLT<StaticFactor::Sparse, Eigen::Lower> {
 public:
  long breakdown_row()
  {
    cholmod_factor *L = m_cholmodFactor;
    if (!L) return 0;
    const int *perm = static_cast<const int *>(L->Perm);
    if (L->minor < L->n) return perm ? perm[L->minor] : (long) L->minor;
    // cholmod_rcond: (min / max of the diagonal of L)^2, the pivots' spread
    const double rcond = cholmod_rcond(L, &cholmod());
    return rcond < SINGULAR_PIVOT ? -2 : -1;
  }
  double nonzeros() const
  {
    const cholmod_factor *L = m_cholmodFactor;
    return L ? (L->is_super ? (double) L->xsize : (double) L->nzmax) : 0.0;
  }
};

struct StaticFactor::Impl {
  CholmodFactor llt;
  Eigen::VectorXd scale;
  long factorize_scaled(const Sparse &A)
  {
    llt.compute(A);
    return llt.breakdown_row();
  }
  Eigen::MatrixXd solve_scaled(const Eigen::MatrixXd &B) const { return llt.solve(B); }
  double nonzeros() const { return llt.nonzeros(); }
};

const char *StaticFactor::name()
{
  return "CHOLMOD supernodal LL^T";
}


#else

struct StaticFactor::Impl {
  Eigen::SimplicialLDLT<StaticFactor::Sparse, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt;
  Eigen::VectorXd scale;
  long factorize_scaled(const Sparse &A)
  {
    ldlt.compute(A);
    if (ldlt.info() != Eigen::Success) {
      // an exact zero pivot stops Eigen there, leaving the later pivots
      // unset: a small shift lets it run through, and the mechanism shows
      // as the smallest pivot
      ldlt.setShift(SINGULAR_PIVOT);
      ldlt.compute(A);
      ldlt.setShift(0.0);
      if (ldlt.info() != Eigen::Success) return -2;
      return smallest_pivot_row(true);
    }
    return smallest_pivot_row(false);
  }
  // the row of A with the smallest pivot: if it is a zero against the
  // largest, or always when the matrix is known to be singular; else -1
  long smallest_pivot_row(bool singular) const
  {
    const Eigen::VectorXd d = ldlt.vectorD();
    if (d.size() == 0) return -1;
    Eigen::Index low = 0;
    const double smallest = d.minCoeff(&low), largest = d.cwiseAbs().maxCoeff();
    if (!singular && smallest > SINGULAR_PIVOT * largest) return -1;
    return ldlt.permutationPinv().indices()(low);    // the permuted row back to a row of A
  }
  Eigen::MatrixXd solve_scaled(const Eigen::MatrixXd &B) const { return ldlt.solve(B); }
  double nonzeros() const { return (double) ldlt.matrixL().nestedExpression().nonZeros(); }
};

const char *StaticFactor::name()
{
  return "Eigen SimplicialLDLT (AMD)";
}

#endif

/* ----------------------------------------------------------------------
   A is factorised as S A S with S = diag(A)^-1/2, so that the pivot tests
   see a unit diagonal: rotations (stiffness ~ kt l0^2) and translations
   (~ kn) alike, in any units
------------------------------------------------------------------------- */

long StaticFactor::factorize(const Sparse &A)
{
  const Eigen::Index n = A.rows();
  impl->scale.resize(n);
  const Eigen::VectorXd diag = A.diagonal();
  for (Eigen::Index i = 0; i < n; i++) {
    if (!(diag[i] > 0.0)) return (long) i;    // no stiffness at all at that unknown
    impl->scale[i] = 1.0 / std::sqrt(diag[i]);
  }
  Sparse scaled = impl->scale.asDiagonal() * A * impl->scale.asDiagonal();
  return impl->factorize_scaled(scaled);
}

Eigen::MatrixXd StaticFactor::solve(const Eigen::MatrixXd &B) const
{
  return impl->scale.asDiagonal() * impl->solve_scaled(impl->scale.asDiagonal() * B);
}

double StaticFactor::factor_nonzeros() const
{
  return impl->nonzeros();
}

StaticFactor::StaticFactor() : impl(new Impl) {}
StaticFactor::~StaticFactor() = default;
