// A small figure renderer for time series: stacked panels sharing one time axis, drawn with cairo
// so that PNG, SVG and PDF come from one code path.
//
// A figure is plain data (panels of line series, shaded spans, point markers and vertical lines,
// plus figure-wide vertical lines that cross every panel); `render_figure` lays it out and draws
// it. Long recordings are split into rows: each row shows `row_duration_s` seconds at the same
// scale (pixels per second are the same in every row), so a count or a second has the same width
// everywhere and the figure stays readable at 100 % on a screen instead of growing to a width an
// image viewer would shrink (see docs/plot.md for the choice).
//
// Drawing rules that keep the figure honest and testable:
// - vertical lines are snapped to whole pixels (crisp, and at a column `figure_layout::x_of` tells),
// - the x scale is linear in time, one scale for the whole figure,
// - data outside a panel's y range is clipped to the panel, never drawn over its neighbours.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/core/error.h"

namespace dancecut {

// An sRGB colour, each component in [0, 1].
struct color {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
  // From 0xRRGGBB.
  static constexpr color hex(std::uint32_t rgb) {
    return {static_cast<double>((rgb >> 16) & 0xffu) / 255.0, static_cast<double>((rgb >> 8) & 0xffu) / 255.0,
            static_cast<double>(rgb & 0xffu) / 255.0};
  }
  friend bool operator==(const color&, const color&) = default;
};

// The Okabe-Ito palette (distinguishable with the common colour-vision deficiencies), from
// Okabe & Ito, "Color Universal Design", 2008, https://jfly.uni-koeln.de/color/.
namespace palette {
inline constexpr color black = color::hex(0x000000);
inline constexpr color orange = color::hex(0xE69F00);
inline constexpr color sky_blue = color::hex(0x56B4E9);
inline constexpr color bluish_green = color::hex(0x009E73);
inline constexpr color yellow = color::hex(0xF0E442);
inline constexpr color blue = color::hex(0x0072B2);
inline constexpr color vermillion = color::hex(0xD55E00);
inline constexpr color reddish_purple = color::hex(0xCC79A7);
inline constexpr color grey = color::hex(0x999999);
inline constexpr color light_grey = color::hex(0xDDDDDD);
}  // namespace palette

enum class image_format { png, svg, pdf };

// The format named by a path's extension (.png, .svg, .pdf, any letter case). Fails with
// error_code::usage, naming the extension found and the three accepted, otherwise.
result<image_format> image_format_from_path(const std::filesystem::path& path);

// A polyline through (time_s[i], value[i]). Non-finite values break the line (a gap).
struct line_series {
  std::string label;  // shown in the panel legend when not empty
  std::vector<double> time_s;
  std::vector<double> value;  // same size as time_s
  color stroke = palette::blue;
  double width_px = 1.5;
  bool dashed = false;
};

// A shaded time interval [begin_s, end_s] over the panel's full height (or a band of it).
struct shaded_span {
  double begin_s = 0.0;
  double end_s = 0.0;
  color fill = palette::grey;
  double opacity = 0.25;      // 0..1
  double band_bottom = 0.0;   // fraction of the panel height where the band starts (0 = bottom)
  double band_top = 1.0;      // fraction where it ends (1 = top)
};

enum class marker_shape { circle, triangle_down, triangle_up, square, diamond };

// A point marker at (time_s, value) in the panel's data coordinates.
struct point_marker {
  double time_s = 0.0;
  double value = 0.0;
  color fill = palette::vermillion;
  marker_shape shape = marker_shape::circle;
  double size_px = 7.0;  // width of the marker
};

// A vertical line at time_s. In a panel it spans the panel (or the band [band_bottom, band_top]
// of its height); at figure level it crosses every panel of its row. The label of a figure-level
// line is written above the row's first panel.
struct vertical_line {
  double time_s = 0.0;
  color stroke = palette::grey;
  double width_px = 1.0;  // rounded to whole pixels (at least 1), centred on the time's column
  bool dashed = false;
  double opacity = 1.0;
  std::string label;
  bool bold_label = false;
  double band_bottom = 0.0;  // panel lines only: fraction of the panel height (0 = bottom)
  double band_top = 1.0;
};

// A short text at a time in a panel (a boundary's count label, say), centred on the time's column.
struct text_note {
  double time_s = 0.0;
  double y_frac = 0.5;  // the text's baseline, as a fraction of the panel height from the bottom
  std::string text;
  color c = palette::black;
  bool bold = false;
};

// One entry of a legend: a short line, a filled patch or a marker, and its text.
struct legend_entry {
  enum class kind { line, patch, marker, vline };
  std::string label;
  color c = palette::black;
  kind k = kind::line;
  marker_shape shape = marker_shape::circle;  // for kind::marker
  double opacity = 1.0;                       // for kind::patch
};

// One panel: a y axis and what is drawn against it.
struct panel {
  std::string title;    // written inside, top-left
  std::string y_label;  // the unit or quantity, written rotated left of the y axis
  double height_px = 110.0;
  std::optional<double> y_min;  // the y range; from the data (with 5 % headroom) when absent
  std::optional<double> y_max;
  bool y_ticks = true;  // numbered y ticks; off for a panel that is only markers or lines
  bool highlights = true;  // draw the figure-level highlights over this panel (off where they would hide its own lines)
  std::vector<shaded_span> spans;         // drawn first
  std::vector<vertical_line> vlines;      // then these
  std::vector<line_series> lines;         // then the series
  std::vector<point_marker> markers;      // then markers, on top
  // Then these notes (in time order); a note that would overlap the one before it in the row is
  // moved one text line down, so close labels stay readable.
  std::vector<text_note> notes;
  std::vector<legend_entry> legend;       // written top-right; entries for labelled lines are added
};

// A whole figure.
struct figure {
  std::string title;
  std::string subtitle;  // smaller lines (parameters, source), wrapped at "  |  " to fit the width
  double time_begin_s = 0.0;
  double time_end_s = 0.0;  // > time_begin_s
  std::vector<panel> panels;
  std::vector<vertical_line> grid;        // figure-level lines drawn behind every panel's data
  std::vector<vertical_line> highlights;  // figure-level lines drawn over every panel's data
  std::vector<legend_entry> legend;       // written under the title
  double width_px = 1600.0;               // total width of the image (pixels for PNG, points for SVG/PDF)
  double row_duration_s = 0.0;            // seconds per row; <= 0: one row for the whole time range
  // Explicit row starts (seconds, increasing, inside the time range; the first row always starts
  // at time_begin_s). When given they replace row_duration_s, so rows can start on musical
  // phrases; the scale then fits the longest row into the width.
  std::vector<double> row_starts_s;
  double font_px = 13.0;                  // base text size
  std::string time_label = "time (s)";
};

// Fixed margins left and right of the plotting area (y numbers and label; breathing room).
inline constexpr double k_figure_margin_left_px = 86.0;
inline constexpr double k_figure_margin_right_px = 24.0;

// Where things go: computed from a figure alone, so tests can find the pixel of a time.
struct figure_layout {
  struct rect {
    double x = 0.0, y = 0.0, width = 0.0, height = 0.0;
  };
  struct row {
    double begin_s = 0.0;
    double end_s = 0.0;
    std::vector<rect> panels;  // one per figure panel, top to bottom
  };
  double width_px = 0.0;
  double height_px = 0.0;
  double plot_left_px = 0.0;   // x of time row.begin_s in every row
  double px_per_s = 0.0;       // one scale for the whole figure
  std::vector<row> rows;

  // The row that shows time t (the last row whose begin is <= t; clamped to the first/last row).
  std::size_t row_of(double time_s) const;
  // x of time t inside its row (unsnapped).
  double x_of(double time_s) const;
  // The pixel column a 1-pixel vertical line at time t is drawn in (the snapping rule).
  int column_of(double time_s) const;
};

// Lays out a figure. Fails (error_code::usage) when the time range is empty or not finite, the
// width is too small to hold the margins (< 200 px), there are no panels, a series has time_s and
// value of different sizes (which panel, which series, both sizes), or row_starts_s is not
// increasing.
result<figure_layout> layout_figure(const figure& fig);

// Draws a figure and returns the bytes of the file (PNG, SVG or PDF). Fails as layout_figure does,
// or with error_code::internal if cairo reports an error (its message is included).
result<std::string> render_figure(const figure& fig, image_format format);

// Draws a figure into `path` in the format its extension names, written atomically (a temporary
// file renamed into place): on any failure no file is left half-written.
status write_figure(const std::filesystem::path& path, const figure& fig);

}  // namespace dancecut
