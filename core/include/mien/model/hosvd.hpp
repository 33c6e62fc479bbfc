// Higher-order SVD (De Lathauwer et al. 2000) of a 3-mode data tensor along its second and
// third modes, as Vlasic et al. (2005) use it to build a multilinear face model: the shape
// mode (first) is kept whole, the expression and identity modes are truncated.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace mien {

// A dense tensor D of size n1 × n2 × n3, stored as n1 slabs of n2 × n3 (row-major):
// D(a, b, c) = values[(a * n2 + b) * n3 + c].
struct Tensor3 {
  int n1 = 0, n2 = 0, n3 = 0;
  std::vector<double> values;
  double& operator()(int a, int b, int c) {
    return values[(static_cast<size_t>(a) * n2 + b) * n3 + c];
  }
  double operator()(int a, int b, int c) const {
    return values[(static_cast<size_t>(a) * n2 + b) * n3 + c];
  }
};

struct Hosvd {
  Eigen::MatrixXd u2;       // n2 × k2, orthonormal columns: the mode-2 singular vectors
  Eigen::MatrixXd u3;       // n3 × k3
  Eigen::VectorXd energy2;  // squared singular values of the mode-2 unfolding, all n2, descending
  Eigen::VectorXd energy3;  // the same for mode 3
  Tensor3 core;             // n1 × k2 × k3: D ×2 u2ᵀ ×3 u3ᵀ
};

// Truncated HOSVD: D ≈ core ×2 u2 ×3 u3. The singular vectors come from the eigenvectors of
// the small Gram matrices of the unfoldings (n2 × n2 and n3 × n3), so the cost is linear in n1.
Hosvd truncated_hosvd(const Tensor3& data, int keep2, int keep3);

}  // namespace mien
