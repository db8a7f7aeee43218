// Cameras: presets ("three-quarter", "side", "top", "follow"), each looking at the hull's
// horizontal position unless render.camera.target fixes the point, and an orbit camera (target,
// azimuth, elevation, distance, field of view). Azimuth is measured in the horizontal plane from
// +x toward +y to the direction from the target to the eye; elevation above the horizontal.
// Matrices follow OpenGL conventions (right-handed view, clip z in [-1, 1]).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "core/types.hpp"

namespace bs::render {

using Mat4f = Eigen::Matrix4f;
using Vec3f = Eigen::Vector3f;

struct CameraSpec {
  std::string preset = "three-quarter";  // one of camera_presets() or "orbit"
  Vec3 target = Vec3::Zero();
  double azimuth_deg = -125, elevation_deg = 16, distance = 0;  // distance 0 = automatic
  double fov_deg = 40;
  bool follow = true;  // target follows the hull's horizontal position (false: the fixed target)
};

const std::vector<std::string>& camera_presets();  // includes "orbit"

// The preset's values for a hull of the given radius (throws InputError on an unknown name).
CameraSpec camera_preset(const std::string& name, double hull_radius);

// Camera from [render.camera]: the preset's values, each replaced by a key whose value differs
// from its declared default (render.camera.target/azimuth_deg/elevation_deg/distance/fov_deg).
CameraSpec camera_from_params(const Scenario& p, double hull_radius);

struct View {
  Mat4f view, proj;
  Vec3 eye, target;
  double near_plane = 0.01, far_plane = 3000;
  Mat4f view_proj() const { return proj * view; }
};

// The view for one frame: `hull_position` is used by follow cameras.
View make_view(const CameraSpec& c, const Vec3& hull_position, int width, int height,
               double hull_radius);

Mat4f look_at(const Vec3& eye, const Vec3& target, const Vec3& up);
Mat4f perspective(double fov_y_rad, double aspect, double near_plane, double far_plane);

}  // namespace bs::render
