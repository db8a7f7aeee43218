// Rendering from Python (bind_render of script/bindings.hpp): frames of a Simulation to numpy
// arrays / PNG (with or without the explorer panel), cameras, PNG I/O, the golden-image
// comparison and an MP4 writer. Frames use the same Renderer and options ([render] parameters) as
// `buoyscope render`.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <optional>

#include "capture/image_compare.hpp"
#include "capture/png_io.hpp"
#include "capture/video_encoder.hpp"
#include "core/error.hpp"
#include "explorer/offscreen.hpp"
#include "registry.hpp"
#include "render/camera.hpp"
#include "script/bindings.hpp"

namespace py = pybind11;

namespace bs::script {

namespace {

using Array = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;

py::array to_numpy(const render::Image& img, bool alpha) {
  const int c = alpha ? 4 : 3;
  py::array_t<std::uint8_t> a({img.height, img.width, c});
  std::uint8_t* d = a.mutable_data();
  const size_t n = static_cast<size_t>(img.width) * img.height;
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < c; ++k) d[i * c + k] = img.rgba[i * 4 + k];
  return a;
}

render::Image from_numpy(const Array& a, const char* what) {
  if (a.ndim() != 3 || (a.shape(2) != 3 && a.shape(2) != 4))
    throw InputError(std::string(what) + ": expected an (height, width, 3 or 4) uint8 array");
  render::Image img(static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)));
  const int c = static_cast<int>(a.shape(2));
  const std::uint8_t* d = a.data();
  const size_t n = static_cast<size_t>(img.width) * img.height;
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) img.rgba[i * 4 + k] = d[i * c + k];
    img.rgba[i * 4 + 3] = c == 4 ? d[i * c + 3] : 255;
  }
  return img;
}

render::CameraSpec camera_of(const py::object& cam, const render::CameraSpec& base, double R) {
  if (cam.is_none()) return base;
  if (py::isinstance<py::str>(cam)) return render::camera_preset(cam.cast<std::string>(), R);
  if (!py::isinstance<py::dict>(cam))
    throw InputError(
        "camera: a preset name (" + std::string(py::str(py::cast(render::camera_presets()))) +
        ") or a dict with preset/target/azimuth_deg/elevation_deg/distance/fov_deg/follow");
  py::dict d = cam.cast<py::dict>();
  render::CameraSpec c =
      d.contains("preset") ? render::camera_preset(d["preset"].cast<std::string>(), R) : base;
  for (auto item : d) {
    const std::string k = item.first.cast<std::string>();
    py::handle v = item.second;
    if (k == "preset") continue;
    if (k == "target") {
      auto t = v.cast<std::vector<double>>();
      if (t.size() != 3) throw InputError("camera target: three numbers");
      c.target = Vec3(t[0], t[1], t[2]);
      c.follow = false;
    } else if (k == "azimuth_deg") {
      c.azimuth_deg = v.cast<double>();
    } else if (k == "elevation_deg") {
      c.elevation_deg = v.cast<double>();
      if (c.elevation_deg < -89 || c.elevation_deg > 90)
        throw InputError("camera elevation_deg must be within [-89, 90]");
    } else if (k == "distance") {
      c.distance = v.cast<double>();
      if (!(c.distance > 0)) throw InputError("camera distance must be > 0");
    } else if (k == "fov_deg") {
      c.fov_deg = v.cast<double>();
      if (c.fov_deg < 1 || c.fov_deg > 150)
        throw InputError("camera fov_deg must be within [1, 150]");
    } else if (k == "follow") {
      c.follow = v.cast<bool>();
    } else {
      throw InputError("camera: unknown key '" + k +
                       "' (preset, target, azimuth_deg, elevation_deg, distance, fov_deg, follow)");
    }
  }
  if (c.preset != "orbit" && d.size() > (d.contains("preset") ? 1u : 0u)) c.preset = "orbit";
  return c;
}

py::dict camera_dict(const render::CameraSpec& c) {
  py::dict d;
  d["preset"] = c.preset;
  d["target"] = std::vector<double>{c.target.x(), c.target.y(), c.target.z()};
  d["azimuth_deg"] = c.azimuth_deg;
  d["elevation_deg"] = c.elevation_deg;
  d["distance"] = c.distance;
  d["fov_deg"] = c.fov_deg;
  d["follow"] = c.follow;
  return d;
}

class PyVideo;
// The open VideoWriters, newest last: render() without a size uses the newest one's.
std::vector<const PyVideo*>& open_videos() {
  static std::vector<const PyVideo*> v;
  return v;
}

class PyVideo {
 public:
  PyVideo(const std::string& path, int w, int h, double fps, const std::string& preset, int crf)
      : path_(path), w_(w), h_(h) {
    capture::VideoSettings s;
    s.width = w;
    s.height = h;
    s.fps = fps;
    s.preset = preset;
    s.crf = crf;
    enc_ = std::make_unique<capture::VideoEncoder>(path, s);
    open_videos().push_back(this);
  }
  ~PyVideo() { forget(); }
  PyVideo(const PyVideo&) = delete;
  PyVideo& operator=(const PyVideo&) = delete;
  void add(const Array& a) {
    if (!enc_) throw InputError("VideoWriter.add: " + path_ + " is already closed");
    if (a.ndim() == 3 && (a.shape(1) != w_ || a.shape(0) != h_))
      throw InputError("VideoWriter.add: the frame is " + std::to_string(a.shape(1)) + "x" +
                       std::to_string(a.shape(0)) + " but " + path_ + " is " + std::to_string(w_) +
                       "x" + std::to_string(h_) + " (render with width=" + std::to_string(w_) +
                       ", height=" + std::to_string(h_) + ")");
    enc_->add(from_numpy(a, "VideoWriter.add"));
  }
  void close() {
    if (enc_) enc_->finish();
    if (enc_) frames_ = enc_->frames();
    enc_.reset();
    forget();
  }
  long frames() const { return enc_ ? enc_->frames() : frames_; }
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  void forget() {
    auto& v = open_videos();
    v.erase(std::remove(v.begin(), v.end(), this), v.end());
  }
  std::unique_ptr<capture::VideoEncoder> enc_;
  std::string path_;
  int w_, h_;
  long frames_ = 0;
};

// Options of one frame: the [render] parameters with the call's overrides.
struct FrameRequest {
  std::optional<int> width, height, msaa;
  std::optional<bool> hud;
  std::optional<std::string> hull_style;
  bool panel = false;
};

render::RenderOptions frame_options(const ui::Session& s, const FrameRequest& r,
                                    const py::object& camera) {
  const double R = s.model().hull.radius;
  render::RenderOptions o = render::RenderOptions::from_params(s.params(), R);
  // No size given: the newest open VideoWriter's (frames go into it), else render.width/height.
  if (!r.width && !r.height && !open_videos().empty()) {
    o.width = open_videos().back()->width();
    o.height = open_videos().back()->height();
  }
  if (r.width) o.width = *r.width;
  if (r.height) o.height = *r.height;
  if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192)
    throw InputError("render: width and height must be within [16, 8192]");
  o.hud = r.hud.value_or(r.panel ? false : o.hud);  // the panel shows the HUD's numbers
  if (r.msaa) o.msaa = *r.msaa;
  if (r.hull_style) o.hull_style = render::hull_style_from_name(*r.hull_style);
  o.camera = camera_of(camera, o.camera, R);
  return o;
}

// The frame at exactly t (inside the last solver step), as `buoyscope render` does: a later t
// advances the simulation first. In the explorer window (the run on its worker) the frame shown
// at t: any computed time.
FrameSnapshot snapshot_at(ui::Session& s, std::optional<double> t) {
  if (!t) return s.snapshot_at(s.time());
  if (*t > s.time()) {
    py::gil_scoped_release nogil;
    s.advance_to(*t);
  }
  const double step = s.dt();
  if ((!s.live() && *t < s.time() - step * (1 + 1e-9)) || *t < 0)
    throw InputError("render(t=" + std::to_string(*t) +
                     "): t is before the last solver step (t = " + std::to_string(s.time()) +
                     " s); frames go forward in time (reset() to start again)");
  return s.snapshot_at(*t);
}

py::array render_frame(ui::Session& s, const py::object& path, std::optional<double> t,
                       const FrameRequest& r, const py::object& camera, bool alpha) {
  const render::RenderOptions o = frame_options(s, r, camera);
  const FrameSnapshot snap = snapshot_at(s, t);
  std::shared_ptr<ui::Panel> p = registry().panel;
  ui::Panel def;
  const ui::Panel* use = nullptr;
  if (r.panel) {
    if (p->empty()) def = ui::Panel::default_panel();
    use = p->empty() ? &def : p.get();
  }
  ui::UiState st;
  st.playing = false;
  st.camera = o.camera.preset;
  const render::Image img =
      ui::offscreen_frames().render(snap, o, r.panel ? &s : nullptr, use, &st);
  if (!path.is_none()) capture::write_png(py::str(path), img);
  return to_numpy(img, alpha);
}

}  // namespace

void bind_render(py::module_& m) {
  m.attr("can_render") = true;
  m.def("camera_presets", &render::camera_presets,
        "camera_presets() -> list of str\n\nThe camera preset names (three-quarter, side, top, "
        "follow, orbit).");
  m.def(
      "camera_preset",
      [](const std::string& name, double radius) {
        return camera_dict(render::camera_preset(name, radius));
      },
      py::arg("name"), py::arg("hull_radius") = 0.25,
      "camera_preset(name, hull_radius=0.25) -> dict\n\nA preset as a camera dict (preset, "
      "target, azimuth_deg, elevation_deg, distance, fov_deg, follow); change values and pass it "
      "to render(camera=...) for an orbit camera.");

  auto sim = py::reinterpret_borrow<py::object>(m.attr("Simulation"));
  auto cls = py::class_<ui::Session, std::shared_ptr<ui::Session>>(sim);
  cls.def(
      "render",
      [](ui::Session& s, const py::object& path, std::optional<double> t, std::optional<int> width,
         std::optional<int> height, const py::object& camera, std::optional<bool> hud, bool panel,
         std::optional<int> msaa, std::optional<std::string> hull_style, bool alpha) {
        return render_frame(s, path, t, {width, height, msaa, hud, hull_style, panel}, camera,
                            alpha);
      },
      py::arg("path") = py::none(), py::arg("t") = py::none(), py::arg("width") = py::none(),
      py::arg("height") = py::none(), py::arg("camera") = py::none(), py::arg("hud") = py::none(),
      py::arg("panel") = false, py::arg("msaa") = py::none(), py::arg("hull_style") = py::none(),
      py::arg("alpha") = false,
      "render(path=None, t=None, width=None, height=None, camera=None, hud=None, panel=False, "
      "msaa=None, hull_style=None, alpha=False) -> numpy.ndarray\n\n"
      "Render the state at time t (default: sim.time; a later t advances the simulation first, "
      "the frame shows exactly t as in `buoyscope render`) with the [render] options. Size: "
      "width/height, else the newest open VideoWriter's, else render.width x render.height. "
      "camera: a preset name or a dict (preset, target, azimuth_deg, elevation_deg, distance, "
      "fov_deg, follow); panel=True draws the explorer panel (buoyscope.panel, or the default "
      "one) over it. Writes a PNG when path is given; returns an (height, width, 3) uint8 array "
      "((height, width, 4) with alpha=True).");
  cls.def(
      "camera",
      [](const ui::Session& s) {
        return camera_dict(render::camera_from_params(s.params(), s.model().hull.radius));
      },
      "camera() -> dict\n\nThe camera the [render] parameters describe.");

  m.def(
      "write_png",
      [](const std::string& path, const Array& a) {
        capture::write_png(path, from_numpy(a, "write_png"));
      },
      py::arg("path"), py::arg("image"),
      "write_png(path, image)\n\nWrite an (height, width, 3|4) uint8 array as PNG "
      "(atomically).");
  m.def(
      "read_png", [](const std::string& path) { return to_numpy(capture::read_png(path), false); },
      py::arg("path"), "read_png(path) -> numpy.ndarray\n\nAn RGB PNG as (height, width, 3).");
  m.def(
      "compare_images",
      [](const Array& a, const Array& b, int pixel_tolerance, double rms_tolerance,
         double bad_fraction) {
        capture::CompareTolerance t;
        t.pixel_tolerance = pixel_tolerance;
        t.rms_tolerance = rms_tolerance;
        t.bad_fraction = bad_fraction;
        const auto r = capture::compare_images(from_numpy(a, "compare_images"),
                                               from_numpy(b, "compare_images"), t);
        py::dict d;
        d["passed"] = r.passed;
        d["size_match"] = r.size_match;
        d["rms"] = r.rms;
        d["bad_fraction"] = r.bad_fraction;
        d["max_diff"] = r.max_diff;
        d["bad_pixels"] = r.bad_pixels;
        d["summary"] = r.summary();
        if (!r.diff.empty()) d["diff"] = to_numpy(r.diff, false);
        return d;
      },
      py::arg("actual"), py::arg("baseline"), py::arg("pixel_tolerance") = 32,
      py::arg("rms_tolerance") = 2.0, py::arg("bad_fraction") = 0.002,
      "compare_images(actual, baseline, pixel_tolerance=32, rms_tolerance=2.0, "
      "bad_fraction=0.002) -> dict\n\n"
      "The golden-image comparison of `buoyscope golden` (RMS over RGB and the fraction of "
      "pixels off by more than pixel_tolerance): passed, size_match, rms, bad_fraction, "
      "max_diff, bad_pixels, summary and diff (an image of the differences).");

  py::class_<PyVideo>(m, "VideoWriter",
                      "VideoWriter(path, width, height, fps=30.0, preset='veryfast', crf=20)\n\n"
                      "MP4/H.264 writer (fragmented MP4: a file cut short stays playable). Use as "
                      "a context manager; while it is open, Simulation.render() without a size "
                      "renders at its size.")
      .def(py::init<const std::string&, int, int, double, const std::string&, int>(),
           py::arg("path"), py::arg("width"), py::arg("height"), py::arg("fps") = 30.0,
           py::arg("preset") = "veryfast", py::arg("crf") = 20,
           "VideoWriter(path, width, height, fps=30.0, preset='veryfast', crf=20): even sizes; "
           "preset and crf are libx264's.")
      .def("add", &PyVideo::add, py::arg("frame"),
           "add(frame)\n\nAppend an (height, width, 3|4) uint8 frame of the video's size (a "
           "frame of another size raises InputError naming both sizes).")
      .def("close", &PyVideo::close, "Finish the file (also done by the with-statement).")
      .def_property_readonly("frames", &PyVideo::frames, "Frames written so far.")
      .def_property_readonly("width", &PyVideo::width, "Frame width in pixels.")
      .def_property_readonly("height", &PyVideo::height, "Frame height in pixels.")
      .def(
          "__enter__", [](PyVideo& v) -> PyVideo& { return v; }, "Enter: the writer itself.")
      .def(
          "__exit__", [](PyVideo& v, py::args) { v.close(); }, "Exit: close().");
}

}  // namespace bs::script
