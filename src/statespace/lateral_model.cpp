#include "statespace/lateral_model.h"

#include <algorithm>

namespace railsim {

LateralStateSpaceModel::LateralStateSpaceModel(const LateralLayout& layout)
    : layout_(layout), model_(layout.getLayout()) {}

Eigen::MatrixXd LateralStateSpaceModel::calcB() const {
  // The linear model's inputs are {x_C'; x_C; y_a} with x_C the cross-level of the wheelsets
  // that roll with the track; a welded one has none. The speed does not enter B (the contact has
  // no constrained coordinate), so any positive one does.
  const Eigen::MatrixXd b = model_.calcB(1.0);
  const std::vector<int>& wheelsets = layout_.getWheelsets();
  const int n_w = static_cast<int>(wheelsets.size());
  const VehicleLayout& linear = model_.getLayout();
  const int n_c = linear.getNumConstrained();
  Eigen::MatrixXd result = Eigen::MatrixXd::Zero(b.rows(), 3 * n_w);
  for (int k = 0; k < n_c; ++k) {
    const int body = linear.getConstrainedCoordinates()[k].body;
    const int w = static_cast<int>(std::find(wheelsets.begin(), wheelsets.end(), body) -
                                   wheelsets.begin());
    result.col(w) = b.col(k);
    result.col(n_w + w) = b.col(n_c + k);
  }
  result.rightCols(n_w) = b.rightCols(n_w);
  return result;
}

}  // namespace railsim
