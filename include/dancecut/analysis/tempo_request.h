// From a tempo request (given, from a beat file, or estimated) to the count grid a segmentation
// counts on: the library path every front end takes (the CLI's --bpm/--start/--beats/--phrase/
// --phrase-offset/--audio/--audio-offset, the Python package, the library index).
//
//   motion --analyse_motion--> analysed_motion --resolve_tempo(tempo_request)--> resolved_tempo
//
// A grid is given (bpm with start_s: a constant tempo, Okada et al. 2015's hand-set grid; or a
// beat list) or estimated (tempo/rhythm.h: from the motion, or the song and the motion with
// audio_path). bpm without start_s, or start_s without bpm, fixes that value and estimates the
// other. An estimate's 4-count phrase shifts reach the grid (count_grid_from_estimate).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>

#include "dancecut/analysis/analysed_motion.h"
#include "dancecut/core/error.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/report.h"
#include "dancecut/skeleton/motion.h"
#include "dancecut/tempo/rhythm.h"

namespace dancecut {

// What the user says about the tempo; every unset value is estimated or defaulted.
struct tempo_request {
  std::optional<double> bpm;                        // tempo, BPM (0, 1000]
  std::optional<double> start_s;                    // time of count 0, capture seconds >= 0
  std::optional<std::filesystem::path> beats_path;  // explicit beat times (count_grid.h read_beat_file)
  int phrase_length = 8;                            // counts per phrase: 8 or 4
  std::optional<int> phrase_offset;                 // count index of the first phrase start (default 0, or the estimator's)
  std::optional<std::filesystem::path> audio_path;  // a song to estimate the beats from, with the motion
  double audio_offset_s = 0.0;                      // song time at capture time 0
  rhythm_options rhythm{};                          // the estimator's other options (known_* are set from bpm/start_s)
  // An estimated 4-count shift moves the grid's phrases only from this confidence (0..1) on: on
  // shift-free synthetic dances (bench/segment/est_vs_given.sh) spurious shifts of 0.19-0.21 cost
  // up to 0.29 F1 against the given tempo (docs/tempo.md).
  double shift_min_confidence = 0.5;

  // ok, or error_code::usage / value naming the option: phrase_length not 4 or 8, a beat file
  // with bpm, start_s or audio, bpm outside (0, 1000], start_s negative or not finite, a
  // negative phrase offset, or a bad rhythm option.
  status validate() const;
  // True when the grid needs an estimate (so analyse_motion must compute the tempo's signals).
  bool estimates() const { return !beats_path && !(bpm && start_s && !audio_path); }
};

// A count grid, where its tempo came from, and the estimate when there was one.
struct resolved_tempo {
  count_grid grid;
  tempo_source source;
  std::optional<rhythm_estimate> estimate;
};

// The count grid of an estimate: its beats (those inside the motion; count 0 is the first kept)
// and its phrases. With phrase_length 8 and no phrase_offset, the 8-count phrases run from the
// estimate's first phrase start and restart at each 4-count shift whose confidence reaches
// `shift_min_confidence` (count_grid::with_phrase_starts); a given phrase_offset, or phrases of 4,
// use the regular rule from that offset (default: the estimate's first phrase start). Fails as
// count_grid::from_beats.
result<count_grid> count_grid_from_estimate(const rhythm_estimate& e, double frame_time_s, std::size_t num_frames,
                                            int phrase_length = 8, std::optional<int> phrase_offset = {},
                                            double shift_min_confidence = 0.5);

// The grid for analysed motion `a` under `t` (see the file comment). Fails with error_code::usage
// or value for a bad request (validate), error_code::missing for a motion of 0 frames, the beat
// file's read error, or the estimator's error with a sentence saying how to give the tempo by
// hand. Estimating needs `a` analysed with the tempo's signals.
result<resolved_tempo> resolve_tempo(const analysed_motion& a, const tempo_request& t);

// A dance analysed and counted: analyse_motion (with the tempo's signals only when `t` estimates)
// then resolve_tempo.
struct counted_dance {
  analysed_motion analysis;
  resolved_tempo tempo;
};
result<counted_dance> analyse_dance(const motion& m, const analysis_options& options, const tempo_request& t,
                                    const joint_mapping* mapping = nullptr);

}  // namespace dancecut
