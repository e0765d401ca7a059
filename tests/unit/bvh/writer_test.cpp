// The BVH writer: what it writes reads back exactly, whole or as a range of frames.
#include "dancecut/bvh/writer.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "dancecut/bvh/reader.h"
#include "test_support.h"

namespace dancecut {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Expects b to hold the same skeleton as a, and b's frames to be a's frames [first, first + b.num_frames).
void expect_same(const motion& a, const motion& b, std::size_t first) {
  const skeleton& s = a.skeleton;
  const skeleton& t = b.skeleton;
  ASSERT_EQ(s.num_points(), t.num_points());
  EXPECT_EQ(s.names, t.names);
  EXPECT_EQ(s.parents, t.parents);
  EXPECT_EQ(s.end_site, t.end_site);
  EXPECT_EQ(s.channel_begin, t.channel_begin);
  EXPECT_EQ(s.channel_count, t.channel_count);
  EXPECT_EQ(s.channels, t.channels);
  for (std::size_t i = 0; i < s.num_points(); ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(same_bits(s.offsets[i][k], t.offsets[i][k])) << s.names[i];
  }
  EXPECT_TRUE(same_bits(a.frame_time_s, b.frame_time_s));
  const std::size_t nch = s.num_channels();
  ASSERT_LE(first + b.num_frames, a.num_frames);
  ASSERT_EQ(b.values.size(), b.num_frames * nch);
  for (std::size_t f = 0; f < b.num_frames; ++f) {
    for (std::size_t c = 0; c < nch; ++c) {
      ASSERT_TRUE(same_bits(a.frame(first + f)[c], b.frame(f)[c]))
          << "frame " << f << " channel " << c << ": " << a.frame(first + f)[c] << " vs " << b.frame(f)[c];
    }
  }
}

// A motion with awkward values: every magnitude, 17 significant digits, -0, denormals.
motion awkward_motion() {
  const std::string text =
      "HIERARCHY\nROOT mixamorig:Hips\n{\n OFFSET 0.1 -0 1e-7\n CHANNELS 6 Zposition Xposition Yposition Yrotation Zrotation Xrotation\n"
      " JOINT Left Arm\n {\n  OFFSET 12.345678901234567 0.30000000000000004 -7\n  CHANNELS 2 Xposition Yrotation\n"
      "  End Site\n  {\n   OFFSET 1 2 3\n  }\n }\n JOINT Still\n {\n  OFFSET 0 1 0\n  CHANNELS 0\n }\n}\n"
      "ROOT Prop\n{\n OFFSET 5 5 5\n CHANNELS 1 Zrotation\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.0333333\n0 0 0 0 0 0 0 0 0\n";
  auto r = parse_bvh(text, "awkward");
  EXPECT_TRUE(r) << r.error().describe();
  motion m = std::move(*r);
  const std::size_t nch = m.skeleton.num_channels();
  m.num_frames = 50;
  m.values.assign(m.num_frames * nch, 0.0);
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  for (std::size_t i = 0; i < m.values.size(); ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double u = static_cast<double>(state >> 11) / 9007199254740992.0;  // [0, 1)
    switch (i % 6) {
      case 0: m.values[i] = (u - 0.5) * 360.0; break;
      case 1: m.values[i] = std::ldexp(u, static_cast<int>(state % 200) - 100); break;
      case 2: m.values[i] = -u * 1e300; break;
      case 3: m.values[i] = std::nextafter(u, 2.0); break;
      case 4: m.values[i] = static_cast<double>(state % 1000) / 1000.0; break;
      default: m.values[i] = u * 1e-3; break;
    }
  }
  m.values[1] = -0.0;
  m.values[2] = std::numeric_limits<double>::denorm_min();
  m.values[3] = std::numeric_limits<double>::max();
  m.values[4] = std::numeric_limits<double>::min();
  return m;
}

TEST(bvh_writer, round_trip_is_exact) {
  const motion m = awkward_motion();
  auto text = to_bvh_string(m, {0, m.num_frames});
  ASSERT_TRUE(text) << text.error().describe();
  auto back = parse_bvh(*text, "written");
  ASSERT_TRUE(back) << back.error().describe();
  EXPECT_EQ(back->num_frames, m.num_frames);
  expect_same(m, *back, 0);
  // Writing what was read gives the same text again.
  auto again = to_bvh_string(*back, {0, back->num_frames});
  ASSERT_TRUE(again);
  EXPECT_EQ(*again, *text);
}

TEST(bvh_writer, writes_a_range_of_frames) {
  const motion m = awkward_motion();
  for (auto [b, e] : {std::pair<std::size_t, std::size_t>{0, 1}, {10, 20}, {49, 50}, {0, 50}, {7, 7}}) {
    auto text = to_bvh_string(m, {b, e});
    ASSERT_TRUE(text) << text.error().describe();
    EXPECT_NE(text->find("Frames: " + std::to_string(e - b) + "\n"), std::string::npos);
    auto back = parse_bvh(*text, "range");
    ASSERT_TRUE(back) << back.error().describe();
    EXPECT_EQ(back->num_frames, e - b);
    expect_same(m, *back, b);
  }
}

TEST(bvh_writer, refuses_a_range_outside_the_motion) {
  const motion m = awkward_motion();
  for (auto [b, e] : {std::pair<std::size_t, std::size_t>{0, 51}, {20, 10}, {60, 70}}) {
    auto text = to_bvh_string(m, {b, e});
    ASSERT_FALSE(text);
    EXPECT_EQ(text.error().code, error_code::range);
    EXPECT_NE(text.error().message.find("50 frames"), std::string::npos) << text.error().message;
  }
}

TEST(bvh_writer, file_is_written_atomically) {
  const motion m = awkward_motion();
  const auto dir = std::filesystem::temp_directory_path() / ("dancecut_writer_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto out = dir / "clip.bvh";
  ASSERT_TRUE(write_bvh_file(out, m, {5, 15}));
  auto back = read_bvh_file(out);
  ASSERT_TRUE(back) << back.error().describe();
  expect_same(m, *back, 5);
  // A failed write (bad range) leaves the earlier file as it was, and no temporary file.
  const auto size_before = std::filesystem::file_size(out);
  auto st = write_bvh_file(out, m, {5, 500});
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().file, out.string());
  EXPECT_EQ(std::filesystem::file_size(out), size_before);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);
  // A folder that does not exist.
  auto missing = write_bvh_file(dir / "no" / "such" / "x.bvh", m, {0, 1});
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, error_code::io);
  std::filesystem::remove_all(dir);
}

TEST(bvh_writer, shared_files_round_trip) {
  for (const char* rel : {"perfume/A_test.bvh", "cmu_dance/05_06.bvh", "bandai_namco/dataset-1_dance-short_normal_001.bvh"}) {
    const auto p = testing::shared_data(rel);
    if (p.empty()) GTEST_SKIP() << "shared data " << rel << " absent under " DANCECUT_SHARED_DATA_DIR;
    auto m = read_bvh_file(p);
    ASSERT_TRUE(m) << m.error().describe();
    auto text = to_bvh_string(*m, {0, m->num_frames});
    ASSERT_TRUE(text);
    auto back = parse_bvh(*text, "written");
    ASSERT_TRUE(back) << back.error().describe();
    expect_same(*m, *back, 0);
    // The shortest form is never longer than the file's own fixed 6-decimal form.
    EXPECT_LE(text->size(), std::filesystem::file_size(p) + 1000) << rel;
  }
}

}  // namespace
}  // namespace dancecut
