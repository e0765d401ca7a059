// The library file (library_db.h): a new file gets its tables and meta rows; a take and its
// segments round-trip with every field and descriptor; writing a take again replaces its rows
// and keeps its id; failed takes are counted apart; files that are no library, or of another
// schema version, are refused with messages that say what to do; a read-only open writes nothing.
#include "dancecut/library/library_db.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "dancecut/bvh/reader.h"

namespace dancecut {
namespace {

namespace fs = std::filesystem;

class library_file : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dancecut_library_db_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path path(const char* name) const { return dir_ / name; }
  fs::path dir_;
};

take_record a_take(const std::string& path) {
  take_record t;
  t.path = path;
  t.content_hash = "fnv1a64:0123456789abcdef";
  t.size_bytes = 1234;
  t.frames = 480;
  t.fps = 120.0;
  t.duration_s = 4.0;
  t.skeleton_signature = "sig";
  t.joint_convention = "perfume";
  t.body_height = 170.0;
  t.leg_length = 85.0;
  t.unit_guess = "cm";
  t.up_axis = "y";
  t.bpm = 120.0;
  t.tempo_source = "manual";
  t.tempo_description = "--bpm 120";
  t.tempo_confidence = 1.0;
  t.count0_s = 0.5;
  t.num_counts = 7;
  t.parameters = "{\"bpm\":120}";
  t.parameters_hash = "fnv1a64:feedfacefeedface";
  t.analysis_parameters = "{}";
  t.dancecut_version = "test";
  t.phrase_offset = 0;
  for (int c = 0; c < 7; ++c) t.count_times.push_back(0.5 + 0.5 * c);
  return t;
}

segment_record a_segment(int position, std::int64_t start, std::int64_t end) {
  segment_record s;
  s.position = position;
  s.start_count = start;
  s.end_count = end;
  s.start_label = "0." + std::to_string(start);
  s.end_label = "0." + std::to_string(end);
  s.start_frame = 60 + 60 * start;
  s.end_frame = 60 + 60 * end - 1;
  s.start_s = 0.5 + 0.5 * static_cast<double>(start);
  s.end_s = 0.5 + 0.5 * static_cast<double>(end);
  s.cues = "phrase";
  s.score = 0.25 * position;
  s.dancecut_version = "test";
  unit_descriptor& d = s.descriptor;
  d.counts = static_cast<int>(end - start);
  d.bpm = 120.0;
  d.symmetric_share = 0.5;
  d.left_feet = std::string(static_cast<std::size_t>(2 * d.counts), '.');
  d.right_feet = d.left_feet;
  d.right_feet[0] = 'x';
  d.landings = 1;
  d.steps_per_count = 1.0 / d.counts;
  d.energy = 2.5;
  d.travel = 0.1;
  d.turn_deg = 90.0;
  d.level = 1.1;
  d.pose.resize(static_cast<std::size_t>(d.counts * k_samples_per_count) * k_pose_floats);
  for (std::size_t i = 0; i < d.pose.size(); ++i)
    d.pose[i] = 0.001f * static_cast<float>(i) + static_cast<float>(position);
  d.pose_mirror = mirror_pose(d.pose);
  d.first.pose.assign(d.pose.begin(), d.pose.begin() + k_pose_floats);
  d.first.velocity.assign(k_pose_floats, 0.5f);
  d.first.root_velocity = {0.1f, 0.0f, -0.2f};
  d.first.root_height = 1.05f;
  d.first.left_planted = true;
  d.last = d.first;
  d.last.right_planted = true;
  return s;
}

TEST_F(library_file, a_new_file_has_its_meta_rows) {
  auto db = library_db::open(path("new.sqlite"), library_db::mode::read_write);
  ASSERT_TRUE(db) << db.error().describe();
  EXPECT_EQ(*db->meta("format"), "dancecut-library");
  EXPECT_EQ(*db->meta("schema_version"), std::to_string(k_library_schema_version));
  EXPECT_EQ(*db->meta("descriptor_version"), std::to_string(k_descriptor_version));
  EXPECT_EQ(db->meta("pose_points")->substr(0, 10), "left_elbow");
  EXPECT_EQ(*db->meta("no such key"), "");
  EXPECT_TRUE(db->takes()->empty());
  const auto totals = db->count();
  ASSERT_TRUE(totals);
  EXPECT_EQ(totals->takes_ok + totals->takes_failed + totals->segments, 0);
}

TEST_F(library_file, a_take_and_its_segments_round_trip) {
  {
    auto db = library_db::open(path("lib.sqlite"), library_db::mode::read_write);
    ASSERT_TRUE(db) << db.error().describe();
    const std::vector<segment_record> segs = {a_segment(0, 0, 2), a_segment(1, 2, 6)};
    auto id = db->write_take(a_take("dances/a.bvh"), segs);
    ASSERT_TRUE(id) << id.error().describe();
    EXPECT_GT(*id, 0);
  }
  // Read back in a new connection, read-only.
  auto db = library_db::open(path("lib.sqlite"), library_db::mode::read_only);
  ASSERT_TRUE(db) << db.error().describe();
  auto takes = db->takes();
  ASSERT_TRUE(takes);
  ASSERT_EQ(takes->size(), 1u);
  const take_record want = a_take("dances/a.bvh");
  const take_record& t = (*takes)[0];
  EXPECT_EQ(t.path, want.path);
  EXPECT_EQ(t.content_hash, want.content_hash);
  EXPECT_EQ(t.frames, want.frames);
  EXPECT_DOUBLE_EQ(t.fps, want.fps);
  EXPECT_DOUBLE_EQ(t.bpm, want.bpm);
  EXPECT_EQ(t.tempo_source, want.tempo_source);
  ASSERT_TRUE(t.tempo_confidence.has_value());
  EXPECT_DOUBLE_EQ(*t.tempo_confidence, 1.0);
  EXPECT_FALSE(t.phase_confidence.has_value());
  EXPECT_EQ(t.parameters, want.parameters);
  EXPECT_EQ(t.status, "ok");
  EXPECT_EQ(t.count_times, want.count_times);
  EXPECT_EQ(t.cut_source, k_cut_automatic);
  auto by_path = db->take_by_path("dances/a.bvh");
  ASSERT_TRUE(by_path && by_path->has_value());
  EXPECT_EQ((*by_path)->id, t.id);
  EXPECT_FALSE(db->take_by_path("dances/b.bvh")->has_value());

  auto segs = db->segments_of(t.id);
  ASSERT_TRUE(segs) << segs.error().describe();
  ASSERT_EQ(segs->size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const segment_record want_s = i == 0 ? a_segment(0, 0, 2) : a_segment(1, 2, 6);
    const segment_record& s = (*segs)[static_cast<std::size_t>(i)];
    EXPECT_EQ(s.take_id, t.id);
    EXPECT_EQ(s.position, i);
    EXPECT_EQ(s.start_count, want_s.start_count);
    EXPECT_EQ(s.end_label, want_s.end_label);
    EXPECT_EQ(s.end_frame, want_s.end_frame);
    EXPECT_EQ(s.cues, want_s.cues);
    const unit_descriptor& d = s.descriptor;
    EXPECT_EQ(d.counts, want_s.descriptor.counts);
    EXPECT_EQ(d.right_feet, want_s.descriptor.right_feet);
    EXPECT_DOUBLE_EQ(d.turn_deg, 90.0);
    EXPECT_EQ(d.pose, want_s.descriptor.pose);  // float32 blobs, bit for bit
    EXPECT_EQ(d.pose_mirror, want_s.descriptor.pose_mirror);
    EXPECT_EQ(d.first.velocity, want_s.descriptor.first.velocity);
    EXPECT_EQ(d.first.root_velocity, want_s.descriptor.first.root_velocity);
    EXPECT_TRUE(d.first.left_planted);
    EXPECT_FALSE(d.first.right_planted);
    EXPECT_TRUE(d.last.right_planted);
    auto one = db->segment_by_id(s.id);
    ASSERT_TRUE(one && one->has_value());
    EXPECT_EQ((*one)->start_count, s.start_count);
  }
  // Without descriptors: the same rows, no pose.
  auto bare = db->segments_of(t.id, false);
  ASSERT_TRUE(bare);
  ASSERT_EQ(bare->size(), 2u);
  EXPECT_TRUE((*bare)[0].descriptor.pose.empty());
  const auto totals = db->count();
  ASSERT_TRUE(totals);
  EXPECT_EQ(totals->takes_ok, 1);
  EXPECT_EQ(totals->segments, 2);
  EXPECT_NEAR(totals->hours, 4.0 / 3600.0, 1e-12);
  // A read-only library refuses writes and is left as it was.
  EXPECT_FALSE(db->write_take(a_take("dances/c.bvh"), {}));
  EXPECT_EQ(db->takes()->size(), 1u);
}

TEST_F(library_file, writing_a_take_again_replaces_its_rows_and_keeps_its_id) {
  auto db = library_db::open(path("lib.sqlite"), library_db::mode::read_write);
  ASSERT_TRUE(db);
  const std::vector<segment_record> two = {a_segment(0, 0, 2), a_segment(1, 2, 6)};
  const std::int64_t first = *db->write_take(a_take("a.bvh"), two);
  const std::int64_t other = *db->write_take(a_take("b.bvh"), two);
  EXPECT_NE(first, other);
  take_record changed = a_take("a.bvh");
  changed.content_hash = "fnv1a64:1111111111111111";
  const std::vector<segment_record> one = {a_segment(0, 0, 6)};
  auto again = db->write_take(changed, one);
  ASSERT_TRUE(again);
  EXPECT_EQ(*again, first);
  EXPECT_EQ((*db->take_by_id(first))->content_hash, changed.content_hash);
  EXPECT_EQ(db->segments_of(first)->size(), 1u);
  EXPECT_EQ(db->segments_of(other)->size(), 2u);
  EXPECT_EQ(db->count()->segments, 3);
  // A failed take: counted apart, with its message; sorted by path among the others.
  take_record bad = a_take("0_broken.bvh");
  bad.status = "failed";
  bad.error = "line 3: expected a number";
  ASSERT_TRUE(db->write_take(bad, {}));
  const auto totals = db->count();
  EXPECT_EQ(totals->takes_ok, 2);
  EXPECT_EQ(totals->takes_failed, 1);
  auto takes = db->takes();
  ASSERT_EQ(takes->size(), 3u);
  EXPECT_EQ((*takes)[0].path, "0_broken.bvh");
  EXPECT_EQ((*takes)[0].error, bad.error);
  // The file itself is sound.
  sqlite3* h = db->handle();
  sqlite3_stmt* st = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(h, "PRAGMA integrity_check", -1, &st, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(st, 0)), "ok");
  sqlite3_finalize(st);
}

TEST_F(library_file, files_that_are_no_library_are_refused_with_what_to_do) {
  // Missing, read-only: says how to build one.
  auto missing = library_db::open(path("none.sqlite"), library_db::mode::read_only);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, error_code::io);
  EXPECT_NE(missing.error().message.find("dancecut index"), std::string::npos) << missing.error().describe();
  EXPECT_FALSE(fs::exists(path("none.sqlite")));
  // A folder.
  auto folder = library_db::open(dir_, library_db::mode::read_write);
  ASSERT_FALSE(folder);
  EXPECT_NE(folder.error().message.find("folder"), std::string::npos);
  // A text file.
  std::ofstream(path("notes.sqlite")) << "these are my notes, not a database, and they go on for a while\n";
  auto text = library_db::open(path("notes.sqlite"), library_db::mode::read_write);
  ASSERT_FALSE(text);
  EXPECT_EQ(text.error().code, error_code::io);
  EXPECT_NE(text.error().message.find("not an SQLite file"), std::string::npos) << text.error().describe();
  // An SQLite file of someone else's.
  sqlite3* h = nullptr;
  ASSERT_EQ(sqlite3_open(path("other.sqlite").c_str(), &h), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(h, "CREATE TABLE songs(title TEXT)", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(h);
  auto other = library_db::open(path("other.sqlite"), library_db::mode::read_write);
  ASSERT_FALSE(other);
  EXPECT_EQ(other.error().code, error_code::value);
  EXPECT_NE(other.error().message.find("no dancecut library"), std::string::npos) << other.error().describe();
  // A library of a newer schema: refused, and left as it was.
  {
    auto db = library_db::open(path("newer.sqlite"), library_db::mode::read_write);
    ASSERT_TRUE(db);
    ASSERT_TRUE(db->set_meta("schema_version", "99"));
  }
  for (auto m : {library_db::mode::read_only, library_db::mode::read_write}) {
    auto newer = library_db::open(path("newer.sqlite"), m);
    ASSERT_FALSE(newer);
    EXPECT_EQ(newer.error().code, error_code::value);
    EXPECT_NE(newer.error().message.find("schema version 99"), std::string::npos) << newer.error().describe();
  }
}

TEST(fnv1a64_hex, reference_vectors_and_skeleton_signatures) {
  // FNV-1a 64 of "" is the offset basis; of "a" the published test vector.
  EXPECT_EQ(fnv1a64_hex(""), "cbf29ce484222325");
  EXPECT_EQ(fnv1a64_hex("a"), "af63dc4c8601ec8c");
  const char* bvh =
      "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
      "Yrotation\n JOINT Spine\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End "
      "Site\n  "
      "{\n   OFFSET 0 10 0\n  }\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0 0 0 0 0 0 0\n";
  auto a = parse_bvh(bvh);
  ASSERT_TRUE(a);
  std::string renamed = bvh;
  renamed.replace(renamed.find("Spine"), 5, "Chest");
  auto b = parse_bvh(renamed);
  ASSERT_TRUE(b);
  EXPECT_EQ(skeleton_signature(a->skeleton), skeleton_signature(a->skeleton));
  EXPECT_NE(skeleton_signature(a->skeleton), skeleton_signature(b->skeleton));
}

}  // namespace
}  // namespace dancecut
