// The count grid: the music's counts (beats) laid over a motion, grouped into phrases.
//
// Okada et al. 2015, section 4.1: dancers count 8 counts (two bars) and every 8th count is a
// choreography boundary; the tempo and the dance's first count are given by hand. A grid is
// built either from a constant tempo (BPM + the time of count 0) or from an explicit list of
// beat times (any beat tracker, a drifting tempo), and every time <-> frame conversion goes
// through frame_at / time_at (core/time.h, rounding::nearest).
//
// Count k is 0-based. Phrases have `phrase_length` counts (8, or 4); count k is a phrase start
// when (k - phrase_offset) mod phrase_length == 0. Labels are 1-based like a dancer counts them:
// "P.C" is phrase P, count C, so with phrase_offset 0, count 0 is "1.1" and count 21 is "3.6".
// Counts before the first phrase start (phrase_offset > 0) belong to phrase 0 ("0.6", "0.7"...).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/core/error.h"

namespace dancecut {

class count_grid {
 public:
  count_grid() = default;

  // Counts at start_s + k * 60 / bpm for every k >= 0 whose time lies inside the motion
  // [0, (num_frames - 1) * frame_time_s] (half a frame of slack at the end). Fails with
  // error_code::value when bpm is not in (0, 1000], start_s is negative or not finite,
  // frame_time_s <= 0 or phrase_length < 1; with error_code::range when no count falls inside.
  static result<count_grid> from_tempo(double bpm, double start_s, double frame_time_s, std::size_t num_frames,
                                       int phrase_length = 8, int phrase_offset = 0);

  // Counts at the given beat times (seconds, strictly increasing); beats outside the motion are
  // dropped, and count 0 is the first beat kept. `phrase_offset` counts the kept beats. Fails
  // with error_code::value when the times are not finite or not strictly increasing (the error
  // names the index), error_code::range when fewer than 2 beats fall inside the motion.
  static result<count_grid> from_beats(std::vector<double> beat_times_s, double frame_time_s,
                                       std::size_t num_frames, int phrase_length = 8, int phrase_offset = 0);

  // Number of counts.
  std::size_t size() const { return times_s_.size(); }
  bool empty() const { return times_s_.empty(); }
  // Time of count k in seconds (k < size()).
  double time_s(std::size_t k) const { return times_s_[k]; }
  // Nearest frame of count k (frame_at, rounding::nearest), clamped to the motion.
  std::int64_t frame(std::size_t k) const { return frames_[k]; }
  // Local beat length around count k in seconds: the interval to the next count (to the previous
  // one for the last count).
  double beat_s(std::size_t k) const;
  // Mean tempo over the grid (60 / mean beat length), BPM.
  double bpm() const;
  double frame_time_s() const { return frame_time_s_; }
  std::size_t num_frames() const { return num_frames_; }
  int phrase_length() const { return phrase_length_; }
  int phrase_offset() const { return phrase_offset_; }
  const std::vector<double>& times_s() const { return times_s_; }

  // The same counts with explicit phrase starts (count indices, strictly increasing, < size()):
  // where a dance shifts its 8-count by half a phrase (rhythm_estimate::shifts) one phrase has 4
  // counts (or 12: its counts after the 8th run 5..8 again). Counts before the first start count
  // back from it; phrase_offset() becomes the first start. Fails with error_code::value when the
  // starts are empty, not increasing or past the grid.
  result<count_grid> with_phrase_starts(std::vector<std::size_t> starts) const;
  // The explicit phrase starts; empty when the regular rule below holds.
  const std::vector<std::size_t>& phrase_starts() const { return phrase_starts_; }

  // True when count k starts a phrase ((k - phrase_offset) mod phrase_length == 0, or k is one of
  // the explicit phrase starts).
  bool is_phrase_start(std::size_t k) const;
  // Position of count k in its phrase, 0-based (0 for a phrase start).
  int count_in_phrase(std::size_t k) const;
  // 1-based phrase number of count k (0 for counts before the first phrase start).
  int phrase_number(std::size_t k) const;
  // "P.C" label (see the file comment): "1.1", "3.5".
  std::string label(std::size_t k) const;

  // The count nearest to `time_s` (ties go to the later count). Expects a non-empty grid.
  std::size_t nearest_count(double time_s) const;
  // `time_s` as a fractional count: k + the share of count k's interval it lies into, k the count
  // at or before it (the first or last interval extended outside the grid); increasing in
  // `time_s` on grids of uneven beats too. Expects at least two counts.
  double count_at(double time_s) const;
  // The count nearest to `time_s` when it lies within `tolerance_beats` local beats of it
  // (|time_s - time_s(k)| <= tolerance_beats * beat_s(k) + 1e-9), else -1.
  std::int64_t snap(double time_s, double tolerance_beats) const;
  // The count nearest to frame `frame`'s time (time_at), or -1 as `snap`.
  std::int64_t snap_frame(std::int64_t frame, double tolerance_beats) const;

 private:
  // A grid of checked, increasing count times, each at its nearest frame (clamped to the motion).
  static count_grid with_times(std::vector<double> times_s, double frame_time_s, std::size_t num_frames,
                               int phrase_length, int phrase_offset);

  std::vector<double> times_s_;
  std::vector<std::int64_t> frames_;
  double frame_time_s_ = 0.0;
  std::size_t num_frames_ = 0;
  int phrase_length_ = 8;
  int phrase_offset_ = 0;
  std::vector<std::size_t> phrase_starts_;  // explicit starts (empty: the regular rule)
};

// Reads a beat list: either one time in seconds per line, or an Audacity label track (lines
// "start<TAB>end[<TAB>label]"; the start is the beat). Blank lines and lines starting with '#'
// are ignored. Fails with error_code::io when the file cannot be read, error_code::syntax
// (file:line) on a line that is not a number, error_code::value when times are not increasing.
result<std::vector<double>> read_beat_file(const std::filesystem::path& path);
// The same from text already in memory; `source` names it in messages.
result<std::vector<double>> parse_beat_list(std::string_view text, std::string_view source);

}  // namespace dancecut
