// Private: reading STL/OFF/OBJ into polygon soups (import()) — mesh_io.cpp.
#pragma once

#include <string>

#include "geometry.h"

namespace csg {

/// Reads `path` (ASCII/binary STL, OFF or OBJ by content and extension). On failure returns
/// false with a message naming `shownName` ("Can't open import file '...'", truncated data,
/// NaN coordinates, no faces).
bool readPolyMesh(const std::string& path, const std::string& shownName, PolyMesh* out,
                  std::string* error);

}  // namespace csg
