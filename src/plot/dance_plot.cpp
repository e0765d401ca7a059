#include "dancecut/plot/dance_plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "dancecut/core/format.h"
#include "dancecut/core/time.h"
#include "dancecut/features/signal.h"

namespace dancecut {

namespace {

constexpr color k_left = palette::blue;     // left side of the body, in every panel
constexpr color k_right = palette::orange;  // right side
constexpr color k_count_line = color::hex(0xE2E2E2);
constexpr color k_phrase_line = color::hex(0x8C8C8C);
constexpr color k_segment_shade = color::hex(0xEDEDED);
constexpr double k_count_label_min_px = 36.0;  // counts at least this wide are numbered (3 digits of text)
constexpr double k_boundary_bar_top = 0.5;  // the cue bars fill this fraction of the boundaries panel
constexpr std::array<std::uint32_t, 6> k_cues = {cue_tempo, cue_symmetry, cue_landing, cue_effort, cue_novelty, cue_rhythm};

// v with `decimals` digits after the point, or in %g form when decimals < 0.
std::string fmt(int decimals, double v) { return decimals < 0 ? format_significant(v, 6) : format_fixed(v, decimals); }

std::string cue_legend_text(std::uint32_t c) {
  switch (c) {
    case cue_tempo: return "tempo (phrase start)";
    case cue_symmetry: return "arm symmetry switch";
    case cue_landing: return "foot landing";
    case cue_effort: return "Weight Effort minimum";
    case cue_novelty: return "movement novelty";
    case cue_rhythm: return "foot rhythm change";
    default: return "cue";
  }
}

legend_entry entry(std::string label, color c, legend_entry::kind k, marker_shape shape = marker_shape::circle,
                   double opacity = 1.0) {
  legend_entry e;
  e.label = std::move(label);
  e.c = c;
  e.k = k;
  e.shape = shape;
  e.opacity = opacity;
  return e;
}

line_series series(std::string label, const std::vector<double>& t, const std::vector<double>& v, color c,
                   double width_px) {
  line_series s;
  s.label = std::move(label);
  s.time_s = t;
  s.value = v;
  s.stroke = c;
  s.width_px = width_px;
  return s;
}

// A dashed horizontal line across the whole time range (a threshold).
line_series level(double value, double t0, double t1) {
  line_series s;
  s.time_s = {t0, t1};
  s.value = {value, value};
  s.stroke = palette::grey;
  s.width_px = 1.0;
  s.dashed = true;
  return s;
}

// Shaded spans over the runs where state[i] != 0, frames [first, n).
void add_state_spans(panel& p, const std::vector<std::uint8_t>& state, std::size_t first, double dt, color c,
                     double opacity, double band_bottom, double band_top) {
  const std::size_t n = state.size();
  std::size_t i = first;
  while (i < n) {
    if (!state[i]) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && state[j]) ++j;
    shaded_span s;
    s.begin_s = time_at(static_cast<std::int64_t>(i), dt);
    // The run covers frames i..j-1; shade to the start of frame j (half-open), clamped to the end.
    s.end_s = time_at(static_cast<std::int64_t>(std::min(j, n - 1)), dt);
    if (j == n) s.end_s = time_at(static_cast<std::int64_t>(n - 1), dt);
    s.fill = c;
    s.opacity = opacity;
    s.band_bottom = band_bottom;
    s.band_top = band_top;
    p.spans.push_back(s);
    i = j;
  }
}

void add_landing_markers(panel& p, const std::vector<std::size_t>& frames, const std::vector<double>& value,
                         double dt, color c) {
  for (std::size_t f : frames) {
    if (f >= value.size() || !std::isfinite(value[f])) continue;
    point_marker m;
    m.time_s = time_at(static_cast<std::int64_t>(f), dt);
    m.value = value[f];
    m.fill = c;
    m.shape = marker_shape::triangle_down;
    m.size_px = 9.0;
    p.markers.push_back(m);
  }
}

// Top of a y range that ignores the rare spikes (mocap glitches): the p-th percentile of both
// signals, with headroom, and at least `floor_value`.
double robust_top(const std::vector<double>& a, const std::vector<double>& b, double p, double floor_value) {
  std::vector<double> both(a);
  both.insert(both.end(), b.begin(), b.end());
  const double q = percentile(both, p);
  return std::max(std::isfinite(q) ? q * 1.15 : 1.0, floor_value);
}

// Row starts at phrase starts, `phrases_per_row` phrases per row, the first row holding the lead-in
// and fewer phrases so it is no longer than the others; any row still longer than row_s (a grid
// that ends before the motion, a long lead-in) is cut into pieces of row_s.
std::vector<double> phrase_row_starts(const count_grid& grid, std::size_t phrases_per_row, double row_s,
                                      double end_s) {
  std::vector<double> phrase_times;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (grid.is_phrase_start(k)) phrase_times.push_back(grid.time_s(k));
  }
  std::vector<double> starts{0.0};
  if (!phrase_times.empty()) {
    const double phrase_s = row_s / static_cast<double>(phrases_per_row);
    const double lead_s = phrase_times.front();
    const auto lead_phrases = static_cast<std::size_t>(std::ceil(lead_s / phrase_s - 1e-6));
    const std::size_t m = lead_phrases >= phrases_per_row ? 0 : phrases_per_row - lead_phrases;
    for (std::size_t i = m; i < phrase_times.size(); i += phrases_per_row) {
      if (phrase_times[i] > 1e-9) starts.push_back(phrase_times[i]);
    }
  }
  std::vector<double> out;
  for (std::size_t r = 0; r < starts.size(); ++r) {
    const double b = starts[r], e = r + 1 < starts.size() ? starts[r + 1] : end_s;
    const auto pieces = static_cast<std::size_t>(std::max(1.0, std::ceil((e - b) / (row_s * 1.05))));
    for (std::size_t k = 0; k < pieces; ++k) out.push_back(b + (e - b) * static_cast<double>(k) / static_cast<double>(pieces));
  }
  return out;
}

}  // namespace

color cue_color(std::uint32_t single_cue) {
  switch (single_cue) {
    case cue_tempo: return palette::black;
    case cue_symmetry: return palette::reddish_purple;
    case cue_landing: return palette::bluish_green;
    case cue_effort: return palette::sky_blue;
    case cue_novelty: return palette::vermillion;
    case cue_rhythm: return color::hex(0xB59B00);  // Okabe-Ito yellow darkened to read on white
    default: return palette::grey;
  }
}

std::uint32_t main_cue(std::uint32_t cues) {
  if (cues & cue_tempo) return cue_tempo;
  for (std::uint32_t c : k_cues) {
    if (cues & c) return c;
  }
  return 0;
}

namespace {

// The motion and its count grid must describe the same frames.
status check_plot_inputs(const feature_set& f, const count_grid* grid) {
  if (f.num_frames < 2 || !(f.frame_time_s > 0.0) || f.left_elbow_deg.size() != f.num_frames) {
    return make_error(error_code::usage, "the features hold " + std::to_string(f.num_frames) +
                                             " frames; expected at least 2 with per-frame signals");
  }
  if (grid && (grid->num_frames() != f.num_frames || std::fabs(grid->frame_time_s() - f.frame_time_s) > 1e-12)) {
    return make_error(error_code::usage, "the count grid is for " + std::to_string(grid->num_frames()) +
                                             " frames at " + fmt(-1, grid->frame_time_s()) + " s, the features for " +
                                             std::to_string(f.num_frames) + " frames at " +
                                             fmt(-1, f.frame_time_s) + " s; expected the same motion");
  }
  return ok_status();
}

// The line under the title: the motion, its grid, the method and the feature thresholds.
std::string figure_subtitle(const feature_set& f, const count_grid* grid, const segmentation* seg,
                            double end_s) {
  const double dt = f.frame_time_s;
  std::string sub =
      std::to_string(f.num_frames) + " frames at " + fmt(-1, 1.0 / dt) + " fps (" + fmt(1, end_s) + " s)";
  if (f.first_frame > 0) sub += ", frame 0 (reference pose) not analysed";
  if (grid) {
    sub += "  |  " + fmt(2, grid->bpm()) + " BPM, count 0 at " + fmt(3, grid->time_s(0)) + " s, phrases of " +
           std::to_string(grid->phrase_length());
  }
  if (seg) {
    sub += "  |  method " + std::string(method_name(seg->which)) + ": " +
           std::to_string(seg->boundaries.size()) + " boundaries, " + std::to_string(seg->segments.size()) +
           " segments, beta " + fmt(-1, seg->options.beta_beats) + " beat";
  }
  sub += "  |  symmetric if |L-R| < " + fmt(-1, f.options.symmetry_threshold_deg) + " deg, alpha " +
         fmt(-1, f.options.alpha_s) + " s; landing < " + fmt(-1, f.options.contact.landing_speed_leg_per_s) +
         " leg/s, take-off > " + fmt(-1, f.options.contact.takeoff_accel_leg_per_s2) + " leg/s^2, lift " +
         fmt(-1, f.options.contact.lift_height_leg) + " leg";
  return sub;
}

// Rows of whole phrases when there is a grid, else rows of a fixed duration.
void layout_rows(figure& fig, const count_grid* grid, double end_s, const dance_plot_options& options) {
  const double plot_width = options.width_px - k_figure_margin_left_px - k_figure_margin_right_px;
  if (grid && grid->size() >= 2) {
    const double beat_s = 60.0 / grid->bpm();
    const double phrase_counts = static_cast<double>(grid->phrase_length());
    const auto per_row = static_cast<std::size_t>(std::max(1.0, std::floor(plot_width / (phrase_counts * options.min_count_px))));
    const double row_s = static_cast<double>(per_row) * phrase_counts * beat_s;
    if (row_s < end_s) fig.row_starts_s = phrase_row_starts(*grid, per_row, row_s, end_s);
  } else {
    fig.row_duration_s = options.row_s_without_grid;
  }
}

// A line per count; phrase starts bold with "P.1", other counts numbered when wide enough.
void add_count_lines(figure& fig, const count_grid& grid, double end_s, const dance_plot_options& options) {
  const double plot_width = options.width_px - k_figure_margin_left_px - k_figure_margin_right_px;
  const double row_s = fig.row_starts_s.empty()      ? end_s
                       : fig.row_starts_s.size() > 1 ? fig.row_starts_s[1] - fig.row_starts_s[0]
                                                     : end_s;
  const double count_px = plot_width / std::max(row_s, 1e-9) * (60.0 / grid.bpm());
  const bool label_counts = count_px >= k_count_label_min_px;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    vertical_line v;
    v.time_s = grid.time_s(k);
    if (grid.is_phrase_start(k)) {
      v.stroke = k_phrase_line;
      v.label = grid.label(k);
      v.bold_label = true;
    } else {
      v.stroke = k_count_line;
      if (label_counts) {
        const std::string full = grid.label(k);
        const std::size_t dot = full.rfind('.');
        v.label = dot == std::string::npos ? full : full.substr(dot + 1);
      }
    }
    fig.grid.push_back(v);
  }
}

// An empty panel: its title, y axis label and range (from 0), and height in pixels.
panel make_panel(std::string title, std::string y_label, double height_px, double y_max) {
  panel p;
  p.title = std::move(title);
  p.y_label = std::move(y_label);
  p.height_px = height_px;
  p.y_min = 0.0;
  p.y_max = y_max;
  return p;
}

// Panel 1: the two elbow angles over the symmetric spans.
panel elbow_panel(const feature_set& f, const std::vector<double>& t) {
  panel elbows = make_panel("elbow angles", "angle (deg)", 120.0, 185.0);
  add_state_spans(elbows, f.symmetric, f.first_frame, f.frame_time_s, palette::reddish_purple, 0.16, 0.0,
                  1.0);
  elbows.lines.push_back(series("left", t, f.left_elbow_deg, k_left, 1.4));
  elbows.lines.push_back(series("right", t, f.right_elbow_deg, k_right, 1.4));
  elbows.legend.push_back(entry("symmetric", palette::reddish_purple, legend_entry::kind::patch,
                                marker_shape::circle, 0.35));
  return elbows;
}

// Panels 2 and 3 share a shape: one foot signal per side with its threshold, contacts and landings.
struct foot_signal {
  std::string title, unit;
  const std::vector<double>* left;
  const std::vector<double>* right;
  double threshold;
  std::string threshold_text;
  double top;
};

panel foot_panel(const feature_set& f, const std::vector<double>& t, const foot_signal& s) {
  const double dt = f.frame_time_s;
  const double end_s = t.back();
  panel p = make_panel(s.title, s.unit, 95.0, s.top);
  // Contacts as two bands along the bottom: left below, right above it.
  add_state_spans(p, f.left_foot.contact, f.first_frame, dt, k_left, 0.45, 0.0, 0.07);
  add_state_spans(p, f.right_foot.contact, f.first_frame, dt, k_right, 0.45, 0.08, 0.15);
  p.lines.push_back(level(s.threshold, 0.0, end_s));
  p.lines.push_back(series("left", t, *s.left, k_left, 1.2));
  p.lines.push_back(series("right", t, *s.right, k_right, 1.2));
  add_landing_markers(p, f.left_foot.landings, *s.left, dt, k_left);
  add_landing_markers(p, f.right_foot.landings, *s.right, dt, k_right);
  p.legend.push_back(entry(s.threshold_text, palette::grey, legend_entry::kind::line));
  p.legend.push_back(
      entry("contact (band)", palette::grey, legend_entry::kind::patch, marker_shape::circle, 0.45));
  p.legend.push_back(
      entry("landing", palette::grey, legend_entry::kind::marker, marker_shape::triangle_down));
  return p;
}

void add_foot_panels(figure& fig, const feature_set& f, const std::vector<double>& t) {
  const contact_thresholds& c = f.options.contact;
  const double speed_top = robust_top(f.left_foot.speed_leg_per_s, f.right_foot.speed_leg_per_s, 99.0,
                                      3.0 * c.landing_speed_leg_per_s);
  fig.panels.push_back(foot_panel(
      f, t,
      {"toe speed", "leg lengths/s", &f.left_foot.speed_leg_per_s, &f.right_foot.speed_leg_per_s,
       c.landing_speed_leg_per_s, "landing threshold " + fmt(-1, c.landing_speed_leg_per_s), speed_top}));
  const double height_top =
      robust_top(f.left_foot.height_leg, f.right_foot.height_leg, 99.5, 3.0 * c.lift_height_leg);
  fig.panels.push_back(foot_panel(
      f, t,
      {"toe height above the floor", "leg lengths", &f.left_foot.height_leg, &f.right_foot.height_leg,
       c.lift_height_leg, "lift threshold " + fmt(-1, c.lift_height_leg), height_top}));
}

// Panel 4: the Weight Effort, raw and smoothed, with its minima.
panel effort_panel(const feature_set& f, const std::vector<double>& t) {
  panel p = make_panel("Weight Effort (sum of joint angular speeds)", "rad/s", 95.0,
                       robust_top(f.weight_effort_rad_per_s, f.weight_effort_smooth_rad_per_s, 99.5, 1e-6));
  p.lines.push_back(series("raw", t, f.weight_effort_rad_per_s, color::hex(0xC4C4C4), 1.0));
  p.lines.push_back(series("smoothed", t, f.weight_effort_smooth_rad_per_s, color::hex(0x303030), 1.5));
  for (std::size_t fr : f.effort_minima) {
    if (fr >= t.size() || !std::isfinite(f.weight_effort_smooth_rad_per_s[fr])) continue;
    point_marker m;
    m.time_s = t[fr];
    m.value = f.weight_effort_smooth_rad_per_s[fr];
    m.fill = cue_color(cue_effort);
    m.shape = marker_shape::circle;
    m.size_px = 8.0;
    p.markers.push_back(m);
  }
  p.legend.push_back(entry("minimum", cue_color(cue_effort), legend_entry::kind::marker));
  return p;
}

// Panel 5: each boundary as one coloured band per cue, under its count label, the segments
// shaded alternately; a thin line through every panel marks it too. Returns the cues seen.
std::uint32_t add_boundary_panel(figure& fig, const segmentation& seg, const count_grid* grid) {
  std::uint32_t cues_seen = 0;
  panel p = make_panel("boundaries: " + std::string(method_name(seg.which)), "cues", 90.0, 1.0);
  p.y_ticks = false;
  p.highlights = false;  // the bars are the boundaries here; a line over them would darken their colours
  for (std::size_t s = 1; s < seg.segments.size(); s += 2) {
    shaded_span sp;
    sp.begin_s = seg.segments[s].start_s;
    sp.end_s = seg.segments[s].end_s;
    sp.fill = k_segment_shade;
    sp.opacity = 1.0;
    p.spans.push_back(sp);
  }
  for (const boundary& b : seg.boundaries) {
    cues_seen |= b.cues;
    std::vector<std::uint32_t> present;
    for (std::uint32_t c : k_cues) {
      if (b.cues & c) present.push_back(c);
    }
    if (present.empty()) present.push_back(0);
    // One band per cue, from the bottom; above them the boundary's count label (two lines of
    // labels fit between the bars and the panel title).
    const double usable = k_boundary_bar_top;
    for (std::size_t i = 0; i < present.size(); ++i) {
      vertical_line v;
      v.time_s = b.time_s;
      v.stroke = cue_color(present[i]);
      v.width_px = 5.0;
      v.band_bottom = usable * static_cast<double>(i) / static_cast<double>(present.size());
      v.band_top = usable * static_cast<double>(i + 1) / static_cast<double>(present.size());
      p.vlines.push_back(v);
    }
    text_note note;
    note.time_s = b.time_s;
    note.y_frac = 0.66;
    note.text = grid ? grid->label(b.count) : std::to_string(b.count);
    note.c = color::hex(0x333333);
    note.bold = (b.cues & cue_tempo) != 0;
    p.notes.push_back(std::move(note));
    vertical_line h;
    h.time_s = b.time_s;
    h.stroke = cue_color(main_cue(b.cues));
    h.width_px = 1.0;
    h.opacity = 0.55;
    fig.highlights.push_back(h);
  }
  fig.panels.push_back(std::move(p));
  return cues_seen;
}

void add_figure_legend(figure& fig, bool with_grid, std::uint32_t cues_seen) {
  if (with_grid) {
    fig.legend.push_back(entry("count", color::hex(0xBBBBBB), legend_entry::kind::vline));
    fig.legend.push_back(entry("phrase start (P.1)", k_phrase_line, legend_entry::kind::vline));
  }
  for (std::uint32_t c : k_cues) {
    if (cues_seen & c) fig.legend.push_back(entry(cue_legend_text(c), cue_color(c), legend_entry::kind::vline));
  }
  fig.legend.push_back(entry("left", k_left, legend_entry::kind::line));
  fig.legend.push_back(entry("right", k_right, legend_entry::kind::line));
}

}  // namespace

result<figure> dance_figure(const feature_set& f, const count_grid* grid, const segmentation* seg,
                            const dance_plot_options& options) {
  if (status s = check_plot_inputs(f, grid); !s) return s.error();
  if (grid && grid->empty()) grid = nullptr;
  const std::size_t n = f.num_frames;
  const double end_s = time_at(static_cast<std::int64_t>(n - 1), f.frame_time_s);
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = time_at(static_cast<std::int64_t>(i), f.frame_time_s);

  figure fig;
  fig.width_px = options.width_px;
  fig.time_begin_s = 0.0;
  fig.time_end_s = end_s;
  const std::string name =
      f.source.empty() ? std::string("motion") : std::filesystem::path(f.source).filename().string();
  fig.title = options.title.empty() ? name : options.title;
  fig.subtitle = figure_subtitle(f, grid, seg, end_s);
  layout_rows(fig, grid, end_s, options);
  if (grid) add_count_lines(fig, *grid, end_s, options);
  fig.panels.push_back(elbow_panel(f, t));
  add_foot_panels(fig, f, t);
  fig.panels.push_back(effort_panel(f, t));
  const std::uint32_t cues_seen = seg ? add_boundary_panel(fig, *seg, grid) : 0;
  add_figure_legend(fig, grid != nullptr, cues_seen);
  return fig;
}

}  // namespace dancecut
