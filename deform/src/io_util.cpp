#include "io_util.h"

#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>

namespace deform {
namespace io {

bool readFile(const std::string& path, std::string& text, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open file: " + std::strerror(errno);
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) {
    error = path + ": read error";
    return false;
  }
  text = ss.str();
  return true;
}

std::string extension(const std::string& path) {
  size_t slash = path.find_last_of('/');
  size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot);
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

Tokens::Tokens(const std::string& path, const std::string& text, char comment) : path_(path) {
  int line = 1;
  size_t i = 0, n = text.size();
  while (i < n) {
    char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (comment && c == comment) {
      while (i < n && text[i] != '\n') ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else {
      size_t j = i;
      while (j < n && !std::isspace(static_cast<unsigned char>(text[j])) &&
             !(comment && text[j] == comment))
        ++j;
      toks_.push_back({text.substr(i, j - i), line});
      i = j;
    }
  }
}

int Tokens::line() const {
  if (toks_.empty()) return 1;
  return pos_ < toks_.size() ? toks_[pos_].line : toks_.back().line;
}

bool parseDouble(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return false;
  return std::isfinite(v);
}

bool parseInt(const std::string& s, long long& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtoll(s.c_str(), &end, 10);
  return end == s.c_str() + s.size() && errno == 0;
}

bool parseNumbers(const std::string& line, const std::string& path, int lineNo,
                  std::vector<double>& vals, std::string& error) {
  std::istringstream ls(line);
  std::string tok;
  while (ls >> tok) {
    double v;
    if (!parseDouble(tok, v)) {
      error = path + ":" + std::to_string(lineNo) + ": expected a number, got '" + tok + "'";
      return false;
    }
    vals.push_back(v);
  }
  return true;
}

namespace {

// "FILE:LINE: unexpected end of file, expected WHAT" when tk has no token left.
bool endOfFile(const Tokens& tk, std::string& error, const char* what) {
  if (!tk.done()) return false;
  error = tk.where() + ": unexpected end of file, expected " + what;
  return true;
}

// The next token through the strict conversion `parse`, consumed; else false with
// "FILE:LINE: expected WHAT (KIND), got 'TOKEN'" (or the end-of-file message).
template <typename T>
bool convertNext(Tokens& tk, T& v, std::string& error, const char* what, const char* kind,
                 bool (*parse)(const std::string&, T&)) {
  if (endOfFile(tk, error, what)) return false;
  if (!parse(tk.peek(), v)) {
    error = tk.where() + ": expected " + what + " (" + kind + "), got '" + tk.peek() + "'";
    return false;
  }
  tk.skip();
  return true;
}

}  // namespace

bool Tokens::number(double& v, std::string& error, const char* what) {
  return convertNext(*this, v, error, what, "a finite number", parseDouble);
}

bool Tokens::integer(long long& v, std::string& error, const char* what) {
  return convertNext(*this, v, error, what, "an integer", parseInt);
}

bool Tokens::word(std::string& w, std::string& error, const char* what) {
  if (endOfFile(*this, error, what)) return false;
  w = toks_[pos_++].text;
  return true;
}

OutFile::OutFile(const std::string& path, bool binary) : path_(path) {
  if (path == "-") {
    toStdout_ = true;
    stdoutStream_ = &std::cout;
    ok_ = true;
    return;
  }
  tmp_ = path + ".tmp." + std::to_string(::getpid());
  file_.open(tmp_, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
  if (!file_) {
    error_ = path + ": cannot write file: " + std::strerror(errno);
    return;
  }
  file_.precision(17);
  ok_ = true;
}

OutFile::~OutFile() {
  if (!toStdout_ && !committed_ && !tmp_.empty()) {
    if (file_.is_open()) file_.close();
    std::remove(tmp_.c_str());
  }
}

bool OutFile::commit(std::string& error) {
  if (!ok_) {
    error = error_;
    return false;
  }
  if (toStdout_) {
    std::cout.flush();
    committed_ = true;
    return true;
  }
  file_.flush();
  bool good = bool(file_);
  file_.close();
  if (!good) {
    error = path_ + ": write error";
    return false;
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    error = path_ + ": cannot rename temporary file: " + std::strerror(errno);
    return false;
  }
  committed_ = true;
  return true;
}

}  // namespace io
}  // namespace deform
