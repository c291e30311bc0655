#pragma once
// Dense LU factorisation through LAPACK (dgetrf/dgetrs, multithreaded in OpenBLAS): the
// direct solver of the steady problem's unsymmetric system (method.md sec. 7).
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

}  // namespace seakeep
