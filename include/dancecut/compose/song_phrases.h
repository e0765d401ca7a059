// Which phrases of a song repeat an earlier one, so a composed dance may repeat its unit sequence
// where the music does (verse 2 danced as verse 1, as choreographers do; ChoreoMaster, Chen et
// al. 2021, ties repeated music to repeated choreography the same way).
//
// Each 8-beat phrase is described beat-synchronously (Bartsch and Wakefield 2005, beat-synchronous
// features for repetition; Paulus, Mueller and Klapuri 2010, "Audio-based music structure
// analysis"): per beat, the mean energy of each of the onset analysis's bands (dB) and the mean
// onset strength. Two phrases repeat when the Pearson correlation of their descriptors (the band
// energies and onsets of all 8 beats, each band's mean over the song removed) is at least
// `min_correlation`. Each phrase repeats the earliest earlier phrase it matches, or the phrase
// that one repeats.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "dancecut/audio/audio_file.h"
#include "dancecut/core/error.h"

namespace dancecut {

struct phrase_repeat_options {
  // Pearson correlation of two phrases' descriptors at or above which the second repeats the
  // first (docs/compose.md: a copied phrase scores > 0.99, phrases of one beat pattern on other
  // notes 0.5-0.8 in the rendered test songs).
  double min_correlation = 0.9;
  status validate() const;  // fails (error_code::value) unless 0 < min_correlation <= 1
};

// For each of the `num_phrases` 8-beat phrases starting at beat_times_s[0] (beat_times_s holds
// at least 8 * num_phrases + 1 beats), the index of the earlier phrase it repeats, or -1. Fails
// with error_code::value when the beats are too few or not increasing or an option is out of
// range.
result<std::vector<int>> find_repeated_phrases(const audio_clip& song, std::span<const double> beat_times_s,
                                               std::size_t num_phrases,
                                               const phrase_repeat_options& options = {});

}  // namespace dancecut
