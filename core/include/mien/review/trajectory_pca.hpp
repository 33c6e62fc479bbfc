// A trajectory of coefficient vectors (β_t) reduced to its first principal components, as
// the paper's Fig. 3 draws the expression trajectory of a shot in 3D.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace mien {

// Rows: the trajectory's points projected on its first `components` principal axes
// (centred on the trajectory's mean); T × components.
Eigen::MatrixXd principal_coordinates(const std::vector<Eigen::VectorXd>& trajectory,
                                      int components);

}  // namespace mien
