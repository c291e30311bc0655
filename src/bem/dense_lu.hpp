#pragma once
// Dense LU factorisation through LAPACK (dgetrf/dgetrs, multithreaded in OpenBLAS): the
// direct solvers of the steady problem's real and the unsteady problem's complex
// unsymmetric systems (method.md sec. 7).
#include <vector>

#include "bem/neumann_solver.hpp"

namespace seakeep {

class DenseLu {
 public:
  DenseLu() = default;
  /// Factors `matrix` in place of a copy; throws std::runtime_error if it is singular.
  explicit DenseLu(DenseMatrix matrix);
  Index size() const { return factors_.rows(); }
  DenseVector solve(const DenseVector& rhs) const;

 private:
  DenseMatrix factors_;
  std::vector<int> pivots_;
};

using ComplexMatrix = Eigen::Matrix<complex, Eigen::Dynamic, Eigen::Dynamic>;

/// LAPACK zgetrf/zgetrs: one factorisation per encounter frequency and symmetry class,
/// shared by its four right-hand sides.
class ComplexDenseLu {
 public:
  ComplexDenseLu() = default;
  explicit ComplexDenseLu(ComplexMatrix matrix);
  Index size() const { return factors_.rows(); }
  /// Solves for every column of `rhs`.
  ComplexMatrix solve(const ComplexMatrix& rhs) const;

 private:
  ComplexMatrix factors_;
  std::vector<int> pivots_;
};

}  // namespace seakeep
