// Nearest and linear (inverse distance) weights.
#include "deform/deform.h"
#include "test_util.h"

using namespace deform;

TEST(SimpleWeights, NearestAndInverseDistance) {
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 4, 0, 0, 1, 0, 0, 3, 1, 0;
  Handles H;
  std::string err;
  ASSERT_TRUE(parseHandles("2 3 0 0 0 4 0 0 2 0 1 0 2 0 2", "h", H, err)) << err;
  HandleConstraints hc;
  ASSERT_TRUE(handleConstraints(V, H, HandleRule(), hc, err)) << err;
  const Eigen::MatrixXd N = nearestWeights(V, H, hc);
  Eigen::MatrixXd expectN(4, 2);
  expectN << 1, 0, 0, 1, 1, 0, 0, 1;
  EXPECT_EQ(N, expectN);
  const Eigen::MatrixXd L = linearWeights(V, H, hc);
  // vertex 2 at x=1: distances 1 and 3 -> (1, 1/3) normalized -> (3/4, 1/4)
  EXPECT_NEAR(L(2, 0), 0.75, 1e-15);
  EXPECT_NEAR(L(2, 1), 0.25, 1e-15);
  // vertex 3 at (3,1): distances sqrt10 and sqrt2
  const double a = 1 / std::sqrt(10.0), b = 1 / std::sqrt(2.0);
  EXPECT_NEAR(L(3, 0), a / (a + b), 1e-15);
  // handles' own vertices are exact
  EXPECT_EQ(L(0, 0), 1.0);
  EXPECT_EQ(L(0, 1), 0.0);
  EXPECT_EQ(L(1, 1), 1.0);
  const Eigen::MatrixXd U = linearWeights(V, H, hc, false);
  EXPECT_NEAR(U(2, 1), 1.0 / 3.0, 1e-15);
  // bone handle: distance to the segment
  ASSERT_TRUE(parseHandles("3 3 0 0 0 1 0 0 4 0 0  1 2  1 2 0 1  0 2", "h", H, err)) << err;
  ASSERT_TRUE(handleConstraints(V, H, HandleRule(), hc, err)) << err;
  const Eigen::MatrixXd N2 = nearestWeights(V, H, hc);
  EXPECT_EQ(N2(2, 1), 1.0);  // vertex 2 (x=1) lies on the bone (column 1)
  EXPECT_EQ(N2(1, 0), 1.0);  // vertex 1 is the point handle
}
