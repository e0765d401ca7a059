// The synthetic dancer: renders a choreography (choreography.h) as motion on the Perfume-like
// skeleton (perfume_skeleton.h), with its truth (docs/synth.md, docs/formats/truth.md).
//
// Timeline: frame 0 is an optional T-pose (all rotations zero, like every Perfume take); the
// dancer then stands still, starts to move half a beat before count 0 (at start_s), dances
// num_phrases * 8 counts at `bpm`, and the motion ends half a beat after the last count, so a
// count grid from (bpm, start_s) runs from count 0 to count num_phrases * 8 exactly.
// Poses: arm directions are set in the body frame and turned into shoulder / elbow rotations;
// legs use two-bone inverse kinematics to planted or lifted foot targets on a floor at y = 0, the
// feet kept flat, so the toes rest on the floor between steps and land exactly on the counts.
// Noise, all optional: joint jitter (smooth band-limited noise on every rotation channel), tempo
// wobble (the dancer's counts drift around the music's) and a constant lag behind the beat. The
// truth stays on the music's counts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/skeleton/motion.h"
#include "dancecut/synth/choreography.h"

namespace dancecut {

struct synth_options {
  double bpm = 120.0;       // music tempo, 40..240 BPM
  double fps = 40.0;        // frame rate, 10..480 fps (Perfume: 40)
  double start_s = 2.0;     // time of count 0; the still lead-in lasts until half a beat before it
  bool t_pose = true;       // frame 0 holds a T-pose
  choreography_options choreography;
  // Noise.
  double jitter_deg = 0.0;     // standard deviation of the jitter on every rotation channel, 0..10 deg
  double wobble_beats = 0.0;   // amplitude of the dancer's timing drift, 0..0.25 beats
  double behind_beat_s = 0.0;  // the dancer is late by this much, -0.2..0.3 s
};

// A rendered dance and its truth.
struct synth_dance {
  motion dance;                              // the motion (source "synth:seed=N")
  choreography plan;                         // the units
  std::vector<double> count_times_s;         // the music's count k at start_s + k * 60 / bpm, k = 0..num_counts
  std::vector<std::int64_t> boundary_counts; // plan.boundary_counts(): unit starts and the end
  std::vector<double> boundary_times_s;      // their music times
  std::vector<double> landing_times_s[2];    // the dancer's planned landings, per foot (0 left, 1 right)
};

// Renders a dance. Fails with error_code::value naming the parameter when an option is outside
// its range (or start_s leaves no room for the lead-in: start_s >= 60 / bpm is required).
result<synth_dance> synthesize_dance(const synth_options& options);

// Renders a given plan (options.choreography is not used): plan_choreography's output, or a
// hand-made one for a test (a steady figure with no change). Fails as synthesize_dance, and with
// error_code::value when the units do not cover [0, plan.num_counts) in order.
result<synth_dance> render_dance(const synth_options& options, choreography plan);

// The truth file of a dance (docs/formats/truth.md): a comment header with the parameters, then
// one boundary count per line with its phrase.count label, music time and cues as a comment.
std::string truth_text(const synth_dance& dance, const synth_options& options);

// The same boundaries as times ("12.25s" lines).
std::string truth_times_text(const synth_dance& dance);

// The music's count times, one per line (a beat list for --beats).
std::string beats_text(const synth_dance& dance);

}  // namespace dancecut
