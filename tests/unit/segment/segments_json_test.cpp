// The segments JSON reader (segment/segments_json.h): what write_segmentation_json writes reads
// back to the same boundaries, segments and count grid; an edited file keeps both boundary sets;
// files for another take, newer versions and broken boundaries are refused with a clear message.
#include "dancecut/segment/segments_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "segmented_dance.h"

namespace dancecut {
namespace {

struct written {
  testing::segmented_dance d;
  std::string text;
};

written write_synth(double bpm = 125.0) {
  synth_options so;
  so.choreography.seed = 4;
  so.choreography.num_phrases = 3;
  so.bpm = bpm;
  so.start_s = 1.25;
  written w{testing::segmented_synth_dance(so), {}};
  std::ostringstream out;
  report_context ctx;
  ctx.input_path = "dance.bvh";
  ctx.tempo.kind = tempo_kind::manual;
  ctx.tempo.description = "--bpm 125 --start 1.25";
  ctx.tempo.bpm = bpm;
  ctx.tempo.start_s = 1.25;
  ctx.content_hash = "fnv1a64:00000000000000aa";
  write_segmentation_json(out, w.d.seg, w.d.f, w.d.grid, ctx);
  w.text = out.str();
  return w;
}

TEST(segments_json, round_trip_gives_the_same_boundaries_segments_and_grid) {
  const written w = write_synth();
  auto doc = parse_segments_json(w.text, "dance.json");
  ASSERT_TRUE(doc) << doc.error().describe();
  EXPECT_EQ(doc->origin, "automatic");
  EXPECT_FALSE(doc->edited());
  EXPECT_EQ(doc->method, "dancecut");
  EXPECT_EQ(doc->frames, w.d.m.num_frames);
  EXPECT_EQ(doc->content_hash, "fnv1a64:00000000000000aa");
  auto grid = segments_grid(*doc);
  ASSERT_TRUE(grid) << grid.error().describe();
  ASSERT_EQ(grid->size(), w.d.grid.size());
  for (std::size_t k = 0; k < grid->size(); ++k) {
    EXPECT_DOUBLE_EQ(grid->time_s(k), w.d.grid.time_s(k));
    EXPECT_EQ(grid->frame(k), w.d.grid.frame(k));
    EXPECT_EQ(grid->label(k), w.d.grid.label(k));
  }
  auto seg = segmentation_from_document(*doc, *grid);
  ASSERT_TRUE(seg) << seg.error().describe();
  ASSERT_EQ(seg->boundaries.size(), w.d.seg.boundaries.size());
  ASSERT_GE(seg->boundaries.size(), 3u);
  for (std::size_t i = 0; i < seg->boundaries.size(); ++i) {
    EXPECT_EQ(seg->boundaries[i].count, w.d.seg.boundaries[i].count);
    EXPECT_EQ(seg->boundaries[i].frame, w.d.seg.boundaries[i].frame);
    EXPECT_EQ(seg->boundaries[i].cues, w.d.seg.boundaries[i].cues) << "cue names read back to the same bits";
  }
  ASSERT_EQ(seg->segments.size(), w.d.seg.segments.size());
  for (std::size_t i = 0; i < seg->segments.size(); ++i) {
    EXPECT_EQ(seg->segments[i].start_count, w.d.seg.segments[i].start_count);
    EXPECT_EQ(seg->segments[i].end_count, w.d.seg.segments[i].end_count);
  }
}

TEST(segments_json, count_scores_read_back_as_written) {
  const written w = write_synth();
  auto doc = parse_segments_json(w.text, "dance.json");
  ASSERT_TRUE(doc) << doc.error().describe();
  ASSERT_FALSE(w.d.seg.count_scores.empty());
  ASSERT_EQ(doc->count_scores.size(), w.d.seg.count_scores.size());
  for (std::size_t k = 0; k < doc->count_scores.size(); ++k)
    EXPECT_NEAR(doc->count_scores[k], w.d.seg.count_scores[k],
                1e-9 * (1.0 + std::abs(w.d.seg.count_scores[k])))
        << k;
  // A file without diagnostics (an older or hand-made one) has none.
  nlohmann::json j = nlohmann::json::parse(w.text);
  j.erase("diagnostics");
  auto bare = parse_segments_json(j.dump(), "bare.json");
  ASSERT_TRUE(bare) << bare.error().describe();
  EXPECT_TRUE(bare->count_scores.empty());
}

TEST(segments_json, edited_file_uses_the_edited_boundaries_and_keeps_the_automatic_ones) {
  const written w = write_synth();
  nlohmann::json j = nlohmann::json::parse(w.text);
  j["source"] = "edited";
  j["automatic_boundaries"] = j["boundaries"];
  j["boundaries"] =
      nlohmann::json::array({{{"count", 0}}, {{"count", 5}, {"cues", {"made_up"}}}, {{"count", 16}}});
  auto doc = parse_segments_json(j.dump(), "edited.json");
  ASSERT_TRUE(doc) << doc.error().describe();
  EXPECT_TRUE(doc->edited());
  EXPECT_EQ(doc->automatic_boundaries.size(), w.d.seg.boundaries.size());
  auto seg = segmentation_from_document(*doc, *segments_grid(*doc));
  ASSERT_TRUE(seg);
  ASSERT_EQ(seg->boundaries.size(), 3u);
  EXPECT_EQ(seg->boundaries[1].count, 5u);
  EXPECT_EQ(seg->boundaries[1].cues, 0u) << "an unknown cue name is ignored";
  EXPECT_EQ(seg->boundaries[1].frame, w.d.grid.frame(5)) << "frames come from the grid";
  ASSERT_EQ(seg->segments.size(), 3u);
  EXPECT_EQ(seg->segments[1].start_count, 5u);
  EXPECT_EQ(seg->segments[1].end_count, 16u);
}

TEST(segments_json, grid_of_an_older_file_without_count_times_is_the_constant_tempo) {
  const written w = write_synth();
  nlohmann::json j = nlohmann::json::parse(w.text);
  j["tempo"].erase("count_times_s");
  auto doc = parse_segments_json(j.dump(), "old.json");
  ASSERT_TRUE(doc);
  auto grid = segments_grid(*doc);
  ASSERT_TRUE(grid) << grid.error().describe();
  ASSERT_EQ(grid->size(), w.d.grid.size());
  EXPECT_NEAR(grid->time_s(grid->size() - 1), w.d.grid.time_s(w.d.grid.size() - 1), 1e-9);
  j["tempo"].erase("start_s");
  auto no_tempo = parse_segments_json(j.dump(), "old.json");
  ASSERT_TRUE(no_tempo);
  auto g2 = segments_grid(*no_tempo);
  ASSERT_FALSE(g2);
  EXPECT_EQ(g2.error().code, error_code::missing);
  EXPECT_NE(g2.error().message.find("--bpm"), std::string::npos) << g2.error().message;
}

TEST(segments_json, another_take_is_refused) {
  const written w = write_synth();
  auto doc = parse_segments_json(w.text, "dance.json");
  ASSERT_TRUE(doc);
  const std::size_t n = w.d.m.num_frames;
  const double ft = w.d.m.frame_time_s;
  EXPECT_TRUE(check_segments_take(*doc, n, ft, "fnv1a64:00000000000000aa", "dance.bvh"));
  EXPECT_TRUE(check_segments_take(*doc, n, ft, "", "dance.bvh")) << "an unknown hash is not a mismatch";
  auto other_hash = check_segments_take(*doc, n, ft, "fnv1a64:00000000000000bb", "other.bvh");
  ASSERT_FALSE(other_hash);
  EXPECT_EQ(other_hash.error().code, error_code::usage);
  EXPECT_NE(other_hash.error().message.find("another take"), std::string::npos);
  EXPECT_NE(other_hash.error().message.find("other.bvh"), std::string::npos);
  EXPECT_FALSE(check_segments_take(*doc, n + 1, ft, "", "longer.bvh"));
  EXPECT_FALSE(check_segments_take(*doc, n, ft / 2, "", "faster.bvh"));
}

TEST(segments_json, bad_documents_are_refused_with_the_field_named) {
  const written w = write_synth();
  const auto refuse = [](const std::string& text, error_code code, const std::string& needle) {
    auto d = parse_segments_json(text, "f.json");
    ASSERT_FALSE(d) << text.substr(0, 80);
    EXPECT_EQ(d.error().code, code);
    EXPECT_EQ(d.error().file, "f.json");
    EXPECT_NE(d.error().message.find(needle), std::string::npos) << d.error().message;
  };
  refuse("{ not json", error_code::syntax, "not valid JSON");
  refuse("[1, 2]", error_code::syntax, "not a JSON object");
  refuse(R"({"format": "dancecut-eval", "version": 1})", error_code::syntax, "dancecut-segments");
  nlohmann::json j = nlohmann::json::parse(w.text);
  j["version"] = 2;
  refuse(j.dump(), error_code::value, "newer");
  j["version"] = 1;
  j["source"] = "guessed";
  refuse(j.dump(), error_code::syntax, "\"source\"");
  j["source"] = "automatic";
  j["boundaries"][1]["count"] = -3;
  refuse(j.dump(), error_code::syntax, "boundaries[1]");
  j["boundaries"][1]["count"] = 100000;
  auto far = parse_segments_json(j.dump(), "f.json");
  ASSERT_TRUE(far);
  auto seg = segmentation_from_document(*far, *segments_grid(*far));
  ASSERT_FALSE(seg);
  EXPECT_EQ(seg.error().code, error_code::range);
}

}  // namespace
}  // namespace dancecut
