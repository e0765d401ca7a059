// The BVH reader: every feature real files use, and a located error for every malformed case.
#include "dancecut/bvh/reader.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.h"

namespace dancecut {
namespace {

// A two-joint skeleton with `rows` appended after "Frames:".
std::string small_bvh(const std::string& frames_line, const std::string& rows) {
  return "HIERARCHY\n"
         "ROOT Hips\n"
         "{\n"
         "  OFFSET 0 0 0\n"
         "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
         "  JOINT Spine\n"
         "  {\n"
         "    OFFSET 0 10 0\n"
         "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
         "    End Site\n"
         "    {\n"
         "      OFFSET 0 5 0\n"
         "    }\n"
         "  }\n"
         "}\n"
         "MOTION\n" +
         frames_line + "\nFrame Time: 0.04\n" + rows;  // rows start at line 19
}

const std::string k_two_rows = "1 2 3 4 5 6 7 8 9\n-1 -2 -3 -4 -5 -6 -7 -8 -9\n";

error parse_error(const std::string& text) {
  auto r = parse_bvh(text, "t.bvh");
  EXPECT_FALSE(r) << "expected an error";
  if (r) return {};
  return r.error();
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(bvh_reader, reads_a_small_file) {
  auto r = parse_bvh(small_bvh("Frames: 2", k_two_rows), "t.bvh");
  ASSERT_TRUE(r) << r.error().describe();
  const motion& m = *r;
  EXPECT_EQ(m.source, "t.bvh");
  EXPECT_EQ(m.num_frames, 2u);
  EXPECT_DOUBLE_EQ(m.frame_time_s, 0.04);
  EXPECT_DOUBLE_EQ(m.fps(), 25.0);
  ASSERT_EQ(m.skeleton.num_points(), 3u);
  EXPECT_EQ(m.skeleton.num_joints(), 2u);
  EXPECT_EQ(m.skeleton.names[0], "Hips");
  EXPECT_EQ(m.skeleton.names[1], "Spine");
  EXPECT_EQ(m.skeleton.names[2], "Spine_End");
  EXPECT_EQ(m.skeleton.parents, (std::vector<int>{-1, 0, 1}));
  EXPECT_EQ(m.skeleton.end_site[2], 1);
  EXPECT_EQ(m.skeleton.offsets[1][1], 10.0);
  EXPECT_EQ(m.skeleton.offsets[2][1], 5.0);
  ASSERT_EQ(m.skeleton.num_channels(), 9u);
  EXPECT_EQ(m.skeleton.channel_begin[1], 6u);
  EXPECT_EQ(m.skeleton.channel_count[2], 0u);
  EXPECT_EQ(m.skeleton.channels[3], channel::z_rotation);
  ASSERT_EQ(m.values.size(), 18u);
  for (std::size_t c = 0; c < 9; ++c) {
    EXPECT_EQ(m.frame(0)[c], static_cast<double>(c + 1));
    EXPECT_EQ(m.frame(1)[c], -static_cast<double>(c + 1));
  }
}

TEST(bvh_reader, keywords_in_any_letter_case) {
  const std::string text =
      "hierarchy\nroot Hips\n{\n offset 0 0 0\n channels 3 XPOSITION yposition ZPosition\n"
      " joint A\n {\n  OFFSET 1 0 0\n  CHANNELS 1 xROTATION\n  end site\n  {\n   OFFSET 1 0 0\n  }\n }\n"
      " JoInT B\n {\n  Offset 0 1 0\n  END SITE\n  {\n   OFFSET 0 1 0\n  }\n }\n}\n"
      "motion\nframes: 1\nframe time: 0.5\n1 2 3 4\n";
  auto r = parse_bvh(text);
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_EQ(r->skeleton.num_points(), 5u);
  EXPECT_EQ(r->skeleton.num_channels(), 4u);
  EXPECT_EQ(r->skeleton.channels[3], channel::x_rotation);
  EXPECT_EQ(r->skeleton.channel_count[3], 0u);  // B has no CHANNELS line: 0 channels
  EXPECT_EQ(r->frame(0)[3], 4.0);
}

TEST(bvh_reader, several_roots) {
  const std::string text =
      "HIERARCHY\nROOT A\n{\n OFFSET 1 0 0\n CHANNELS 1 Xposition\n End Site\n {\n  OFFSET 0 1 0\n }\n}\n"
      "ROOT B\n{\n OFFSET 2 0 0\n CHANNELS 2 Yposition Zrotation\n JOINT C\n {\n  OFFSET 0 0 1\n  CHANNELS 0\n }\n}\n"
      "MOTION\nFrames: 2\nFrame Time: 0.01\n1 2 3\n4 5 6\n";
  auto r = parse_bvh(text);
  ASSERT_TRUE(r) << r.error().describe();
  const skeleton& s = r->skeleton;
  EXPECT_EQ(s.parents, (std::vector<int>{-1, 0, -1, 2}));
  EXPECT_EQ(s.names[2], "B");
  EXPECT_EQ(s.channel_begin[2], 1u);
  EXPECT_EQ(s.channel_count[3], 0u);
  EXPECT_EQ(r->frame(1)[2], 6.0);
}

TEST(bvh_reader, zero_to_six_channels_in_any_order_on_any_joint) {
  // Every joint carries a different count and order; position channels on non-root joints, as
  // in the Bandai Namco files (6 on every joint); rotation orders mixed in one file.
  const std::string text =
      "HIERARCHY\nROOT R\n{\n OFFSET 0 0 0\n CHANNELS 0\n"
      " JOINT A\n {\n  OFFSET 0 1 0\n  CHANNELS 6 Zrotation Yposition Xrotation Zposition Yrotation Xposition\n"
      "  JOINT B\n  {\n   OFFSET 0 1 0\n   CHANNELS 1 Yrotation\n"
      "   JOINT C\n   {\n    OFFSET 0 1 0\n    CHANNELS 2 Xposition Zrotation\n"
      "    JOINT D\n    {\n     OFFSET 0 1 0\n     CHANNELS 4 Xrotation Yrotation Zrotation Yposition\n"
      "     JOINT E\n     {\n      OFFSET 0 1 0\n      CHANNELS 5 Yrotation Zrotation Xrotation Zposition Xposition\n"
      "      End Site\n      {\n       OFFSET 0 1 0\n      }\n     }\n    }\n   }\n  }\n }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.1\n"
      "1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18\n";
  auto r = parse_bvh(text);
  ASSERT_TRUE(r) << r.error().describe();
  const skeleton& s = r->skeleton;
  EXPECT_EQ(s.num_channels(), 18u);
  EXPECT_EQ(std::vector<int>(s.channel_count.begin(), s.channel_count.end()), (std::vector<int>{0, 6, 1, 2, 4, 5, 0}));
  EXPECT_EQ(s.channels[0], channel::z_rotation);
  EXPECT_EQ(s.channels[1], channel::y_position);
  EXPECT_EQ(s.channels[5], channel::x_position);
  EXPECT_EQ(s.channels[6], channel::y_rotation);
  EXPECT_EQ(s.channels[17], channel::x_position);
  EXPECT_EQ(r->frame(0)[17], 18.0);
}

TEST(bvh_reader, any_float_syntax) {
  const std::string rows = "1e2 +1.5 .5 -.5 5. 1E-3 +.25e+1 -0 0.000000 1.7976931348623157e308\n"
                           "123456789012345678901234567890 0.1 -2.5e-3 4.9e-324 0.30000000000000004 1e-310 "
                           "12345.678901234567 +0 00012 -7\n";
  std::string text = "HIERARCHY\nROOT A\n{\n OFFSET +1e1 .5 -0.5E0\n CHANNELS 4 Xposition Yposition Zposition Zrotation\n"
                     " JOINT B\n {\n  OFFSET 0 0 0\n  CHANNELS 6 Xrotation Yrotation Zrotation Xposition Yposition Zposition\n"
                     " }\n}\nMOTION\nFrames: 2\nFrame Time: 4e-2\n" + rows;
  auto r = parse_bvh(text);
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_EQ(r->skeleton.offsets[0][0], 10.0);
  EXPECT_EQ(r->skeleton.offsets[0][1], 0.5);
  EXPECT_EQ(r->skeleton.offsets[0][2], -0.5);
  EXPECT_EQ(r->frame_time_s, 0.04);
  const std::vector<double> want0 = {100.0, 1.5, 0.5, -0.5, 5.0, 0.001, 2.5, -0.0, 0.0, 1.7976931348623157e308};
  const std::vector<double> want1 = {123456789012345678901234567890.0, 0.1, -0.0025, 4.9e-324, 0.30000000000000004,
                                     1e-310, 12345.678901234567, 0.0, 12.0, -7.0};
  for (std::size_t c = 0; c < 10; ++c) {
    EXPECT_EQ(r->frame(0)[c], want0[c]) << "column " << c;
    EXPECT_EQ(r->frame(1)[c], want1[c]) << "column " << c;
  }
  EXPECT_TRUE(std::signbit(r->frame(0)[7]));  // "-0" keeps its sign
}

TEST(bvh_reader, fast_path_agrees_with_from_chars) {
  // Plain decimals take a fast path; it must give the correctly rounded double every time.
  std::uint64_t state = 88172645463325252ull;
  auto next = [&] {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  std::string rows;
  std::vector<std::string> tokens;
  for (int i = 0; i < 3000; ++i) {
    const int int_digits = static_cast<int>(next() % 8);
    const int frac_digits = static_cast<int>(next() % 17);
    std::string t = (next() % 2) ? "-" : "";
    for (int d = 0; d < int_digits; ++d) t += static_cast<char>('0' + next() % 10);
    if (int_digits == 0) t += '0';
    if (frac_digits > 0) {
      t += '.';
      for (int d = 0; d < frac_digits; ++d) t += static_cast<char>('0' + next() % 10);
    }
    tokens.push_back(t);
    rows += t + "\n";
  }
  const std::string text = "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 1 Xposition\n}\nMOTION\nFrames: 3000\n"
                           "Frame Time: 0.01\n" + rows;
  auto r = parse_bvh(text);
  ASSERT_TRUE(r) << r.error().describe();
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const double want = std::strtod(tokens[i].c_str(), nullptr);
    ASSERT_EQ(r->values[i], want) << tokens[i];
  }
}

TEST(bvh_reader, crlf_bom_tabs_blank_and_trailing_lines) {
  std::string text = "\xEF\xBB\xBFHIERARCHY\r\n\r\nROOT\tHips\r\n{\r\n\tOFFSET\t0\t0\t0\t\r\n"
                     "\tCHANNELS 3\tXposition Yposition\tZposition \r\n\r\n\tEnd Site\r\n\t{\r\n\t\tOFFSET 0 1 0\r\n\t}\r\n"
                     "}\r\n   \r\nMOTION\r\nFrames:\t2\r\nFrame Time:\t0.0333333\r\n\t1\t2 3 \r\n\r\n  4 5\t6\r\n\r\n  \r\n\t\n";
  auto r = parse_bvh(text);
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_EQ(r->skeleton.names[0], "Hips");
  EXPECT_EQ(r->num_frames, 2u);
  EXPECT_EQ(r->frame_time_s, 0.0333333);
  EXPECT_EQ(r->frame(1)[2], 6.0);
  // Without a final line end too.
  text = small_bvh("Frames: 2", "1 2 3 4 5 6 7 8 9\r\n-1 -2 -3 -4 -5 -6 -7 -8 -9");
  auto r2 = parse_bvh(text);
  ASSERT_TRUE(r2) << r2.error().describe();
  EXPECT_EQ(r2->frame(1)[8], -9.0);
}

TEST(bvh_reader, names_with_colons_and_spaces) {
  const std::string text =
      "HIERARCHY\nROOT mixamorig:Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xrotation Yrotation Zrotation\n"
      " JOINT Left Upper Arm (twist)  \n {\n  OFFSET 1 0 0\n  CHANNELS 1 Zrotation\n }\n"
      " JOINT Character1_Spine{\n  OFFSET 0 1 0\n  CHANNELS 0\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3 4\n";
  auto r = parse_bvh(text);
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_EQ(r->skeleton.names[0], "mixamorig:Hips");
  EXPECT_EQ(r->skeleton.names[1], "Left Upper Arm (twist)");
  EXPECT_EQ(r->skeleton.names[2], "Character1_Spine");
  EXPECT_EQ(r->skeleton.find("Left Upper Arm (twist)"), 1);
}

TEST(bvh_reader, zero_frames_reads_fine) {
  auto r = parse_bvh(small_bvh("Frames: 0", ""), "t.bvh");
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_EQ(r->num_frames, 0u);
  EXPECT_TRUE(r->values.empty());
  EXPECT_EQ(r->duration_s(), 0.0);
  EXPECT_EQ(r->skeleton.num_points(), 3u);
  // Blank lines after the header do not count as rows.
  auto r2 = parse_bvh(small_bvh("Frames: 0", "\n  \n\n"), "t.bvh");
  ASSERT_TRUE(r2) << r2.error().describe();
  EXPECT_EQ(r2->num_frames, 0u);
}

TEST(bvh_reader, parallel_parse_gives_identical_values_and_errors) {
  std::string rows;
  const int n = 4000;
  for (int f = 0; f < n; ++f) {
    for (int c = 0; c < 9; ++c) rows += std::to_string(f) + "." + std::to_string(c * 37 % 100) + (c < 8 ? " " : "\n");
    if (f % 500 == 7) rows += "\n";  // a blank line now and then
  }
  const std::string text = small_bvh("Frames: " + std::to_string(n), rows);
  auto one = parse_bvh(text, "t.bvh", {1, 0});
  ASSERT_TRUE(one) << one.error().describe();
  for (unsigned threads : {2u, 3u, 7u}) {
    auto many = parse_bvh(text, "t.bvh", {threads, 0});
    ASSERT_TRUE(many) << many.error().describe();
    ASSERT_EQ(many->num_frames, static_cast<std::size_t>(n));
    EXPECT_EQ(many->values, one->values) << threads << " threads";
  }
  // An error near the end is reported at the same line whatever the thread count.
  std::string bad = text;
  const auto pos = bad.rfind("3999.0");
  ASSERT_NE(pos, std::string::npos);
  bad.replace(pos, 6, "39x9.0");
  auto e1 = parse_bvh(bad, "t.bvh", {1, 0});
  auto e2 = parse_bvh(bad, "t.bvh", {2, 0});
  ASSERT_FALSE(e1);
  ASSERT_FALSE(e2);
  EXPECT_EQ(e1.error().line, e2.error().line);
  EXPECT_EQ(e1.error().column, e2.error().column);
  EXPECT_EQ(e1.error().message, e2.error().message);
  const int blank_lines = n / 500;
  EXPECT_EQ(e1.error().line, 19 + 3999 + blank_lines);
  EXPECT_TRUE(contains(e1.error().message, "frame 3999")) << e1.error().message;
}

TEST(bvh_reader, reads_a_file_from_disk) {
  auto r = read_bvh_file(testing::test_data("perfume_like.bvh"));
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_EQ(r->skeleton.num_points(), 25u);  // 20 joints + 5 End Sites
  EXPECT_EQ(r->num_frames, 40u);
  auto missing = read_bvh_file("/nonexistent/x.bvh");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, error_code::io);
  EXPECT_EQ(missing.error().file, "/nonexistent/x.bvh");
  EXPECT_TRUE(contains(missing.error().message, "cannot open"));
  auto folder = read_bvh_file(DANCECUT_TEST_DATA_DIR);
  ASSERT_FALSE(folder);
  EXPECT_TRUE(contains(folder.error().message, "folder"));
}

TEST(bvh_reader, shared_files_read_with_their_frame_counts) {
  struct want {
    const char* path;
    std::size_t frames;
    std::size_t points;
    std::size_t channels;
  };
  const want files[] = {
      {"perfume/A_test.bvh", 1300, 28, 72},   {"perfume/aachan.bvh", 2820, 28, 72},
      {"cmu_dance/05_02.bvh", 1124, 38, 96},  {"bandai_namco/dataset-1_dance-short_normal_001.bvh", 1901, 27, 132},
  };
  for (const auto& w : files) {
    const auto p = testing::shared_data(w.path);
    if (p.empty()) GTEST_SKIP() << "shared data " << w.path << " absent under " DANCECUT_SHARED_DATA_DIR;
    auto r = read_bvh_file(p);
    ASSERT_TRUE(r) << r.error().describe();
    EXPECT_EQ(r->num_frames, w.frames) << w.path;
    EXPECT_EQ(r->skeleton.num_points(), w.points) << w.path;
    EXPECT_EQ(r->skeleton.num_channels(), w.channels) << w.path;
    EXPECT_EQ(r->values.size(), w.frames * w.channels);
  }
}

// ---- errors ---------------------------------------------------------------------------------

TEST(bvh_reader_errors, empty_file) {
  for (const std::string& text : {std::string(), std::string("\xEF\xBB\xBF"), std::string("  \n\n\t\r\n")}) {
    const error e = parse_error(text);
    EXPECT_EQ(e.file, "t.bvh");
    EXPECT_EQ(e.line, 1);
    EXPECT_TRUE(contains(e.message, "empty file")) << e.message;
    EXPECT_TRUE(contains(e.describe(), "t.bvh:1")) << e.describe();
  }
}

TEST(bvh_reader_errors, binary_junk) {
  std::string junk;
  for (int i = 0; i < 512; ++i) junk += static_cast<char>((i * 131 + 7) % 256);
  const error e = parse_error(junk);
  EXPECT_EQ(e.line, 1);
  EXPECT_TRUE(contains(e.message, "expected 'HIERARCHY'")) << e.message;
  EXPECT_TRUE(contains(e.message, "\\x")) << "non-printable bytes are escaped: " << e.message;
  EXPECT_LT(e.message.size(), 300u);
  // Junk in the MOTION block.
  const error e2 = parse_error(small_bvh("Frames: 2", "1 2 3 4 5 6 7 8 9\n\x01\x02\xff\xfe 1 2\n"));
  EXPECT_EQ(e2.line, 20);
  EXPECT_EQ(e2.column, 1);
  EXPECT_TRUE(contains(e2.message, "frame 1: expected a number")) << e2.message;
  // NUL bytes.
  const error e3 = parse_error(small_bvh("Frames: 1", std::string("1 2 3\0 4 5 6 7 8 9\n", 19)));
  EXPECT_EQ(e3.line, 19);
  EXPECT_EQ(e3.column, 6);
}

TEST(bvh_reader_errors, truncated_hierarchy) {
  const std::string full = small_bvh("Frames: 2", k_two_rows);
  // Cut in the middle of the Spine block (after line 8, its OFFSET).
  std::size_t cut = 0;
  for (int line = 0; line < 8; ++line) cut = full.find('\n', cut) + 1;
  error e = parse_error(full.substr(0, cut));
  EXPECT_EQ(e.line, 8);
  EXPECT_TRUE(contains(e.message, "truncated hierarchy")) << e.message;
  EXPECT_TRUE(contains(e.message, "'Spine'")) << e.message;
  // Cut right after a JOINT line, before its '{'.
  e = parse_error("HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n JOINT Spine\n");
  EXPECT_EQ(e.line, 5);
  EXPECT_TRUE(contains(e.message, "truncated hierarchy")) << e.message;
  // Only the HIERARCHY line.
  e = parse_error("HIERARCHY\n");
  EXPECT_TRUE(contains(e.message, "no ROOT")) << e.message;
  // A complete hierarchy and no MOTION.
  e = parse_error("HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n}\n");
  EXPECT_EQ(e.line, 5);
  EXPECT_TRUE(contains(e.message, "MOTION")) << e.message;
  // MOTION and nothing after it.
  e = parse_error("HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n}\nMOTION\n");
  EXPECT_EQ(e.line, 6);
  EXPECT_TRUE(contains(e.message, "Frames")) << e.message;
  e = parse_error("HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n}\nMOTION\nFrames: 3\n");
  EXPECT_EQ(e.line, 7);
  EXPECT_TRUE(contains(e.message, "Frame Time")) << e.message;
  // A joint without OFFSET.
  e = parse_error("HIERARCHY\nROOT A\n{\n CHANNELS 1 Xposition\n JOINT B\n {\n }\n}\nMOTION\nFrames: 0\nFrame Time: 1\n");
  EXPECT_EQ(e.line, 2);
  EXPECT_TRUE(contains(e.message, "no OFFSET")) << e.message;
}

TEST(bvh_reader_errors, unbalanced_braces) {
  // One '}' too few: MOTION arrives with Spine still open.
  std::string text = small_bvh("Frames: 2", k_two_rows);
  text.erase(text.find("  }\n}\nMOTION"), 4);
  error e = parse_error(text);
  EXPECT_EQ(e.line, 15);  // the MOTION line
  EXPECT_EQ(e.column, 1);
  EXPECT_TRUE(contains(e.message, "unbalanced braces")) << e.message;
  EXPECT_TRUE(contains(e.message, "'Hips'")) << e.message;
  // One '}' too many.
  text = small_bvh("Frames: 2", k_two_rows);
  text.insert(text.find("MOTION"), "}\n");
  e = parse_error(text);
  EXPECT_EQ(e.line, 16);
  EXPECT_EQ(e.column, 1);
  EXPECT_TRUE(contains(e.message, "unbalanced braces")) << e.message;
  // A stray '{'.
  e = parse_error("HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n {\n}\n");
  EXPECT_EQ(e.line, 5);
  EXPECT_EQ(e.column, 2);
}

TEST(bvh_reader_errors, unknown_channel) {
  std::string text = small_bvh("Frames: 2", k_two_rows);
  text.replace(text.find("CHANNELS 3 Zrotation Xrotation"), 30, "CHANNELS 3 Zrotation Xrotaton");
  const error e = parse_error(text);
  EXPECT_EQ(e.line, 9);
  EXPECT_EQ(e.column, 26);
  EXPECT_TRUE(contains(e.message, "unknown channel 'Xrotaton'")) << e.message;
  EXPECT_TRUE(contains(e.message, "expected Xposition")) << e.message;
}

TEST(bvh_reader_errors, channels_count_mismatch) {
  std::string text = small_bvh("Frames: 2", k_two_rows);
  text.replace(text.find("CHANNELS 3"), 10, "CHANNELS 4");
  error e = parse_error(text);
  EXPECT_EQ(e.line, 9);
  EXPECT_EQ(e.column, 14);
  EXPECT_TRUE(contains(e.message, "says 4 but lists 3")) << e.message;
  text = small_bvh("Frames: 2", k_two_rows);
  text.replace(text.find("CHANNELS 3"), 10, "CHANNELS 7");
  e = parse_error(text);
  EXPECT_TRUE(contains(e.message, "0 to 6")) << e.message;
  text = small_bvh("Frames: 2", k_two_rows);
  text.replace(text.find("CHANNELS 3 Zrotation Xrotation"), 30, "CHANNELS 3 Zrotation Zrotation");
  e = parse_error(text);
  EXPECT_TRUE(contains(e.message, "listed twice")) << e.message;
}

TEST(bvh_reader_errors, frames_count_differs_from_rows) {
  error e = parse_error(small_bvh("Frames: 3", k_two_rows));
  EXPECT_EQ(e.line, 17);
  EXPECT_TRUE(contains(e.message, "Frames: 3")) << e.message;
  EXPECT_TRUE(contains(e.message, " 2 row")) << e.message;
  e = parse_error(small_bvh("Frames: 1", k_two_rows));
  EXPECT_EQ(e.line, 17);
  EXPECT_TRUE(contains(e.message, "Frames: 1")) << e.message;
  EXPECT_TRUE(contains(e.message, " 2 row")) << e.message;
  // A huge count does not allocate for it.
  e = parse_error(small_bvh("Frames: 999999999999", k_two_rows));
  EXPECT_TRUE(contains(e.message, "999999999999")) << e.message;
  e = parse_error(small_bvh("Frames: many", k_two_rows));
  EXPECT_EQ(e.line, 17);
  EXPECT_EQ(e.column, 9);
  EXPECT_TRUE(contains(e.message, "whole number")) << e.message;
  e = parse_error(small_bvh("Frames: -2", k_two_rows));
  EXPECT_EQ(e.line, 17);
}

TEST(bvh_reader_errors, short_and_long_rows) {
  error e = parse_error(small_bvh("Frames: 2", "1 2 3 4 5 6 7 8 9\n1 2 3 4 5 6 7 8\n"));
  EXPECT_EQ(e.line, 20);
  EXPECT_TRUE(contains(e.message, "frame 1 has 8 value(s), expected 9")) << e.message;
  e = parse_error(small_bvh("Frames: 2", "1 2 3 4 5 6 7 8 9 10 11\n1 2 3 4 5 6 7 8 9\n"));
  EXPECT_EQ(e.line, 19);
  EXPECT_TRUE(contains(e.message, "frame 0 has 11 value(s), expected 9")) << e.message;
  // A number glued to junk.
  e = parse_error(small_bvh("Frames: 2", "1 2 3 4 5 6 7 8 9\n1 2 3 4x 5 6 7 8 9\n"));
  EXPECT_EQ(e.line, 20);
  EXPECT_EQ(e.column, 8);
  EXPECT_TRUE(contains(e.message, "'x'")) << e.message;
  // A '+-' or a lone sign is not a number.
  for (const char* bad : {"+-1", "-", "+", ".", "--1", "++1", "e5"}) {
    e = parse_error(small_bvh("Frames: 1", std::string("1 2 ") + bad + " 4 5 6 7 8 9\n"));
    EXPECT_EQ(e.line, 19) << bad;
    EXPECT_EQ(e.column, 5) << bad << ": " << e.message;
    EXPECT_TRUE(contains(e.message, "expected a number")) << e.message;
  }
  // Junk glued after a number is reported where the junk starts.
  for (auto [bad, column] : {std::pair{"1..2", 7}, std::pair{"1e", 6}, std::pair{"0x10", 6}, std::pair{"2-3", 6}}) {
    e = parse_error(small_bvh("Frames: 1", std::string("1 2 ") + bad + " 4 5 6 7 8 9\n"));
    EXPECT_EQ(e.line, 19) << bad;
    EXPECT_EQ(e.column, column) << bad << ": " << e.message;
  }
}

TEST(bvh_reader_errors, nan_and_inf) {
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "Infinity", "1e999", "-1e400"}) {
    error e = parse_error(small_bvh("Frames: 2", std::string("1 2 3 4 5 6 7 8 9\n1 2 3 ") + bad + " 5 6 7 8 9\n"));
    EXPECT_EQ(e.code, error_code::value) << bad;
    EXPECT_EQ(e.line, 20) << bad;
    EXPECT_EQ(e.column, 7) << bad;
    EXPECT_TRUE(contains(e.message, "not a finite number")) << e.message;
  }
  std::string text = small_bvh("Frames: 2", k_two_rows);
  text.replace(text.find("OFFSET 0 10 0"), 13, "OFFSET 0 nan 0");
  const error e = parse_error(text);
  EXPECT_EQ(e.line, 8);
  EXPECT_EQ(e.column, 14);
  // A value too small for a double is 0, not an error.
  auto r = parse_bvh(small_bvh("Frames: 1", "1e-400 2 3 4 5 6 7 8 9\n"));
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_EQ(r->frame(0)[0], 0.0);
}

TEST(bvh_reader_errors, frame_time_not_positive) {
  for (const char* bad : {"0", "-0.04", "0.0", "nan", "inf", "", "fast"}) {
    std::string text = small_bvh("Frames: 2", k_two_rows);
    text.replace(text.find("0.04"), 4, bad);
    const error e = parse_error(text);
    EXPECT_EQ(e.line, 18) << bad;
    EXPECT_TRUE(contains(e.message, "Frame Time")) << e.message;
  }
  std::string text = small_bvh("Frames: 2", k_two_rows);
  text.replace(text.find("0.04"), 4, "-0.04");
  const error e = parse_error(text);
  EXPECT_EQ(e.code, error_code::value);
  EXPECT_EQ(e.column, 13);
  EXPECT_TRUE(contains(e.message, "positive")) << e.message;
}

TEST(bvh_reader_errors, channels_without_joints_accept_no_values) {
  // A hierarchy without any channel has empty rows; values there are an error, not ignored.
  const std::string head = "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n";
  auto ok = parse_bvh(head + "\n\n");
  ASSERT_TRUE(ok) << ok.error().describe();
  EXPECT_EQ(ok->num_frames, 2u);
  const error e = parse_error(head + "\n1 2\n");
  EXPECT_EQ(e.line, 10);
  EXPECT_TRUE(contains(e.message, "expected 0")) << e.message;
}

TEST(bvh_reader_errors, other_structure_mistakes) {
  error e = parse_error("HIERARCHY\nJOINT A\n{\n OFFSET 0 0 0\n}\nMOTION\n");
  EXPECT_EQ(e.line, 2);
  EXPECT_TRUE(contains(e.message, "outside any ROOT")) << e.message;
  e = parse_error("HIERARCHY\nROOT A\n{\n OFFSET 0 0\n}\n");
  EXPECT_EQ(e.line, 4);
  EXPECT_TRUE(contains(e.message, "3 numbers")) << e.message;
  e = parse_error("HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n End Site\n {\n  OFFSET 0 0 0\n  JOINT B\n");
  EXPECT_EQ(e.line, 8);
  EXPECT_TRUE(contains(e.message, "End Site")) << e.message;
  e = parse_error("HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n JOINT B\n {\n  OFFSET 0 0 0\n }\n CHANNELS 1 Xposition\n}\n");
  EXPECT_EQ(e.line, 9);
  EXPECT_TRUE(contains(e.message, "after its child joints")) << e.message;
  e = parse_error("HIERARCHY\nROOT\n{\n");
  EXPECT_EQ(e.line, 2);
  EXPECT_TRUE(contains(e.message, "joint name")) << e.message;
  e = parse_error("HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n ROTATION 1 2 3\n}\n");
  EXPECT_EQ(e.line, 5);
  EXPECT_EQ(e.column, 2);
  EXPECT_TRUE(contains(e.message, "'ROTATION'")) << e.message;
  e = parse_error("HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n}\nMOTION\nFrame Time: 0.1\nFrames: 1\n");
  EXPECT_EQ(e.line, 7);
  EXPECT_TRUE(contains(e.message, "expected 'Frames:'")) << e.message;
}

// Issue 10, items 2, 15, 16, 19: the limits on what a file may make the analysis allocate.
std::string with_frame_time(const std::string& ft) {
  std::string text = small_bvh("Frames: 2", k_two_rows);
  const auto at = text.find("Frame Time: 0.04");
  return text.replace(at, 16, "Frame Time: " + ft);
}

TEST(bvh_reader_limits, frame_time_outside_its_range_is_refused_at_its_line) {
  for (const char* ft : {"1e-9", "1e300", "1000000", "0.00049", "2.0001"}) {
    const error e = parse_error(with_frame_time(ft));
    EXPECT_EQ(e.line, 18) << ft;
    EXPECT_EQ(e.column, 13) << ft;
    EXPECT_EQ(e.code, error_code::value) << ft;
    EXPECT_TRUE(contains(e.message, "outside 0.0005 to 2 s")) << e.message;
  }
  for (const char* ft : {"0.0005", "2", "0.0083333"}) EXPECT_TRUE(parse_bvh(with_frame_time(ft))) << ft;
  EXPECT_DOUBLE_EQ(k_bvh_min_frame_time_s, 0.0005);
  EXPECT_DOUBLE_EQ(k_bvh_max_frame_time_s, 2.0);
}

TEST(bvh_reader_limits, any_blanks_between_frame_and_time) {
  for (const char* line : {"Frame\tTime: 0.04", "Frame   Time: 0.04", "frame \t time:0.04"}) {
    std::string text = small_bvh("Frames: 2", k_two_rows);
    text.replace(text.find("Frame Time: 0.04"), 16, line);
    auto r = parse_bvh(text);
    ASSERT_TRUE(r) << line << ": " << r.error().describe();
    EXPECT_DOUBLE_EQ(r->frame_time_s, 0.04);
  }
  std::string glued = small_bvh("Frames: 2", k_two_rows);
  glued.replace(glued.find("Frame Time: 0.04"), 16, "FrameTime: 0.04");
  EXPECT_TRUE(contains(parse_error(glued).message, "expected 'Frame Time:'"));
}

TEST(bvh_reader_limits, duplicate_joint_names_are_refused) {
  std::string text = small_bvh("Frames: 2", k_two_rows);
  text.replace(text.find("JOINT Spine"), 11, "JOINT Hips");
  const error e = parse_error(text);
  EXPECT_EQ(e.line, 6);
  EXPECT_EQ(e.column, 9);
  EXPECT_TRUE(contains(e.message, "'Hips' is already used at line 2")) << e.message;
}

TEST(bvh_reader_limits, long_joint_names_are_refused_in_linear_time) {
  std::string text = small_bvh("Frames: 2", k_two_rows);
  const std::string name(k_bvh_max_name_bytes + 1, 'n');
  text.replace(text.find("JOINT Spine"), 11, "JOINT " + name);
  const error e = parse_error(text);
  EXPECT_EQ(e.line, 6);
  EXPECT_TRUE(contains(e.message, "joint name of 1025 bytes")) << e.message;
  text = small_bvh("Frames: 2", k_two_rows);
  text.replace(text.find("JOINT Spine"), 11, "JOINT " + std::string(k_bvh_max_name_bytes, 'n'));
  EXPECT_TRUE(parse_bvh(text));
}

TEST(bvh_reader_limits, values_over_the_limit_are_refused_before_allocating) {
  // 9 channels: 2^30 / 9 + 1 frames is over the limit, and refused at the Frames line.
  const std::size_t frames = k_bvh_max_values / 9 + 1;
  const error e = parse_error(small_bvh("Frames: " + std::to_string(frames), k_two_rows));
  EXPECT_EQ(e.line, 17);
  EXPECT_TRUE(contains(e.message, "is more than 1073741824 values")) << e.message;
}

TEST(bvh_reader_limits, no_channels_means_one_line_per_frame) {
  const std::string head = "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 0\n}\nMOTION\n";
  EXPECT_TRUE(parse_bvh(head + "Frames: 3\nFrame Time: 0.1\n\n\n\n"));
  const error e = parse_error(head + "Frames: 2000000000\nFrame Time: 0.1\n\n");
  EXPECT_TRUE(contains(e.message, "only 2 line(s) follow")) << e.message;
}

}  // namespace
}  // namespace dancecut
