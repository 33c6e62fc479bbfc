// Moving Least Squares (Schaefer et al. 2006): exact at the controls, and each variant
// reproduces the transforms of its own class everywhere.
#include "mien/pixels/mls.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "mien/base/error.hpp"

namespace mien {
namespace {

Eigen::Matrix2Xd random_points(int count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> coordinate(0, 200);
  Eigen::Matrix2Xd points(2, count);
  for (int i = 0; i < count; ++i) points.col(i) << coordinate(random), coordinate(random);
  return points;
}

TEST(MlsTest, InterpolatesItsControlPointsExactly) {
  const Eigen::Matrix2Xd p = random_points(12, 1);
  const Eigen::Matrix2Xd q = p + 5.0 * random_points(12, 2) / 200.0;  // arbitrary displacements
  for (const MlsVariant variant : {MlsVariant::affine, MlsVariant::similarity, MlsVariant::rigid})
    for (int i = 0; i < p.cols(); ++i)
      EXPECT_LT((mls_deform(p, q, p.col(i), variant) - q.col(i)).norm(), 1e-12) << mls_variant_name(variant);
}

TEST(MlsTest, EachVariantReproducesItsOwnTransformEverywhere) {
  const Eigen::Matrix2Xd p = random_points(20, 3);
  const Eigen::Matrix2Xd v = random_points(50, 4);
  const Eigen::Vector2d shift(7.5, -3.25);
  const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(0.3).toRotationMatrix();
  Eigen::Matrix2d affine;
  affine << 1.2, 0.3, -0.1, 0.8;
  const struct {
    MlsVariant variant;
    Eigen::Matrix2d linear;
  } cases[] = {{MlsVariant::affine, affine}, {MlsVariant::similarity, 1.4 * rotation},
               {MlsVariant::rigid, rotation}};
  for (const auto& c : cases) {
    const Eigen::Matrix2Xd q = (c.linear * p).colwise() + shift;
    for (int i = 0; i < v.cols(); ++i) {
      const Eigen::Vector2d expected = c.linear * v.col(i) + shift;
      EXPECT_LT((mls_deform(p, q, v.col(i), c.variant) - expected).norm(), 1e-9) << mls_variant_name(c.variant);
    }
  }
}

TEST(MlsTest, RigidDoesNotReproduceAScaling) {
  // The check above could pass with any variant reproducing everything: rigid must not.
  const Eigen::Matrix2Xd p = random_points(20, 5);
  const Eigen::Matrix2Xd q = 1.5 * p;
  const Eigen::Vector2d v(100, 100);
  EXPECT_GT((mls_deform(p, q, v, MlsVariant::rigid) - 1.5 * v).norm(), 1.0);
  EXPECT_LT((mls_deform(p, q, v, MlsVariant::similarity) - 1.5 * v).norm(), 1e-9);
}

TEST(MlsTest, GridFieldIsExactAtItsNodesAndCloseBetween) {
  const Eigen::Matrix2Xd p = random_points(16, 6);
  Eigen::Matrix2Xd q = p;
  for (int i = 0; i < p.cols(); ++i) q.col(i) += Eigen::Vector2d(std::sin(p(0, i) / 40), std::cos(p(1, i) / 50)) * 4;
  const Rect region{0, 0, 200, 200};
  const MlsField field(p, q, MlsVariant::rigid, region, 8);
  double worst_node = 0, worst_between = 0;
  for (int y = 0; y < 200; y += 4)
    for (int x = 0; x < 200; x += 4) {
      const Eigen::Vector2d point(x + 0.5, y + 0.5);
      const double error = (field.displacement(point.x(), point.y()) -
                            (mls_deform(p, q, point, MlsVariant::rigid) - point)).norm();
      ((x % 8 == 0 && y % 8 == 0) ? worst_node : worst_between) =
          std::max((x % 8 == 0 && y % 8 == 0) ? worst_node : worst_between, error);
    }
  EXPECT_LT(worst_node, 1e-9);
  // Between nodes the bilinear interpolation departs little from exact MLS (displacements of
  // up to 4 px varying over tens of pixels): well under a tenth of a pixel except near controls.
  EXPECT_LT(worst_between, 0.6);
  std::printf("MLS grid step 8: worst error between nodes %.3f px\n", worst_between);
}

TEST(MlsTest, ParsesVariantNames) {
  EXPECT_EQ(parse_mls_variant("rigid"), MlsVariant::rigid);
  EXPECT_EQ(parse_mls_variant("affine"), MlsVariant::affine);
  EXPECT_THROW(parse_mls_variant("elastic"), Error);
}

}  // namespace
}  // namespace mien
