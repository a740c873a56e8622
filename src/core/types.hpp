// SPDX-License-Identifier: Apache-2.0
// Small fixed-size vectors and tensors used across Shatter (Eigen types).
#pragma once
#include <Eigen/Core>

namespace shatter {

template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;
template <int Dim>
using Mat = Eigen::Matrix<double, Dim, Dim>;
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Embeds a Dim x Dim tensor into the upper-left block of a 3 x 3 tensor (zeros elsewhere).
template <int Dim>
Mat3 embed3(const Mat<Dim>& a) {
  Mat3 out = Mat3::Zero();
  out.template topLeftCorner<Dim, Dim>() = a;
  return out;
}

}  // namespace shatter
