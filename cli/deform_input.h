// Input loading for the deform subcommands (tetra, voxelize, weights, deform, view):
// deform::loadTetMeshInput plus `.scad` input, which is rendered through the interpreter and
// csg/ first (deform/ never sees those libraries, so this lives in the CLI).
#pragma once

#include <string>

#include "deform/deform.h"

namespace scadform {

/// A closed surface from .stl/.off/.obj or a rendered .scad (its echo/warnings go to stderr).
/// On failure `unreadable` tells exit code 2 (unreadable, parse error) from 1 (geometry error).
bool loadSurfaceInput(const std::string& path, deform::TriSurface& S, std::string& error,
                      bool& unreadable);

/// deform::loadTetMeshInput, with `.scad` IN rendered first; same contract.
bool loadDeformInput(const deform::InputSpec& in, deform::LoadedInput& out, std::string& error);

/// The positions to insert into a TetGen mesh for these handles: those used by point handles
/// and bone ends (cage-only positions are not inserted), with bones re-indexed into that list.
deform::HandleGeometry geometryOf(const deform::Handles& H);

/// Prints "scadform: PROBLEM" and the subcommand's usage text to stderr; returns exit code 2.
int usage(const char* text, const std::string& problem);

/// The value of the option argv[i]: argv[i + 1] into `v`, leaving i on it; false when argv[i] is
/// the last argument.
bool optionValue(int argc, char** argv, int& i, std::string& v);

/// The mesh-input options of the mesh subcommands (tetra, weights, deform): --vertices V,
/// --tets T, --switches S, --refine, --max-faces N, --voxel-split 5|6, --voxel D. When argv[i]
/// is one of
/// them, stores its value (argv[i + 1]) in `in`, leaves i on that value and returns 0, or prints
/// the problem with `usageText` and returns 2; returns -1 when argv[i] is none of them.
int parseInputOption(int argc, char** argv, int& i, const char* usageText, deform::InputSpec& in);

/// A whole-string finite number / base-10 integer (no trailing characters).
bool parseNumber(const std::string& s, double& v);
bool parseInteger(const std::string& s, long& v);

}  // namespace scadform
