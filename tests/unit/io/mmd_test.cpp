// MMD: a small PMX model and VMD motion made by our own writers, read back through read_motion.
// The positions read are checked against MMD's own rule computed here in MMD's left-handed space
// (world = parent world x T(rest offset + key translation) x R(key quaternion)), mirrored to
// dancecut's right-handed axes (z -> -z); the Bezier curves against a direct evaluation of the
// curve; VMD clips written back keep the bones, renumber the frames from 0 and keep the rotations.
#include "dancecut/io/mmd.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "dancecut/io/motion_file.h"
#include "dancecut/skeleton/forward_kinematics.h"
#include "io_test_support.h"
#include "mmd_fixture.h"

namespace dancecut {
namespace {

namespace fs = std::filesystem;
using testing::dance;
using testing::key;
using testing::model;

// MMD's rule, in MMD's space, at `frame`: keys held before the first / after the last, and between
// two keys each axis follows the later key's curve. Bezier solved by fine sampling (independent of
// the reader's bisection).
double bezier(double x, const std::array<std::uint8_t, 64>& c, std::size_t axis) {
  const double x1 = c[axis] / 127.0, y1 = c[axis + 4] / 127.0, x2 = c[axis + 8] / 127.0,
               y2 = c[axis + 12] / 127.0;
  double best_t = 0, best = 1e9;
  for (int i = 0; i <= 200000; ++i) {
    const double t = i / 200000.0, s = 1 - t;
    const double bx = 3 * s * s * t * x1 + 3 * s * t * t * x2 + t * t * t;
    if (std::abs(bx - x) < best) {
      best = std::abs(bx - x);
      best_t = t;
    }
  }
  const double t = best_t, s = 1 - t;
  return 3 * s * s * t * y1 + 3 * s * t * t * y2 + t * t * t;
}

std::map<std::string, Eigen::Vector3d> mmd_world(const std::vector<pmx_bone>& bones, const vmd_motion& v,
                                                 double frame) {
  std::map<std::string, Eigen::Vector3d> out;
  std::vector<Eigen::Affine3d> world(bones.size());
  for (std::size_t i = 0; i < bones.size(); ++i) {
    std::vector<const vmd_key*> ks;
    for (const vmd_key& k : v.keys) {
      if (k.bone == bones[i].name) ks.push_back(&k);
    }
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    auto tq = [](const vmd_key& k) {
      return std::pair{
          Eigen::Vector3d(k.translation[0], k.translation[1], k.translation[2]),
          Eigen::Quaterniond(k.rotation[3], k.rotation[0], k.rotation[1], k.rotation[2]).normalized()};
    };
    if (!ks.empty()) {
      if (frame <= ks.front()->frame)
        std::tie(t, q) = tq(*ks.front());
      else if (frame >= ks.back()->frame)
        std::tie(t, q) = tq(*ks.back());
      else {
        std::size_t k = 0;
        while (ks[k + 1]->frame < frame) ++k;
        const auto [ta, qa] = tq(*ks[k]);
        const auto [tb, qb] = tq(*ks[k + 1]);
        const double x = (frame - ks[k]->frame) / (ks[k + 1]->frame - ks[k]->frame);
        for (int a = 0; a < 3; ++a)
          t[a] = ta[a] + (tb[a] - ta[a]) * bezier(x, ks[k + 1]->interpolation, static_cast<std::size_t>(a));
        q = qa.slerp(bezier(x, ks[k + 1]->interpolation, 3), qb);
      }
    }
    const Eigen::Vector3d rest(bones[i].position[0], bones[i].position[1], bones[i].position[2]);
    const int p = bones[i].parent;
    const Eigen::Vector3d parent_rest = p < 0
                                            ? Eigen::Vector3d::Zero()
                                            : Eigen::Vector3d(bones[static_cast<std::size_t>(p)].position[0],
                                                              bones[static_cast<std::size_t>(p)].position[1],
                                                              bones[static_cast<std::size_t>(p)].position[2]);
    const Eigen::Affine3d local = Eigen::Translation3d(rest - parent_rest + t) * q;
    world[i] = p < 0 ? local : world[static_cast<std::size_t>(p)] * local;
    const Eigen::Vector3d w = world[i].translation();
    out[bones[i].name] = Eigen::Vector3d(w.x(), w.y(), -w.z());  // mirrored to right-handed
  }
  return out;
}

struct files {
  testing::temp_dir dir{"mmd"};
  fs::path pmx = dir.path / "model.pmx", vmd = dir.path / "dance.vmd";
  files() {
    EXPECT_TRUE(write_pmx_bones(pmx, "テストモデル", model()));
    EXPECT_TRUE(write_vmd(vmd, dance()));
  }
};

TEST(mmd, our_pmx_and_vmd_read_back_with_the_same_bones_names_and_keys) {
  files f;
  auto bones = read_pmx_bones(f.pmx);
  ASSERT_TRUE(bones) << bones.error().describe();
  ASSERT_EQ(bones->size(), model().size());
  EXPECT_EQ((*bones)[5].name, "左ひじ");
  EXPECT_EQ((*bones)[1].english_name, "upper body");
  EXPECT_EQ((*bones)[12].ik_target, 10);
  EXPECT_EQ((*bones)[12].ik_links, (std::vector<int>{9, 8}));
  auto v = read_vmd(f.vmd);
  ASSERT_TRUE(v) << v.error().describe();
  EXPECT_EQ(v->model_name, "テストモデル");
  ASSERT_EQ(v->keys.size(), dance().keys.size());
  EXPECT_EQ(v->keys[1].bone, "センター");
  EXPECT_EQ(v->keys[1].frame, 30u);
  EXPECT_EQ(v->keys[1].interpolation, dance().keys[1].interpolation);
  // A name over VMD's 15 bytes of Shift-JIS is refused, not cut.
  vmd_motion longer = dance();
  longer.keys[0].bone = "とても長いボーンの名前";
  auto s = write_vmd(f.dir.path / "long.vmd", longer);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("15"), std::string::npos);
}

TEST(mmd, vmd_on_pmx_evaluates_at_30_fps_with_the_key_curves) {
  files f;
  motion_read_options o;
  o.model = f.pmx.string();
  auto m = read_motion(f.vmd, o);
  ASSERT_TRUE(m) << m.error().describe();
  EXPECT_EQ(m->num_frames, 31u);
  EXPECT_NEAR(m->fps(), 30.0, 1e-12);
  EXPECT_EQ(m->skeleton.num_points(), model().size());
  EXPECT_TRUE(m->skeleton.end_site[static_cast<std::size_t>(m->skeleton.find("左つま先"))]);
  auto fk = forward_kinematics(*m, fk_options{0, m->num_frames, false});
  ASSERT_TRUE(fk);
  double worst = 0.0;
  for (std::size_t frame = 0; frame < m->num_frames; ++frame) {
    const auto want = mmd_world(model(), dance(), static_cast<double>(frame));
    for (std::size_t p = 0; p < m->skeleton.num_points(); ++p) {
      worst = std::max(worst, (fk->position(frame, p) - want.at(m->skeleton.names[p])).norm());
    }
  }
  // Body height 16 units: 1e-4 of it, with float keys; the sampled curve is solved to 5e-6.
  EXPECT_LT(worst, 1.6e-3);
  std::printf("  largest joint position difference from MMD's rule: %.2e units (body 16 units)\n", worst);
  // The centre's curve starts slowly: halfway between the keys it has moved far less than half of its 1 unit.
  const int c = m->skeleton.find("センター");
  const double half =
      (fk->position(15, static_cast<std::size_t>(c)).x() - fk->position(0, static_cast<std::size_t>(c)).x());
  EXPECT_LT(std::abs(half), 0.5 * 0.9);

  // Without --model, or with --fps: refused.
  EXPECT_EQ(read_motion(f.vmd).error().code, error_code::usage);
  o.fps = 60;
  EXPECT_EQ(read_motion(f.vmd, o).error().code, error_code::usage);
}

TEST(mmd, a_clip_written_as_vmd_renumbers_frames_and_keeps_bones_and_rotations) {
  files f;
  motion_read_options o;
  o.model = f.pmx.string();
  auto m = read_motion(f.vmd, o);
  ASSERT_TRUE(m);
  const fs::path clip = f.dir.path / "clip.vmd";
  ASSERT_TRUE(write_vmd_clip(clip, *m, frame_range{10, 21}, "テストモデル"));
  auto v = read_vmd(clip);
  ASSERT_TRUE(v) << v.error().describe();
  EXPECT_EQ(v->model_name, "テストモデル");
  EXPECT_EQ(v->keys.size(), 11 * m->skeleton.num_joints());
  EXPECT_EQ(v->keys.front().frame, 0u);
  EXPECT_EQ(v->keys.back().frame, 10u);
  auto back = read_vmd_motion(clip, f.pmx);
  ASSERT_TRUE(back) << back.error().describe();
  ASSERT_EQ(back->num_frames, 11u);
  auto a = forward_kinematics(*m, fk_options{10, 11, true});
  auto b = forward_kinematics(*back, fk_options{0, 11, true});
  ASSERT_TRUE(a && b);
  for (std::size_t frame = 0; frame < 11; ++frame) {
    for (std::size_t p = 0; p < m->skeleton.num_points(); ++p) {
      EXPECT_LT((a->position(frame, p) - b->position(frame, p)).norm(), 1e-4)
          << frame << " " << m->skeleton.names[p];
      EXPECT_GT(std::abs(a->rotation(frame, p).dot(b->rotation(frame, p))), 1 - 1e-6);
    }
  }
}

nlohmann::json keys_json(const vmd_motion& v) {
  nlohmann::json keys = nlohmann::json::array();
  for (const vmd_key& k : v.keys) {
    keys.push_back(
        {{"bone", k.bone}, {"frame", k.frame}, {"translation", k.translation}, {"rotation", k.rotation}});
  }
  return keys;
}

// The outside check: mmd-parser (three.js' MMDLoader's parser, shipped with the viewer's three)
// reads our PMX, our VMD and a VMD clip with the bones, names, frame numbers and rotations written.
TEST(mmd, mmd_parser_reads_our_pmx_vmd_and_vmd_clips_as_written) {
  const fs::path three = fs::path(DANCECUT_SOURCE_DIR) / "viewer/node_modules/three";
  if (!fs::exists(three / "examples/jsm/libs/mmdparser.module.js") ||
      std::system("node --version > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "node or viewer/node_modules/three absent (scripts/setup.sh installs both)";
  }
  files f;
  motion_read_options o;
  o.model = f.pmx.string();
  auto m = read_motion(f.vmd, o);
  ASSERT_TRUE(m) << m.error().describe();
  const fs::path clip = f.dir.path / "clip.vmd";
  ASSERT_TRUE(write_vmd_clip(clip, *m, frame_range{5, 16}, "テストモデル"));
  auto clip_keys = read_vmd(clip);
  ASSERT_TRUE(clip_keys);
  nlohmann::json bones = nlohmann::json::array();
  for (const pmx_bone& b : model()) {
    bones.push_back(
        {{"name", b.name}, {"english_name", b.english_name}, {"parent", b.parent}, {"position", b.position}});
  }
  nlohmann::json want = {
      {"pmx", {{"path", f.pmx.string()}, {"bones", bones}}},
      {"vmd",
       {{{"path", f.vmd.string()}, {"model_name", dance().model_name}, {"keys", keys_json(dance())}},
        {{"path", clip.string()}, {"model_name", "テストモデル"}, {"keys", keys_json(*clip_keys)}}}}};
  const fs::path expected = f.dir.path / "expected.json";
  std::ofstream(expected) << want.dump();
  const fs::path log = f.dir.path / "mmd_parser.log";
  const std::string cmd =
      "node '" + (fs::path(DANCECUT_SOURCE_DIR) / "tests/browser/mmd_parser_check.mjs").string() + "' '" +
      three.string() + "' '" + expected.string() + "' > '" + log.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(log);
  const std::string out((std::istreambuf_iterator<char>(in)), {});
  std::printf("%s", out.c_str());
  EXPECT_EQ(rc, 0) << out;
  EXPECT_EQ(out.find("FAIL"), std::string::npos) << out;
  EXPECT_NE(out.find("ok: PMX: every bone"), std::string::npos) << out;
  // The clip: 11 frames of every joint, numbered from 0.
  EXPECT_EQ(clip_keys->keys.size(), 11 * m->skeleton.num_joints());
  EXPECT_EQ(clip_keys->keys.back().frame, 10u);
}

// tests/unit/data/mmd/ (the CLI tests' MMD input) is what our writers write for the fixture.
// DANCECUT_WRITE_MMD_FIXTURE=1 rewrites it.
TEST(mmd, committed_fixture_is_what_our_writers_write) {
  const fs::path data = fs::path(DANCECUT_TEST_DATA_DIR) / "mmd";
  files f;
  if (std::getenv("DANCECUT_WRITE_MMD_FIXTURE") != nullptr) {
    fs::create_directories(data);
    fs::copy_file(f.pmx, data / "model.pmx", fs::copy_options::overwrite_existing);
    fs::copy_file(f.vmd, data / "dance.vmd", fs::copy_options::overwrite_existing);
  }
  const auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  EXPECT_EQ(bytes(data / "model.pmx"), bytes(f.pmx))
      << "rerun with DANCECUT_WRITE_MMD_FIXTURE=1 to rewrite it";
  EXPECT_EQ(bytes(data / "dance.vmd"), bytes(f.vmd))
      << "rerun with DANCECUT_WRITE_MMD_FIXTURE=1 to rewrite it";
  EXPECT_GT(bytes(data / "dance.vmd").size(), 100u);
}

TEST(mmd, broken_files_are_refused_with_the_reason) {
  files f;
  const fs::path cut = f.dir.path / "cut.pmx";
  {
    std::ifstream in(f.pmx, std::ios::binary);
    std::string s((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(cut, std::ios::binary) << s.substr(0, s.size() - 40);
  }
  auto b = read_pmx_bones(cut);
  ASSERT_FALSE(b);
  EXPECT_EQ(b.error().code, error_code::syntax);
  EXPECT_NE(b.error().message.find("cut short"), std::string::npos) << b.error().message;
  auto v = read_vmd(f.pmx);
  ASSERT_FALSE(v);
  EXPECT_NE(v.error().message.find("not a VMD"), std::string::npos);
  // A motion for another model: no key names one of its bones.
  vmd_motion other;
  other.keys = {key("Hips", 0, {0, 0, 0}, Eigen::Quaternionf::Identity())};
  ASSERT_TRUE(write_vmd(f.dir.path / "other.vmd", other));
  auto m = read_vmd_motion(f.dir.path / "other.vmd", f.pmx);
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().code, error_code::value);
}

}  // namespace
}  // namespace dancecut
