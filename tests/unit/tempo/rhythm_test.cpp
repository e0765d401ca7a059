// Rhythm from motion (include/dancecut/tempo/rhythm.h) on synthetic dances with known tempo and
// count 0 (include/dancecut/synth/dancer.h), and on the real takes when ../shared is present.
//
// Tolerances, and why:
//   tempo: within 2 % of the truth (k_tempo_tolerance). A factor 2, 1/2, 3/2 or 2/3 error is 33 %
//          or more away, so this is the octave test the issue asks for; 2 % is 2.6 BPM at 130 BPM,
//          about what tempo wobble of 0.05 beats allows over a 4-phrase (32-count) dance.
//   count 0: within 1/4 beat of the true count 0 (k_count0_beats): a half-beat (the "and") error
//          is twice as far, and 1/4 beat is Okada et al.'s beta window times two.
//   dance start: within 1/2 beat before or 1/4 beat after the dancer's first movement.
#include "dancecut/tempo/rhythm.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <ostream>
#include <string>
#include <tuple>

#include "dancecut/bvh/reader.h"
#include "dancecut/synth/dancer.h"
#include "test_support.h"

namespace dancecut {
namespace {

constexpr double k_tempo_tolerance = 0.02;  // fraction of the true tempo
constexpr double k_count0_beats = 0.25;     // count 0 error, beats

struct synth_case {
  double bpm;
  double fps;
  std::uint64_t seed;
  double jitter_deg;
  double wobble_beats;
};

std::string name_of(const synth_case& c);
// gtest (and ctest's listing) print the parameter with this instead of its bytes.
void PrintTo(const synth_case& c, std::ostream* os) { *os << name_of(c); }

std::string name_of(const synth_case& c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.0fbpm_%.0ffps_seed%llu_jitter%.1f", c.bpm, c.fps,
                static_cast<unsigned long long>(c.seed), c.jitter_deg);
  std::string s = buf;
  for (char& ch : s) if (ch == '.') ch = 'p';
  return s;
}

class synthetic_dance : public ::testing::TestWithParam<synth_case> {};

TEST_P(synthetic_dance, tempo_count0_and_dance_start) {
  const synth_case c = GetParam();
  synth_options so;
  so.bpm = c.bpm;
  so.fps = c.fps;
  so.start_s = 2.0;
  so.choreography.num_phrases = 4;
  so.choreography.seed = c.seed;
  so.jitter_deg = c.jitter_deg;
  so.wobble_beats = c.wobble_beats;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d) << d.error().message;
  result<rhythm_estimate> r = estimate_rhythm(d->dance);
  ASSERT_TRUE(r) << r.error().message;
  const double period = 60.0 / c.bpm;
  EXPECT_NEAR(r->bpm / c.bpm, 1.0, k_tempo_tolerance) << "estimated " << r->bpm << " BPM for " << c.bpm;
  EXPECT_NEAR((r->count0_s - so.start_s) / period, 0.0, k_count0_beats)
      << "count 0 at " << r->count0_s << " s, true " << so.start_s << " s";
  const double first_move_s = so.start_s - 0.5 * period;
  EXPECT_GE(r->dance_start_s, first_move_s - 0.5 * period);
  EXPECT_LE(r->dance_start_s, first_move_s + 0.75 * period) << "the dancer moves from " << first_move_s << " s";
  // Beats: increasing, one period apart on average, covering the dance.
  ASSERT_GE(r->beat_times_s.size(), 30u);
  EXPECT_NEAR(r->beat_times_s.front(), r->count0_s, 1e-9);
  for (std::size_t k = 1; k < r->beat_times_s.size(); ++k) EXPECT_GT(r->beat_times_s[k], r->beat_times_s[k - 1]);
  EXPECT_LE(r->phrase_offset_beats, 7u);
  EXPECT_GE(r->bpm_origin.confidence, 0.0);
  EXPECT_LE(r->bpm_origin.confidence, 1.0);
}

// Tempi 70-180 BPM at the Perfume rate with jitter and wobble; every capture rate at two tempi.
INSTANTIATE_TEST_SUITE_P(
    tempi_and_rates, synthetic_dance,
    ::testing::Values(synth_case{70, 40, 3, 1.0, 0.05}, synth_case{90, 40, 3, 1.0, 0.05}, synth_case{110, 40, 3, 1.0, 0.05},
                      synth_case{130, 40, 3, 1.0, 0.05}, synth_case{150, 40, 3, 1.0, 0.05},
                      synth_case{180, 40, 3, 1.0, 0.05}, synth_case{100, 30, 5, 1.0, 0.05}, synth_case{100, 60, 5, 1.0, 0.05},
                      synth_case{100, 120, 5, 1.0, 0.05}, synth_case{130, 30, 7, 1.0, 0.05},
                      synth_case{130, 60, 7, 1.0, 0.05}, synth_case{130, 120, 7, 0.5, 0.0},
                      // 2 deg of jitter sways the held lead-in pose over the stillness threshold
                      // for moments: the dance start must wait for the body to leave it for good.
                      synth_case{120, 40, 9, 2.0, 0.05}, synth_case{150, 120, 12, 2.0, 0.05}),
    [](const ::testing::TestParamInfo<synth_case>& i) { return name_of(i.param); });

// A sweep the fixed cases above do not pin: 48 shorter dances (3 phrases) at 70-180 BPM (step 10)
// x 30, 40, 60, 120 fps, jitter 1 deg, wobble 0.05 beats, each with its own seed (those of
// `bench/tempo/sweep_motion.sh` with --phrases 3 --seed-base 20). Measured (docs/tempo.md): octave
// right on 46, count 0 within 1/4 beat on 45, half a beat off on none. Before the feet-and-hips
// phase and octave checks, count 0 was right on 30 of bench/tempo/run.sh's 48 dances and 96 of
// 144 with other seeds, mostly missed by half a beat. The floors allow one more miss each.
TEST(rhythm_from_motion, sweep_of_tempi_rates_and_seeds) {
  int total = 0, octave_ok = 0, count0_ok = 0, half_beat = 0;
  std::string misses;
  for (int fps : {30, 40, 60, 120}) {
    for (int bpm = 70; bpm <= 180; bpm += 10) {
      synth_options so;
      so.bpm = bpm;
      so.fps = fps;
      so.start_s = 2.0;
      so.choreography.num_phrases = 3;
      so.choreography.seed = static_cast<std::uint64_t>(20 + (bpm + fps) % 97);
      so.jitter_deg = 1.0;
      so.wobble_beats = 0.05;
      result<synth_dance> d = synthesize_dance(so);
      ASSERT_TRUE(d) << d.error().message;
      result<rhythm_estimate> r = estimate_rhythm(d->dance);
      ASSERT_TRUE(r) << r.error().message;
      ++total;
      const bool ok = std::abs(r->bpm / so.bpm - 1.0) <= k_tempo_tolerance;
      const double c0 = (r->count0_s - so.start_s) * so.bpm / 60.0;
      octave_ok += ok ? 1 : 0;
      count0_ok += ok && std::abs(c0) <= k_count0_beats ? 1 : 0;
      half_beat += ok && std::abs(std::abs(c0) - 0.5) <= k_count0_beats ? 1 : 0;
      if (!ok || std::abs(c0) > k_count0_beats) {
        char buf[128];
        std::snprintf(buf, sizeof buf, " %d BPM %d fps: %.2f BPM, count 0 %+.2f beat;", bpm, fps, r->bpm, c0);
        misses += buf;
      }
    }
  }
  EXPECT_EQ(total, 48);
  EXPECT_GE(octave_ok, 45) << misses;
  EXPECT_GE(count0_ok, 44) << misses;
  EXPECT_LE(half_beat, 1) << misses;
}

TEST(rhythm_from_motion, given_tempo_is_kept_and_tracked) {
  synth_options so;
  so.bpm = 115.0;
  so.choreography.seed = 11;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d);
  rhythm_options o;
  o.known_bpm = 115.0;
  result<rhythm_estimate> r = estimate_rhythm(d->dance, o);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_NEAR(r->bpm, 115.0, 0.5);
  EXPECT_EQ(r->bpm_origin.source, estimate_source::given);
  EXPECT_EQ(estimate_origin_text(r->bpm_origin), "given");
}

TEST(rhythm_from_motion, too_short_a_dance_is_a_value_error) {
  synth_options so;
  so.bpm = 240.0;
  so.choreography.num_phrases = 1;  // 8 counts = 2 s after a 2 s lead-in
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d);
  result<rhythm_estimate> r = estimate_rhythm(d->dance);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, error_code::value);
  EXPECT_NE(r.error().message.find("expects at least"), std::string::npos) << r.error().message;
}

TEST(rhythm_json, carries_format_version_and_every_parameter) {
  synth_options so;
  so.bpm = 125.0;
  so.choreography.seed = 2;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d);
  result<rhythm_estimate> r = estimate_rhythm(d->dance);
  ASSERT_TRUE(r);
  const std::string j = rhythm_estimate_json(*r, -1);
  EXPECT_NE(j.find("\"format\":\"dancecut-tempo\""), std::string::npos) << j.substr(0, 200);
  EXPECT_NE(j.find("\"version\":"), std::string::npos);
  for (const auto& [name, value] : r->parameters) EXPECT_NE(j.find("\"" + name + "\""), std::string::npos) << name;
}

// Replaces the channels of the `joints` of `m` (those the skeleton has) from frame 1 on (frame 0
// is the T-pose) by those of `from` (the same skeleton) `lead` frames later, clamped to its end.
// The synthetic dancer: four phrases from count 0 at 2 s.
synth_options four_phrases_from_2s(double bpm, double fps, std::uint64_t seed) {
  synth_options so;
  so.bpm = bpm;
  so.fps = fps;
  so.start_s = 2.0;
  so.choreography.num_phrases = 4;
  so.choreography.seed = seed;
  return so;
}

void replace_joints(motion& m, const motion& from, std::initializer_list<role> joints, std::size_t lead) {
  const body_roles roles = find_body_roles(m.skeleton);
  const std::size_t nc = m.skeleton.num_channels();
  for (role r : joints) {
    if (!roles.has(r)) continue;
    const auto p = static_cast<std::size_t>(roles[r]);
    for (std::size_t f = 1; f < m.num_frames; ++f) {
      const std::size_t g = std::min(from.num_frames - 1, f + lead);
      for (std::uint32_t ch = m.skeleton.channel_begin[p];
           ch < m.skeleton.channel_begin[p] + m.skeleton.channel_count[p]; ++ch)
        m.values[f * nc + ch] = from.values[g * nc + ch];
    }
  }
}

// The beat's phase follows the hips, not the feet: a captured dancer's foot arrives before the
// count where the hips bottom out (the landing rule fires as the toe slows, the foot-landing
// envelope at the impact; on the Perfume takes 0.2-0.3 beat before the hand-set counts, the hips
// within 0.06 of them: docs/tempo.md, "Count 0 on composed dances"). The synthetic dancer's legs
// (hip, knee, ankle and toe rotations) played 3/8 beat ahead of the rest of its body move its
// landings that much earlier and leave the hips' bounce (the root) where it was. With the feet in
// the down's phase, the 105 BPM dance read count 0 +0.62 beat off (the other three within 0.11);
// following the hips, all four within a quarter beat of the music's count 0. (Dances whose legs
// lead that far can read another octave: 90 and 100 BPM seeds 1 and 2 read 180 and 200.)
TEST(rhythm_from_motion, beat_phase_follows_the_hips_when_the_feet_lead) {
  for (const auto& [bpm, fps, seed] : {std::tuple{105.0, 120.0, 9ULL}, std::tuple{110.0, 40.0, 3ULL},
                                       std::tuple{124.0, 60.0, 5ULL}, std::tuple{140.0, 30.0, 7ULL}}) {
    const synth_options so = four_phrases_from_2s(bpm, fps, seed);
    result<synth_dance> d = synthesize_dance(so);
    ASSERT_TRUE(d) << d.error().message;
    motion& m = d->dance;
    const motion original = m;
    replace_joints(m, original,
                   {role::left_hip, role::left_knee, role::left_ankle, role::left_toe, role::right_hip,
                    role::right_knee, role::right_ankle, role::right_toe},
                   static_cast<std::size_t>(std::lround(0.375 * 60.0 / bpm / m.frame_time_s)));
    result<rhythm_estimate> r = estimate_rhythm(m);
    ASSERT_TRUE(r) << r.error().message;
    const double beat = 60.0 / bpm;
    EXPECT_NEAR(r->bpm, bpm, k_tempo_tolerance * bpm) << bpm << " BPM";
    const double c0 = (r->count0_s - so.start_s) / beat;
    EXPECT_LE(std::abs(c0), k_count0_beats) << bpm << " BPM: count 0 " << c0 << " beats off";
  }
}

// Hips that never bounce (the root held at one height, as an in-place export has it) fold to a
// flat profile; the down phase then takes the feet and hips together. Following the flat profile's
// first bin instead, the synthetic dances at 120 BPM read count 0 +0.47 to +0.49 beat off.
TEST(rhythm_from_motion, a_root_at_one_height_leaves_the_phase_to_the_feet) {
  for (std::uint64_t seed : {3ULL, 5ULL, 7ULL}) {
    const synth_options so = four_phrases_from_2s(120.0, 60.0, seed);
    result<synth_dance> d = synthesize_dance(so);
    ASSERT_TRUE(d) << d.error().message;
    motion& m = d->dance;
    const std::size_t nc = m.skeleton.num_channels();
    std::size_t y = nc;
    for (std::uint32_t ch = m.skeleton.channel_begin[0]; ch < m.skeleton.channel_begin[0] + m.skeleton.channel_count[0]; ++ch)
      if (m.skeleton.channels[ch] == channel::y_position) y = ch;
    ASSERT_LT(y, nc) << "the synthetic root has a Yposition channel";
    for (std::size_t f = 1; f < m.num_frames; ++f) m.values[f * nc + y] = m.values[y];
    result<rhythm_estimate> r = estimate_rhythm(m);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_NEAR(r->bpm, 120.0, k_tempo_tolerance * 120.0) << "seed " << seed;
    const double c0 = (r->count0_s - so.start_s) / 0.5;
    EXPECT_LE(std::abs(c0), k_count0_beats) << "seed " << seed << ": count 0 " << c0 << " beats off";
  }
}

// The tempo vote end to end (vote_on_tempo, docs/tempo.md "Composed dances"): a dance whose
// legs and hips (their rotations and the root) come from a synthetic dance at 137 BPM and the rest
// of its body from one at 110 BPM. The hips' bounce (periodicity 0.8-0.9) carries the summed
// salience to 136 BPM; the speed minima and the Weight Effort, the sums over the whole body, both
// read ~110, so their family wins: the estimate is 110, and the note says which tempo the sum had.
// (Such a body has no single right tempo; the test pins the rule: whole-body cues that agree
// overrule the sum.)
TEST(rhythm_from_motion, whole_body_cues_overrule_the_summed_salience) {
  for (std::uint64_t seed : {2ULL, 3ULL}) {
    synth_options upper;
    upper.bpm = 110.0;
    upper.fps = 40.0;
    upper.start_s = 2.0;
    upper.jitter_deg = 1.0;
    upper.wobble_beats = 0.02;
    upper.choreography.num_phrases = 6;
    upper.choreography.seed = seed;
    synth_options lower = upper;
    lower.bpm = 137.0;
    lower.choreography.num_phrases = 8;
    lower.choreography.seed = seed + 100;
    result<synth_dance> a = synthesize_dance(upper), b = synthesize_dance(lower);
    ASSERT_TRUE(a && b);
    motion& m = a->dance;
    replace_joints(m, b->dance,
                   {role::hips, role::left_hip, role::left_knee, role::left_ankle, role::left_toe,
                    role::right_hip, role::right_knee, role::right_ankle, role::right_toe},
                   0);
    result<rhythm_estimate> r = estimate_rhythm(m);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_NEAR(r->bpm, 110.0, k_tempo_tolerance * 110.0) << "seed " << seed;
    double from = 0.0, to = 0.0;
    bool voted = false;
    for (const std::string& n : r->notes) {
      if (n.find("the whole-body cues agree on its family") == std::string::npos) continue;
      voted = std::sscanf(n.c_str(), "tempo %lf -> %lf BPM", &from, &to) == 2;
    }
    ASSERT_TRUE(voted) << "seed " << seed << ": no vote in the notes";
    EXPECT_NEAR(from, 137.0, k_tempo_tolerance * 137.0) << "seed " << seed << ": the summed salience's tempo";
    EXPECT_NEAR(to, 110.0, k_tempo_tolerance * 110.0) << "seed " << seed;
  }
}

// The real takes (skipped without ../shared): the Perfume trio dances one song at ~130 BPM and
// starts moving at ~2.5 s; the Bandai Namco dance-short take is also ~130 BPM.
struct real_take {
  const char* path;
  double min_bpm, max_bpm;
};
void PrintTo(const real_take& t, std::ostream* os) { *os << t.path; }
class real_dance : public ::testing::TestWithParam<real_take> {};
TEST_P(real_dance, about_130_bpm) {
  DANCECUT_REQUIRE_SHARED(path, GetParam().path);
  result<motion> m = read_bvh_file(path);
  ASSERT_TRUE(m) << m.error().message;
  result<rhythm_estimate> r = estimate_rhythm(*m);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_GE(r->bpm, GetParam().min_bpm);
  EXPECT_LE(r->bpm, GetParam().max_bpm);
}
INSTANTIATE_TEST_SUITE_P(takes, real_dance,
                         ::testing::Values(real_take{"perfume/aachan.bvh", 129.0, 131.0},
                                           real_take{"perfume/kashiyuka.bvh", 129.0, 131.0},
                                           real_take{"perfume/nocchi.bvh", 129.0, 131.0},
                                           real_take{"bandai_namco/dataset-1_dance-short_normal_001.bvh",
                                                     126.0, 132.0}),
                         [](const ::testing::TestParamInfo<real_take>& i) {
                           std::string n = std::filesystem::path(i.param.path).stem().string();
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

// Time-stretched takes (skipped without ../shared): a ~130 BPM take played faster or slower, by
// dividing its frame time, is a dance at 130 x the factor. nocchi at 150-165 BPM was read 4.2 %
// fast (160 -> 166.7): the off-beat check doubled a half tempo read 2.7 % fast, and the comb
// searched +-2 % around it. kashiyuka at 90 and 100 BPM was doubled by the feet (runs of steps
// half a beat apart) to a tempo no channel's salience supports.
struct stretched_take {
  const char* path;
  double bpm;  // the target tempo; the take dances at 130 BPM
};
void PrintTo(const stretched_take& t, std::ostream* os) { *os << t.path << " at " << t.bpm << " BPM"; }
class stretched_dance : public ::testing::TestWithParam<stretched_take> {};
TEST_P(stretched_dance, time_stretched_take_is_read_at_its_tempo) {
  DANCECUT_REQUIRE_SHARED(path, GetParam().path);
  result<motion> m = read_bvh_file(path);
  ASSERT_TRUE(m) << m.error().message;
  m->frame_time_s /= GetParam().bpm / 130.0;
  result<rhythm_estimate> r = estimate_rhythm(*m);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_NEAR(r->bpm, GetParam().bpm, 0.005 * GetParam().bpm);
}
INSTANTIATE_TEST_SUITE_P(takes, stretched_dance,
                         ::testing::Values(stretched_take{"perfume/nocchi.bvh", 150.0},
                                           stretched_take{"perfume/nocchi.bvh", 160.0},
                                           stretched_take{"perfume/nocchi.bvh", 165.0},
                                           stretched_take{"perfume/aachan.bvh", 160.0},
                                           stretched_take{"perfume/kashiyuka.bvh", 90.0},
                                           stretched_take{"perfume/kashiyuka.bvh", 100.0},
                                           stretched_take{"bandai_namco/dataset-1_dance-short_normal_001.bvh",
                                                          160.0}),
                         [](const ::testing::TestParamInfo<stretched_take>& i) {
                           std::string n = std::filesystem::path(i.param.path).stem().string() + "_" +
                                           std::to_string(static_cast<int>(i.param.bpm));
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

TEST(real_dance_start, perfume_trio_stands_still_until_about_2_5_s) {
  for (const char* name : {"perfume/aachan.bvh", "perfume/kashiyuka.bvh", "perfume/nocchi.bvh"}) {
    const std::filesystem::path p = testing::shared_data(name);
    if (p.empty()) GTEST_SKIP() << "shared data absent";
    result<motion> m = read_bvh_file(p);
    ASSERT_TRUE(m);
    result<rhythm_estimate> r = estimate_rhythm(*m);
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->dance_start_s, 2.55, 0.2) << name;
    // Count 0 at 2.70-2.75 s (docs/tempo.md; the paper's grid puts the first count near 2.8 s):
    // within 1/8 beat (58 ms) of 2.725 s.
    EXPECT_NEAR(r->count0_s, 2.725, 0.058) << name;
    EXPECT_GE(r->count0_s, r->dance_start_s - 0.1) << name;
    EXPECT_LE(r->count0_s, r->dance_start_s + 60.0 / r->bpm) << name;
  }
}

}  // namespace
}  // namespace dancecut
