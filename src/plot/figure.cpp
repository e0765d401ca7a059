#include "dancecut/plot/figure.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/core/atomic_file.h"
#include "dancecut/core/format.h"
#include "dancecut/core/text.h"

namespace dancecut {

namespace {

// ---- fixed layout measures (pixels; see docs/plot.md) ----------------------------------------
constexpr double k_margin_left_px = k_figure_margin_left_px;
constexpr double k_margin_right_px = k_figure_margin_right_px;
constexpr double k_margin_top_px = 12.0;
constexpr double k_margin_bottom_px = 12.0;
constexpr double k_panel_gap_px = 6.0;      // between panels of a row
constexpr double k_row_gap_px = 22.0;       // between rows
constexpr double k_min_width_px = 200.0;
// cairo's image surfaces are at most 32767 pixels a side (MAX_IMAGE_SIZE in cairo-image-surface.c).
constexpr double k_max_png_side_px = 32767.0;
// PDF readers limit a page to 14400 units a side (200 inches; PDF 1.7, ISO 32000-1, annex C.2).
constexpr double k_max_pdf_page_pt = 14400.0;
constexpr const char* k_font = "DejaVu Sans";

double row_label_height(const figure& fig) { return fig.font_px * 1.5; }
double time_axis_height(const figure& fig) { return fig.font_px * 2.6; }

// A "nice" step (1, 2 or 5 times a power of ten) close to `raw`.
double nice_step(double raw) {
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / p;
  const double n = f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0;
  return n * p;
}

// Shortest decimal text of v rounded to the precision of `step`.
std::string tick_text(double v, double step) {
  int decimals = 0;
  while (decimals < 6 && std::fabs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) > 1e-6) {
    ++decimals;
  }
  if (std::fabs(v) < step * 1e-6) v = 0.0;
  return format_fixed(v, decimals);
}

struct y_range {
  double lo = 0.0;
  double hi = 1.0;
};

y_range panel_range(const panel& p) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& s : p.lines) {
    for (double v : s.value) {
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  for (const auto& m : p.markers) {
    if (std::isfinite(m.value)) {
      lo = std::min(lo, m.value);
      hi = std::max(hi, m.value);
    }
  }
  if (!std::isfinite(lo)) {
    lo = 0.0;
    hi = 1.0;
  }
  if (hi - lo <= 1e-12) {
    lo -= 1.0;
    hi += 1.0;
  }
  const double pad = 0.05 * (hi - lo);
  y_range r{lo - pad, hi + pad};
  if (p.y_min) r.lo = *p.y_min;
  if (p.y_max) r.hi = *p.y_max;
  if (r.hi <= r.lo) r.hi = r.lo + 1.0;
  return r;
}

// ---- cairo helpers --------------------------------------------------------------------------
struct cairo_deleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using cairo_ptr = std::unique_ptr<cairo_t, cairo_deleter>;
using surface_ptr = std::unique_ptr<cairo_surface_t, cairo_deleter>;

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::string*>(closure);
  out->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void set_color(cairo_t* cr, color c, double alpha = 1.0) {
  if (alpha >= 1.0) {
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
  } else {
    cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
  }
}

void set_font(cairo_t* cr, double size_px, bool bold = false) {
  cairo_select_font_face(cr, k_font, CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
}

double text_width(cairo_t* cr, const std::string& text) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  return e.x_advance;
}

enum class h_align { left, center, right };

// Writes text with its baseline at y.
void draw_text(cairo_t* cr, const std::string& text, double x, double y, h_align align = h_align::left) {
  const double w = text_width(cr, text);
  const double x0 = align == h_align::left ? x : align == h_align::center ? x - w / 2.0 : x - w;
  cairo_move_to(cr, x0, y);
  cairo_show_text(cr, text.c_str());
}

// Text on a translucent white box so it stays readable over data.
void draw_boxed_text(cairo_t* cr, const std::string& text, double x, double y, double font_px) {
  const double w = text_width(cr, text);
  cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, 0.85);
  cairo_rectangle(cr, x - 3.0, y - font_px * 0.95, w + 6.0, font_px * 1.25);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  draw_text(cr, text, x, y);
}

void marker_path(cairo_t* cr, marker_shape shape, double x, double y, double size) {
  const double h = size / 2.0;
  switch (shape) {
    case marker_shape::circle:
      cairo_new_sub_path(cr);
      cairo_arc(cr, x, y, h, 0.0, 2.0 * M_PI);
      break;
    case marker_shape::square:
      cairo_rectangle(cr, x - h, y - h, size, size);
      break;
    case marker_shape::triangle_down:
      cairo_move_to(cr, x - h, y - h);
      cairo_line_to(cr, x + h, y - h);
      cairo_line_to(cr, x, y + h);
      cairo_close_path(cr);
      break;
    case marker_shape::triangle_up:
      cairo_move_to(cr, x - h, y + h);
      cairo_line_to(cr, x + h, y + h);
      cairo_line_to(cr, x, y - h);
      cairo_close_path(cr);
      break;
    case marker_shape::diamond:
      cairo_move_to(cr, x, y - h);
      cairo_line_to(cr, x + h, y);
      cairo_line_to(cr, x, y + h);
      cairo_line_to(cr, x - h, y);
      cairo_close_path(cr);
      break;
  }
}

// Width of one legend entry (swatch + gap + text + spacing).
double legend_entry_width(cairo_t* cr, const legend_entry& e) { return 22.0 + text_width(cr, e.label) + 16.0; }

void draw_legend_swatch(cairo_t* cr, const legend_entry& e, double x, double y_mid) {
  switch (e.k) {
    case legend_entry::kind::line:
      set_color(cr, e.c);
      cairo_set_line_width(cr, 2.0);
      cairo_move_to(cr, x, y_mid);
      cairo_line_to(cr, x + 16.0, y_mid);
      cairo_stroke(cr);
      break;
    case legend_entry::kind::patch:
      set_color(cr, e.c, e.opacity);
      cairo_rectangle(cr, x, y_mid - 5.0, 16.0, 10.0);
      cairo_fill(cr);
      break;
    case legend_entry::kind::marker:
      set_color(cr, e.c);
      marker_path(cr, e.shape, x + 8.0, y_mid, 8.0);
      cairo_fill(cr);
      break;
    case legend_entry::kind::vline:
      set_color(cr, e.c);
      cairo_rectangle(cr, x + 6.0, y_mid - 7.0, 3.0, 14.0);
      cairo_fill(cr);
      break;
  }
}

// Lines of legend entries wrapped to `max_width`.
std::vector<std::vector<const legend_entry*>> wrap_legend(cairo_t* cr, const std::vector<legend_entry>& entries,
                                                          double max_width) {
  std::vector<std::vector<const legend_entry*>> lines;
  double w = 0.0;
  for (const auto& e : entries) {
    const double ew = legend_entry_width(cr, e);
    if (lines.empty() || (w + ew > max_width && !lines.back().empty())) {
      lines.emplace_back();
      w = 0.0;
    }
    lines.back().push_back(&e);
    w += ew;
  }
  return lines;
}

// A measuring context (text extents) independent of the output surface.
struct measurer {
  surface_ptr surface{cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1)};
  cairo_ptr cr{cairo_create(surface.get())};
};

// The subtitle as lines no wider than `width`: its "  |  "-separated parts packed greedily (a
// part wider than the line gets a line of its own).
std::vector<std::string> wrap_subtitle(cairo_t* cr, const std::string& text, double width) {
  static constexpr std::string_view k_sep = "  |  ";
  std::vector<std::string> parts;
  for (std::size_t at = 0;;) {
    const std::size_t next = text.find(k_sep, at);
    parts.push_back(text.substr(at, next == std::string::npos ? std::string::npos : next - at));
    if (next == std::string::npos) break;
    at = next + k_sep.size();
  }
  std::vector<std::string> lines;
  for (const std::string& part : parts) {
    if (!lines.empty() && text_width(cr, lines.back() + std::string(k_sep) + part) <= width) {
      lines.back() += std::string(k_sep) + part;
    } else {
      lines.push_back(part);
    }
  }
  return lines;
}

double header_height(cairo_t* cr, const figure& fig, double plot_width) {
  double h = k_margin_top_px;
  if (!fig.title.empty()) h += fig.font_px * 1.6;
  if (!fig.subtitle.empty()) {
    set_font(cr, fig.font_px * 0.9);
    h += static_cast<double>(wrap_subtitle(cr, fig.subtitle, plot_width).size()) * fig.font_px * 1.3;
  }
  if (!fig.legend.empty()) {
    set_font(cr, fig.font_px);
    h += static_cast<double>(wrap_legend(cr, fig.legend, plot_width).size()) * fig.font_px * 1.5;
  }
  return h + 4.0;
}

// Draws a vertical line as filled pixel columns (crisp, exactly at column_of).
void draw_vline(cairo_t* cr, const figure_layout& lay, const vertical_line& v, double top, double bottom) {
  const int col = lay.column_of(v.time_s);
  const int w = std::max(1, static_cast<int>(std::lround(v.width_px)));
  const double x0 = static_cast<double>(col - (w - 1) / 2);
  set_color(cr, v.stroke, v.opacity);
  if (!v.dashed) {
    cairo_rectangle(cr, x0, top, w, bottom - top);
  } else {
    for (double y = top; y < bottom; y += 7.0) cairo_rectangle(cr, x0, y, w, std::min(4.0, bottom - y));
  }
  cairo_fill(cr);
}

bool in_row(const figure_layout::row& r, double t, bool last_row) {
  return t >= r.begin_s && (t < r.end_s || (last_row && t <= r.end_s));
}

// One panel in one row: the context every drawing step of draw_panel reads.
struct panel_canvas {
  cairo_t* cr;
  const figure& fig;
  const figure_layout& lay;
  const figure_layout::row& row;
  bool last_row;
  const panel& p;
  const figure_layout::rect& rc;
  y_range yr;
  double tick_step;
  std::vector<double> ticks;

  double y_of(double v) const { return rc.y + rc.height - (v - yr.lo) / (yr.hi - yr.lo) * rc.height; }
  double x_of(double t) const { return lay.plot_left_px + (t - row.begin_s) * lay.px_per_s; }
  bool shows(double t) const { return in_row(row, t, last_row); }
};

panel_canvas make_canvas(cairo_t* cr, const figure& fig, const figure_layout& lay, std::size_t row_index,
                         std::size_t panel_index) {
  const auto& row = lay.rows[row_index];
  const auto& p = fig.panels[panel_index];
  const auto& rc = row.panels[panel_index];
  const y_range yr = panel_range(p);
  // y ticks: about one per 35 px of height.
  const double step = nice_step((yr.hi - yr.lo) / std::max(2.0, std::floor(rc.height / 35.0)));
  std::vector<double> ticks;
  for (double v = std::ceil(yr.lo / step - 1e-9) * step; v <= yr.hi + step * 1e-9; v += step) ticks.push_back(v);
  return {cr, fig, lay, row, row_index + 1 == lay.rows.size(), p, rc, yr, step, std::move(ticks)};
}

// Horizontal guide lines at the y ticks.
void draw_guides(const panel_canvas& c) {
  if (!c.p.y_ticks) return;
  cairo_set_source_rgb(c.cr, 0.93, 0.93, 0.93);
  for (double v : c.ticks) cairo_rectangle(c.cr, c.rc.x, std::floor(c.y_of(v)), c.rc.width, 1.0);
  cairo_fill(c.cr);
}

void draw_spans(const panel_canvas& c) {
  for (const auto& s : c.p.spans) {
    const double b = std::max(s.begin_s, c.row.begin_s), e = std::min(s.end_s, c.row.end_s);
    if (e <= b && !(s.begin_s == s.end_s && c.shows(s.begin_s))) continue;
    const double x0 = c.x_of(b);
    const double x1 = std::max(x0 + 1.0, c.x_of(e));
    const double y0 = c.rc.y + c.rc.height * (1.0 - s.band_top),
                 y1 = c.rc.y + c.rc.height * (1.0 - s.band_bottom);
    set_color(c.cr, s.fill, s.opacity);
    cairo_rectangle(c.cr, x0, y0, x1 - x0, y1 - y0);
    cairo_fill(c.cr);
  }
}

// The figure-level grid, then the panel's own vertical lines (each over its band).
void draw_vlines(const panel_canvas& c) {
  for (const auto& v : c.fig.grid) {
    if (c.shows(v.time_s)) draw_vline(c.cr, c.lay, v, c.rc.y, c.rc.y + c.rc.height);
  }
  for (const auto& v : c.p.vlines) {
    if (c.shows(v.time_s)) {
      draw_vline(c.cr, c.lay, v, c.rc.y + c.rc.height * (1.0 - v.band_top),
                 c.rc.y + c.rc.height * (1.0 - v.band_bottom));
    }
  }
}

// A point is drawn when it or a neighbour lies in the row (so the segments that cross the row's
// ends are drawn, then clipped); a non-finite value breaks the line.
void draw_one_series(const panel_canvas& c, const line_series& s) {
  cairo_t* cr = c.cr;
  set_color(cr, s.stroke);
  cairo_set_line_width(cr, s.width_px);
  if (s.dashed) {
    const std::array<double, 2> dash{5.0, 3.0};
    cairo_set_dash(cr, dash.data(), 2, 0.0);
  } else {
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  const double t_pad = 2.0 / c.lay.px_per_s;  // draw slightly past the row's ends (then clip)
  const auto inside = [&](std::size_t i) {
    return s.time_s[i] >= c.row.begin_s - t_pad && s.time_s[i] <= c.row.end_s + t_pad;
  };
  bool pen_down = false;
  for (std::size_t i = 0; i < s.time_s.size(); ++i) {
    const double t = s.time_s[i], v = s.value[i];
    const bool wanted = inside(i) || (i > 0 && inside(i - 1)) || (i + 1 < s.time_s.size() && inside(i + 1));
    if (!wanted || !std::isfinite(v) || !std::isfinite(t)) {
      if (pen_down) cairo_stroke(cr);
      pen_down = false;
      continue;
    }
    if (pen_down) {
      cairo_line_to(cr, c.x_of(t), c.y_of(v));
    } else {
      cairo_move_to(cr, c.x_of(t), c.y_of(v));
      pen_down = true;
    }
  }
  if (pen_down) cairo_stroke(cr);
  cairo_new_path(cr);
}

void draw_series(const panel_canvas& c) {
  cairo_set_line_join(c.cr, CAIRO_LINE_JOIN_ROUND);
  for (const auto& s : c.p.lines) draw_one_series(c, s);
  cairo_set_dash(c.cr, nullptr, 0, 0.0);
}

void draw_markers(const panel_canvas& c) {
  for (const auto& m : c.p.markers) {
    if (!c.shows(m.time_s) || !std::isfinite(m.value)) continue;
    marker_path(c.cr, m.shape, c.x_of(m.time_s), c.y_of(m.value), m.size_px);
    set_color(c.cr, m.fill);
    cairo_fill_preserve(c.cr);
    cairo_set_source_rgb(c.cr, 1.0, 1.0, 1.0);
    cairo_set_line_width(c.cr, 0.8);
    cairo_stroke(c.cr);
  }
}

// The figure-level highlights, on top of the panel's own drawing.
void draw_highlights(const panel_canvas& c) {
  if (!c.p.highlights) return;
  for (const auto& v : c.fig.highlights) {
    if (c.shows(v.time_s)) draw_vline(c.cr, c.lay, v, c.rc.y, c.rc.y + c.rc.height);
  }
}

// Notes: centred on their column; one that would touch the previous note's text (on its line)
// goes one line down.
void draw_notes(const panel_canvas& c) {
  const double note_px = c.fig.font_px * 0.8;
  const double line_px = note_px * 1.15;
  std::vector<double> right_edge;  // per line: where the last note on it ends
  for (const auto& n : c.p.notes) {
    if (!c.shows(n.time_s) || n.text.empty()) continue;
    set_font(c.cr, note_px, n.bold);
    const double w = text_width(c.cr, n.text);
    // Kept inside the panel (a label at a row's first or last column is not cut in half).
    const double x = std::clamp(static_cast<double>(c.lay.column_of(n.time_s)) + 0.5, c.rc.x + w / 2.0 + 2.0,
                                std::max(c.rc.x + w / 2.0 + 2.0, c.rc.x + c.rc.width - w / 2.0 - 2.0));
    std::size_t line = 0;
    while (line < right_edge.size() && x - w / 2.0 < right_edge[line] + 3.0) ++line;
    if (line == right_edge.size()) right_edge.push_back(0.0);
    right_edge[line] = x + w / 2.0;
    set_color(c.cr, n.c);
    draw_text(c.cr, n.text, x, c.rc.y + c.rc.height * (1.0 - n.y_frac) + static_cast<double>(line) * line_px,
              h_align::center);
  }
}

// The frame, the y ticks with their numbers and the rotated y label, outside the clip.
void draw_axes(const panel_canvas& c) {
  cairo_t* cr = c.cr;
  const figure& fig = c.fig;
  cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, std::floor(c.rc.x) - 0.5, std::floor(c.rc.y) - 0.5, std::ceil(c.rc.width) + 1.0,
                  std::ceil(c.rc.height) + 1.0);
  cairo_stroke(cr);
  set_font(cr, fig.font_px * 0.85);
  if (c.p.y_ticks) {
    for (double v : c.ticks) {
      const double y = std::floor(c.y_of(v)) + 0.5;
      cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
      cairo_move_to(cr, c.rc.x - 5.0, y);
      cairo_line_to(cr, c.rc.x, y);
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
      draw_text(cr, tick_text(v, c.tick_step), c.rc.x - 7.0, y + fig.font_px * 0.3, h_align::right);
    }
  }
  if (!c.p.y_label.empty()) {
    cairo_save(cr);
    set_font(cr, fig.font_px * 0.85);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cairo_translate(cr, c.rc.x - k_margin_left_px + fig.font_px * 1.1, c.rc.y + c.rc.height / 2.0);
    cairo_rotate(cr, -M_PI / 2.0);
    draw_text(cr, c.p.y_label, 0.0, 0.0, h_align::center);
    cairo_restore(cr);
  }
}

// The title top-left inside; the legend (its entries, then one per labelled series) top-right.
void draw_title_and_legend(const panel_canvas& c) {
  cairo_t* cr = c.cr;
  const figure& fig = c.fig;
  if (!c.p.title.empty()) {
    set_font(cr, fig.font_px, true);
    draw_boxed_text(cr, c.p.title, c.rc.x + 6.0, c.rc.y + fig.font_px * 1.15, fig.font_px);
  }
  std::vector<legend_entry> entries = c.p.legend;
  for (const auto& s : c.p.lines) {
    if (s.label.empty()) continue;
    legend_entry e;
    e.label = s.label;
    e.c = s.stroke;
    e.k = legend_entry::kind::line;
    entries.push_back(e);
  }
  if (entries.empty()) return;
  set_font(cr, fig.font_px * 0.9);
  double w = 0.0;
  for (const auto& e : entries) w += legend_entry_width(cr, e);
  // On a short last row the legend may not fit: keep it inside the figure, at the row's right.
  double x = std::max(c.rc.x + c.rc.width - w - 2.0, c.rc.x + 6.0);
  const double y_mid = c.rc.y + fig.font_px * 0.85;
  cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, 0.85);
  cairo_rectangle(cr, x - 4.0, c.rc.y + 2.0, w, fig.font_px * 1.4);
  cairo_fill(cr);
  for (const auto& e : entries) {
    draw_legend_swatch(cr, e, x, y_mid);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    draw_text(cr, e.label, x + 22.0, y_mid + fig.font_px * 0.32);
    x += legend_entry_width(cr, e);
  }
}

void draw_panel(cairo_t* cr, const figure& fig, const figure_layout& lay, std::size_t row_index,
                std::size_t panel_index) {
  const panel_canvas c = make_canvas(cr, fig, lay, row_index, panel_index);
  cairo_save(cr);
  cairo_rectangle(cr, c.rc.x, c.rc.y, c.rc.width, c.rc.height);
  cairo_clip(cr);
  draw_guides(c);
  draw_spans(c);
  draw_vlines(c);
  draw_series(c);
  draw_markers(c);
  draw_highlights(c);
  draw_notes(c);
  cairo_restore(cr);
  draw_axes(c);
  draw_title_and_legend(c);
}

void draw_row(cairo_t* cr, const figure& fig, const figure_layout& lay, std::size_t row_index) {
  const auto& row = lay.rows[row_index];
  const bool last_row = row_index + 1 == lay.rows.size();
  for (std::size_t p = 0; p < fig.panels.size(); ++p) draw_panel(cr, fig, lay, row_index, p);

  // Labels of figure-level lines above the row's first panel.
  const auto& first = row.panels.front();
  for (const auto* lines : {&fig.grid, &fig.highlights}) {
    for (const auto& v : *lines) {
      if (v.label.empty() || !in_row(row, v.time_s, last_row)) continue;
      set_font(cr, fig.font_px * 0.85, v.bold_label);
      // A line too light for its label to read on white labels it in mid grey.
      const double luminance = 0.30 * v.stroke.r + 0.59 * v.stroke.g + 0.11 * v.stroke.b;
      set_color(cr, luminance > 0.7 ? color::hex(0x6E6E6E) : v.stroke);
      if (v.bold_label) cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
      draw_text(cr, v.label, static_cast<double>(lay.column_of(v.time_s)) + 0.5, first.y - 4.0, h_align::center);
    }
  }

  // Time axis under the last panel.
  const auto& last = row.panels.back();
  const double base = last.y + last.height;
  const double step = nice_step(90.0 / lay.px_per_s);
  set_font(cr, fig.font_px * 0.85);
  for (double t = std::ceil(row.begin_s / step - 1e-9) * step; t <= row.end_s + step * 1e-9; t += step) {
    // The end of a row that is not the last is the next row's start: its tick belongs there.
    if (!last_row && t > row.end_s - step * 1e-9) break;
    const double x = std::floor(lay.plot_left_px + (t - row.begin_s) * lay.px_per_s) + 0.5;
    cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
    cairo_set_line_width(cr, 1.0);
    cairo_move_to(cr, x, base + 1.0);
    cairo_line_to(cr, x, base + 6.0);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    draw_text(cr, tick_text(t, step), x, base + 6.0 + fig.font_px, h_align::center);
  }
  if (row_index + 1 == lay.rows.size() || lay.rows.size() == 1) {
    set_font(cr, fig.font_px * 0.85);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    draw_text(cr, fig.time_label, last.x + last.width, base + 6.0 + fig.font_px * 2.1, h_align::right);
  }
}

void draw_header(cairo_t* cr, const figure& fig, const figure_layout& lay);

// Draws the header (title, legend) when `header`, and rows [row_begin, row_end).
void draw_figure(cairo_t* cr, const figure& fig, const figure_layout& lay, bool header, std::size_t row_begin,
                 std::size_t row_end) {
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_paint(cr);
  if (header) draw_header(cr, fig, lay);
  cairo_set_line_width(cr, 1.0);
  for (std::size_t r = row_begin; r < row_end; ++r) draw_row(cr, fig, lay, r);
}

void draw_header(cairo_t* cr, const figure& fig, const figure_layout& lay) {
  const double plot_width = lay.width_px - k_margin_left_px - k_margin_right_px;
  double y = k_margin_top_px;
  if (!fig.title.empty()) {
    set_font(cr, fig.font_px * 1.35, true);
    cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
    y += fig.font_px * 1.35;
    draw_text(cr, fig.title, lay.plot_left_px, y);
    y += fig.font_px * 0.25;
  }
  if (!fig.subtitle.empty()) {
    set_font(cr, fig.font_px * 0.9);
    cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
    for (const std::string& line : wrap_subtitle(cr, fig.subtitle, plot_width)) {
      y += fig.font_px * 1.3;
      draw_text(cr, line, lay.plot_left_px, y);
    }
  }
  if (!fig.legend.empty()) {
    set_font(cr, fig.font_px);
    y += fig.font_px * 0.5;
    for (const auto& line : wrap_legend(cr, fig.legend, plot_width)) {
      double x = lay.plot_left_px;
      const double y_mid = y + fig.font_px * 0.6;
      for (const auto* e : line) {
        draw_legend_swatch(cr, *e, x, y_mid);
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
        draw_text(cr, e->label, x + 22.0, y_mid + fig.font_px * 0.35);
        x += legend_entry_width(cr, *e);
      }
      y += fig.font_px * 1.5;
    }
  }
}

// A page of a PDF: rows [row_begin, row_end) from y = top to y = top + height.
struct pdf_page {
  std::size_t row_begin = 0, row_end = 0;
  double top = 0.0, height = 0.0;
};

// The figure cut into pages no higher than k_max_pdf_page_pt, at row boundaries (the header goes
// on the first page). One page when it fits; a row higher than a page gets a page of its own.
std::vector<pdf_page> pdf_pages(const figure& fig, const figure_layout& lay) {
  const auto row_top = [&](std::size_t r) { return lay.rows[r].panels.front().y - row_label_height(fig); };
  const auto row_bottom = [&](std::size_t r) {
    const auto& last = lay.rows[r].panels.back();
    return last.y + last.height + time_axis_height(fig);
  };
  if (lay.height_px <= k_max_pdf_page_pt || lay.rows.empty())
    return {{0, lay.rows.size(), 0.0, lay.height_px}};
  std::vector<pdf_page> pages;
  pdf_page page;
  for (std::size_t r = 0; r < lay.rows.size(); ++r) {
    const double bottom = row_bottom(r) + k_margin_bottom_px;
    if (r > page.row_begin && bottom - page.top > k_max_pdf_page_pt) {
      pages.push_back(page);
      page = pdf_page{r, r, row_top(r) - k_margin_top_px, 0.0};
    }
    page.row_end = r + 1;
    page.height = std::ceil(bottom - page.top);
  }
  pages.push_back(page);
  return pages;
}

error cairo_failure(cairo_status_t s, const char* what) {
  return make_error(error_code::internal, std::string("cairo failed while ") + what + ": " +
                                              cairo_status_to_string(s));
}

}  // namespace

result<image_format> image_format_from_path(const std::filesystem::path& path) {
  const std::string ext = ascii_lower(path.extension().string());
  if (ext == ".png") return image_format::png;
  if (ext == ".svg") return image_format::svg;
  if (ext == ".pdf") return image_format::pdf;
  return with_file(make_error(error_code::usage,
                              "the output name ends in '" + path.extension().string() +
                                  "'; expected .png, .svg or .pdf (the format is chosen by the extension)"),
                   path.string());
}

std::size_t figure_layout::row_of(double time_s) const {
  if (rows.empty()) return 0;
  std::size_t r = 0;
  while (r + 1 < rows.size() && time_s >= rows[r + 1].begin_s) ++r;
  return r;
}

double figure_layout::x_of(double time_s) const {
  if (rows.empty()) return plot_left_px;
  return plot_left_px + (time_s - rows[row_of(time_s)].begin_s) * px_per_s;
}

int figure_layout::column_of(double time_s) const { return static_cast<int>(std::floor(x_of(time_s))); }

result<figure_layout> layout_figure(const figure& fig) {
  if (!std::isfinite(fig.time_begin_s) || !std::isfinite(fig.time_end_s) || !(fig.time_end_s > fig.time_begin_s)) {
    return make_error(error_code::usage, "the figure's time range is [" + std::to_string(fig.time_begin_s) + ", " +
                                             std::to_string(fig.time_end_s) + "] s; expected a finite range with end > begin");
  }
  if (!(fig.width_px >= k_min_width_px) || !std::isfinite(fig.width_px)) {
    return make_error(error_code::usage, "the figure width is " + std::to_string(fig.width_px) +
                                             " px; expected at least " + std::to_string(static_cast<int>(k_min_width_px)));
  }
  if (fig.panels.empty()) return make_error(error_code::usage, "the figure has no panels; expected at least one");
  for (std::size_t p = 0; p < fig.panels.size(); ++p) {
    for (std::size_t s = 0; s < fig.panels[p].lines.size(); ++s) {
      const auto& l = fig.panels[p].lines[s];
      if (l.time_s.size() != l.value.size()) {
        return make_error(error_code::usage, "panel " + std::to_string(p) + " ('" + fig.panels[p].title + "') series " +
                                                 std::to_string(s) + " has " + std::to_string(l.time_s.size()) +
                                                 " times and " + std::to_string(l.value.size()) +
                                                 " values; expected the same number");
      }
    }
    if (!(fig.panels[p].height_px > 0.0)) {
      return make_error(error_code::usage, "panel " + std::to_string(p) + " has height " +
                                               std::to_string(fig.panels[p].height_px) + " px; expected > 0");
    }
  }
  figure_layout lay;
  lay.width_px = std::ceil(fig.width_px);
  lay.plot_left_px = k_margin_left_px;
  const double plot_width = lay.width_px - k_margin_left_px - k_margin_right_px;
  const double total_s = fig.time_end_s - fig.time_begin_s;
  // Row starts: explicit, or every row_duration_s.
  std::vector<double> starts{fig.time_begin_s};
  if (!fig.row_starts_s.empty()) {
    for (std::size_t i = 0; i < fig.row_starts_s.size(); ++i) {
      const double t = fig.row_starts_s[i];
      if (!std::isfinite(t) || (i > 0 && t <= fig.row_starts_s[i - 1])) {
        return make_error(error_code::usage, "row start " + std::to_string(i) + " is " + std::to_string(t) +
                                                 " s; expected finite, increasing row starts");
      }
      if (t > starts.back() + 1e-9 && t < fig.time_end_s - 1e-9) starts.push_back(t);
    }
  } else if (fig.row_duration_s > 0.0 && fig.row_duration_s < total_s) {
    const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(total_s / fig.row_duration_s - 1e-9)));
    for (std::size_t r = 1; r < n; ++r) starts.push_back(fig.time_begin_s + static_cast<double>(r) * fig.row_duration_s);
  }
  double longest_s = 0.0;
  for (std::size_t r = 0; r < starts.size(); ++r) {
    const double end = r + 1 < starts.size() ? starts[r + 1] : fig.time_end_s;
    longest_s = std::max(longest_s, end - starts[r]);
  }
  if (fig.row_starts_s.empty() && fig.row_duration_s > 0.0 && fig.row_duration_s < total_s) {
    longest_s = fig.row_duration_s;
  }
  lay.px_per_s = plot_width / longest_s;
  const std::size_t num_rows = starts.size();

  measurer m;
  double y = header_height(m.cr.get(), fig, plot_width);
  for (std::size_t r = 0; r < num_rows; ++r) {
    figure_layout::row row;
    row.begin_s = starts[r];
    row.end_s = r + 1 == num_rows ? fig.time_end_s : starts[r + 1];
    y += row_label_height(fig);
    const double w = (row.end_s - row.begin_s) * lay.px_per_s;
    for (std::size_t p = 0; p < fig.panels.size(); ++p) {
      if (p > 0) y += k_panel_gap_px;
      row.panels.push_back({lay.plot_left_px, std::round(y), w, std::round(fig.panels[p].height_px)});
      y = std::round(y) + std::round(fig.panels[p].height_px);
    }
    y += time_axis_height(fig);
    if (r + 1 < num_rows) y += k_row_gap_px;
    lay.rows.push_back(std::move(row));
  }
  lay.height_px = std::ceil(y + fig.font_px * 0.8 + k_margin_bottom_px);
  return lay;
}

result<std::string> render_figure(const figure& fig, image_format format) {
  auto lay = layout_figure(fig);
  if (!lay) return std::move(lay).take_error();
  std::string bytes;
  const double w = lay->width_px, h = lay->height_px;
  if (format == image_format::png && (w > k_max_png_side_px || h > k_max_png_side_px)) {
    const double minutes = (fig.time_end_s - fig.time_begin_s) / 60.0;
    char what[160];
    std::snprintf(what, sizeof what, "%.0f x %.0f px (%zu rows for %.1f min)", w, h, lay->rows.size(),
                  minutes);
    return make_error(
        error_code::usage,
        std::string("the plot would be ") + what + "; a PNG can be at most " +
            std::to_string(static_cast<int>(k_max_png_side_px)) +
            " px a side (cairo's image limit). Write .svg or .pdf instead (a PDF is split into pages), "
            "or plot a part of the take (dancecut trim)");
  }
  surface_ptr surface;
  switch (format) {
    case image_format::png:
      surface.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(w), static_cast<int>(h)));
      break;
    case image_format::svg:
      surface.reset(cairo_svg_surface_create_for_stream(append_to_string, &bytes, w, h));
      break;
    case image_format::pdf:
      surface.reset(cairo_pdf_surface_create_for_stream(append_to_string, &bytes, w, h));
      break;
  }
  if (const auto s = cairo_surface_status(surface.get()); s != CAIRO_STATUS_SUCCESS) {
    return cairo_failure(s, "creating the drawing surface");
  }
  if (format == image_format::pdf) {
    cairo_ptr cr{cairo_create(surface.get())};
    const auto pages = pdf_pages(fig, *lay);
    for (std::size_t p = 0; p < pages.size(); ++p) {
      cairo_pdf_surface_set_size(surface.get(), w, pages[p].height);
      cairo_save(cr.get());
      cairo_translate(cr.get(), 0.0, -pages[p].top);
      draw_figure(cr.get(), fig, *lay, p == 0, pages[p].row_begin, pages[p].row_end);
      cairo_restore(cr.get());
      cairo_show_page(cr.get());
    }
    if (const auto s = cairo_status(cr.get()); s != CAIRO_STATUS_SUCCESS) return cairo_failure(s, "drawing");
  } else {
    cairo_ptr cr{cairo_create(surface.get())};
    draw_figure(cr.get(), fig, *lay, true, 0, lay->rows.size());
    if (const auto s = cairo_status(cr.get()); s != CAIRO_STATUS_SUCCESS) return cairo_failure(s, "drawing");
  }
  if (format == image_format::png) {
    cairo_surface_flush(surface.get());
    if (const auto s = cairo_surface_write_to_png_stream(surface.get(), append_to_string, &bytes);
        s != CAIRO_STATUS_SUCCESS) {
      return cairo_failure(s, "encoding the PNG");
    }
  } else {
    cairo_surface_finish(surface.get());
    if (const auto s = cairo_surface_status(surface.get()); s != CAIRO_STATUS_SUCCESS) {
      return cairo_failure(s, "finishing the file");
    }
  }
  return bytes;
}

status write_figure(const std::filesystem::path& path, const figure& fig) {
  auto format = image_format_from_path(path);
  if (!format) return std::move(format).take_error();
  auto bytes = render_figure(fig, *format);
  if (!bytes) return with_file(std::move(bytes).take_error(), path.string());
  return write_file_atomically(path, *bytes);
}

}  // namespace dancecut
