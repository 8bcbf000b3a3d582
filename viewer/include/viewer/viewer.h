// viewer: the interactive window. Load a .scad / STL / voxel model, place handles by clicking,
// choose nearest / linear / bounded biharmonic weights, drag handles and watch the shape bend.
//
// The window has a fixed-width control panel on the left (kPanelWidth pixels) and the 3D view
// to its right. The camera is a perspective orbit camera with a vertical field of view of
// kFovYDegrees. `camera fit` (and every load) puts the target at the bounding-box centre and
// the eye on the +z side of it, looking down -z with +y up, at distance
// radius / sin(fov/2) where radius is half the bounding-box diagonal; yaw and pitch (degrees)
// then orbit about the target (yaw about +y, pitch about the camera's right axis).
// A script (`--script S.txt`) drives the same window headlessly (under Xvfb in the tests):
// see runViewer for its commands.
#pragma once

#include <string>

namespace viewer {

constexpr int kPanelWidth = 320;
constexpr double kFovYDegrees = 30.0;

struct ViewerOptions {
  std::string input;        ///< model to load at start (.scad, .stl/.off/.obj, voxel_info.txt, ...)
  std::string handlesPath;  ///< homework handles file to load at start
  std::string method = "bbw";  ///< nearest | linear | bbw
  std::string scriptPath;      ///< run these commands, then exit
  std::string screenshotPath;  ///< write a PNG of the first complete frame, then exit
  int width = 1280, height = 800;
};

/// Opens the window and runs until it is closed or the script ends.
/// Script commands, one per line ('#' starts a comment):
///   load PATH | method nearest|linear|bbw | bounds on|off | normalize on|off
///   mode create|manipulate | click X Y | drag X0 Y0 X1 Y1 (window pixels, origin top left)
///   handle-add x y z | handle-move I dx dy dz | select-handle I | wait | heatmap on|off
///   screenshot PATH | save-mesh PATH | save-weights PATH | save-handles PATH | save-pose PATH
///   camera fit|yaw DEG|pitch DEG|zoom F | quit
/// A failing command stops the script with "SCRIPT:LINE: message" on stderr and exit code 1.
/// @return the process exit code (0 ok, 1 script or model error, 2 bad input or no display)
int runViewer(const ViewerOptions& options);

}  // namespace viewer
