// Private helpers for the deform file readers and writers: a whitespace tokenizer that knows
// line numbers (for "file:line: what" messages) and an output file that only appears under its
// final name once it is complete (temporary + rename).
#pragma once

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace deform {
namespace io {

/// Reads a whole file; false with a message when it cannot be opened.
bool readFile(const std::string& path, std::string& text, std::string& error);

/// Lowercased extension including the dot ("" when none).
std::string extension(const std::string& path);

/// Whitespace-separated tokens of a text, each with its 1-based line number.
class Tokens {
 public:
  Tokens(const std::string& path, const std::string& text, char comment = 0);
  bool done() const { return pos_ >= toks_.size(); }
  size_t remaining() const { return toks_.size() - pos_; }
  const std::string& peek() const { return toks_[pos_].text; }
  /// Line of the next token (or of the last one at the end).
  int line() const;
  std::string where() const { return path_ + ":" + std::to_string(line()); }
  /// Next token as a finite double / an int; false with "file:line: expected ..." otherwise.
  bool number(double& v, std::string& error, const char* what);
  bool integer(long long& v, std::string& error, const char* what);
  bool word(std::string& w, std::string& error, const char* what);
  void skip() { ++pos_; }

 private:
  struct Tok {
    std::string text;
    int line;
  };
  std::string path_;
  std::vector<Tok> toks_;
  size_t pos_ = 0;
};

/// Strict conversions: the whole string must be a finite number / an integer.
bool parseDouble(const std::string& s, double& v);
bool parseInt(const std::string& s, long long& v);

/// Appends the whitespace-separated numbers of one line to `vals`; false with
/// "PATH:LINE: expected a number, got 'TOKEN'" at the first token that is not a finite number.
bool parseNumbers(const std::string& line, const std::string& path, int lineNo,
                  std::vector<double>& vals, std::string& error);

/// Output file written to `path.tmp.<pid>` and renamed onto `path` by commit(); removed if
/// never committed. "-" writes to stdout.
class OutFile {
 public:
  explicit OutFile(const std::string& path, bool binary = false);
  ~OutFile();
  OutFile(const OutFile&) = delete;
  OutFile& operator=(const OutFile&) = delete;
  bool ok() const { return ok_; }
  std::ostream& stream() { return toStdout_ ? *stdoutStream_ : file_; }
  /// Flushes and renames; false with a message on any write error.
  bool commit(std::string& error);
  const std::string& openError() const { return error_; }

 private:
  std::string path_, tmp_, error_;
  bool toStdout_ = false, ok_ = false, committed_ = false;
  std::ofstream file_;
  std::ostream* stdoutStream_ = nullptr;
};

}  // namespace io
}  // namespace deform
