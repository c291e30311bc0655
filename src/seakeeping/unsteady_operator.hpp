#pragma once
// The unsteady boundary-value problem's operator at one speed, for one symmetry class
// (method.md sec. 4.3-4.5, 7): influence data computed once per speed and combined per
// encounter frequency as L0 + i omega_e L1 - omega_e^2 L2.
#include <vector>

#include "bem/dense_lu.hpp"
#include "kernels/assembly.hpp"
#include "kernels/images.hpp"
#include "seakeeping/unsteady_domain.hpp"

namespace seakeep {

/// Columns: the hull panels, then the free-surface point sources (with the images of
/// `images`). Rows: the hull collocation points (d/dn), then the free-surface collocation
/// points (the free-surface condition). The matrices are stored transposed (columns x
/// rows) so that the assembly, one field point per thread, writes contiguous memory.
struct UnsteadyOperator {
  ImageSystem images;
  Index hull_count = 0, surface_count = 0;
  std::vector<Vec3> hull_points, hull_normals;
  std::vector<UnsteadyFreeSurfaceCondition> conditions;
  DenseMatrix hull_normal_t;      ///< d phi / dn at the hull points
  DenseMatrix l0_t, l1_t, l2_t;   ///< the three parts of the free-surface condition
  DenseMatrix hull_potential_t;   ///< phi at the hull points
  DenseMatrix hull_convective_t;  ///< V . grad phi at the hull points (V the steady velocity)

  Index size() const { return hull_count + surface_count; }
  /// The system matrix at encounter frequency omega_e (the reference the transposed form
  /// is tested against; the run builds system_transposed).
  ComplexMatrix system(real omega_e) const;
  /// Its transpose, which the stored parts give column by column with contiguous reads and
  /// writes where system() must transpose; factor it with ComplexDenseLu::Given::transpose.
  ComplexMatrix system_transposed(real omega_e) const;
  /// The same into `into`, reusing its memory when it has the size already: a fresh N x N
  /// complex matrix costs more in first-touch page faults than the combination itself.
  void system_transposed(real omega_e, ComplexMatrix& into) const;
};

UnsteadyOperator assemble_unsteady_operator(const UnsteadyDomain& domain, ImageSystem images);

}  // namespace seakeep
