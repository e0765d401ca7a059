// A take for the composer from the synthetic dancer (synth/dancer.h): its motion at 60 fps with
// count 0 at 1 s, its count grid, and the dancer's planned units as segments (known units). Shared
// by the compose tests and bench/compose.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "dancecut/compose/compose.h"
#include "dancecut/synth/dancer.h"

namespace dancecut::testing {

inline compose_take synthetic_compose_take(std::uint64_t seed, double bpm, int phrases = 3) {
  synth_options o;
  o.bpm = bpm;
  o.fps = 60.0;
  o.start_s = 1.0;
  o.choreography.seed = seed;
  o.choreography.num_phrases = phrases;
  result<synth_dance> d = synthesize_dance(o);
  if (!d) throw std::runtime_error(d.error().describe());
  compose_take t;
  t.name = "synth_" + std::to_string(seed) + "_" + std::to_string(static_cast<int>(bpm));
  t.grid = *count_grid::from_tempo(bpm, o.start_s, d->dance.frame_time_s, d->dance.num_frames);
  for (const synth_unit& u : d->plan.units) {
    segment_span s;
    s.start_count = static_cast<std::size_t>(u.first_count);
    s.end_count = static_cast<std::size_t>(u.first_count + u.num_counts);
    t.segments.push_back(s);
  }
  t.dance = std::move(d->dance);
  return t;
}

}  // namespace dancecut::testing
