// Weight files: the homework's LBS matrix, libigl's text .dmat, a plain table.
//   lbs    #V lines of 4h numbers: w_i0 x_i, w_i0 y_i, w_i0 z_i, w_i0, w_i1 x_i, ...
//   dmat   first line "cols rows", then the cols*rows values column-major, one per line
//   plain  #V lines of h numbers
#include <cmath>
#include <iomanip>
#include <sstream>

#include "deform/deform.h"
#include "io_util.h"

namespace deform {

bool writeWeights(const std::string& path, const Eigen::MatrixXd& V, const Eigen::MatrixXd& W,
                  WeightFormat format, std::string& error) {
  if (format == WeightFormat::Lbs && V.rows() != W.rows()) {
    error = "internal: vertex and weight row counts differ";
    return false;
  }
  io::OutFile out(path);
  if (!out.ok()) {
    error = out.openError();
    return false;
  }
  std::ostream& s = out.stream();
  s << std::setprecision(17);
  if (format == WeightFormat::Dmat) {
    s << W.cols() << " " << W.rows() << "\n";
    for (Eigen::Index j = 0; j < W.cols(); ++j)
      for (Eigen::Index i = 0; i < W.rows(); ++i) s << W(i, j) << "\n";
  } else {
    const Eigen::MatrixXd A = format == WeightFormat::Lbs ? lbsMatrix(V, W) : W;
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
      for (Eigen::Index j = 0; j < A.cols(); ++j) s << (j ? " " : "") << A(i, j);
      s << "\n";
    }
  }
  return out.commit(error);
}

bool readTable(const std::string& path, Eigen::MatrixXd& A, std::string& error) {
  std::string text;
  if (!io::readFile(path, text, error)) return false;
  std::istringstream in(text);
  std::string line;
  std::vector<std::vector<double>> rows;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    std::vector<double> vals;
    if (!io::parseNumbers(line, path, lineNo, vals, error)) return false;
    if (vals.empty()) continue;
    if (!rows.empty() && vals.size() != rows[0].size()) {
      error = path + ":" + std::to_string(lineNo) + ": " + std::to_string(vals.size()) +
              " numbers, but the first row has " + std::to_string(rows[0].size());
      return false;
    }
    rows.push_back(std::move(vals));
  }
  if (rows.empty()) {
    error = path + ": empty file";
    return false;
  }
  A.resize(rows.size(), rows[0].size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < rows[i].size(); ++j) A(i, j) = rows[i][j];
  return true;
}

namespace {

bool looksLikeLbs(const Eigen::MatrixXd& A, const Eigen::MatrixXd& V) {
  if (A.cols() % 4 != 0 || A.rows() != V.rows() || A.cols() == 0) return false;
  const double scale = std::max(1.0, V.cwiseAbs().maxCoeff());
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < A.cols() / 4; ++j)
      for (int k = 0; k < 3; ++k)
        if (std::abs(A(i, 4 * j + k) - A(i, 4 * j + 3) * V(i, k)) > 1e-6 * scale) return false;
  return true;
}

}  // namespace

namespace {

// A dmat: a first line of exactly two integers "cols rows" followed by cols*rows numbers.
// Returns 1 parsed, 0 not a dmat, -1 error.
int readDmat(const std::string& path, const std::string& text, Eigen::MatrixXd& W,
             std::string& error) {
  std::istringstream in(text);
  std::string first;
  std::getline(in, first);
  std::istringstream fs(first);
  std::string a, b, extra;
  long long cols, rows;
  if (!(fs >> a >> b) || (fs >> extra) || !io::parseInt(a, cols) || !io::parseInt(b, rows) ||
      cols < 0 || rows < 0)
    return 0;
  std::vector<double> vals;
  std::string line;
  int lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!io::parseNumbers(line, path, lineNo, vals, error)) return -1;
  }
  // a two-column table whose first row happens to be integers is not a dmat
  if (static_cast<long long>(vals.size()) != cols * rows) return 0;
  W.resize(rows, cols);
  for (long long j = 0; j < cols; ++j)
    for (long long i = 0; i < rows; ++i) W(i, j) = vals[j * rows + i];
  return 1;
}

}  // namespace

bool readWeights(const std::string& path, const Eigen::MatrixXd& V, int expect_handles,
                 Eigen::MatrixXd& W, std::string& error) {
  std::string text;
  if (!io::readFile(path, text, error)) return false;
  const int dm = readDmat(path, text, W, error);
  if (dm < 0) return false;
  if (dm == 0) {
    Eigen::MatrixXd A;
    if (!readTable(path, A, error)) return false;
    if (expect_handles > 0 && A.cols() == 4 * expect_handles)
      W = weightsFromLbs(A);
    else if (expect_handles <= 0 && looksLikeLbs(A, V))
      W = weightsFromLbs(A);
    else
      W = A;
  }
  if (V.rows() > 0 && W.rows() != V.rows()) {
    error = path + ": " + std::to_string(W.rows()) + " weight rows, but the mesh has " +
            std::to_string(V.rows()) + " vertices";
    return false;
  }
  if (expect_handles > 0 && W.cols() != expect_handles) {
    error = path + ": " + std::to_string(W.cols()) + " weight columns, but there are " +
            std::to_string(expect_handles) + " handles";
    return false;
  }
  if (!W.allFinite()) {
    error = path + ": weights are not finite";
    return false;
  }
  return true;
}

}  // namespace deform
