// Reading a whole source file into memory.
#pragma once

#include <string>

namespace scad::grammar {

/// Reads the file at `path` (a regular file) into `text`; false when it cannot be read.
bool readFileText(const std::string& path, std::string& text);

}  // namespace scad::grammar
