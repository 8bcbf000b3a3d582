// The homework's handles file: one line of numbers, four blocks (deform/README.md):
//   C:  rows 3 v00 v01 v02 ...   handle positions, row-major
//   P:  size i0 i1 ...           point handles (rows of C)
//   BE: rows 2 a0 b0 ...         bone edges (pairs of rows of C)
//   CE: rows 2 a0 b0 ...         cage edges
#include <cmath>
#include <sstream>

#include "deform/deform.h"
#include "io_util.h"

namespace deform {
namespace {

bool count(io::Tokens& tk, long long& v, std::string& error, const char* what, long long max) {
  if (tk.done()) {
    error = tk.where() + ": handles file ends before the " + what;
    return false;
  }
  if (!tk.integer(v, error, what)) return false;
  if (v < 0 || v > max) {
    error = tk.where() + ": " + what + " " + std::to_string(v) + " is out of range";
    return false;
  }
  return true;
}

bool indices(io::Tokens& tk, long long n, long long limit, Eigen::Ref<Eigen::VectorXi> out,
             std::string& error, const char* what) {
  for (long long k = 0; k < n; ++k) {
    if (tk.done()) {
      error = tk.where() + ": handles file ends inside the " + what + " (" + std::to_string(n - k) +
              " more indices expected)";
      return false;
    }
    long long v;
    if (!tk.integer(v, error, what)) return false;
    if (v < 0 || v >= limit) {
      error = tk.where() + ": " + what + " index " + std::to_string(v) +
              " is out of range (there are " + std::to_string(limit) + " handle positions)";
      return false;
    }
    out(k) = static_cast<int>(v);
  }
  return true;
}

bool edges(io::Tokens& tk, long long limit, Eigen::MatrixXi& E, std::string& error,
           const char* what) {
  long long rows, cols;
  if (!count(tk, rows, error, what, 10000000)) return false;
  if (!count(tk, cols, error, what, 10000000)) return false;
  if (cols != 2 && !(rows == 0)) {
    error = tk.where() + ": " + what + " matrix must have 2 columns, not " + std::to_string(cols);
    return false;
  }
  Eigen::VectorXi flat(rows * 2);
  if (!indices(tk, rows * 2, limit, flat, error, what)) return false;
  E.resize(rows, 2);
  for (long long r = 0; r < rows; ++r) E.row(r) << flat(2 * r), flat(2 * r + 1);
  return true;
}

}  // namespace

std::string Handles::describe(int j) const {
  std::ostringstream s;
  if (j < P.size()) {
    const int k = P(j);
    s << "point handle " << j << " at (" << C(k, 0) << ", " << C(k, 1) << ", " << C(k, 2) << ")";
  } else {
    const int b = j - static_cast<int>(P.size());
    s << "bone handle " << j << " (positions " << BE(b, 0) << "-" << BE(b, 1) << ")";
  }
  return s.str();
}

bool parseHandles(const std::string& text, const std::string& name, Handles& H,
                  std::string& error) {
  io::Tokens tk(name, text, '#');
  if (tk.done()) {
    error = name + ": empty handles file";
    return false;
  }
  long long rows, cols;
  if (!count(tk, rows, error, "handle position count", 10000000)) return false;
  if (!count(tk, cols, error, "handle position column count", 10000000)) return false;
  if (cols != 3) {
    error = tk.where() + ": handle positions must have 3 columns, not " + std::to_string(cols);
    return false;
  }
  H = Handles();
  H.C.resize(rows, 3);
  for (long long r = 0; r < rows; ++r)
    for (int c = 0; c < 3; ++c) {
      if (tk.done()) {
        error = tk.where() + ": handles file ends inside the handle positions (" +
                std::to_string((rows - r) * 3 - c) + " more numbers expected)";
        return false;
      }
      if (!tk.number(H.C(r, c), error, "a handle coordinate")) return false;
    }
  long long np;
  if (!count(tk, np, error, "point handle count", 10000000)) return false;
  H.P.resize(np);
  if (!indices(tk, np, rows, H.P, error, "point handle")) return false;
  if (!edges(tk, rows, H.BE, error, "bone edge")) return false;
  if (!edges(tk, rows, H.CE, error, "cage edge")) return false;
  if (!tk.done()) {
    error =
        tk.where() + ": unexpected '" + tk.peek() + "' after the four blocks of the handles file";
    return false;
  }
  return true;
}

bool readHandles(const std::string& path, Handles& H, std::string& error) {
  std::string text;
  if (!io::readFile(path, text, error)) return false;
  return parseHandles(text, path, H, error);
}

}  // namespace deform
