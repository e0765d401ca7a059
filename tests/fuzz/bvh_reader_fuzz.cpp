// libFuzzer harness for the BVH reader: any bytes must give a motion or a located error, never a
// crash, a hang, an out-of-bounds access or undefined behaviour (built with ASan + UBSan).
//
// For every input it parses with one thread and with several (forced: parallel_min_bytes 0),
// checks that both agree, and checks what a successful read promises: the skeleton's arrays are
// consistent, parents come before their children, the motion array is frames x channels and
// every value is finite. A successful read is also written back and read again, which must give
// the same values bit for bit.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "dancecut/bvh/reader.h"
#include "dancecut/bvh/writer.h"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

void check_motion(const dancecut::motion& m) {
  const auto& s = m.skeleton;
  const std::size_t n = s.num_points();
  check(s.names.size() == n && s.offsets.size() == n && s.end_site.size() == n && s.channel_begin.size() == n &&
        s.channel_count.size() == n);
  std::size_t channels = 0;
  for (std::size_t i = 0; i < n; ++i) {
    check(s.parents[i] >= -1 && s.parents[i] < static_cast<int>(i));
    check(s.channel_begin[i] == channels && s.channel_count[i] <= 6);
    channels += s.channel_count[i];
    for (double v : s.offsets[i]) check(std::isfinite(v));
  }
  check(channels == s.num_channels());
  check(m.frame_time_s > 0.0 && std::isfinite(m.frame_time_s));
  check(channels == 0 ? m.values.empty() : m.values.size() == m.num_frames * channels);
  for (double v : m.values) check(std::isfinite(v));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto one = dancecut::parse_bvh(text, "fuzz", {1, 0});
  auto many = dancecut::parse_bvh(text, "fuzz", {3, 0});
  check(one.ok() == many.ok());
  if (!one) {
    const auto& e = one.error();
    check(e.line >= 1 && e.column >= 0 && !e.message.empty());
    check(e.line == many.error().line && e.column == many.error().column && e.message == many.error().message);
    return 0;
  }
  check_motion(*one);
  check(one->values.size() == many->values.size() &&
        std::memcmp(one->values.data(), many->values.data(), one->values.size() * sizeof(double)) == 0);
  auto written = dancecut::to_bvh_string(*one, {0, one->num_frames});
  check(written.ok());
  auto back = dancecut::parse_bvh(*written, "written");
  check(back.ok());
  check(back->num_frames == one->num_frames && back->skeleton.names == one->skeleton.names &&
        back->skeleton.channels == one->skeleton.channels && back->frame_time_s == one->frame_time_s);
  check(std::memcmp(back->values.data(), one->values.data(), one->values.size() * sizeof(double)) == 0);
  return 0;
}
