#include "dancecut/segment/count_grid.h"

#include <algorithm>
#include <cmath>

#include "dancecut/core/format.h"
#include "dancecut/core/input_file.h"
#include "dancecut/core/time.h"
#include "dancecut/io/annotations.h"

namespace dancecut {

namespace {

status check_common(double frame_time_s, std::size_t num_frames, int phrase_length, int phrase_offset) {
  if (!(frame_time_s > 0.0) || !std::isfinite(frame_time_s))
    return make_error(error_code::value, "count grid: frame time must be > 0 s, found " + format_number(frame_time_s));
  if (num_frames == 0) return make_error(error_code::range, "count grid: the motion has 0 frames; expected at least 1");
  if (phrase_length < 1 || phrase_length > 64)
    return make_error(error_code::value,
                      "count grid: phrase length must be 1..64 counts (8 or 4 in practice), found " +
                          std::to_string(phrase_length));
  if (phrase_offset < 0)
    return make_error(error_code::value,
                      "count grid: phrase offset must be >= 0 counts, found " + std::to_string(phrase_offset));
  return ok_status();
}

}  // namespace

result<count_grid> count_grid::from_tempo(double bpm, double start_s, double frame_time_s, std::size_t num_frames,
                                          int phrase_length, int phrase_offset) {
  if (auto s = check_common(frame_time_s, num_frames, phrase_length, phrase_offset); !s) return s.error();
  if (!std::isfinite(bpm) || bpm <= 0.0 || bpm > 1000.0)
    return make_error(error_code::value, "tempo must be in (0, 1000] BPM, found " + format_number(bpm));
  if (!std::isfinite(start_s) || start_s < 0.0)
    return make_error(error_code::value,
                      "time of the first count must be a finite time >= 0 s, found " + format_number(start_s));
  const double duration_s = time_at(static_cast<std::int64_t>(num_frames) - 1, frame_time_s);
  const double beat = 60.0 / bpm;
  std::vector<double> times;
  const double end_s = duration_s + 0.5 * frame_time_s;
  for (std::size_t k = 0;; ++k) {
    const double t = start_s + static_cast<double>(k) * beat;
    if (t > end_s) break;
    times.push_back(t);
  }
  if (times.empty())
    return make_error(error_code::range, "the first count (" + format_number(start_s) +
                                             " s) lies after the end of the motion (" + format_number(duration_s) +
                                             " s)");
  return with_times(std::move(times), frame_time_s, num_frames, phrase_length, phrase_offset);
}

result<count_grid> count_grid::from_beats(std::vector<double> beat_times_s, double frame_time_s,
                                          std::size_t num_frames, int phrase_length, int phrase_offset) {
  if (auto s = check_common(frame_time_s, num_frames, phrase_length, phrase_offset); !s) return s.error();
  for (std::size_t i = 0; i < beat_times_s.size(); ++i) {
    if (!std::isfinite(beat_times_s[i]))
      return make_error(error_code::value, "beat " + std::to_string(i + 1) + " is not a finite time");
    if (i > 0 && !(beat_times_s[i] > beat_times_s[i - 1]))
      return make_error(error_code::value, "beat times must increase strictly: beat " + std::to_string(i + 1) +
                                               " (" + format_number(beat_times_s[i]) + " s) is not after beat " +
                                               std::to_string(i) + " (" + format_number(beat_times_s[i - 1]) + " s)");
  }
  const double duration_s = time_at(static_cast<std::int64_t>(num_frames) - 1, frame_time_s);
  const double end_s = duration_s + 0.5 * frame_time_s;
  std::vector<double> kept;
  for (double t : beat_times_s)
    if (t >= 0.0 && t <= end_s) kept.push_back(t);
  if (kept.size() < 2)
    return make_error(error_code::range, "only " + std::to_string(kept.size()) + " of " +
                                             std::to_string(beat_times_s.size()) +
                                             " beats fall inside the motion (0 to " + format_number(duration_s) +
                                             " s); expected at least 2");
  return with_times(std::move(kept), frame_time_s, num_frames, phrase_length, phrase_offset);
}

count_grid count_grid::with_times(std::vector<double> times_s, double frame_time_s, std::size_t num_frames,
                                  int phrase_length, int phrase_offset) {
  count_grid g;
  g.frame_time_s_ = frame_time_s;
  g.num_frames_ = num_frames;
  g.phrase_length_ = phrase_length;
  g.phrase_offset_ = phrase_offset;
  g.times_s_ = std::move(times_s);
  g.frames_.reserve(g.times_s_.size());
  const auto last = static_cast<std::int64_t>(num_frames) - 1;
  for (double t : g.times_s_) g.frames_.push_back(std::clamp(frame_at(t, frame_time_s), std::int64_t{0}, last));
  return g;
}

double count_grid::beat_s(std::size_t k) const {
  const std::size_t n = times_s_.size();
  if (n < 2) return 0.0;
  if (k + 1 < n) return times_s_[k + 1] - times_s_[k];
  return times_s_[n - 1] - times_s_[n - 2];
}

double count_grid::bpm() const {
  const std::size_t n = times_s_.size();
  if (n < 2) return 0.0;
  return 60.0 * static_cast<double>(n - 1) / (times_s_[n - 1] - times_s_[0]);
}

result<count_grid> count_grid::with_phrase_starts(std::vector<std::size_t> starts) const {
  if (starts.empty()) return make_error(error_code::value, "count grid: expected at least one phrase start");
  for (std::size_t i = 0; i < starts.size(); ++i) {
    if (starts[i] >= times_s_.size())
      return make_error(error_code::value, "count grid: phrase start " + std::to_string(starts[i]) + " is past the last count (" +
                                               std::to_string(times_s_.size()) + " counts)");
    if (i > 0 && starts[i] <= starts[i - 1])
      return make_error(error_code::value, "count grid: phrase starts must increase strictly (" + std::to_string(starts[i]) +
                                               " after " + std::to_string(starts[i - 1]) + ")");
  }
  count_grid g = *this;
  g.phrase_offset_ = static_cast<int>(starts.front());
  g.phrase_starts_ = std::move(starts);
  return g;
}

bool count_grid::is_phrase_start(std::size_t k) const {
  if (!phrase_starts_.empty()) return std::binary_search(phrase_starts_.begin(), phrase_starts_.end(), k);
  return count_in_phrase(k) == 0;
}

int count_grid::count_in_phrase(std::size_t k) const {
  const long long L = phrase_length_;
  if (!phrase_starts_.empty() && k >= phrase_starts_.front()) {
    const auto it = std::upper_bound(phrase_starts_.begin(), phrase_starts_.end(), k) - 1;
    long long c = static_cast<long long>(k - *it);
    if (c >= L) c = (c - L) % std::max(1LL, L / 2) + (L - std::max(1LL, L / 2));  // a long phrase: its last half again
    return static_cast<int>(c);
  }
  const long long d = static_cast<long long>(k) - phrase_offset_;
  return static_cast<int>(((d % L) + L) % L);
}

int count_grid::phrase_number(std::size_t k) const {
  if (!phrase_starts_.empty()) {
    return static_cast<int>(std::upper_bound(phrase_starts_.begin(), phrase_starts_.end(), k) - phrase_starts_.begin());
  }
  const long long d = static_cast<long long>(k) - phrase_offset_;
  if (d < 0) return 0;
  return static_cast<int>(d / phrase_length_) + 1;
}

std::string count_grid::label(std::size_t k) const {
  return std::to_string(phrase_number(k)) + "." + std::to_string(count_in_phrase(k) + 1);
}

std::size_t count_grid::nearest_count(double t) const {
  assert(!times_s_.empty());
  const auto it = std::lower_bound(times_s_.begin(), times_s_.end(), t);
  if (it == times_s_.begin()) return 0;
  if (it == times_s_.end()) return times_s_.size() - 1;
  const auto hi = static_cast<std::size_t>(it - times_s_.begin());
  const std::size_t lo = hi - 1;
  return (t - times_s_[lo] < times_s_[hi] - t) ? lo : hi;
}

double count_grid::count_at(double t) const {
  assert(times_s_.size() >= 2);
  const auto it = std::upper_bound(times_s_.begin(), times_s_.end(), t);
  const std::size_t k =
      std::min(times_s_.size() - 2, it == times_s_.begin() ? 0 : static_cast<std::size_t>(it - times_s_.begin()) - 1);
  return static_cast<double>(k) + (t - times_s_[k]) / (times_s_[k + 1] - times_s_[k]);
}

std::int64_t count_grid::snap(double t, double tolerance_beats) const {
  if (times_s_.empty()) return -1;
  const std::size_t k = nearest_count(t);
  const double tol = tolerance_beats * beat_s(k) + 1e-9;
  return std::abs(t - times_s_[k]) <= tol ? static_cast<std::int64_t>(k) : -1;
}

std::int64_t count_grid::snap_frame(std::int64_t f, double tolerance_beats) const {
  return snap(time_at(f, frame_time_s_), tolerance_beats);
}

result<std::vector<double>> parse_beat_list(std::string_view text, std::string_view source) {
  // The one reader of time files (io/annotations.h): one number a line, CSV with a header, or an
  // Audacity label track.
  auto list = parse_time_list(text, source);
  if (!list) return std::move(list).take_error();
  const std::vector<double>& t = list->times_s;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!(t[i] > t[i - 1])) {
      error e = make_error(error_code::value, "beat times must increase: " + format_number(t[i]) +
                                                  " s is not after the previous beat " +
                                                  format_number(t[i - 1]) + " s");
      e.file = std::string(source);
      e.line = list->lines[i];
      return e;
    }
  }
  return std::move(list->times_s);
}

result<std::vector<double>> read_beat_file(const std::filesystem::path& path) {
  auto text = read_input_file(
      path, "a beat list (one time in seconds a line, a CSV with a time column, or an Audacity label track)");
  if (!text) return std::move(text).take_error();
  return parse_beat_list(*text, path.string());
}

}  // namespace dancecut
