// The motion's novelty channels (include/dancecut/tempo/motion_novelty.h) on a synthetic dance.
#include "dancecut/tempo/motion_novelty.h"

#include <gtest/gtest.h>

#include <cstddef>

#include "dancecut/synth/dancer.h"

namespace dancecut {
namespace {

TEST(motion_signals, channels_come_in_the_order_of_their_kinds) {
  synth_options so;
  so.bpm = 120.0;
  so.fps = 60.0;
  so.choreography.num_phrases = 2;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d) << d.error().message;
  result<motion_signals> s = compute_motion_signals(d->dance);
  ASSERT_TRUE(s) << s.error().message;
  ASSERT_EQ(s->channels.size(), k_motion_channel_count);
  for (std::size_t i = 0; i < k_motion_channel_count; ++i) {
    EXPECT_EQ(s->channels[i].name, motion_channel_name(static_cast<motion_channel>(i))) << i;
    EXPECT_EQ(s->channels[i].values.size(), s->body_speed_height_per_s.size()) << i;
  }
  EXPECT_EQ(motion_channel_name(motion_channel::hip_bounce), "hip_bounce");
  EXPECT_FALSE(s->landing_times_s.empty());
}

}  // namespace
}  // namespace dancecut
