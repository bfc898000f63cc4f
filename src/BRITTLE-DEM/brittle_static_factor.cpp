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
};

const char *StaticFactor::name()
{
  return "CHOLMOD supernodal LL^T";
}

long StaticFactor::factorize(const Sparse &A)
{
  impl->llt.compute(A);
  return impl->llt.breakdown_row();
}

Eigen::MatrixXd StaticFactor::solve(const Eigen::MatrixXd &B) const
{
  return impl->llt.solve(B);
}

double StaticFactor::factor_nonzeros() const
{
  return impl->llt.nonzeros();
}

#else

struct StaticFactor::Impl {
  Eigen::SimplicialLDLT<StaticFactor::Sparse, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt;
};

const char *StaticFactor::name()
{
  return "Eigen SimplicialLDLT (AMD)";
}

long StaticFactor::factorize(const Sparse &A)
{
  impl->ldlt.compute(A);
  const Eigen::VectorXd d = impl->ldlt.vectorD();
  if (d.size() == 0) return 0;
  Eigen::Index low = 0;
  const double smallest = d.minCoeff(&low), largest = d.cwiseAbs().maxCoeff();
  if (impl->ldlt.info() == Eigen::Success && smallest > SINGULAR_PIVOT * largest) return -1;
  // the permuted row back to a row of A
  return impl->ldlt.permutationPinv().indices()(low);
}

Eigen::MatrixXd StaticFactor::solve(const Eigen::MatrixXd &B) const
{
  return impl->ldlt.solve(B);
}

double StaticFactor::factor_nonzeros() const
{
  return (double) impl->ldlt.matrixL().nestedExpression().nonZeros();
}

#endif

StaticFactor::StaticFactor() : impl(new Impl) {}
StaticFactor::~StaticFactor() = default;
