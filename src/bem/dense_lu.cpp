#include "bem/dense_lu.hpp"

#include <fmt/format.h>
#include <lapacke.h>

#include <stdexcept>

namespace seakeep {

DenseLu::DenseLu(DenseMatrix matrix, Given given) : factors_(std::move(matrix)), given_(given) {
  if (factors_.rows() != factors_.cols()) throw std::invalid_argument("DenseLu: matrix not square");
  const int n = int(factors_.rows());
  pivots_.resize(size_t(n));
  // Eigen's default storage is column-major, as LAPACK wants it.
  const int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, factors_.data(), n, pivots_.data());
  if (info > 0)
    throw std::runtime_error(fmt::format("LU factorisation: the matrix is singular (pivot {})", info));
  if (info < 0) throw std::runtime_error(fmt::format("LU factorisation: bad argument {}", -info));
}

DenseVector DenseLu::solve(const DenseVector& rhs) const {
  DenseVector x = rhs;
  const int n = int(factors_.rows());
  LAPACKE_dgetrs(LAPACK_COL_MAJOR, given_ == Given::transpose ? 'T' : 'N', n, 1, factors_.data(), n,
                 pivots_.data(), x.data(), n);
  return x;
}

ComplexDenseLu::ComplexDenseLu(ComplexMatrix matrix, Given given) : factors_(std::move(matrix)), given_(given) {
  if (factors_.rows() != factors_.cols())
    throw std::invalid_argument("ComplexDenseLu: matrix not square");
  const int n = int(factors_.rows());
  pivots_.resize(size_t(n));
  // std::complex<double> has the layout of LAPACK's double complex.
  const int info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n,
                                  reinterpret_cast<lapack_complex_double*>(factors_.data()), n,
                                  pivots_.data());
  if (info > 0)
    throw std::runtime_error(fmt::format("complex LU factorisation: the matrix is singular (pivot {})", info));
  if (info < 0) throw std::runtime_error(fmt::format("complex LU factorisation: bad argument {}", -info));
}

ComplexMatrix ComplexDenseLu::solve(const ComplexMatrix& rhs) const {
  ComplexMatrix x = rhs;
  const int n = int(factors_.rows());
  // Factors of A^T: (A^T)^T x = b is zgetrs with 'T' (transpose, not conjugate).
  LAPACKE_zgetrs(LAPACK_COL_MAJOR, given_ == Given::transpose ? 'T' : 'N', n, int(x.cols()),
                 reinterpret_cast<const lapack_complex_double*>(factors_.data()), n, pivots_.data(),
                 reinterpret_cast<lapack_complex_double*>(x.data()), n);
  return x;
}

}  // namespace seakeep
