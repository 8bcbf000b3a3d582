// Pose files (deform/README.md): one line per handle, in weight-column order, holding either
// `tx ty tz` (a translation) or 12 numbers, a 3 by 4 affine matrix row-major
// (`r00 r01 r02 tx  r10 r11 r12 ty  r20 r21 r22 tz`). '#' starts a comment; blank lines are
// ignored.
#include <sstream>

#include "deform/deform.h"
#include "io_util.h"

namespace deform {

bool parsePose(const std::string& text, const std::string& name, int handles, Pose& pose,
               std::string& error) {
  std::vector<std::vector<double>> rows;
  std::vector<int> lines;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::vector<double> vals;
    if (!io::parseNumbers(line, name, lineNo, vals, error)) return false;
    if (vals.empty()) continue;
    if (vals.size() != 3 && vals.size() != 12) {
      error = name + ":" + std::to_string(lineNo) + ": a pose line holds 3 numbers (translation) " +
              "or 12 (3x4 matrix), not " + std::to_string(vals.size());
      return false;
    }
    rows.push_back(vals);
    lines.push_back(lineNo);
  }
  if (static_cast<int>(rows.size()) != handles) {
    error = name + ": the pose has " + std::to_string(rows.size()) +
            " transform(s) but there are " + std::to_string(handles) + " handle(s)";
    return false;
  }
  pose = identityPose(handles);
  for (int j = 0; j < handles; ++j) {
    const auto& v = rows[j];
    Eigen::Matrix<double, 3, 4> T;
    if (v.size() == 3) {
      T.leftCols<3>().setIdentity();
      T.col(3) << v[0], v[1], v[2];
    } else {
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) T(r, c) = v[4 * r + c];
    }
    pose.block<4, 3>(4 * j, 0) = T.transpose();
  }
  return true;
}

bool readPose(const std::string& path, int handles, Pose& pose, std::string& error) {
  std::string text;
  if (!io::readFile(path, text, error)) return false;
  return parsePose(text, path, handles, pose, error);
}

}  // namespace deform
