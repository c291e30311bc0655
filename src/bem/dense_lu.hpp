#pragma once
// Dense LU factorisation through LAPACK (dgetrf/dgetrs, multithreaded in OpenBLAS): the
// direct solvers of the steady problem's real and the unsteady problem's complex
// unsymmetric systems (method.md sec. 7).
#include <utility>
#include <vector>

#include "bem/neumann_solver.hpp"

namespace seakeep {

/// What a factorisation is handed: the system A itself, or its transpose A^T (which some
/// assemblies can write with contiguous stores where A would need a strided transpose).
/// Either way solve() solves A x = b: for A^T through getrs' transposed solve.
enum class LuInput { system, transpose };

class DenseLu {
 public:
  using Given = LuInput;
  DenseLu() = default;
  /// Factors `matrix` in place of a copy; throws std::runtime_error if it is singular.
  explicit DenseLu(DenseMatrix matrix, Given given = Given::system);
  Index size() const { return factors_.rows(); }
  /// Solves A x = b.
  DenseVector solve(const DenseVector& rhs) const;

 private:
  DenseMatrix factors_;
  std::vector<int> pivots_;
  Given given_ = Given::system;
};

using ComplexMatrix = Eigen::Matrix<complex, Eigen::Dynamic, Eigen::Dynamic>;

/// LAPACK zgetrf/zgetrs: one factorisation per encounter frequency and symmetry class,
/// shared by its four right-hand sides.
class ComplexDenseLu {
 public:
  using Given = LuInput;

  ComplexDenseLu() = default;
  explicit ComplexDenseLu(ComplexMatrix matrix, Given given = Given::system);
  Index size() const { return factors_.rows(); }
  /// Solves A x = b for every column b of `rhs`.
  ComplexMatrix solve(const ComplexMatrix& rhs) const;
  /// Hands the factors' memory back (the factorisation is gone), so that the next system of
  /// the same size can be built in it without new pages.
  ComplexMatrix release() && { return std::move(factors_); }

 private:
  ComplexMatrix factors_;
  std::vector<int> pivots_;
  Given given_ = Given::system;
};

}  // namespace seakeep
