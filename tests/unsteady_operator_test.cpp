// The unsteady operator's system matrix built transposed, column by column from the stored
// parts (the fast path of every frequency), is the transpose of the one built row by row,
// and its LU solves the same system: the same strengths, and A x = b to rounding.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "bem/dense_lu.hpp"
#include "seakeeping/unsteady_operator.hpp"
#include "support/case_problem.hpp"

namespace seakeep {
namespace {

UnsteadyOperator coarse_wigley_operator() {
  const testing::LoadedCase wigley = testing::load_case("examples/wigley_classic.yaml", 16, 4);
  return assemble_unsteady_operator(classical_domain(wigley.problem, testing::coarse_wigley_steady_options(10)),
                                    ImageSystem::symmetric_in_y());
}

TEST(UnsteadyOperator, TheTransposedSystemSolvesTheSameProblem) {
  const UnsteadyOperator op = coarse_wigley_operator();
  const real omega_e = 4.0;  // rad/s: tau about 1.5 at the example's speed
  const ComplexMatrix a = op.system(omega_e);
  const ComplexMatrix a_transposed = op.system_transposed(omega_e);
  // The same arithmetic, entry for entry.
  EXPECT_EQ((a_transposed - a.transpose()).cwiseAbs().maxCoeff(), 0.0);

  std::mt19937 random(11);
  std::normal_distribution<real> normal;
  ComplexMatrix b(op.size(), 4);
  for (Index j = 0; j < b.cols(); ++j)
    for (Index i = 0; i < b.rows(); ++i) b(i, j) = complex(normal(random), normal(random));
  const ComplexMatrix x = ComplexDenseLu(a).solve(b);
  const ComplexMatrix x_from_transpose = ComplexDenseLu(a_transposed, ComplexDenseLu::Given::transpose).solve(b);
  const real difference = (x_from_transpose - x).norm() / x.norm();
  const real residual = (a * x_from_transpose - b).norm() / b.norm();
  std::cout << op.size() << " unknowns: strengths differ by " << difference << ", residual " << residual << "\n";
  EXPECT_LT(difference, 1e-10);
  EXPECT_LT(residual, 1e-12);
}

}  // namespace
}  // namespace seakeep
