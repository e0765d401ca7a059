// The viewer's data block and page, on synthetic dancers: the positions are the forward
// kinematics in metres with the floor at 0, the counts and segments match the grid and the
// segmentation, the page is self-contained and its JSON cannot close the script element, and
// songs are recognised by their bytes.
#include "dancecut/view/report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dancecut/features/feature_set.h"
#include "dancecut/skeleton/forward_kinematics.h"
#include "dancecut/synth/dancer.h"
#include "segmented_dance.h"
#include "view/detail/base64.h"

namespace dancecut {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

using dancer_input = testing::segmented_dance;

dancer_input make_dancer(std::uint64_t seed) {
  synth_options so;
  so.bpm = 120.0;
  so.start_s = 2.0;
  so.choreography.num_phrases = 2;
  so.choreography.seed = seed;
  return testing::segmented_synth_dance(so);
}

view_dancer as_view(const dancer_input& in, std::string name) {
  view_dancer v;
  v.name = std::move(name);
  v.source_motion = &in.m;
  v.grid = &in.grid;
  v.segments = &in.seg;
  v.tempo_source = "given";
  return v;
}

std::vector<float> decode_f32(const std::string& b64) {
  const std::string bytes = detail::base64_decode(b64);
  std::vector<float> out(bytes.size() / 4);
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::uint32_t u = 0;
    for (int b = 0; b < 4; ++b)
      u |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i * 4 + static_cast<std::size_t>(b)]))
           << (8 * b);
    std::memcpy(&out[i], &u, 4);
  }
  return out;
}

TEST(view_data, positions_are_the_dance_in_metres_on_the_floor) {
  const dancer_input a = make_dancer(1);
  const std::vector<view_dancer> ds = {as_view(a, "a")};
  auto text = view_data_json(ds, nullptr, view_page_options{});
  ASSERT_TRUE(text) << text.error().message;
  const json j = json::parse(*text);
  EXPECT_EQ(j["format"], "dancecut-view");
  ASSERT_EQ(j["dancers"].size(), 1u);
  const json& d = j["dancers"][0];
  EXPECT_EQ(d["num_frames"], a.m.num_frames);
  const std::size_t np = a.m.skeleton.num_points();
  EXPECT_EQ(d["num_points"], np);
  const std::vector<float> xyz = decode_f32(d["positions_f32_b64"].get<std::string>());
  ASSERT_EQ(xyz.size(), a.m.num_frames * np * 3);
  // Synth is in centimetres, Y up, floor at 0: the page's positions are FK / 100.
  auto fk = forward_kinematics(a.m, fk_options{0, a.m.num_frames, false});
  ASSERT_TRUE(fk);
  const double to_m = d["to_m"].get<double>();
  EXPECT_NEAR(to_m, 0.01, 1e-12);
  double max_err = 0.0, lowest = 1e9;
  for (std::size_t f = 1; f < a.m.num_frames; f += 7) {
    for (std::size_t p = 0; p < np; ++p) {
      const Eigen::Vector3d q = fk->position(f, p);
      const float* v = &xyz[(f * np + p) * 3];
      max_err = std::max({max_err, std::abs(static_cast<double>(v[0]) - q.x() * to_m),
                          std::abs(static_cast<double>(v[2]) - q.z() * to_m)});
      lowest = std::min(lowest, static_cast<double>(v[1]));
    }
  }
  EXPECT_LT(max_err, 1e-5);
  EXPECT_NEAR(lowest, 0.0, 0.03) << "the floor is not at height 0";
  EXPECT_GT(d["height_m"].get<double>(), 1.3);
  EXPECT_LT(d["height_m"].get<double>(), 2.1);
  EXPECT_EQ(d["reference_pose_frame"], 0);
}

TEST(view_data, counts_and_segments_match_the_grid_and_segmentation) {
  const dancer_input a = make_dancer(1), b = make_dancer(2);
  const std::vector<view_dancer> ds = {as_view(a, "a"), as_view(b, "b")};
  auto text = view_data_json(ds, nullptr, view_page_options{});
  ASSERT_TRUE(text);
  const json j = json::parse(*text);
  ASSERT_EQ(j["dancers"].size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const dancer_input& in = i == 0 ? a : b;
    const json& d = j["dancers"][i];
    EXPECT_EQ(d["name"], i == 0 ? "a" : "b");
    ASSERT_EQ(d["counts"]["times_s"].size(), in.grid.size());
    for (std::size_t k = 0; k < in.grid.size(); ++k) {
      EXPECT_DOUBLE_EQ(d["counts"]["times_s"][k].get<double>(), in.grid.time_s(k));
      EXPECT_EQ(d["counts"]["labels"][k], in.grid.label(k));
      EXPECT_EQ(d["counts"]["phrase_start"][k] == 1, in.grid.is_phrase_start(k));
    }
    ASSERT_EQ(d["segments"].size(), in.seg.segments.size());
    for (std::size_t s = 0; s < in.seg.segments.size(); ++s) {
      EXPECT_EQ(d["segments"][s]["start_count"], in.seg.segments[s].start_count);
      EXPECT_DOUBLE_EQ(d["segments"][s]["start_s"].get<double>(), in.seg.segments[s].start_s);
      EXPECT_DOUBLE_EQ(d["segments"][s]["end_s"].get<double>(), in.seg.segments[s].end_s);
    }
    EXPECT_DOUBLE_EQ(d["tempo"]["bpm"].get<double>(), 120.0);
  }
  EXPECT_TRUE(j["audio"].is_null());
}

TEST(view_data, a_grid_of_another_motion_is_refused) {
  const dancer_input a = make_dancer(1);
  const count_grid other = *count_grid::from_tempo(120.0, 2.0, a.m.frame_time_s, a.m.num_frames + 3);
  view_dancer v = as_view(a, "a");
  v.grid = &other;
  v.segments = nullptr;
  const std::vector<view_dancer> ds = {v};
  auto text = view_data_json(ds, nullptr, view_page_options{});
  ASSERT_FALSE(text);
  EXPECT_EQ(text.error().code, error_code::value);
  EXPECT_FALSE(view_data_json(std::vector<view_dancer>{}, nullptr, view_page_options{}));
}

TEST(view_page, is_self_contained_and_the_data_cannot_close_its_script) {
  if (!view_page_available())
    GTEST_SKIP() << "this build has no bundled viewer page (viewer/node_modules absent)";
  const dancer_input a = make_dancer(1);
  view_dancer v = as_view(a, "</script><script>alert(1)</script> & <!--");
  const std::vector<view_dancer> ds = {v};
  view_audio song;
  song.name = "song.wav";
  song.mime = "audio/wav";
  song.bytes = std::string("RIFF\x24\0\0\0WAVE", 12);
  song.offset_s = 0.25;
  auto page = render_view_page(ds, &song, view_page_options{});
  ASSERT_TRUE(page) << page.error().message;
  // Exactly the template's own script elements: the hostile name did not open or close one.
  std::size_t closes = 0;
  for (std::size_t at = page->find("</script"); at != std::string::npos; at = page->find("</script", at + 1))
    ++closes;
  EXPECT_EQ(closes, 2u);
  EXPECT_EQ(page->find("<!--"), std::string::npos);
  EXPECT_EQ(page->find("__DANCECUT_DATA__"), std::string::npos);
  EXPECT_NE(page->find("<title>dancecut view: &lt;/script&gt;"), std::string::npos);
  // Nothing is fetched from elsewhere: no src/href to a URL.
  for (const char* outside : {"src=\"http", "href=\"http", "src=\"//", "href=\"//", "src='http"}) {
    EXPECT_EQ(page->find(outside), std::string::npos) << outside;
  }
  // The data block parses back with the song in it.
  const std::string open = "<script type=\"application/json\" id=\"dancecut-data\">";
  const std::size_t b = page->find(open);
  ASSERT_NE(b, std::string::npos);
  const std::size_t e = page->find("</script>", b);
  const json j = json::parse(page->substr(b + open.size(), e - b - open.size()));
  EXPECT_EQ(j["dancers"][0]["name"], v.name);
  EXPECT_EQ(j["audio"]["mime"], "audio/wav");
  EXPECT_DOUBLE_EQ(j["audio"]["offset_s"].get<double>(), 0.25);
  EXPECT_EQ(detail::base64_decode(j["audio"]["data_b64"].get<std::string>()), song.bytes);
}

TEST(read_view_audio, recognises_songs_by_their_first_bytes) {
  const fs::path dir = fs::temp_directory_path() / ("dancecut_view_audio_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    return dir / name;
  };
  EXPECT_EQ(read_view_audio(write("a.bin", std::string("RIFF\0\0\0\0WAVEfmt ", 16)))->mime, "audio/wav");
  EXPECT_EQ(read_view_audio(write("b.wav", "fLaC\0\0\0"))->mime, "audio/flac");
  EXPECT_EQ(read_view_audio(write("c.wav", "OggS\0\0"))->mime, "audio/ogg");
  EXPECT_EQ(read_view_audio(write("d.wav", "ID3\3\0"))->mime, "audio/mpeg");
  auto bad = read_view_audio(write("e.mp3", "<html>"));
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().code, error_code::value);
  EXPECT_NE(bad.error().message.find("<htm"), std::string::npos) << bad.error().message;
  auto empty = read_view_audio(write("f.wav", ""));
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().message.find("empty"), std::string::npos);
  auto missing = read_view_audio(dir / "none.wav");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, error_code::io);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dancecut
