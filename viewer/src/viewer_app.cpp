// The viewer's window: event handling, the ImGui panel, the scene, and the script runner.
// Scripted commands call the same handlers as the mouse and the panel, so a test of the script
// tests what a person does.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <stb_image_write.h>
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "camera.h"
#include "colormap.h"
#include "gl.h"
#include "grammar/grammar.h"
#include "model.h"
#include "renderer.h"
#include "viewer/viewer.h"
#include "worker.h"

namespace viewer {
namespace {

using Affine = Eigen::Matrix<double, 3, 4>;

Affine identityAffine() {
  Affine a = Affine::Zero();
  a.block<3, 3>(0, 0).setIdentity();
  return a;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

double fileTime(const std::string& path) {
  struct stat st;
  if (stat(path.c_str(), &st) != 0) return 0;
  return double(st.st_mtim.tv_sec) + 1e-9 * double(st.st_mtim.tv_nsec);
}

/// A top-level numeric or boolean assignment of a .scad file, shown as a slider or checkbox.
struct Parameter {
  std::string name;
  bool isBool = false;
  float value = 0, initial = 0;
};

std::vector<Parameter> scanParameters(const std::string& path) {
  std::vector<Parameter> params;
  scad::ast::ParseResult parsed = scad::ast::parseFile(path);
  if (!parsed.file) return params;
  for (const auto& a : parsed.file->scope.assignments) {
    if (!a.expr || a.name.empty() || a.name[0] == '$') continue;
    const auto& e = *a.expr;
    Parameter p;
    p.name = a.name;
    if (e.kind == scad::ast::ExprKind::Number) {
      p.value = float(e.number);
    } else if (e.kind == scad::ast::ExprKind::Unary && e.op == scad::ast::Op::Negate &&
               e.operands.size() == 1 && e.operands[0]->kind == scad::ast::ExprKind::Number) {
      p.value = float(-e.operands[0]->number);
    } else if (e.kind == scad::ast::ExprKind::Bool) {
      p.isBool = true;
      p.value = e.boolValue ? 1 : 0;
    } else {
      continue;
    }
    p.initial = p.value;
    params.push_back(p);
  }
  return params;
}

/// Möller–Trumbore; returns the ray parameter or a negative number.
double rayTriangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                   const Eigen::Vector3d& b, const Eigen::Vector3d& c, double& u, double& v) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a, p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return -1;
  const Eigen::Vector3d s = o - a;
  u = s.dot(p) / det;
  if (u < 0 || u > 1) return -1;
  const Eigen::Vector3d q = s.cross(e1);
  v = d.dot(q) / det;
  if (v < 0 || u + v > 1) return -1;
  return e2.dot(q) / det;
}

class App {
 public:
  explicit App(const ViewerOptions& o) : options_(o) { settings_.method = o.method; }
  int run();

 private:
  // --- model, handles, weights
  void requestLoad(const std::string& path, bool keepHandles);
  void applyModel(Model m, std::vector<ConsoleLine> console);
  bool loadHandlesFile(const std::string& path, std::string& error);
  void setMode(bool manipulate);
  void requestWeights();
  void invalidateWeights();
  void rebuildDisplay();
  void updateDeformation();
  Eigen::MatrixXd deformedVertices(const std::vector<int>& rows) const;
  Eigen::Vector3d handlePosition(int j) const;

  // --- input (shared by mouse and script)
  void mouseDown(double x, double y, int button, int mods);
  void mouseMove(double x, double y);
  void mouseUp(double x, double y, int button);
  void scroll(double dy);
  bool pickSurface(double x, double y, int& vertex) const;
  int pickHandle(double x, double y) const;

  // --- drawing
  void drawScene();
  void drawPanel();
  bool writeScreenshot(const std::string& path, std::string& error);
  void updateViewport();

  // --- script
  bool runScriptCommand(const std::string& line, std::string& error);
  void deleteSelected();
  void log(ConsoleLine::Kind k, const std::string& text);

  ViewerOptions options_;
  GLFWwindow* window_ = nullptr;
  Renderer renderer_;
  Camera camera_;
  std::unique_ptr<Worker> worker_;

  Model model_;
  int modelGeneration_ = 0;
  HandleSet handles_;
  std::vector<Affine> pose_;
  int selected_ = -1;
  bool manipulate_ = false;
  WeightSettings settings_;
  Eigen::MatrixXd W_;
  std::string weightsKey_;  // key of W_ ("" = none)
  std::map<std::string, Eigen::MatrixXd> weightCache_;
  std::string pendingWeightsKey_;

  std::vector<int> displayRows_;       // rows of model_.tets.V shown
  std::vector<unsigned> displayTris_;  // into displayRows_
  Eigen::MatrixXd lbs_;                // LBS matrix of the displayed rows (empty: no weights)
  bool deformationDirty_ = true, scalarsDirty_ = true;

  DrawOptions draw_;
  bool cutView_ = false;
  float cutFraction_ = 0.5f;

  std::vector<ConsoleLine> console_;
  std::vector<Parameter> parameters_;
  double watchedTime_ = 0, lastWatch_ = 0;

  // mouse state
  int pressedButton_ = -1, pressedMods_ = 0;
  double pressX_ = 0, pressY_ = 0, lastX_ = 0, lastY_ = 0;
  bool draggingHandle_ = false, moved_ = false;

  // panel fields
  char loadPath_[1024] = "", handlesPath_[1024] = "", savePath_[1024] = "out.stl";
  char weightsPath_[1024] = "weights.dmat", screenshotPath_[1024] = "screenshot.png";

  // script
  std::vector<std::string> script_;
  size_t scriptLine_ = 0;
  bool scriptWaiting_ = false;
  int exitCode_ = 0;
  std::string pendingScreenshot_;
};

void App::log(ConsoleLine::Kind k, const std::string& text) {
  console_.push_back({k, text});
  if (!options_.scriptPath.empty() || !options_.screenshotPath.empty()) std::cerr << text << '\n';
}

void App::requestLoad(const std::string& path, bool keepHandles) {
  std::vector<std::string> defines;
  for (const Parameter& p : parameters_)
    if (p.value != p.initial)
      defines.push_back(
          p.name + "=" +
          (p.isBool ? std::string(p.value ? "true" : "false") : std::to_string(p.value)));
  if (!keepHandles && path != model_.source) parameters_.clear();
  const deform::Handles handles = keepHandles ? handles_.h : deform::Handles();
  worker_->submit("Loading " + path,
                  [this, path, defines, keepHandles, handles]() -> Worker::Completion {
                    auto m = std::make_shared<Model>();
                    auto console = std::make_shared<std::vector<ConsoleLine>>();
                    std::string error;
                    const bool ok = loadModel(path, defines, handles, *m, *console, error);
                    return [this, ok, m, console, error, path, keepHandles]() {
                      if (!ok) {
                        for (auto& l : *console) log(l.kind, l.text);
                        log(ConsoleLine::Kind::Error, error);
                        if (!options_.scriptPath.empty()) exitCode_ = 1;
                        return;
                      }
                      if (!keepHandles) {
                        handles_ = HandleSet();
                        selected_ = -1;
                      }
                      if (endsWith(path, ".scad") && (parameters_.empty() || path != model_.source))
                        parameters_ = scanParameters(path);
                      watchedTime_ = fileTime(path);
                      applyModel(std::move(*m), std::move(*console));
                    };
                  });
}

void App::applyModel(Model m, std::vector<ConsoleLine> console) {
  for (auto& l : console) log(l.kind, l.text);
  model_ = std::move(m);
  ++modelGeneration_;
  weightCache_.clear();
  if (handles_.count() > 0) {
    const double moved = snapHandlesToVertices(model_.tets.V, handles_.h);
    if (moved > 0)
      log(ConsoleLine::Kind::Info,
          "handles snapped to the new mesh (moved up to " + std::to_string(moved) + ")");
  }
  pose_.assign(handles_.count(), identityAffine());
  invalidateWeights();
  const Eigen::Vector3d lo = model_.tets.V.colwise().minCoeff(),
                        hi = model_.tets.V.colwise().maxCoeff();
  camera_.fit(lo, hi);
  rebuildDisplay();
  if (manipulate_) requestWeights();
}

bool App::loadHandlesFile(const std::string& path, std::string& error) {
  deform::Handles h;
  if (!deform::readHandles(path, h, error)) return false;
  if (model_.valid()) {
    const double moved = snapHandlesToVertices(model_.tets.V, h);
    std::ostringstream msg;
    msg << "loaded " << h.count() << " handles from " << path
        << " (snapped to the nearest vertices, "
        << "largest move " << moved << ")";
    log(ConsoleLine::Kind::Info, msg.str());
  }
  handles_.h = h;
  if (handles_.h.BE.cols() != 2) handles_.h.BE.resize(0, 2);
  if (handles_.h.CE.cols() != 2) handles_.h.CE.resize(0, 2);
  pose_.assign(handles_.count(), identityAffine());
  selected_ = handles_.count() > 0 ? 0 : -1;
  invalidateWeights();
  // Mesh the model again with the handles inserted as vertices (surfaces and .scad files; voxel
  // and tet-mesh inputs snap them to their nearest vertices instead).
  if (!model_.source.empty()) requestLoad(model_.source, true);
  return true;
}

void App::setMode(bool manipulate) {
  if (manipulate == manipulate_) return;
  manipulate_ = manipulate;
  if (manipulate) {
    requestWeights();
  } else {
    // Create mode shows and edits the rest shape.
    pose_.assign(handles_.count(), identityAffine());
    deformationDirty_ = true;
  }
}

void App::invalidateWeights() {
  W_.resize(0, 0);
  weightsKey_.clear();
  lbs_.resize(0, 0);
  deformationDirty_ = scalarsDirty_ = true;
}

void App::requestWeights() {
  if (!model_.valid() || handles_.count() == 0) return;
  const std::string key =
      std::to_string(modelGeneration_) + "#" + handles_.key() + "#" + settings_.key();
  if (key == weightsKey_ || key == pendingWeightsKey_) return;
  auto cached = weightCache_.find(key);
  if (cached != weightCache_.end()) {
    W_ = cached->second;
    weightsKey_ = key;
    rebuildDisplay();
    return;
  }
  pendingWeightsKey_ = key;
  auto model = std::make_shared<Model>(model_);
  const deform::Handles h = handles_.h;
  const WeightSettings s = settings_;
  worker_->submit("Computing " + s.method + " weights",
                  [this, model, h, s, key]() -> Worker::Completion {
                    auto W = std::make_shared<Eigen::MatrixXd>();
                    std::string report, error;
                    const bool ok = computeWeights(*model, h, s, *W, report, error);
                    return [this, ok, W, report, error, key]() {
                      if (pendingWeightsKey_ == key) pendingWeightsKey_.clear();
                      if (!ok) {
                        log(ConsoleLine::Kind::Error, error);
                        if (!options_.scriptPath.empty()) exitCode_ = 1;
                        return;
                      }
                      log(ConsoleLine::Kind::Info, report);
                      weightCache_[key] = *W;
                      W_ = *W;
                      weightsKey_ = key;
                      rebuildDisplay();
                    };
                  });
}

void App::rebuildDisplay() {
  // Which boundary faces to show: all of them, or (cut view) the boundary of the tets whose
  // centroid lies below the cut plane x = xmin + fraction * (xmax - xmin).
  Eigen::MatrixXi F = model_.F;
  if (cutView_ && model_.valid()) {
    const Eigen::MatrixXd& V = model_.tets.V;
    const double lo = V.col(0).minCoeff(), hi = V.col(0).maxCoeff();
    const double cut = lo + cutFraction_ * (hi - lo);
    std::vector<int> kept;
    for (int t = 0; t < model_.tets.T.rows(); ++t) {
      double cx = 0;
      for (int c = 0; c < 4; ++c) cx += V(model_.tets.T(t, c), 0) / 4;
      if (cx <= cut) kept.push_back(t);
    }
    Eigen::MatrixXi T(static_cast<int>(kept.size()), 4);
    for (size_t i = 0; i < kept.size(); ++i)
      T.row(static_cast<int>(i)) = model_.tets.T.row(kept[i]);
    F = deform::boundaryFaces(T);
  }
  std::vector<int> slot(model_.tets.V.rows(), -1);
  displayRows_.clear();
  displayTris_.clear();
  for (int f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      int& s = slot[F(f, c)];
      if (s < 0) {
        s = static_cast<int>(displayRows_.size());
        displayRows_.push_back(F(f, c));
      }
      displayTris_.push_back(static_cast<unsigned>(s));
    }
  std::vector<float> positions(displayRows_.size() * 3);
  for (size_t i = 0; i < displayRows_.size(); ++i)
    for (int c = 0; c < 3; ++c) positions[3 * i + c] = float(model_.tets.V(displayRows_[i], c));
  renderer_.setMesh(positions, displayTris_);
  lbs_.resize(0, 0);
  if (W_.rows() == model_.tets.V.rows() && W_.cols() == handles_.count()) {
    Eigen::MatrixXd Vd(displayRows_.size(), 3), Wd(displayRows_.size(), W_.cols());
    for (size_t i = 0; i < displayRows_.size(); ++i) {
      Vd.row(static_cast<int>(i)) = model_.tets.V.row(displayRows_[i]);
      Wd.row(static_cast<int>(i)) = W_.row(displayRows_[i]);
    }
    lbs_ = deform::lbsMatrix(Vd, Wd);
  }
  deformationDirty_ = scalarsDirty_ = true;
}

Eigen::MatrixXd App::deformedVertices(const std::vector<int>& rows) const {
  Eigen::MatrixXd Vr(rows.size(), 3);
  for (size_t i = 0; i < rows.size(); ++i) Vr.row(static_cast<int>(i)) = model_.tets.V.row(rows[i]);
  const bool posed = W_.rows() == model_.tets.V.rows() && W_.cols() == handles_.count() &&
                     static_cast<int>(pose_.size()) == handles_.count() && manipulate_;
  if (!posed) return Vr;
  Eigen::MatrixXd Wr(rows.size(), W_.cols());
  for (size_t i = 0; i < rows.size(); ++i) Wr.row(static_cast<int>(i)) = W_.row(rows[i]);
  deform::Pose pose(4 * handles_.count(), 3);
  for (int j = 0; j < handles_.count(); ++j) pose.block<4, 3>(4 * j, 0) = pose_[j].transpose();
  return deform::applyPose(deform::lbsMatrix(Vr, Wr), pose);
}

void App::updateDeformation() {
  if (deformationDirty_) {
    deformationDirty_ = false;
    std::vector<float> positions(displayRows_.size() * 3);
    if (lbs_.rows() == static_cast<int>(displayRows_.size()) && manipulate_ &&
        static_cast<int>(pose_.size()) == handles_.count()) {
      deform::Pose pose(4 * handles_.count(), 3);
      for (int j = 0; j < handles_.count(); ++j) pose.block<4, 3>(4 * j, 0) = pose_[j].transpose();
      const Eigen::MatrixXd Vd = deform::applyPose(lbs_, pose);
      for (int i = 0; i < Vd.rows(); ++i)
        for (int c = 0; c < 3; ++c) positions[3 * i + c] = float(Vd(i, c));
    } else {
      for (size_t i = 0; i < displayRows_.size(); ++i)
        for (int c = 0; c < 3; ++c) positions[3 * i + c] = float(model_.tets.V(displayRows_[i], c));
    }
    renderer_.updatePositions(positions);
  }
  if (scalarsDirty_) {
    scalarsDirty_ = false;
    std::vector<float> s(displayRows_.size(), 0.0f);
    if (selected_ >= 0 && selected_ < W_.cols() && W_.rows() == model_.tets.V.rows())
      for (size_t i = 0; i < displayRows_.size(); ++i) s[i] = float(W_(displayRows_[i], selected_));
    renderer_.setScalars(s);
  }
}

Eigen::Vector3d App::handlePosition(int j) const {
  // The rest position of handle j (its point, or the midpoint of a bone), moved by its pose.
  Eigen::Vector3d p;
  const int points = static_cast<int>(handles_.h.P.size());
  if (j < points) {
    p = handles_.h.C.row(handles_.h.P(j)).transpose();
  } else {
    const int b = j - points;
    p = (handles_.h.C.row(handles_.h.BE(b, 0)) + handles_.h.C.row(handles_.h.BE(b, 1)))
            .transpose() /
        2;
  }
  if (manipulate_ && j < static_cast<int>(pose_.size()))
    p = pose_[j].block<3, 3>(0, 0) * p + pose_[j].col(3);
  return p;
}

bool App::pickSurface(double x, double y, int& vertex) const {
  if (displayTris_.empty()) return false;
  Eigen::Vector3d o, d;
  camera_.ray(x, y, o, d);
  const Eigen::MatrixXd Vd = deformedVertices(displayRows_);
  double best = std::numeric_limits<double>::infinity();
  int bestTri = -1;
  double bu = 0, bv = 0;
  for (size_t t = 0; t + 2 < displayTris_.size(); t += 3) {
    double u, v;
    const double s = rayTriangle(o, d, Vd.row(displayTris_[t]).transpose(),
                                 Vd.row(displayTris_[t + 1]).transpose(),
                                 Vd.row(displayTris_[t + 2]).transpose(), u, v);
    if (s > 0 && s < best) {
      best = s;
      bestTri = static_cast<int>(t);
      bu = u;
      bv = v;
    }
  }
  if (bestTri < 0) return false;
  // Snap to the triangle corner nearest the hit, so the handle is exactly a mesh vertex.
  const double w[3] = {1 - bu - bv, bu, bv};
  const int corner = int(std::max_element(w, w + 3) - w);
  vertex = displayRows_[displayTris_[bestTri + corner]];
  return true;
}

int App::pickHandle(double x, double y) const {
  int best = -1;
  double bestDist = 14;  // pixels
  for (int j = 0; j < handles_.count(); ++j) {
    double px, py;
    if (!camera_.project(handlePosition(j), px, py)) continue;
    const double dist = std::hypot(px - x, py - y);
    if (dist < bestDist) {
      bestDist = dist;
      best = j;
    }
  }
  return best;
}

void App::mouseDown(double x, double y, int button, int mods) {
  pressedButton_ = button;
  pressedMods_ = mods;
  pressX_ = lastX_ = x;
  pressY_ = lastY_ = y;
  moved_ = false;
  draggingHandle_ = false;
  if (button == GLFW_MOUSE_BUTTON_LEFT && manipulate_) {
    const int j = pickHandle(x, y);
    if (j >= 0) {
      selected_ = j;
      scalarsDirty_ = true;
      draggingHandle_ = true;
    }
  }
}

void App::mouseMove(double x, double y) {
  if (pressedButton_ < 0) return;
  const double dx = x - lastX_, dy = y - lastY_;
  lastX_ = x;
  lastY_ = y;
  if (std::hypot(x - pressX_, y - pressY_) > 3) moved_ = true;
  if (draggingHandle_ && selected_ >= 0 && selected_ < static_cast<int>(pose_.size())) {
    const Eigen::Vector3d p = handlePosition(selected_);
    const Eigen::Matrix3d r = camera_.rotation();
    Affine& T = pose_[selected_];
    if (pressedMods_ & GLFW_MOD_SHIFT) {
      // Rotate about the handle's own position, about the viewing axis.
      const Eigen::Matrix3d R = Eigen::AngleAxisd(dx * 0.01, r.col(2)).matrix();
      T.block<3, 3>(0, 0) = R * T.block<3, 3>(0, 0);
      T.col(3) = R * (T.col(3) - p) + p;
    } else {
      const double s = camera_.pixelSize(p);
      T.col(3) += r.col(0) * dx * s - r.col(1) * dy * s;
    }
    deformationDirty_ = true;
    return;
  }
  if (pressedButton_ == GLFW_MOUSE_BUTTON_LEFT) {
    camera_.orbit(-dx * 0.4, -dy * 0.4);
  } else {
    int w, h;
    glfwGetWindowSize(window_, &w, &h);
    camera_.pan(dx, dy, h);
  }
}

void App::mouseUp(double x, double y, int button) {
  mouseMove(x, y);
  if (button == GLFW_MOUSE_BUTTON_LEFT && !moved_ && !draggingHandle_ && !manipulate_) {
    const int j = pickHandle(x, y);
    int vertex;
    if (j >= 0) {
      selected_ = j;
      scalarsDirty_ = true;
    } else if (pickSurface(x, y, vertex)) {
      handles_.add(model_.tets.V.row(vertex).transpose());
      pose_.push_back(identityAffine());
      selected_ = handles_.count() - 1;
      invalidateWeights();
      std::ostringstream msg;
      msg << "handle " << selected_ << " at vertex " << vertex << " (" << model_.tets.V.row(vertex)
          << ")";
      log(ConsoleLine::Kind::Info, msg.str());
    }
  }
  pressedButton_ = -1;
  draggingHandle_ = false;
}

void App::scroll(double dy) { camera_.zoom(std::pow(0.9, dy)); }

void App::updateViewport() {
  int w, h;
  glfwGetWindowSize(window_, &w, &h);
  camera_.setViewport(kPanelWidth, 0, std::max(w - kPanelWidth, 1), std::max(h, 1));
}

void App::drawScene() {
  int fw, fh, w, h;
  glfwGetFramebufferSize(window_, &fw, &fh);
  glfwGetWindowSize(window_, &w, &h);
  const double scale = w > 0 ? double(fw) / w : 1;
  glViewport(0, 0, fw, fh);
  glClearColor(0.96f, 0.96f, 0.94f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const int x0 = int(kPanelWidth * scale);
  renderer_.beginFrame(x0, 0, std::max(fw - x0, 1), fh);
  updateDeformation();
  const Eigen::Matrix4f view = camera_.viewMatrix(), proj = camera_.projectionMatrix();
  renderer_.drawMesh(view, proj, draw_);
  if (draw_.axes && model_.valid())
    renderer_.drawAxes(view, proj, camera_.target().cast<float>(), float(camera_.radius() * 0.3));
  const float radius = float(camera_.radius() * 0.025);
  for (int j = 0; j < handles_.count(); ++j) {
    const Eigen::Vector3f color =
        j == selected_ ? Eigen::Vector3f(1.0f, 0.85f, 0.1f) : Eigen::Vector3f(0.9f, 0.45f, 0.9f);
    renderer_.drawSphere(view, proj, handlePosition(j).cast<float>(), radius, color);
  }
}

void App::drawPanel() {
  int w, h;
  glfwGetWindowSize(window_, &w, &h);
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(float(kPanelWidth), float(h)));
  ImGui::Begin("scadform", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);

  ImGui::InputText("file", loadPath_, sizeof loadPath_);
  if (ImGui::Button("Load .scad")) requestLoad(loadPath_, false);
  ImGui::SameLine();
  if (ImGui::Button("Load triangle mesh")) requestLoad(loadPath_, false);
  if (ImGui::Button("Load voxel file")) requestLoad(loadPath_, false);

  if (worker_->busy()) {
    const double t = worker_->secondsRunning();
    ImGui::ProgressBar(float(std::fmod(t, 2.0) / 2.0), ImVec2(-1, 0),
                       (worker_->label() + " ...").c_str());
    if (ImGui::Button("Cancel")) {
      worker_->cancel();
      pendingWeightsKey_.clear();
      log(ConsoleLine::Kind::Info, "cancelled");
    }
  }
  ImGui::Separator();
  ImGui::Text("%d vertices, %d tets, %d handles", int(model_.tets.V.rows()),
              int(model_.tets.T.rows()), handles_.count());

  int mode = manipulate_ ? 1 : 0;
  if (ImGui::RadioButton("Create", &mode, 0)) setMode(false);
  ImGui::SameLine();
  if (ImGui::RadioButton("Manipulate", &mode, 1)) setMode(true);

  ImGui::InputText("handles", handlesPath_, sizeof handlesPath_);
  if (ImGui::Button("Load handles")) {
    std::string error;
    if (!loadHandlesFile(handlesPath_, error)) log(ConsoleLine::Kind::Error, error);
  }
  ImGui::SameLine();
  if (ImGui::Button("Save handles")) {
    std::string error;
    if (!writeHandles(handlesPath_, handles_.h, error)) log(ConsoleLine::Kind::Error, error);
  }
  if (selected_ >= 0 && ImGui::Button("Delete selected handle")) deleteSelected();

  ImGui::Separator();
  ImGui::Text("Weights");
  static const char* methods[] = {"nearest", "linear", "bbw"};
  static const char* labels[] = {"Nearest", "Linear", "Bounded biharmonic"};
  for (int i = 0; i < 3; ++i) {
    if (ImGui::RadioButton(labels[i], settings_.method == methods[i])) {
      settings_.method = methods[i];
      if (manipulate_) requestWeights();
    }
  }
  if (ImGui::Checkbox("bounds [0,1]", &settings_.bounds) && manipulate_) requestWeights();
  ImGui::SameLine();
  if (ImGui::Checkbox("normalize rows", &settings_.normalize) && manipulate_) requestWeights();

  if (ImGui::Checkbox("heat map of selected handle", &draw_.heatmap)) scalarsDirty_ = true;
  if (draw_.heatmap) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float width = ImGui::GetContentRegionAvail().x;
    for (int i = 0; i < 64; ++i) {
      const auto c = heatColor(i / 63.0f);
      dl->AddRectFilled(ImVec2(p.x + width * i / 64, p.y),
                        ImVec2(p.x + width * (i + 1) / 64, p.y + 14),
                        IM_COL32(int(c[0] * 255), int(c[1] * 255), int(c[2] * 255), 255));
    }
    ImGui::Dummy(ImVec2(width, 16));
    ImGui::Text("0");
    ImGui::SameLine(width - 10);
    ImGui::Text("1");
  }
  ImGui::Checkbox("wireframe", &draw_.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox("axes", &draw_.axes);
  if (ImGui::Checkbox("cut view", &cutView_)) rebuildDisplay();
  if (cutView_ && ImGui::SliderFloat("cut", &cutFraction_, 0.0f, 1.0f)) rebuildDisplay();
  if (ImGui::Button("Fit view") && model_.valid())
    camera_.fit(model_.tets.V.colwise().minCoeff(), model_.tets.V.colwise().maxCoeff());

  if (!parameters_.empty()) {
    ImGui::Separator();
    ImGui::Text("Parameters");
    for (Parameter& p : parameters_) {
      bool changed;
      if (p.isBool) {
        bool b = p.value != 0;
        changed = ImGui::Checkbox(p.name.c_str(), &b);
        p.value = b ? 1 : 0;
      } else {
        const float span = p.initial == 0 ? 10.0f : std::abs(p.initial) * 2;
        ImGui::SliderFloat(p.name.c_str(), &p.value, p.initial - span, p.initial + span);
        changed = ImGui::IsItemDeactivatedAfterEdit();
      }
      if (changed) requestLoad(model_.source, true);
    }
  }

  ImGui::Separator();
  ImGui::InputText("mesh out", savePath_, sizeof savePath_);
  if (ImGui::Button("Save deformed mesh")) {
    std::string error;
    if (!runScriptCommand(std::string("save-mesh ") + savePath_, error))
      log(ConsoleLine::Kind::Error, error);
  }
  ImGui::InputText("weights out", weightsPath_, sizeof weightsPath_);
  if (ImGui::Button("Save weights")) {
    std::string error;
    if (!runScriptCommand(std::string("save-weights ") + weightsPath_, error))
      log(ConsoleLine::Kind::Error, error);
  }
  ImGui::InputText("png out", screenshotPath_, sizeof screenshotPath_);
  if (ImGui::Button("Screenshot")) pendingScreenshot_ = screenshotPath_;

  ImGui::Separator();
  ImGui::Text("Console");
  ImGui::BeginChild("console", ImVec2(0, 0), true);
  for (const ConsoleLine& l : console_) {
    const ImVec4 color = l.kind == ConsoleLine::Kind::Error     ? ImVec4(0.9f, 0.2f, 0.2f, 1)
                         : l.kind == ConsoleLine::Kind::Warning ? ImVec4(0.8f, 0.6f, 0.1f, 1)
                                                                : ImVec4(0.2f, 0.2f, 0.2f, 1);
    ImGui::TextColored(color, "%s", l.text.c_str());
  }
  ImGui::EndChild();
  ImGui::End();
}

bool App::writeScreenshot(const std::string& path, std::string& error) {
  int fw, fh;
  glfwGetFramebufferSize(window_, &fw, &fh);
  std::vector<unsigned char> pixels(size_t(fw) * fh * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, fw, fh, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
  std::vector<unsigned char> flipped(pixels.size());
  for (int y = 0; y < fh; ++y)
    std::copy_n(&pixels[size_t(fh - 1 - y) * fw * 3], size_t(fw) * 3, &flipped[size_t(y) * fw * 3]);
  return writeViaTemporary(
      path, ".tmp.png",
      [&](const std::string& tmp) {
        return stbi_write_png(tmp.c_str(), fw, fh, 3, flipped.data(), fw * 3) != 0;
      },
      "cannot write PNG", error);
}

bool parseOnOff(const std::string& word, bool& out) {
  if (word == "on") return out = true, true;
  if (word == "off") return out = false, true;
  return false;
}

bool App::runScriptCommand(const std::string& line, std::string& error) {
  std::istringstream in(line);
  std::string cmd;
  if (!(in >> cmd) || cmd[0] == '#') return true;
  std::string rest;
  std::getline(in >> std::ws, rest);
  std::istringstream args(rest);
  auto needNumbers = [&](int n, double* out) {
    for (int i = 0; i < n; ++i)
      if (!(args >> out[i])) {
        error = "'" + cmd + "' needs " + std::to_string(n) + " numbers";
        return false;
      }
    return true;
  };
  auto needModel = [&]() {
    if (!model_.valid())
      error = "'" + cmd + "': no model is loaded (a load may still be running: use 'wait')";
    return model_.valid();
  };
  double v[6];
  bool flag;
  if (cmd == "load") {
    if (rest.empty()) return error = "load needs a path", false;
    requestLoad(rest, false);
  } else if (cmd == "method") {
    if (rest != "nearest" && rest != "linear" && rest != "bbw")
      return error = "method must be nearest, linear or bbw", false;
    settings_.method = rest;
    if (manipulate_) requestWeights();
  } else if (cmd == "bounds" || cmd == "normalize") {
    if (!parseOnOff(rest, flag)) return error = cmd + " must be on or off", false;
    (cmd == "bounds" ? settings_.bounds : settings_.normalize) = flag;
    if (manipulate_) requestWeights();
  } else if (cmd == "mode") {
    if (rest != "create" && rest != "manipulate")
      return error = "mode must be create or manipulate", false;
    setMode(rest == "manipulate");
  } else if (cmd == "click") {
    if (!needNumbers(2, v)) return false;
    mouseDown(v[0], v[1], GLFW_MOUSE_BUTTON_LEFT, 0);
    mouseUp(v[0], v[1], GLFW_MOUSE_BUTTON_LEFT);
  } else if (cmd == "drag") {
    if (!needNumbers(4, v)) return false;
    mouseDown(v[0], v[1], GLFW_MOUSE_BUTTON_LEFT, 0);
    for (int i = 1; i <= 10; ++i)
      mouseMove(v[0] + (v[2] - v[0]) * i / 10, v[1] + (v[3] - v[1]) * i / 10);
    mouseUp(v[2], v[3], GLFW_MOUSE_BUTTON_LEFT);
  } else if (cmd == "handle-add") {
    if (!needNumbers(3, v) || !needModel()) return false;
    Eigen::Index best;
    (model_.tets.V.rowwise() - Eigen::RowVector3d(v[0], v[1], v[2]))
        .rowwise()
        .squaredNorm()
        .minCoeff(&best);
    handles_.add(model_.tets.V.row(best).transpose());
    pose_.push_back(identityAffine());
    selected_ = handles_.count() - 1;
    invalidateWeights();
    if (manipulate_) requestWeights();
  } else if (cmd == "handle-move") {
    int j;
    if (!(args >> j) || !needNumbers(3, v)) return error = "handle-move needs I dx dy dz", false;
    if (j < 0 || j >= static_cast<int>(pose_.size()))
      return error = "handle-move: no handle " + std::to_string(j), false;
    pose_[j].col(3) += Eigen::Vector3d(v[0], v[1], v[2]);
    deformationDirty_ = true;
  } else if (cmd == "delete-handle") {
    int j;
    if (!(args >> j) || j < 0 || j >= static_cast<int>(handles_.h.P.size()))
      return error = "delete-handle: no such point handle", false;
    selected_ = j;
    deleteSelected();
  } else if (cmd == "select-handle") {
    int j;
    if (!(args >> j) || j < 0 || j >= handles_.count())
      return error = "select-handle: no such handle", false;
    selected_ = j;
    scalarsDirty_ = true;
  } else if (cmd == "wait") {
    scriptWaiting_ = true;
  } else if (cmd == "heatmap") {
    if (!parseOnOff(rest, draw_.heatmap)) return error = "heatmap must be on or off", false;
    scalarsDirty_ = true;
  } else if (cmd == "wireframe") {
    if (!parseOnOff(rest, draw_.wireframe)) return error = "wireframe must be on or off", false;
  } else if (cmd == "axes") {
    if (!parseOnOff(rest, draw_.axes)) return error = "axes must be on or off", false;
  } else if (cmd == "screenshot") {
    if (rest.empty()) return error = "screenshot needs a path", false;
    pendingScreenshot_ = rest;
  } else if (cmd == "save-mesh") {
    if (!needModel()) return false;
    deform::TriSurface S;
    std::vector<int> rows(model_.tets.V.rows());
    for (int i = 0; i < model_.tets.V.rows(); ++i) rows[i] = i;
    deform::TetMesh posed{deformedVertices(rows), model_.tets.T};
    S = deform::boundarySurface(posed);
    if (!deform::writeSurface(rest, S, error)) return false;
  } else if (cmd == "save-weights") {
    if (!needModel()) return false;
    if (W_.rows() != model_.tets.V.rows())
      return error = "save-weights: no weights yet (enter manipulate mode, then 'wait')", false;
    const deform::WeightFormat f =
        endsWith(rest, ".dmat") ? deform::WeightFormat::Dmat : deform::WeightFormat::Lbs;
    if (!deform::writeWeights(rest, model_.tets.V, W_, f, error)) return false;
  } else if (cmd == "save-handles") {
    if (!writeHandles(rest, handles_.h, error)) return false;
  } else if (cmd == "save-pose") {
    std::ostringstream out;
    out.precision(17);
    out << "# one 3x4 affine transform per handle, row-major\n";
    for (const Affine& T : pose_) {
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) out << T(r, c) << (r == 2 && c == 3 ? '\n' : ' ');
    }
    std::ofstream f(rest);
    if (!(f << out.str())) return error = rest + ": cannot write", false;
  } else if (cmd == "load-handles") {
    if (!loadHandlesFile(rest, error)) return false;
  } else if (cmd == "camera") {
    std::string what;
    args.clear();
    args.str(rest);
    args >> what;
    if (what == "fit") {
      if (!needModel()) return false;
      camera_.fit(model_.tets.V.colwise().minCoeff(), model_.tets.V.colwise().maxCoeff());
    } else if (what == "yaw" || what == "pitch" || what == "zoom") {
      double a;
      if (!(args >> a)) return error = "camera " + what + " needs a number", false;
      if (what == "yaw")
        camera_.orbit(a, 0);
      else if (what == "pitch")
        camera_.orbit(0, a);
      else
        camera_.zoom(a);
    } else {
      return error = "camera fit|yaw DEG|pitch DEG|zoom F", false;
    }
  } else if (cmd == "quit") {
    glfwSetWindowShouldClose(window_, 1);
  } else {
    error = "unknown command '" + cmd + "'";
    return false;
  }
  return true;
}

void App::deleteSelected() {
  if (selected_ < 0 || selected_ >= static_cast<int>(handles_.h.P.size())) return;
  handles_.remove(selected_);
  pose_.assign(handles_.count(), identityAffine());
  selected_ = -1;
  invalidateWeights();
  if (manipulate_) requestWeights();
}

App* appFor(GLFWwindow* w) { return static_cast<App*>(glfwGetWindowUserPointer(w)); }

}  // namespace

int App::run() {
  if (!glfwInit()) {
    std::cerr << "scadform view: cannot open a window (no display? run under xvfb-run)\n";
    return 2;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(options_.width, options_.height, "scadform", nullptr, nullptr);
  if (!window_) {
    std::cerr << "scadform view: cannot create an OpenGL 3.3 core window\n";
    glfwTerminate();
    return 2;
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(options_.scriptPath.empty() ? 1 : 0);
  glfwSetWindowUserPointer(window_, this);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsLight();
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  std::string error;
  if (!renderer_.init(error)) {
    std::cerr << "scadform view: " << error << '\n';
    return 2;
  }
  worker_ = std::make_unique<Worker>();

  glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int mods) {
    if (ImGui::GetIO().WantCaptureMouse) return;
    double x, y;
    glfwGetCursorPos(w, &x, &y);
    if (x < kPanelWidth) return;
    if (action == GLFW_PRESS)
      appFor(w)->mouseDown(x, y, button, mods);
    else
      appFor(w)->mouseUp(x, y, button);
  });
  glfwSetCursorPosCallback(window_,
                           [](GLFWwindow* w, double x, double y) { appFor(w)->mouseMove(x, y); });
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
    if (!ImGui::GetIO().WantCaptureMouse) appFor(w)->scroll(dy);
  });
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
    if (ImGui::GetIO().WantCaptureKeyboard || action != GLFW_PRESS) return;
    if (key == GLFW_KEY_DELETE) appFor(w)->deleteSelected();
  });

  if (!options_.scriptPath.empty()) {
    std::ifstream f(options_.scriptPath);
    if (!f) {
      std::cerr << options_.scriptPath << ": cannot read the script\n";
      return 2;
    }
    for (std::string l; std::getline(f, l);) script_.push_back(l);
  }
  if (!options_.handlesPath.empty()) {
    std::snprintf(handlesPath_, sizeof handlesPath_, "%s", options_.handlesPath.c_str());
    if (!loadHandlesFile(options_.handlesPath, error)) {
      std::cerr << error << '\n';
      return 2;
    }
  }
  if (!options_.input.empty()) {
    std::snprintf(loadPath_, sizeof loadPath_, "%s", options_.input.c_str());
    requestLoad(options_.input, true);
  }

  const bool scripted = !options_.scriptPath.empty() || !options_.screenshotPath.empty();
  while (!glfwWindowShouldClose(window_)) {
    if (scripted)
      glfwPollEvents();
    else
      glfwWaitEventsTimeout(worker_->busy() ? 0.05 : 0.5);
    worker_->poll();
    if (exitCode_ != 0 && scripted) break;
    // Automatic reload of a .scad file that changed on disk.
    const double now = glfwGetTime();
    if (endsWith(model_.source, ".scad") && now - lastWatch_ > 0.5) {
      lastWatch_ = now;
      const double t = fileTime(model_.source);
      if (t != 0 && t != watchedTime_ && !worker_->busy()) {
        watchedTime_ = t;
        log(ConsoleLine::Kind::Info, model_.source + " changed: reloading");
        requestLoad(model_.source, true);
      }
    }
    updateViewport();

    // The script: one command per frame, 'wait' until the worker is idle.
    if (!options_.scriptPath.empty() && pendingScreenshot_.empty()) {
      if (scriptWaiting_ && !worker_->busy()) scriptWaiting_ = false;
      if (!scriptWaiting_) {
        if (scriptLine_ >= script_.size()) {
          if (!worker_->busy()) break;
        } else {
          const std::string& line = script_[scriptLine_++];
          if (!runScriptCommand(line, error)) {
            std::cerr << options_.scriptPath << ":" << scriptLine_ << ": " << error << '\n';
            exitCode_ = 1;
            break;
          }
        }
      }
    }
    if (!options_.screenshotPath.empty() && options_.scriptPath.empty() && !worker_->busy() &&
        pendingScreenshot_.empty()) {
      pendingScreenshot_ = options_.screenshotPath;
      options_.screenshotPath.clear();
      glfwSetWindowShouldClose(window_, 0);
    }

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    drawPanel();
    ImGui::Render();
    drawScene();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (!pendingScreenshot_.empty()) {
      if (!writeScreenshot(pendingScreenshot_, error)) {
        std::cerr << error << '\n';
        exitCode_ = 1;
      }
      pendingScreenshot_.clear();
      if (scripted && options_.scriptPath.empty()) break;
    }
    glfwSwapBuffers(window_);
  }
  worker_->cancel();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  worker_.reset();
  glfwDestroyWindow(window_);
  glfwTerminate();
  return exitCode_;
}

int runViewer(const ViewerOptions& options) {
  App app(options);
  return app.run();
}

}  // namespace viewer
