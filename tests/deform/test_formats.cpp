// Handles, pose and weight files: good input parses, bad input gets a message naming the file
// (and line), and a failed write leaves no file behind.
#include <cstdio>

#include "deform/deform.h"
#include "test_util.h"

using namespace deform;

TEST(HandlesFile, ParsesTheHomeworkExample) {
  Handles H;
  std::string err;
  ASSERT_TRUE(parseHandles("3 3 1 0 1 0 0 1 0 1 1 3 0 1 2 0 2 0 2", "h.txt", H, err)) << err;
  EXPECT_EQ(H.C.rows(), 3);
  EXPECT_EQ(H.count(), 3);
  EXPECT_EQ(H.C(2, 1), 1.0);
  EXPECT_EQ(H.P(2), 2);
  EXPECT_EQ(H.BE.rows(), 0);
  // a bone between positions 0 and 1, no point handles
  ASSERT_TRUE(parseHandles("2 3 0 0 0 1 0 0  0  1 2 0 1  0 2", "b.txt", H, err)) << err;
  EXPECT_EQ(H.count(), 1);
  EXPECT_EQ(H.BE(0, 1), 1);
  EXPECT_NE(H.describe(0).find("bone handle 0"), std::string::npos);
}

TEST(HandlesFile, BadInputIsRejectedWithAMessage) {
  struct Case {
    const char* text;
    const char* expect;
  } cases[] = {
      {"", "empty"},
      {"3 3 1 0 1 0 0 1 0 1", "ends inside the handle positions"},
      {"3 3 1 0 1 0 0 1 0 1 1 3 0 1", "ends inside the point handle"},
      {"3 3 1 0 1 0 0 1 0 x 1 3 0 1 2 0 2 0 2", "got 'x'"},
      {"3 3 1 0 1 0 0 1 0 1 1 3 0 1 7 0 2 0 2", "out of range"},
      {"3 3 1 0 1 0 0 1 0 1 1 3 0 1 -1 0 2 0 2", "out of range"},
      {"3 3 1 0 1 0 0 1 0 1 1 3 0 1 1.5 0 2 0 2", "integer"},
      {"3 2 1 0 1 0 0 1 3 0 1 2 0 2 0 2", "3 columns"},
      {"3 3 1 0 1 0 0 1 0 1 1 3 0 1 2 0 2", "ends before the cage edge"},
      {"3 3 1 0 1 0 0 1 0 1 1 3 0 1 2 0 2 0 2 5", "unexpected '5'"},
  };
  for (const auto& c : cases) {
    Handles H;
    std::string err;
    EXPECT_FALSE(parseHandles(c.text, "bad_handles.txt", H, err)) << c.text;
    EXPECT_NE(err.find("bad_handles.txt"), std::string::npos) << err;
    EXPECT_NE(err.find(c.expect), std::string::npos) << "'" << c.text << "' -> " << err;
  }
  Handles H;
  std::string err;
  EXPECT_FALSE(readHandles("/nonexistent/handles.txt", H, err));
  EXPECT_NE(err.find("/nonexistent/handles.txt"), std::string::npos) << err;
}

TEST(HandleConstraints, OffMeshAndCageAndConflicts) {
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  Handles H;
  std::string err;
  HandleConstraints hc;
  ASSERT_TRUE(parseHandles("2 3 0 0 0 5 5 5 2 0 1 0 2 0 2", "h", H, err)) << err;
  EXPECT_FALSE(handleConstraints(V, H, HandleRule(), hc, err));
  EXPECT_NE(err.find("point handle 1 at (5, 5, 5) is not on the mesh"), std::string::npos) << err;
  ASSERT_TRUE(parseHandles("2 3 0 0 0 1 0 0 2 0 1 0 2 1 2 0 1", "h", H, err)) << err;
  EXPECT_FALSE(handleConstraints(V, H, HandleRule(), hc, err));
  EXPECT_NE(err.find("cage edges are not supported"), std::string::npos) << err;
  ASSERT_TRUE(parseHandles("2 3 0 0 0 0 0 0 2 0 1 0 2 0 2", "h", H, err)) << err;
  EXPECT_FALSE(handleConstraints(V, H, HandleRule(), hc, err));
  EXPECT_NE(err.find("both constrain mesh vertex 0"), std::string::npos) << err;
  // a bone along the x edge constrains both of its vertices; a point handle another
  ASSERT_TRUE(parseHandles("3 3 0 0 0 1 0 0 0 0 1 1 2 1 2 0 1 0 2", "h", H, err)) << err;
  ASSERT_TRUE(handleConstraints(V, H, HandleRule(), hc, err)) << err;
  ASSERT_EQ(hc.b.size(), 3);
  EXPECT_EQ(hc.owner[0], 1);  // vertex 0: the bone (column 1)
  EXPECT_EQ(hc.owner[1], 1);
  EXPECT_EQ(hc.owner[2], 0);  // vertex 3: the point handle
}

TEST(PoseFile, TranslationsMatricesAndErrors) {
  Pose P;
  std::string err;
  ASSERT_TRUE(parsePose("# two handles\n1 2 3\n\n0 -1 0 4  1 0 0 5  0 0 1 6 # rotation\n", "p.txt",
                        2, P, err))
      << err;
  ASSERT_EQ(P.rows(), 8);
  Eigen::MatrixXd V(1, 3);
  V << 1, 0, 0;
  Eigen::MatrixXd W(1, 2);
  W << 0, 1;  // the second handle's rotation about z by 90 degrees, then (4,5,6)
  Eigen::MatrixXd out = applyPose(lbsMatrix(V, W), P);
  EXPECT_LT((out - Eigen::RowVector3d(4, 6, 6)).norm(), 1e-15) << out;
  W << 1, 0;
  out = applyPose(lbsMatrix(V, W), P);
  EXPECT_LT((out - Eigen::RowVector3d(2, 2, 3)).norm(), 1e-15) << out;
  EXPECT_FALSE(parsePose("1 2 3\n", "p.txt", 2, P, err));
  EXPECT_NE(err.find("1 transform(s) but there are 2 handle(s)"), std::string::npos) << err;
  EXPECT_FALSE(parsePose("1 2 3\n1 2\n", "p.txt", 2, P, err));
  EXPECT_NE(err.find("p.txt:2:"), std::string::npos) << err;
  EXPECT_FALSE(parsePose("1 2 3\n1 2 zz\n", "p.txt", 2, P, err));
  EXPECT_NE(err.find("p.txt:2: expected a number, got 'zz'"), std::string::npos) << err;
}

TEST(WeightFiles, RoundTripAllFormats) {
  const std::string dir = scratchDir();
  Eigen::MatrixXd V(3, 3);
  V << 0, 0, 0, 1, 2, 3, -1, 0.5, 2;
  Eigen::MatrixXd W(3, 2);
  W << 1, 0, 0.25, 0.75, 1.0 / 3.0, 2.0 / 3.0;
  for (auto [fmt, name] :
       {std::pair{WeightFormat::Lbs, "w.lbs.txt"}, std::pair{WeightFormat::Dmat, "w.dmat"},
        std::pair{WeightFormat::Plain, "w.txt"}}) {
    const std::string p = dir + "/" + name;
    std::string err;
    ASSERT_TRUE(writeWeights(p, V, W, fmt, err)) << err;
    Eigen::MatrixXd R;
    ASSERT_TRUE(readWeights(p, V, 2, R, err)) << err;
    EXPECT_EQ(R, W) << name;
    ASSERT_TRUE(readWeights(p, V, -1, R, err)) << err;
    EXPECT_EQ(R, W) << name << " (format detected without the handle count)";
    EXPECT_FALSE(readWeights(p, V, 3, R, err)) << name;
    EXPECT_NE(err.find("there are 3 handles"), std::string::npos) << err;
  }
  // dmat header then values
  std::string text;
  ASSERT_TRUE(std::ifstream(dir + "/w.dmat") >> text);
  EXPECT_EQ(text, "2");
  // a failed write leaves nothing
  std::string err;
  EXPECT_FALSE(writeWeights(dir + "/missing_dir/w.txt", V, W, WeightFormat::Plain, err));
  EXPECT_FALSE(fileExists(dir + "/missing_dir/w.txt"));
  EXPECT_FALSE(err.empty());
  // bad tables
  writeText(dir + "/bad.txt", "0.5 0.5\n0.25\n");
  Eigen::MatrixXd R;
  EXPECT_FALSE(readWeights(dir + "/bad.txt", V, 2, R, err));
  EXPECT_NE(err.find("bad.txt:2:"), std::string::npos) << err;
  writeText(dir + "/rows.txt", "0.5 0.5\n0.25 0.75\n");
  EXPECT_FALSE(readWeights(dir + "/rows.txt", V, 2, R, err));
  EXPECT_NE(err.find("mesh has 3 vertices"), std::string::npos) << err;
}
