// Helpers of the io tests: a short synthetic dance, a scratch folder, and joint positions composed
// from an assimp scene.
#pragma once

#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <filesystem>
#include <map>
#include <string>

#include "dancecut/skeleton/motion.h"
#include "dancecut/synth/dancer.h"

namespace dancecut::testing {

// A short synthetic dance: 60 frames at 30 fps, past its T-pose and lead-in (the exporters'
// and readers' test input).
inline const motion& short_synthetic_dance() {
  static const motion m = [] {
    synth_options o;
    o.fps = 30.0;
    o.choreography.num_phrases = 1;
    o.choreography.seed = 4;
    auto d = synthesize_dance(o);
    EXPECT_TRUE(d) << d.error().message;
    motion cut = d->dance;
    const std::size_t begin = 75, n = 60;  // past the T-pose and lead-in
    const std::size_t nc = cut.skeleton.num_channels();
    cut.values.assign(d->dance.values.begin() + static_cast<std::ptrdiff_t>(begin * nc),
                      d->dance.values.begin() + static_cast<std::ptrdiff_t>((begin + n) * nc));
    cut.num_frames = n;
    return cut;
  }();
  return m;
}

struct temp_dir {
  std::filesystem::path path;
  explicit temp_dir(const std::string& tag) {
    path = std::filesystem::temp_directory_path() / ("dancecut_io_" + std::to_string(::getpid()) + "_" + tag);
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~temp_dir() { std::filesystem::remove_all(path); }
};

// World position of every node, composed from the nodes and the keys of the channels in `ch` as
// every importer composes them: local = T(position) R(rotation) S(scale), each taken from the
// channel's keys by `vec(keys, n)` / `quat(keys, n)` where it has keys, else from the node.
template <class Vec, class Quat>
void compose_world(const aiNode* n, const aiMatrix4x4& parent,
                   const std::map<std::string, const aiNodeAnim*>& ch, const Vec& vec, const Quat& quat,
                   std::map<std::string, Eigen::Vector3d>& out) {
  aiMatrix4x4 local = n->mTransformation;
  if (const auto it = ch.find(n->mName.C_Str()); it != ch.end()) {
    aiVector3D s, p;
    aiQuaternion r;
    local.Decompose(s, r, p);
    const aiNodeAnim* c = it->second;
    if (c->mNumPositionKeys > 0) p = vec(c->mPositionKeys, c->mNumPositionKeys);
    if (c->mNumRotationKeys > 0) r = quat(c->mRotationKeys, c->mNumRotationKeys);
    if (c->mNumScalingKeys > 0) s = vec(c->mScalingKeys, c->mNumScalingKeys);
    aiMatrix4x4 tm, sm;
    aiMatrix4x4::Translation(p, tm);
    aiMatrix4x4::Scaling(s, sm);
    local = tm * aiMatrix4x4(r.GetMatrix()) * sm;
  }
  const aiMatrix4x4 w = parent * local;
  out[n->mName.C_Str()] = Eigen::Vector3d(w.a4, w.b4, w.c4);
  for (unsigned i = 0; i < n->mNumChildren; ++i) compose_world(n->mChildren[i], w, ch, vec, quat, out);
}

// At frame f of keys every frame: key f of each channel (its last when it has fewer).
inline void world_positions(const aiNode* n, const aiMatrix4x4& parent,
                            const std::map<std::string, const aiNodeAnim*>& ch, unsigned f,
                            std::map<std::string, Eigen::Vector3d>& out) {
  const auto pick = [f](const auto* keys, unsigned count) { return keys[std::min(f, count - 1)].mValue; };
  compose_world(n, parent, ch, pick, pick, out);
}

// At time t (ticks), each channel's keys interpolated with assimp's own functions (linear for
// positions and scales, aiQuaternion::Interpolate for rotations), held outside the keys.
template <class Key, class Lerp>
auto key_at(const Key* keys, unsigned n, double t, Lerp lerp) {
  if (t <= keys[0].mTime) return keys[0].mValue;
  for (unsigned k = 0; k + 1 < n; ++k) {
    if (t <= keys[k + 1].mTime) {
      const auto u = static_cast<ai_real>((t - keys[k].mTime) / (keys[k + 1].mTime - keys[k].mTime));
      return lerp(keys[k].mValue, keys[k + 1].mValue, u);
    }
  }
  return keys[n - 1].mValue;
}

inline void world_positions_at(const aiNode* n, const aiMatrix4x4& parent,
                               const std::map<std::string, const aiNodeAnim*>& ch, double t,
                               std::map<std::string, Eigen::Vector3d>& out) {
  const auto vec = [t](const aiVectorKey* keys, unsigned count) {
    return key_at(keys, count, t,
                  [](const aiVector3D& a, const aiVector3D& b, ai_real u) { return a + (b - a) * u; });
  };
  const auto quat = [t](const aiQuatKey* keys, unsigned count) {
    return key_at(keys, count, t, [](const aiQuaternion& a, const aiQuaternion& b, ai_real u) {
      aiQuaternion q;
      aiQuaternion::Interpolate(q, a, b, u);
      return q.Normalize();
    });
  };
  compose_world(n, parent, ch, vec, quat, out);
}

}  // namespace dancecut::testing
