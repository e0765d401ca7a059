// dancecut._core: the compiled half of the Python package (docs/python.md). It calls the same
// library path as the CLI's analysing commands, so a Python user gets the CLI's numbers:
//
//   read:     read_motion_file (below) -> override_frame_rate (fps=) -> prepare_for_analysis
//             (skeleton/motion_check.h: what cli/common.cpp's read_motion does)
//   features: analyse_motion (analysis/analysed_motion.h)
//   tempo:    estimate_rhythm / estimate_rhythm_from_audio / estimate_rhythm_combined (tempo/rhythm.h)
//   segment:  tempo_request -> analyse_dance (analysis/tempo_request.h) -> segment
//             (segment/segmentation.h) -> write_segmentation_json (segment/report.h)
//
// Errors: every dancecut::error becomes dancecut.Error with the error's code, file, line, column
// and message. The GIL is released while the library reads or analyses. Arrays are numpy views of
// the library's own buffers (the motion's channels, the forward kinematics' positions, the feature
// vectors), owned by the Motion object or by a capsule: no copy.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "dancecut/analysis/analysed_motion.h"
#include "dancecut/analysis/tempo_request.h"
#include "dancecut/core/content_hash.h"
#include "dancecut/core/error.h"
#include "dancecut/core/format.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/io/motion_file.h"
#include "dancecut/segment/report.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/skeleton/forward_kinematics.h"
#include "dancecut/skeleton/motion.h"
#include "dancecut/skeleton/motion_check.h"
#include "dancecut/tempo/rhythm.h"

namespace py = pybind11;
namespace dc = dancecut;

namespace {

// The one place the package reads a motion file: the library's read-by-file-type entry point
// (io/motion_file.h: BVH, FBX, glTF, Collada, VMD on its PMX model), as the CLI's read does: a
// keyed animation is sampled at `fps`; a BVH's frame time is replaced after the read (by the
// caller); a VMD refuses `fps`.
dc::result<dc::motion> read_motion_file(const std::filesystem::path& path, std::optional<double> fps,
                                        const std::string& animation, const std::string& model) {
  dc::motion_read_options ro;
  ro.animation = animation;
  ro.model = model;
  if (fps && dc::motion_format_of(path) != dc::motion_format::bvh) ro.fps = *fps;
  return dc::read_motion(path, ro);
}

// ---- errors -------------------------------------------------------------------------------

PyObject* g_error_type = nullptr;  // dancecut.Error (created in PYBIND11_MODULE, never freed)

const char* code_name(dc::error_code c) {
  switch (c) {
    case dc::error_code::io:
      return "io";
    case dc::error_code::syntax:
      return "syntax";
    case dc::error_code::value:
      return "value";
    case dc::error_code::range:
      return "range";
    case dc::error_code::missing:
      return "missing";
    case dc::error_code::usage:
      return "usage";
    case dc::error_code::internal:
      return "internal";
    case dc::error_code::runtime:
      return "runtime";
  }
  return "internal";
}

// Raises dancecut.Error(describe()) with .code, .file, .line, .column and .message. Needs the GIL.
[[noreturn]] void raise_error(dc::error e, const std::string& file = {}) {
  if (e.file.empty()) e.file = file;
  py::object type = py::reinterpret_borrow<py::object>(g_error_type);
  py::object exc = type(e.describe());
  exc.attr("code") = code_name(e.code);
  exc.attr("file") = e.file.empty() ? py::object(py::none()) : py::object(py::str(e.file));
  exc.attr("line") = e.line;
  exc.attr("column") = e.column;
  exc.attr("message") = e.message;
  PyErr_SetObject(g_error_type, exc.ptr());
  throw py::error_already_set();
}

template <class T>
T take(dc::result<T> r, const std::string& file = {}) {
  if (!r) raise_error(std::move(r).take_error(), file);
  return std::move(r).value();
}

[[noreturn]] void raise_usage(std::string message) {
  raise_error(dc::make_error(dc::error_code::usage, std::move(message)));
}

// ---- arrays without copies ----------------------------------------------------------------

// A numpy array over `v`'s buffer, which the array's capsule then owns.
template <class T>
py::array steal(std::vector<T>&& v, py::dtype dtype, std::vector<py::ssize_t> shape) {
  // T is a plain value type (double, bytes, indices, Eigen::Vector3d): the vector's buffer is the array.
  auto* owned = new std::vector<T>(std::move(v));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  std::vector<py::ssize_t> strides(shape.size());
  py::ssize_t stride = dtype.itemsize();
  for (std::size_t i = shape.size(); i-- > 0;) {
    strides[i] = stride;
    stride *= shape[i];
  }
  return py::array(dtype, std::move(shape), std::move(strides), owned->data(), owner);
}
py::array steal(std::vector<double>&& v) {
  const auto n = static_cast<py::ssize_t>(v.size());
  return steal(std::move(v), py::dtype::of<double>(), {n});
}
py::array steal_flags(std::vector<std::uint8_t>&& v) {  // 0/1 states as numpy bool (one byte each)
  const auto n = static_cast<py::ssize_t>(v.size());
  return steal(std::move(v), py::dtype("bool"), {n});
}
py::array steal_frames(std::vector<std::size_t>&& v) {  // frame indices as int64
  static_assert(sizeof(std::size_t) == sizeof(std::int64_t));
  const auto n = static_cast<py::ssize_t>(v.size());
  return steal(std::move(v), py::dtype::of<std::int64_t>(), {n});
}
py::array steal_points(std::vector<Eigen::Vector3d>&& v) {  // n x 3
  static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double));
  const auto n = static_cast<py::ssize_t>(v.size());
  return steal(std::move(v), py::dtype::of<double>(), {n, 3});
}

void make_read_only(py::array& a) { a.attr("flags").attr("writeable") = false; }

// ---- the motion ---------------------------------------------------------------------------

struct py_motion {
  dc::motion m;
  std::optional<dc::joint_mapping> mapping;  // read(..., joints=FILE)
  std::vector<std::string> warnings;         // prepare_for_analysis's, and the fps override's

  const dc::joint_mapping* mapping_or_null() const { return mapping ? &*mapping : nullptr; }
};

std::string num(double v) { return dc::format_significant(v, 6); }

std::unique_ptr<py_motion> read_file(const std::filesystem::path& path, std::optional<double> fps,
                                     std::optional<std::filesystem::path> joints,
                                     const std::string& animation,
                                     std::optional<std::filesystem::path> model) {
  auto pm = std::make_unique<py_motion>();
  if (joints) pm->mapping = take(dc::read_joint_mapping(*joints));
  dc::result<dc::motion> r = [&] {
    py::gil_scoped_release nogil;
    return read_motion_file(path, fps, animation, model ? model->string() : std::string());
  }();
  pm->m = take(std::move(r), path.string());
  if (pm->mapping) {
    if (dc::status s = dc::check_joint_mapping(pm->m.skeleton, *pm->mapping); !s)
      raise_error(s.error(), path.string());
  }
  if (fps && dc::motion_format_of(path) == dc::motion_format::bvh) {
    const double header = pm->m.fps();
    if (dc::status s = dc::override_frame_rate(pm->m, *fps); !s) raise_error(s.error(), path.string());
    pm->warnings.push_back("frame rate " + num(*fps) + " fps from fps= (the header says " + num(header) +
                           ")");
  }
  py::gil_scoped_release nogil;
  for (std::string& w : dc::prepare_for_analysis(pm->m, true, !fps)) pm->warnings.push_back(std::move(w));
  return pm;
}

py::array channels(py::object self) {
  const py_motion& pm = self.cast<const py_motion&>();
  const auto frames = static_cast<py::ssize_t>(pm.m.num_frames);
  const auto n = static_cast<py::ssize_t>(pm.m.skeleton.num_channels());
  const auto d = static_cast<py::ssize_t>(sizeof(double));
  py::array a(py::dtype::of<double>(), {frames, n}, {n * d, d}, pm.m.values.data(), self);
  make_read_only(a);
  return a;
}

py::array positions(const py_motion& pm) {
  dc::result<dc::poses> r = [&] {
    py::gil_scoped_release nogil;
    dc::fk_options o;
    o.rotations = false;
    return dc::forward_kinematics(pm.m, o);
  }();
  dc::poses p = take(std::move(r), pm.m.source);
  const auto frames = static_cast<py::ssize_t>(p.num_frames);
  const auto points = static_cast<py::ssize_t>(p.num_points);
  return steal(std::move(p.positions), py::dtype::of<double>(), {frames, points, 3});
}

// ---- options from keyword arguments -------------------------------------------------------

// Every feature and segmentation threshold by the name the JSON's parameters block gives it.
struct option_table {
  std::vector<std::pair<const char*, double*>> reals;
  std::vector<std::pair<const char*, int*>> ints;
  std::vector<std::pair<const char*, bool*>> flags;
};

void add_feature_options(option_table& t, dc::feature_options& f) {
  t.reals.insert(t.reals.end(), {{"symmetry_threshold_deg", &f.symmetry_threshold_deg},
                                 {"alpha_s", &f.alpha_s},
                                 {"landing_speed_leg_per_s", &f.contact.landing_speed_leg_per_s},
                                 {"takeoff_accel_leg_per_s2", &f.contact.takeoff_accel_leg_per_s2},
                                 {"lift_height_leg", &f.contact.lift_height_leg},
                                 {"landing_max_height_leg", &f.contact.landing_max_height_leg},
                                 {"speed_smoothing_s", &f.speed_smoothing_s},
                                 {"floor_percentile", &f.floor_percentile},
                                 {"effort_smoothing_s", &f.effort_smoothing_s},
                                 {"effort_minima_half_window_s", &f.effort_minima_half_window_s}});
  t.flags.push_back({"include_reference_pose", &f.include_reference_pose});
}

void add_segment_options(option_table& t, dc::segment_options& s) {
  t.reals.insert(t.reals.end(), {{"beta_beats", &s.beta_beats},
                                 {"landing_merge_beats", &s.landing_merge_beats},
                                 {"even_tolerance_beats", &s.even_tolerance_beats},
                                 {"novelty_weight", &s.novelty_weight},
                                 {"foot_novelty_weight", &s.foot_novelty_weight},
                                 {"symmetry_weight", &s.symmetry_weight},
                                 {"rhythm_weight", &s.rhythm_weight},
                                 {"effort_weight", &s.effort_weight},
                                 {"even_penalty", &s.even_penalty},
                                 {"odd_count_penalty", &s.odd_count_penalty},
                                 {"score_threshold", &s.score_threshold}});
  t.ints.insert(t.ints.end(),
                {{"novelty_window_counts", &s.novelty_window_counts}, {"min_gap_counts", &s.min_gap_counts}});
}

void apply(const option_table& t, const py::dict& options) {
  for (auto [key, value] : options) {
    const std::string name = py::str(key);
    bool found = false;
    for (auto& [n, p] : t.reals)
      if (name == n) *p = value.cast<double>(), found = true;
    for (auto& [n, p] : t.ints)
      if (name == n) *p = value.cast<int>(), found = true;
    for (auto& [n, p] : t.flags)
      if (name == n) *p = value.cast<bool>(), found = true;
    if (!found) {
      std::string names;
      for (auto& [n, p] : t.reals) names += std::string(names.empty() ? "" : ", ") + n;
      for (auto& [n, p] : t.ints) names += std::string(", ") + n;
      for (auto& [n, p] : t.flags) names += std::string(", ") + n;
      throw py::type_error("unknown option '" + name + "'; expected one of " + names);
    }
  }
}

// ---- features -----------------------------------------------------------------------------

py::dict features(const py_motion& pm, const py::dict& options) {
  dc::analysis_options ao;
  ao.want_tempo_signals = false;
  option_table t;
  add_feature_options(t, ao.features);
  apply(t, options);
  dc::result<dc::analysed_motion> r = [&] {
    py::gil_scoped_release nogil;
    return dc::analyse_motion(pm.m, ao, pm.mapping_or_null());
  }();
  dc::analysed_motion a = take(std::move(r), pm.m.source);
  dc::feature_set& f = *a.features;
  std::vector<double> time_s(f.num_frames);
  std::vector<std::uint8_t> analysed(f.num_frames);
  for (std::size_t i = 0; i < f.num_frames; ++i) {
    time_s[i] = static_cast<double>(i) * f.frame_time_s;
    analysed[i] = i >= f.first_frame ? 1 : 0;
  }
  py::dict d;
  d["time_s"] = steal(std::move(time_s));
  d["analysed"] = steal_flags(std::move(analysed));
  d["left_elbow_deg"] = steal(std::move(f.left_elbow_deg));
  d["right_elbow_deg"] = steal(std::move(f.right_elbow_deg));
  d["symmetric_raw"] = steal_flags(std::move(f.symmetric_raw));
  d["symmetric"] = steal_flags(std::move(f.symmetric));
  for (auto [side, foot] : {std::pair{"left", &f.left_foot}, std::pair{"right", &f.right_foot}}) {
    const std::string s = side;
    d[py::str(s + "_toe_speed_leg_per_s")] = steal(std::move(foot->speed_leg_per_s));
    d[py::str(s + "_toe_accel_leg_per_s2")] = steal(std::move(foot->accel_leg_per_s2));
    d[py::str(s + "_toe_height_leg")] = steal(std::move(foot->height_leg));
    d[py::str(s + "_contact")] = steal_flags(std::move(foot->contact));
    d[py::str(s + "_landings")] = steal_frames(std::move(foot->landings));
    d[py::str(s + "_takeoffs")] = steal_frames(std::move(foot->takeoffs));
  }
  d["left_wrist_body_leg"] = steal_points(std::move(f.left_wrist_body_leg));
  d["right_wrist_body_leg"] = steal_points(std::move(f.right_wrist_body_leg));
  d["weight_effort_rad_per_s"] = steal(std::move(f.weight_effort_rad_per_s));
  d["weight_effort_smooth_rad_per_s"] = steal(std::move(f.weight_effort_smooth_rad_per_s));
  d["symmetry_switches"] = steal_frames(std::move(f.symmetry_switches));
  d["effort_minima"] = steal_frames(std::move(f.effort_minima));
  dc::body_signals& b = f.body_motion;
  d["hip_height_leg"] = steal(std::move(b.hip_height_leg));
  d["heading_deg"] = steal(std::move(b.heading_deg));
  d["floor_a_body"] = steal(std::move(b.floor_a_body));
  d["floor_b_body"] = steal(std::move(b.floor_b_body));
  d["hip_sway_leg"] = steal(std::move(b.hip_sway_leg));
  d["chest_twist_deg"] = steal(std::move(b.chest_twist_deg));
  d["head_tilt_deg"] = steal(std::move(b.head_tilt_deg));
  return d;
}

// ---- tempo --------------------------------------------------------------------------------

// `dancecut tempo [FILE] [--audio SONG] --format json`'s document, as a JSON string.
std::string tempo(const py_motion* pm, std::optional<std::filesystem::path> audio, double audio_offset_s,
                  std::optional<double> bpm, double min_bpm, double max_bpm, bool shifts) {
  if (!pm && !audio) raise_usage("tempo: give a motion, audio=SONG, or both");
  dc::rhythm_options ro;
  ro.min_bpm = min_bpm;
  ro.max_bpm = max_bpm;
  ro.audio_offset_s = audio_offset_s;
  ro.detect_phrase_shifts = shifts;
  ro.known_bpm = bpm;
  if (pm) ro.mapping = pm->mapping_or_null();
  dc::result<dc::rhythm_estimate> r = [&]() -> dc::result<dc::rhythm_estimate> {
    py::gil_scoped_release nogil;
    if (!pm) return dc::estimate_rhythm_from_audio(*audio, ro);
    if (!audio) return dc::estimate_rhythm(pm->m, ro);
    return dc::estimate_rhythm_combined(pm->m, *audio, ro);
  }();
  const dc::rhythm_estimate e = take(std::move(r), pm ? pm->m.source : audio->string());
  return dc::rhythm_estimate_json(e, -1);
}

// ---- segment ------------------------------------------------------------------------------

// `dancecut segment FILE --format json`'s document for the same options, as a JSON string.
std::string segment(const py_motion& pm, std::optional<double> bpm, std::optional<double> start,
                    std::optional<std::filesystem::path> beats, std::optional<std::filesystem::path> audio,
                    double audio_offset_s, int phrase, std::optional<int> phrase_offset,
                    const std::string& method_name, const py::dict& options) {
  const std::optional<dc::method> which = dc::method_from_name(method_name);
  if (!which) {
    std::string names;
    for (dc::method m : dc::all_methods())
      names += (names.empty() ? "" : ", ") + std::string(dc::method_name(m));
    raise_usage("unknown method \"" + method_name + "\"; expected one of " + names);
  }
  dc::tempo_request t;
  t.bpm = bpm;
  t.start_s = start;
  t.beats_path = beats;
  t.phrase_length = phrase;
  t.phrase_offset = phrase_offset;
  t.audio_path = audio;
  t.audio_offset_s = audio_offset_s;
  if (dc::status s = t.validate(); !s) raise_error(s.error(), pm.m.source);
  dc::analysis_options ao;
  dc::segment_options so;
  so.which = *which;
  option_table table;
  add_feature_options(table, ao.features);
  add_segment_options(table, so);
  apply(table, options);

  struct outcome {
    dc::counted_dance dance;
    dc::segmentation segments;
  };
  dc::result<outcome> r = [&]() -> dc::result<outcome> {
    py::gil_scoped_release nogil;
    dc::result<dc::counted_dance> c = dc::analyse_dance(pm.m, ao, t, pm.mapping_or_null());
    if (!c) return std::move(c).take_error();
    dc::result<dc::segmentation> s = dc::segment(*c->analysis.features, c->tempo.grid, so);
    if (!s) return std::move(s).take_error();
    return outcome{std::move(*c), std::move(*s)};
  }();
  const outcome o = take(std::move(r), pm.m.source);
  // The take's content hash, as the CLI writes it; left out (as the format allows) when the file is
  // gone since it was read.
  std::string hash;
  {
    py::gil_scoped_release nogil;
    if (dc::result<std::string> h = dc::file_content_hash(pm.m.source)) hash = std::move(*h);
  }
  const dc::report_context ctx{pm.m.source, o.dance.tempo.source, hash, pm.warnings};
  std::ostringstream out;
  dc::write_segmentation_json(out, o.segments, *o.dance.analysis.features, o.dance.tempo.grid, ctx);
  return out.str();
}

}  // namespace

PYBIND11_MODULE(_core, mod) {
  mod.doc() = "The compiled half of the dancecut package: use `import dancecut` (docs/python.md).";

  g_error_type = PyErr_NewExceptionWithDoc(
      "dancecut.Error",
      "A dancecut error: .code (io, syntax, value, range, missing, usage, internal, runtime), .file, .line,\n"
      ".column (1-based, 0 when unknown) and .message; str() is 'file:line:column: message'.",
      PyExc_Exception, nullptr);
  if (!g_error_type) throw py::error_already_set();
  mod.add_object("Error", py::handle(g_error_type));

  py::class_<py_motion>(
      mod, "Motion",
      "A motion read by dancecut.read(): a skeleton (joints and End Sites, depth-first) and its "
      "frames.")
      .def_property_readonly(
          "fps", [](const py_motion& p) { return p.m.fps(); }, "Frames per second.")
      .def_property_readonly(
          "frame_time", [](const py_motion& p) { return p.m.frame_time_s; },
          "Seconds per frame (the BVH Frame Time, or 1 / fps= when given).")
      .def_property_readonly(
          "num_frames", [](const py_motion& p) { return p.m.num_frames; }, "Number of frames.")
      .def("__len__", [](const py_motion& p) { return p.m.num_frames; })
      .def_property_readonly(
          "duration", [](const py_motion& p) { return p.m.duration_s(); }, "(frames - 1) / fps, seconds.")
      .def_property_readonly(
          "source", [](const py_motion& p) { return p.m.source; }, "The path it was read from.")
      .def_property_readonly(
          "joint_names", [](const py_motion& p) { return p.m.skeleton.names; },
          "Every point's name, depth-first: joints, and End Sites as '<parent>_End'.")
      .def_property_readonly(
          "parents", [](const py_motion& p) { return p.m.skeleton.parents; },
          "Every point's parent index (-1 for a root); a parent comes before its children.")
      .def_property_readonly(
          "end_sites",
          [](const py_motion& p) {
            return std::vector<bool>(p.m.skeleton.end_site.begin(), p.m.skeleton.end_site.end());
          },
          "Per point: True for an End Site (no channels).")
      .def_property_readonly(
          "offsets",
          [](const py_motion& p) {
            std::vector<std::array<double, 3>> o = p.m.skeleton.offsets;
            const auto n = static_cast<py::ssize_t>(o.size());
            return steal(std::move(o), py::dtype::of<double>(), {n, 3});
          },
          "Per point: its OFFSET from the parent (points x 3, file units).")
      .def_property_readonly(
          "channel_names",
          [](const py_motion& p) {
            const dc::skeleton& s = p.m.skeleton;
            std::vector<std::string> names;
            names.reserve(s.num_channels());
            for (std::size_t i = 0; i < s.num_points(); ++i)
              for (std::size_t c = 0; c < s.channel_count[i]; ++c)
                names.push_back(s.names[i] + "." +
                                std::string(dc::channel_name(s.channels[s.channel_begin[i] + c])));
            return names;
          },
          "Per column of .channels: 'Joint.Xrotation', ... in file order.")
      .def_property_readonly(
          "channels", &channels,
          "The frames as a read-only numpy array (frames x channels, float64; positions in file "
          "units, rotations in degrees), a view of the motion's memory (no copy).")
      .def("positions", &positions,
           "World positions of every point, every frame: a numpy array (frames x points x 3, float64, file "
           "units) computed by forward kinematics.")
      .def_property_readonly(
          "warnings", [](const py_motion& p) { return p.warnings; },
          "What the reader found suspicious (frame rate, position channels), one sentence each.")
      .def_property_readonly(
          "body",
          [](const py_motion& p) {
            const dc::body_roles roles = dc::find_body_roles(p.m, p.mapping_or_null());
            const dc::body_measures b = dc::measure_body(p.m, roles);
            py::dict d;
            d["up"] = b.up == dc::axis::x ? "x" : b.up == dc::axis::y ? "y" : "z";
            d["height"] = b.height;
            d["leg_length"] = b.leg_length;
            d["unit_guess"] = b.unit_guess;
            d["unit_to_m"] = b.unit_to_m;
            d["joint_convention"] = std::string(dc::convention_name(roles.convention));
            return d;
          },
          "Body measures: up axis, height and leg length (file units), unit guess, naming convention.")
      .def("__repr__", [](const py_motion& p) {
        return "<dancecut.Motion '" + p.m.source + "': " + std::to_string(p.m.num_frames) + " frames at " +
               num(p.m.fps()) + " fps, " + std::to_string(p.m.skeleton.num_points()) + " points>";
      });

  mod.def("read", &read_file, py::arg("path"), py::arg("fps") = py::none(), py::arg("joints") = py::none(),
          py::arg("animation") = "", py::arg("model") = py::none(),
          "Reads a motion file (BVH, FBX, glTF, Collada, VMD with its model) as the CLI's analysing commands "
          "do.");
  mod.def("_features", &features, py::arg("motion"), py::arg("options"));
  mod.def("_tempo", &tempo, py::arg("motion").none(true), py::arg("audio"), py::arg("audio_offset"),
          py::arg("bpm"), py::arg("min_bpm"), py::arg("max_bpm"), py::arg("shifts"));
  mod.def("_segment", &segment, py::arg("motion"), py::arg("bpm"), py::arg("start"), py::arg("beats"),
          py::arg("audio"), py::arg("audio_offset"), py::arg("phrase"), py::arg("phrase_offset"),
          py::arg("method"), py::arg("options"));
  mod.attr("methods") = [] {
    std::vector<std::string> names;
    for (dc::method m : dc::all_methods()) names.emplace_back(dc::method_name(m));
    return names;
  }();
}
