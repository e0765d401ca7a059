// Fuzz harness for the whole analysis (issue 10, "make the class impossible"): the bytes are not
// BVH text but the parameters of a small generated take on the Perfume-like skeleton, so nearly
// every input gets past the reader and exercises what comes after it:
//
//   byte 0       joints kept (1..all: a cut skeleton misses roles)
//   byte 1       the Frame Time, from a table of real and hostile values (1e-9, 1e300, ...) or,
//                for 0xff, the next 8 bytes as a raw double
//   byte 2       frames (0..255) x 8
//   bytes 3..    per channel: amplitude class and frequency of a sine, from a table that includes
//                1e70, 1e300, tiny and huge offsets
//
// The take is written as BVH text and read back with parse_bvh, so the reader's limits apply as
// they do to a file; then body roles, features, the features CSV, the tempo estimate, a count
// grid, every segmentation method and every report writer run on it. Each step may fail with an
// error value; none may crash, trip a sanitizer, hang or allocate without bound. libFuzzer's
// -timeout and -rss_limit_mb make a slow or huge input a finding (tests/fuzz/run_fuzz.sh); in the
// ordinary build the same function runs over tests/fuzz/regressions/ under a time and memory
// limit (tests/fuzz/replay_test.sh), so every input that once found something stays a test.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <string_view>

#include "dancecut/bvh/reader.h"
#include "dancecut/bvh/writer.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/features/features_csv.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/report.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/skeleton/body.h"
#include "dancecut/synth/perfume_skeleton.h"
#include "dancecut/tempo/rhythm.h"

namespace {

void check_at(bool ok, int line) {
  if (ok) return;
  std::fprintf(stderr, "analysis_fuzz.cpp:%d: check failed\n", line);
  std::abort();
}
#define check(ok) check_at((ok), __LINE__)

class bytes {
 public:
  bytes(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
  std::uint8_t next() { return i_ < n_ ? d_[i_++] : 0; }
  double raw_double() {
    std::uint64_t bits = 0;
    for (int k = 0; k < 8; ++k) bits = bits << 8 | next();
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }

 private:
  const std::uint8_t* d_;
  std::size_t n_;
  std::size_t i_ = 0;
};

constexpr double k_frame_times[] = {1.0 / 40, 1.0 / 120, 1.0 / 30, 1e-9, 1e300, 1e6, 5e-4, 2.0, 2.0000001,
                                    4.9e-4, 1.0, 0.1, 1.0 / 2000, 1e-3, 1.5, 1e-300};
constexpr double k_amplitudes[] = {0.0, 1.0, 10.0, 45.0, 180.0, 1e3, 1e6, 1e15, 1e70, 1e300, 1e-300, 3.0, 90.0, 0.01, 5e307, 360.0};

// Every CSV cell is a number or empty: printable ASCII, no NUL (issue 10, item 1).
void check_csv(const std::string& csv) {
  for (char c : csv) {
    if (c == '\n' || c == '\t' || (c >= 0x20 && c < 0x7f)) continue;
    std::fprintf(stderr, "analysis_fuzz: byte 0x%02x in a report\n", static_cast<unsigned char>(c));
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bytes in(data, size);
  dancecut::motion m;
  m.source = "fuzz";
  const dancecut::skeleton full = dancecut::perfume_like_skeleton();
  // Joints kept: a prefix of the points (parents come first, so a prefix is a skeleton).
  const std::size_t keep = 1 + in.next() % full.num_points();
  for (std::size_t i = 0; i < keep; ++i) {
    std::vector<dancecut::channel> ch(full.channels.begin() + static_cast<std::ptrdiff_t>(full.channel_begin[i]),
                                      full.channels.begin() +
                                          static_cast<std::ptrdiff_t>(full.channel_begin[i] + full.channel_count[i]));
    m.skeleton.add_point(full.names[i], full.parents[i], full.offsets[i], full.end_site[i] != 0, ch);
  }
  const std::uint8_t ft = in.next();
  m.frame_time_s = ft == 0xff ? in.raw_double() : k_frame_times[ft % std::size(k_frame_times)];
  if (!(m.frame_time_s > 0.0) || !std::isfinite(m.frame_time_s)) m.frame_time_s = 1.0 / 40;  // the writer's input
  m.num_frames = static_cast<std::size_t>(in.next()) * 8;
  const std::size_t nch = m.skeleton.num_channels();
  m.values.assign(m.num_frames * nch, 0.0);
  for (std::size_t c = 0; c < nch; ++c) {
    const std::uint8_t a = in.next();
    const double amp = k_amplitudes[a % std::size(k_amplitudes)] * (a & 0x80 ? -1.0 : 1.0);
    const double cycles_per_frame = static_cast<double>(in.next()) / 512.0;
    for (std::size_t f = 0; f < m.num_frames; ++f) {
      m.values[f * nch + c] = amp * std::sin(2.0 * 3.141592653589793 * cycles_per_frame * static_cast<double>(f));
    }
  }
  auto text = dancecut::to_bvh_string(m, {0, m.num_frames});
  check(text.ok());
  auto r = dancecut::parse_bvh(*text, "fuzz.bvh");
  if (!r) {
    check(!r.error().message.empty() && r.error().line >= 1);
    return 0;
  }
  const dancecut::motion& read = *r;
  check(read.frame_time_s >= dancecut::k_bvh_min_frame_time_s && read.frame_time_s <= dancecut::k_bvh_max_frame_time_s);

  const dancecut::body_roles roles = dancecut::find_body_roles(read.skeleton);
  auto f = dancecut::extract_features(read, {}, &roles);
  if (!f) return 0;
  {
    std::ostringstream csv;
    dancecut::write_features_csv(csv, *f, nullptr);
    check_csv(csv.str());
  }
  auto est = dancecut::estimate_rhythm(read);
  auto grid = dancecut::count_grid::from_tempo(120.0, 0.5, read.frame_time_s, read.num_frames, 8);
  if (!grid) return 0;
  {
    std::ostringstream csv;
    dancecut::write_features_csv(csv, *f, &*grid);
    check_csv(csv.str());
  }
  dancecut::tempo_source src;
  src.kind = dancecut::tempo_kind::manual;
  src.bpm = 120.0;
  dancecut::report_context ctx;
  ctx.input_path = "fuzz.bvh";
  ctx.tempo = src;
  for (dancecut::method which : dancecut::all_methods()) {
    dancecut::segment_options so;
    so.which = which;
    auto s = dancecut::segment(*f, *grid, so);
    if (!s) continue;
    std::ostringstream out;
    dancecut::write_segmentation_text(out, *s, *f, *grid, ctx);
    dancecut::write_segmentation_json(out, *s, *f, *grid, ctx);
    dancecut::write_segmentation_csv(out, *s, *grid);
    dancecut::write_segmentation_audacity(out, *s, *grid);
    check_csv(out.str());
  }
  (void)est;
  return 0;
}
