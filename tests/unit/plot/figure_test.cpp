// The figure renderer on synthetic data: valid files in the three formats, and pixels that show
// the data where the layout says they are.
#include "dancecut/plot/figure.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <cairo.h>
#include <gtest/gtest.h>

#include "plot_test_support.h"

#ifdef DANCECUT_HAVE_EXPAT
#include <expat.h>
#endif

namespace dancecut {
namespace {

using plot_testing::decoded_png;
using plot_testing::decode_png;
using plot_testing::png_size;

shaded_span span_of(double b, double e, color c, double opacity) {
  shaded_span s;
  s.begin_s = b;
  s.end_s = e;
  s.fill = c;
  s.opacity = opacity;
  return s;
}

point_marker marker_at(double t, double v, color c, marker_shape shape, double size_px = 7.0) {
  point_marker m;
  m.time_s = t;
  m.value = v;
  m.fill = c;
  m.shape = shape;
  m.size_px = size_px;
  return m;
}

vertical_line vline_at(double t, color c, double width_px) {
  vertical_line v;
  v.time_s = t;
  v.stroke = c;
  v.width_px = width_px;
  return v;
}

legend_entry entry(std::string label, color c, legend_entry::kind k) {
  legend_entry e;
  e.label = std::move(label);
  e.c = c;
  e.k = k;
  return e;
}

figure synthetic_figure() {
  figure fig;
  fig.title = "synthetic";
  fig.subtitle = "two panels, a sine and a ramp";
  fig.time_begin_s = 0.0;
  fig.time_end_s = 25.0;
  fig.width_px = 1000.0;
  fig.row_duration_s = 10.0;
  panel a;
  a.title = "sine";
  a.y_label = "value";
  line_series sine;
  sine.label = "sin";
  for (int i = 0; i <= 250; ++i) {
    sine.time_s.push_back(0.1 * i);
    sine.value.push_back(std::sin(0.1 * i));
  }
  a.lines.push_back(sine);
  a.spans.push_back(span_of(2.0, 4.0, palette::orange, 0.3));
  panel b;
  b.title = "ramp";
  line_series ramp;
  ramp.stroke = palette::bluish_green;
  ramp.time_s = {0.0, 25.0};
  ramp.value = {0.0, 1.0};
  b.lines.push_back(ramp);
  b.markers.push_back(marker_at(12.5, 0.5, palette::vermillion, marker_shape::triangle_down));
  fig.panels = {a, b};
  fig.legend = {entry("boundary", palette::vermillion, legend_entry::kind::vline)};
  return fig;
}

TEST(image_format, from_extension_in_any_case) {
  EXPECT_EQ(*image_format_from_path("a/b.png"), image_format::png);
  EXPECT_EQ(*image_format_from_path("B.SVG"), image_format::svg);
  EXPECT_EQ(*image_format_from_path("x.Pdf"), image_format::pdf);
  const auto bad = image_format_from_path("plot.jpg");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().code, error_code::usage);
  EXPECT_NE(bad.error().message.find(".jpg"), std::string::npos);
  EXPECT_NE(bad.error().message.find(".svg"), std::string::npos);
  EXPECT_FALSE(image_format_from_path("noextension"));
}

TEST(layout, rows_share_one_scale_and_the_last_row_is_shorter) {
  const auto lay = layout_figure(synthetic_figure());
  ASSERT_TRUE(lay) << lay.error().describe();
  ASSERT_EQ(lay->rows.size(), 3u);
  EXPECT_DOUBLE_EQ(lay->rows[2].begin_s, 20.0);
  EXPECT_DOUBLE_EQ(lay->rows[2].end_s, 25.0);
  const double full = lay->rows[0].panels[0].width;
  EXPECT_NEAR(lay->rows[2].panels[0].width, full / 2.0, 1e-9);
  EXPECT_NEAR(lay->px_per_s * 10.0, full, 1e-9);
  EXPECT_EQ(lay->row_of(9.99), 0u);
  EXPECT_EQ(lay->row_of(10.0), 1u);
  EXPECT_EQ(lay->row_of(25.0), 2u);
  EXPECT_NEAR(lay->x_of(12.0), lay->plot_left_px + 2.0 * lay->px_per_s, 1e-9);
  // Rows go down the page, panels inside a row too.
  EXPECT_LT(lay->rows[0].panels[1].y, lay->rows[1].panels[0].y);
  EXPECT_LT(lay->rows[0].panels[0].y, lay->rows[0].panels[1].y);
  EXPECT_LE(lay->rows[2].panels[1].y + lay->rows[2].panels[1].height, lay->height_px);
}

TEST(layout, one_row_when_no_row_duration) {
  figure fig = synthetic_figure();
  fig.row_duration_s = 0.0;
  const auto lay = layout_figure(fig);
  ASSERT_TRUE(lay);
  EXPECT_EQ(lay->rows.size(), 1u);
  EXPECT_NEAR(lay->px_per_s * 25.0, lay->rows[0].panels[0].width, 1e-9);
}

TEST(layout, explicit_row_starts_fit_the_longest_row) {
  figure fig = synthetic_figure();
  fig.row_starts_s = {-5.0, 4.0, 16.0, 30.0};  // outside the range: ignored; 0 is always a start
  const auto lay = layout_figure(fig);
  ASSERT_TRUE(lay) << lay.error().describe();
  ASSERT_EQ(lay->rows.size(), 3u);
  EXPECT_DOUBLE_EQ(lay->rows[0].end_s, 4.0);
  EXPECT_DOUBLE_EQ(lay->rows[1].end_s, 16.0);
  EXPECT_DOUBLE_EQ(lay->rows[2].end_s, 25.0);
  // The longest row (12 s) fills the plot width; the others are shorter at the same scale.
  EXPECT_NEAR(lay->rows[1].panels[0].width, lay->width_px - lay->plot_left_px - 24.0, 1e-9);
  EXPECT_NEAR(lay->rows[0].panels[0].width, 4.0 * lay->px_per_s, 1e-9);
  EXPECT_EQ(lay->row_of(3.9), 0u);
  EXPECT_EQ(lay->row_of(16.0), 2u);
  fig.row_starts_s = {4.0, 3.0};
  EXPECT_FALSE(layout_figure(fig));
}

TEST(layout, rejects_bad_figures_saying_what_was_found) {
  figure fig = synthetic_figure();
  fig.time_end_s = fig.time_begin_s;
  auto r = layout_figure(fig);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, error_code::usage);

  fig = synthetic_figure();
  fig.panels[1].lines[0].value.pop_back();
  r = layout_figure(fig);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("2 times and 1 values"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("ramp"), std::string::npos);

  fig = synthetic_figure();
  fig.panels.clear();
  EXPECT_FALSE(layout_figure(fig));
  fig = synthetic_figure();
  fig.width_px = 50;
  EXPECT_FALSE(layout_figure(fig));
}

TEST(render, png_has_signature_and_the_layout_size) {
  const figure fig = synthetic_figure();
  const auto bytes = render_figure(fig, image_format::png);
  ASSERT_TRUE(bytes) << bytes.error().describe();
  const auto lay = layout_figure(fig);
  ASSERT_TRUE(lay);
  const auto size = png_size(*bytes);
  ASSERT_TRUE(size.has_value()) << "no PNG signature / IHDR";
  EXPECT_EQ(size->first, static_cast<std::uint32_t>(lay->width_px));
  EXPECT_EQ(size->second, static_cast<std::uint32_t>(lay->height_px));
  EXPECT_EQ(size->first, 1000u);
}

TEST(render, svg_is_well_formed_xml_with_an_svg_root) {
  const auto bytes = render_figure(synthetic_figure(), image_format::svg);
  ASSERT_TRUE(bytes) << bytes.error().describe();
#ifdef DANCECUT_HAVE_EXPAT
  struct state {
    std::string root;
    int depth = 0;
    int max_depth = 0;
  } st;
  std::unique_ptr<XML_ParserStruct, void (*)(XML_Parser)> parser(XML_ParserCreate(nullptr), XML_ParserFree);
  XML_SetUserData(parser.get(), &st);
  XML_SetElementHandler(
      parser.get(),
      [](void* data, const XML_Char* name, const XML_Char**) {
        auto* s = static_cast<state*>(data);
        if (s->depth == 0) s->root = name;
        s->max_depth = std::max(s->max_depth, ++s->depth);
      },
      [](void* data, const XML_Char*) { --static_cast<state*>(data)->depth; });
  const auto ok = XML_Parse(parser.get(), bytes->data(), static_cast<int>(bytes->size()), 1);
  ASSERT_EQ(ok, XML_STATUS_OK) << XML_ErrorString(XML_GetErrorCode(parser.get())) << " at line "
                               << XML_GetCurrentLineNumber(parser.get());
  EXPECT_EQ(st.root, "svg");
  EXPECT_GT(st.max_depth, 1);
  EXPECT_EQ(st.depth, 0);
#else
  GTEST_SKIP() << "expat not found at configure time; the SVG was produced but not parsed";
#endif
}

TEST(render, pdf_has_header_and_trailer) {
  const auto bytes = render_figure(synthetic_figure(), image_format::pdf);
  ASSERT_TRUE(bytes) << bytes.error().describe();
  ASSERT_GT(bytes->size(), 1000u);
  EXPECT_EQ(bytes->substr(0, 5), "%PDF-");
  EXPECT_NE(bytes->rfind("%%EOF"), std::string::npos);
  EXPECT_GT(bytes->rfind("%%EOF"), bytes->size() - 10);
}

// A figure taller than cairo's image limit: PNG refused (usage, naming the limit and the
// alternatives), PDF split into pages no higher than PDF readers accept, every row drawn once.
TEST(render, a_figure_too_tall_for_one_image_is_refused_as_png_and_paged_as_pdf) {
  figure fig = synthetic_figure();
  fig.time_end_s = 4000.0;  // 400 rows of 10 s
  fig.panels[0].lines[0].time_s = {0.0, 4000.0};
  fig.panels[0].lines[0].value = {0.0, 1.0};
  fig.panels[1].lines[0].time_s = {0.0, 4000.0};
  const auto lay = layout_figure(fig);
  ASSERT_TRUE(lay);
  ASSERT_GT(lay->height_px, 32767.0);
  const auto png = render_figure(fig, image_format::png);
  ASSERT_FALSE(png);
  EXPECT_EQ(png.error().code, error_code::usage);
  for (const char* said : {"32767", ".svg", ".pdf"}) {
    EXPECT_NE(png.error().message.find(said), std::string::npos) << png.error().message;
  }
  const auto pdf = render_figure(fig, image_format::pdf);
  ASSERT_TRUE(pdf) << pdf.error().describe();
  std::size_t pages = 0;
  double total = 0.0;
  for (std::size_t at = pdf->find("/MediaBox ["); at != std::string::npos; at = pdf->find("/MediaBox [", at + 1)) {
    double x0 = 0, y0 = 0, w = 0, h = 0;
    ASSERT_EQ(std::sscanf(pdf->c_str() + at, "/MediaBox [ %lf %lf %lf %lf", &x0, &y0, &w, &h), 4);
    EXPECT_LE(h, 14400.0);
    EXPECT_EQ(w, lay->width_px);
    total += h;
    ++pages;
  }
  EXPECT_GE(static_cast<double>(pages), std::ceil(lay->height_px / 14400.0));
  EXPECT_GE(total, lay->height_px - 1.0) << "no row is left out";
  // A figure that fits is one page of its own size.
  const auto small = render_figure(synthetic_figure(), image_format::pdf);
  ASSERT_TRUE(small);
  EXPECT_EQ(small->find("/MediaBox [", small->find("/MediaBox [") + 1), std::string::npos);
}

// Vertical lines of a colour used nowhere else land exactly at the columns the layout names,
// in the right row, in every panel, and nowhere else.
TEST(render, highlight_lines_are_at_their_columns_in_their_rows) {
  figure fig = synthetic_figure();
  fig.panels[1].markers.clear();
  fig.panels[0].spans.clear();
  const color c = palette::reddish_purple;
  const std::vector<double> times = {1.0, 3.37, 9.5, 10.0, 14.2, 24.9};
  for (double t : times) fig.highlights.push_back(vline_at(t, c, 3.0));
  const auto bytes = render_figure(fig, image_format::png);
  ASSERT_TRUE(bytes);
  const auto img = decode_png(*bytes);
  ASSERT_TRUE(img.ok());
  const auto lay = layout_figure(fig);
  ASSERT_TRUE(lay);
  for (std::size_t r = 0; r < lay->rows.size(); ++r) {
    std::set<int> expected;
    for (double t : times) {
      if (lay->row_of(t) != r) continue;
      const int col = lay->column_of(t);
      const auto& rc = lay->rows[r].panels[0];
      // A 3-pixel line covers its column and one each side, clipped to the panel.
      for (int x = col - 1; x <= col + 1; ++x) {
        if (x >= rc.x && x < rc.x + rc.width) expected.insert(x);
      }
    }
    for (std::size_t p = 0; p < fig.panels.size(); ++p) {
      const auto& rc = lay->rows[r].panels[p];
      // A scan line near the bottom of the panel, below the title and legend.
      const int y = static_cast<int>(rc.y + rc.height * 0.8);
      std::set<int> found;
      for (int x = 0; x < img.width; ++x) {
        if (img.near(x, y, c, 0.02)) found.insert(x);
      }
      EXPECT_EQ(found, expected) << "row " << r << " panel " << p;
    }
  }
}

TEST(render, a_series_is_drawn_at_its_values) {
  figure fig;
  fig.time_begin_s = 0.0;
  fig.time_end_s = 10.0;
  fig.width_px = 800.0;
  panel p;
  p.height_px = 200.0;
  p.y_min = 0.0;
  p.y_max = 10.0;
  line_series step;
  step.stroke = palette::blue;
  step.width_px = 3.0;
  step.time_s = {0.0, 4.99, 5.0, 10.0};
  step.value = {2.0, 2.0, 8.0, 8.0};
  p.lines.push_back(step);
  fig.panels.push_back(p);
  const auto img = decode_png(*render_figure(fig, image_format::png));
  const auto lay = layout_figure(fig);
  ASSERT_TRUE(lay && img.ok());
  const auto& rc = lay->rows[0].panels[0];
  const auto blue_rows_at = [&](double t) {
    std::vector<int> ys;
    const int x = lay->column_of(t);
    for (int y = static_cast<int>(rc.y); y < static_cast<int>(rc.y + rc.height); ++y) {
      if (img.near(x, y, palette::blue, 0.1)) ys.push_back(y);
    }
    return ys;
  };
  const auto y_of = [&](double v) { return rc.y + rc.height - v / 10.0 * rc.height; };
  for (double t : {2.0, 7.5}) {
    const auto ys = blue_rows_at(t);
    ASSERT_FALSE(ys.empty()) << "no line at t=" << t;
    const double want = y_of(t < 5.0 ? 2.0 : 8.0);
    for (int y : ys) EXPECT_NEAR(y, want, 2.5) << "t=" << t;
  }
}

TEST(render, spans_and_markers_show_where_they_are) {
  figure fig;
  fig.time_begin_s = 0.0;
  fig.time_end_s = 10.0;
  fig.width_px = 800.0;
  panel p;
  p.height_px = 120.0;
  p.y_min = 0.0;
  p.y_max = 1.0;
  p.y_ticks = false;
  p.spans.push_back(span_of(3.0, 6.0, palette::orange, 1.0));
  p.markers.push_back(marker_at(8.0, 0.5, palette::vermillion, marker_shape::circle, 9.0));
  fig.panels.push_back(p);
  const auto img = decode_png(*render_figure(fig, image_format::png));
  const auto lay = layout_figure(fig);
  ASSERT_TRUE(lay && img.ok());
  const auto& rc = lay->rows[0].panels[0];
  const int y = static_cast<int>(rc.y + rc.height * 0.75);
  EXPECT_TRUE(img.near(static_cast<int>(lay->x_of(4.5)), y, palette::orange, 0.02));
  EXPECT_FALSE(img.near(static_cast<int>(lay->x_of(2.5)), y, palette::orange, 0.1));
  EXPECT_FALSE(img.near(static_cast<int>(lay->x_of(6.5)), y, palette::orange, 0.1));
  EXPECT_TRUE(img.near(static_cast<int>(lay->x_of(8.0)), static_cast<int>(rc.y + rc.height * 0.5),
                       palette::vermillion, 0.05));
}

TEST(write_figure, writes_the_format_of_the_extension_atomically) {
  const auto dir = std::filesystem::temp_directory_path() / ("dancecut_plot_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const figure fig = synthetic_figure();
  ASSERT_TRUE(write_figure(dir / "a.png", fig));
  ASSERT_TRUE(write_figure(dir / "a.svg", fig));
  std::ifstream png(dir / "a.png", std::ios::binary);
  std::string head(8, '\0');
  png.read(head.data(), 8);
  EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8));
  std::ifstream svg(dir / "a.svg");
  std::stringstream ss;
  ss << svg.rdbuf();
  EXPECT_NE(ss.str().find("<svg"), std::string::npos);

  const auto bad_ext = write_figure(dir / "a.gif", fig);
  ASSERT_FALSE(bad_ext);
  EXPECT_EQ(bad_ext.error().code, error_code::usage);
  EXPECT_FALSE(std::filesystem::exists(dir / "a.gif"));
  const auto no_dir = write_figure(dir / "missing" / "a.png", fig);
  ASSERT_FALSE(no_dir);
  EXPECT_EQ(no_dir.error().code, error_code::io);
  // Nothing but the two finished files is left (no temporary file).
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  EXPECT_EQ(n, 2u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dancecut
