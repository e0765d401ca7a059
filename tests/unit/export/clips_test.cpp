// Clip export on a synthetic dancer: one BVH per segment with the segment's frames (read back
// with the project's reader), index.json consistent with the files, --pad, --reroot and
// --include-reference-pose, and the refusals.
#include "dancecut/export/clips.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dancecut/bvh/reader.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/skeleton/forward_kinematics.h"
#include "dancecut/synth/dancer.h"
#include "segmented_dance.h"

namespace dancecut {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

using cut_input = testing::segmented_dance;

cut_input make_input(bool t_pose = true, int phrases = 3) {
  synth_options so;
  so.bpm = 120.0;
  so.start_s = 2.0;
  so.t_pose = t_pose;
  so.choreography.num_phrases = phrases;
  so.choreography.seed = 5;
  return testing::segmented_synth_dance(so, method::okada2015);
}

// A fresh folder under the test's temporary directory, removed at the end of the test.
struct temp_dir {
  fs::path path;
  temp_dir() {
    path = fs::temp_directory_path() / ("dancecut_clips_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
  }
  ~temp_dir() { fs::remove_all(path); }
};

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

TEST(clip_file_name, numbers_and_counts_are_zero_padded) {
  EXPECT_EQ(clip_file_name(3, 12, 16, 24), "seg03_c016-c024.bvh");
  EXPECT_EQ(clip_file_name(7, 120, 1016, 1024), "seg007_c1016-c1024.bvh");
  EXPECT_EQ(clip_file_name(1, 1, 0, 8), "seg01_c000-c008.bvh");
}

TEST(write_clips, one_file_per_segment_holding_exactly_its_frames) {
  const cut_input in = make_input();
  ASSERT_GE(in.seg.segments.size(), 3u);
  temp_dir dir;
  clip_source_info info{"synth.bvh", "given", "test", R"({"segment": {"beta_beats": 0.25}})"};
  auto clips = write_clips(dir.path, in.m, in.grid, in.seg, clip_options{}, info);
  ASSERT_TRUE(clips) << clips.error().message;
  ASSERT_EQ(clips->size(), in.seg.segments.size());
  const std::size_t nc = in.m.skeleton.num_channels();
  std::set<std::string> names;
  for (std::size_t i = 0; i < clips->size(); ++i) {
    const clip& c = (*clips)[i];
    const segment_span& sp = in.seg.segments[i];
    EXPECT_EQ(c.file_name, clip_file_name(i + 1, clips->size(), sp.start_count, sp.end_count));
    names.insert(c.file_name);
    auto back = read_bvh_file(dir.path / c.file_name);
    ASSERT_TRUE(back) << c.file_name << ": " << back.error().message;
    EXPECT_EQ(back->skeleton.names, in.m.skeleton.names);
    EXPECT_EQ(back->skeleton.parents, in.m.skeleton.parents);
    EXPECT_DOUBLE_EQ(back->frame_time_s, in.m.frame_time_s);
    ASSERT_EQ(back->num_frames, static_cast<std::size_t>(sp.end_frame - sp.start_frame + 1)) << c.file_name;
    for (std::size_t f = 0; f < back->num_frames; ++f) {
      const auto a = back->frame(f);
      const auto b = in.m.frame(static_cast<std::size_t>(sp.start_frame) + f);
      for (std::size_t k = 0; k < nc; ++k) ASSERT_EQ(a[k], b[k]) << c.file_name << " frame " << f << " channel " << k;
    }
  }
  EXPECT_EQ(names.size(), clips->size());
  // Consecutive clips meet on a shared frame: the last of one is the first of the next.
  for (std::size_t i = 1; i < clips->size(); ++i) {
    EXPECT_EQ((*clips)[i - 1].segment_last_frame, (*clips)[i].segment_first_frame);
  }

  // index.json describes the same clips.
  const json j = read_json(dir.path / "index.json");
  EXPECT_EQ(j["format"], "dancecut-clips");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["source"]["path"], "synth.bvh");
  EXPECT_EQ(j["source"]["frames"], in.m.num_frames);
  EXPECT_EQ(j["method"], "okada2015");
  EXPECT_DOUBLE_EQ(j["parameters"]["segment"]["beta_beats"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(j["tempo"]["bpm"].get<double>(), 120.0);
  ASSERT_EQ(j["clips"].size(), clips->size());
  for (std::size_t i = 0; i < clips->size(); ++i) {
    const json& e = j["clips"][i];
    const segment_span& sp = in.seg.segments[i];
    EXPECT_EQ(e["number"], i + 1);
    EXPECT_TRUE(fs::exists(dir.path / e["file"].get<std::string>()));
    EXPECT_EQ(e["counts"]["start"], sp.start_count);
    EXPECT_EQ(e["counts"]["end"], sp.end_count);
    EXPECT_EQ(e["counts"]["start_label"], in.grid.label(sp.start_count));
    EXPECT_EQ(e["frames"]["source_begin"], sp.start_frame);
    EXPECT_EQ(e["frames"]["source_end"], sp.end_frame + 1);
    EXPECT_EQ(e["frames"]["clip_frames"], sp.end_frame - sp.start_frame + 1);
    EXPECT_DOUBLE_EQ(e["times_s"]["start"].get<double>(), in.grid.time_s(sp.start_count));
    EXPECT_DOUBLE_EQ(e["times_s"]["end"].get<double>(), in.grid.time_s(sp.end_count));
    std::vector<std::string> cues;
    for (std::string_view n : cue_names(sp.cues)) cues.emplace_back(n);
    EXPECT_EQ(e["cues"].get<std::vector<std::string>>(), cues);
    EXPECT_TRUE(e["reroot"].is_null());
  }
}

TEST(write_clips, padding_adds_frames_each_side_but_never_the_reference_pose) {
  const cut_input in = make_input();
  clip_options o;
  o.pad_frames = 6;
  auto clips = plan_clips(in.m, in.grid, in.seg, o);
  ASSERT_TRUE(clips);
  for (const clip& c : *clips) {
    EXPECT_LE(c.pad_before, 6u);
    EXPECT_LE(c.pad_after, 6u);
    EXPECT_GE(c.source_frames.begin, 1u) << c.file_name << " starts in the T-pose frame";
    EXPECT_EQ(c.source_frames.begin + c.pad_before, static_cast<std::size_t>(c.segment_first_frame));
    EXPECT_EQ(c.source_frames.end, static_cast<std::size_t>(c.segment_last_frame) + 1 + c.pad_after);
    EXPECT_EQ(c.num_frames, c.source_frames.end - c.source_frames.begin);
    // Padding is only cut short at the ends of the motion.
    if (c.segment_first_frame >= 7) {
      EXPECT_EQ(c.pad_before, 6u);
    }
    if (static_cast<std::size_t>(c.segment_last_frame) + 6 < in.m.num_frames) {
      EXPECT_EQ(c.pad_after, 6u);
    }
  }
  const clip& last = clips->back();
  EXPECT_EQ(last.source_frames.end, std::min(in.m.num_frames, static_cast<std::size_t>(last.segment_last_frame) + 7));
}

TEST(write_clips, reference_pose_is_frame_zero_of_every_clip) {
  const cut_input in = make_input();
  temp_dir dir;
  clip_options o;
  o.include_reference_pose = true;
  auto clips = write_clips(dir.path, in.m, in.grid, in.seg, o, clip_source_info{});
  ASSERT_TRUE(clips) << clips.error().message;
  const auto tpose = in.m.frame(0);
  for (const clip& c : *clips) {
    auto back = read_bvh_file(dir.path / c.file_name);
    ASSERT_TRUE(back);
    ASSERT_EQ(back->num_frames, c.source_frames.end - c.source_frames.begin + 1);
    const auto f0 = back->frame(0);
    for (std::size_t k = 0; k < f0.size(); ++k) ASSERT_EQ(f0[k], tpose[k]) << c.file_name << " channel " << k;
    const auto f1 = back->frame(1);
    const auto src = in.m.frame(c.source_frames.begin);
    for (std::size_t k = 0; k < f1.size(); ++k) ASSERT_EQ(f1[k], src[k]) << c.file_name << " channel " << k;
    EXPECT_TRUE(detect_reference_pose(*back).present) << c.file_name;
  }
  const json j = read_json(dir.path / "index.json");
  EXPECT_EQ(j["clips"][0]["frames"]["reference_pose_frame"], 0);
  EXPECT_EQ(j["clips"][0]["frames"]["segment_first_in_clip"], 1);
}

TEST(write_clips, rerooted_clips_start_at_the_origin_facing_plus_z) {
  const cut_input in = make_input();
  temp_dir dir;
  clip_options o;
  o.reroot = true;
  auto clips = write_clips(dir.path, in.m, in.grid, in.seg, o, clip_source_info{});
  ASSERT_TRUE(clips) << clips.error().message;
  const body_roles roles = find_body_roles(in.m.skeleton);
  const int hips = roles[role::hips];
  ASSERT_GE(hips, 0);
  for (const clip& c : *clips) {
    ASSERT_TRUE(c.reroot);
    auto back = read_bvh_file(dir.path / c.file_name);
    ASSERT_TRUE(back);
    auto fk = forward_kinematics(*back, fk_options{0, back->num_frames, false});
    ASSERT_TRUE(fk);
    const Eigen::Vector3d h = fk->position(0, static_cast<std::size_t>(hips));
    EXPECT_NEAR(h.x(), 0.0, 1e-6) << c.file_name;
    EXPECT_NEAR(h.z(), 0.0, 1e-6) << c.file_name;
    auto face = facing_at(*back, 0, roles, axis::y);
    ASSERT_TRUE(face);
    EXPECT_NEAR((*face)[0], 0.0, 1e-6) << c.file_name;
    EXPECT_NEAR((*face)[2], 1.0, 1e-6) << c.file_name;
    // The move is rigid: the hips' height and the distance walked are kept.
    auto src_fk = forward_kinematics(in.m, fk_options{c.source_frames.begin, c.source_frames.end - c.source_frames.begin, false});
    ASSERT_TRUE(src_fk);
    const std::size_t last = back->num_frames - 1;
    const Eigen::Vector3d a0 = src_fk->position(0, static_cast<std::size_t>(hips));
    const Eigen::Vector3d a1 = src_fk->position(last, static_cast<std::size_t>(hips));
    const Eigen::Vector3d b1 = fk->position(last, static_cast<std::size_t>(hips));
    EXPECT_NEAR(b1.y(), a1.y(), 1e-6);
    EXPECT_NEAR((b1 - h).norm(), (a1 - a0).norm(), 1e-6) << c.file_name;
  }
  const json j = read_json(dir.path / "index.json");
  EXPECT_TRUE(j["options"]["reroot"].get<bool>());
  EXPECT_TRUE(j["clips"][0]["reroot"].is_object());
}

TEST(write_clips, refusals_say_what_is_wrong_and_write_nothing) {
  const cut_input no_tpose = make_input(false);
  clip_options o;
  o.include_reference_pose = true;
  auto r = plan_clips(no_tpose.m, no_tpose.grid, no_tpose.seg, o);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, error_code::usage);
  EXPECT_NE(r.error().message.find("reference pose"), std::string::npos) << r.error().message;

  const cut_input in = make_input();
  auto other = count_grid::from_tempo(120.0, 2.0, in.m.frame_time_s, in.m.num_frames + 1);
  ASSERT_TRUE(other);
  auto g = plan_clips(in.m, *other, in.seg, clip_options{});
  ASSERT_FALSE(g);
  EXPECT_EQ(g.error().code, error_code::value);

  temp_dir dir;
  fs::create_directories(dir.path);
  const fs::path blocker = dir.path / "file";
  std::ofstream(blocker) << "x";
  auto w = write_clips(blocker, in.m, in.grid, in.seg, clip_options{}, clip_source_info{});
  ASSERT_FALSE(w);
  EXPECT_EQ(w.error().code, error_code::io) << w.error().describe();
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator{}), 1);
}

}  // namespace
}  // namespace dancecut
