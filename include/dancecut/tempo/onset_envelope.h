// The onset envelope the motion's tempo is found on, for export (`tempo --envelope-out`): the
// motion's counterpart of an audio onset strength (librosa.onset.onset_strength), sampled at
// 100 Hz in capture time (docs/formats/annotations.md, docs/tempo.md).
#pragma once

#include "dancecut/analysis/analysed_motion.h"
#include "dancecut/core/error.h"
#include "dancecut/tempo/novelty_envelope.h"
#include "dancecut/tempo/rhythm.h"

namespace dancecut {

// The weighted sum of the motion's novelty channels (tempo/motion_novelty.h: each high-passed,
// rectified and scaled to unit standard deviation, resampled to 100 Hz, from half a second before
// the dance start to the end, weighted by its periodicity at its own tempo) that estimate_rhythm's
// tempo search and beat tracker run on; named "motion_novelty". `motion` must hold the tempo's
// signals (analysis_options::want_tempo_signals). Fails as estimate_rhythm(const analysed_motion&).
result<novelty_envelope> motion_onset_envelope(const analysed_motion& motion,
                                               const rhythm_options& options = {});

}  // namespace dancecut
