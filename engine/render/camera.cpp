// Camera presets and view/projection matrices (see camera.hpp for the conventions).
#include "render/camera.hpp"

#include "core/error.hpp"

namespace bs::render {

const std::vector<std::string>& camera_presets() {
  static const std::vector<std::string> names = {"three-quarter", "side", "top", "follow", "orbit"};
  return names;
}

CameraSpec camera_preset(const std::string& name, double R) {
  CameraSpec c;
  c.preset = name;
  // Every preset keeps the hull in view wherever it drifts: its target follows the hull's
  // horizontal position (a given render.camera.target fixes it; docs/physics.md "Rendering
  // conventions"). "follow" is the three-quarter view under its older name.
  c.follow = true;
  if (name == "three-quarter" || name == "orbit") {
    c.azimuth_deg = -125;
    c.elevation_deg = 16;
    c.distance = 7.0 * R;
  } else if (name == "side") {  // looking along +y: waves run left to right
    c.azimuth_deg = -90;
    c.elevation_deg = 9;
    c.distance = 6.5 * R;
  } else if (name == "top") {  // straight down, +x to the right, +y up the image
    c.azimuth_deg = -90;
    c.elevation_deg = 90;
    c.distance = 9.0 * R;
  } else if (name == "follow") {
    c.azimuth_deg = -125;
    c.elevation_deg = 16;
    c.distance = 7.0 * R;
    c.follow = true;
  } else {
    std::string list;
    for (const auto& n : camera_presets()) list += (list.empty() ? "" : ", ") + n;
    throw InputError("unknown camera '" + name + "' (allowed: " + list + ")");
  }
  return c;
}

CameraSpec camera_from_params(const Scenario& p, double R) {
  CameraSpec c = camera_preset(p.text("render.camera.preset"), R);
  // A key overrides the preset when it was given on the command line (--set) or through the API,
  // whatever its value, or when a file gives it a value other than the declared default (a
  // resolved scenario file lists every key and must keep the preset's camera).
  auto set = [&](const char* key) {
    const ParamSpec* spec = p.table().find(key);
    if (!spec) return false;
    const std::string o = p.origin(key);
    if (o.rfind("--set", 0) == 0 || o == "api") return true;
    return p.value(key) != spec->def;
  };
  if (set("render.camera.target")) {
    const auto& v = p.vec("render.camera.target");
    c.target = Vec3(v[0], v[1], v[2]);
    c.follow = false;
  }
  if (set("render.camera.azimuth_deg")) c.azimuth_deg = p.real("render.camera.azimuth_deg");
  if (set("render.camera.elevation_deg")) c.elevation_deg = p.real("render.camera.elevation_deg");
  if (set("render.camera.distance")) c.distance = p.real("render.camera.distance");
  if (set("render.camera.fov_deg")) c.fov_deg = p.real("render.camera.fov_deg");
  if (c.distance <= 0) c.distance = camera_preset(c.preset, R).distance;
  return c;
}

Mat4f look_at(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 f = (target - eye).normalized();
  const Vec3 s = f.cross(up).normalized();
  const Vec3 u = s.cross(f);
  Mat4f m = Mat4f::Identity();
  m.block<1, 3>(0, 0) = s.cast<float>().transpose();
  m.block<1, 3>(1, 0) = u.cast<float>().transpose();
  m.block<1, 3>(2, 0) = -f.cast<float>().transpose();
  m(0, 3) = static_cast<float>(-s.dot(eye));
  m(1, 3) = static_cast<float>(-u.dot(eye));
  m(2, 3) = static_cast<float>(f.dot(eye));
  return m;
}

Mat4f perspective(double fovy, double aspect, double n, double f) {
  const double t = 1.0 / std::tan(fovy / 2);
  Mat4f m = Mat4f::Zero();
  m(0, 0) = static_cast<float>(t / aspect);
  m(1, 1) = static_cast<float>(t);
  m(2, 2) = static_cast<float>((f + n) / (n - f));
  m(2, 3) = static_cast<float>(2 * f * n / (n - f));
  m(3, 2) = -1.0f;
  return m;
}

View make_view(const CameraSpec& c, const Vec3& hull_position, int width, int height, double R) {
  View v;
  v.target = c.follow ? Vec3(hull_position.x(), hull_position.y(), c.target.z()) : c.target;
  const double az = c.azimuth_deg * kDegToRad, el = c.elevation_deg * kDegToRad;
  const Vec3 dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const double dist = c.distance > 0 ? c.distance : 7.0 * R;
  v.eye = v.target + dist * dir;
  // Straight down (or up) the world z axis is not a valid up vector: use the horizontal direction
  // opposite to the azimuth (top view with azimuth -90 deg: +y points up the image).
  Vec3 up = Vec3::UnitZ();
  if (std::abs(dir.z()) > 0.999) up = -Vec3(std::cos(az), std::sin(az), 0);
  v.view = look_at(v.eye, v.target, up);
  v.near_plane = std::max(1e-3, 0.02 * dist);
  v.far_plane = 4000.0;
  v.proj = perspective(c.fov_deg * kDegToRad, static_cast<double>(width) / height, v.near_plane,
                       v.far_plane);
  return v;
}

}  // namespace bs::render
