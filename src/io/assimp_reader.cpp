// FBX, glTF 2.0 and Collada through assimp, sampled onto the flat BVH-like skeleton
// (the representation is described in dancecut/io/motion_file.h and docs/formats/motion-files.md).
#include "io/detail/assimp_reader.h"

#include <assimp/config.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "dancecut/skeleton/euler.h"

namespace dancecut::detail {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

// A similarity transform: p -> t + s * (q * p). Composition stays exact for uniform scale.
struct xform {
  Vector3d t = Vector3d::Zero();
  Quaterniond q = Quaterniond::Identity();
  double s = 1.0;
};

xform compose(const xform& a, const xform& b) {
  xform r;
  r.t = a.t + a.s * (a.q * b.t);
  r.q = (a.q * b.q).normalized();
  r.s = a.s * b.s;
  return r;
}

// Relative tolerance of "uniform" scale: 0.1 % (float files round their scales to ~1e-7; a real
// non-uniform scale, a squash or a stretch, is percents).
constexpr double k_scale_tolerance = 1e-3;

error file_error(const std::filesystem::path& path, error_code code, std::string message) {
  return error{code, path.string(), 0, 0, std::move(message)};
}

bool uniform(const Vector3d& s) {
  const double m = s.cwiseAbs().maxCoeff();
  return m > 0 && (s.maxCoeff() - s.minCoeff()) <= k_scale_tolerance * m;
}

// The similarity of a node's static matrix; fails on shear, non-uniform scale or a mirror.
result<xform> decompose(const aiMatrix4x4& m, const std::filesystem::path& path, const std::string& name) {
  Eigen::Matrix3d l;
  l << m.a1, m.a2, m.a3, m.b1, m.b2, m.b3, m.c1, m.c2, m.c3;
  const Vector3d s(l.col(0).norm(), l.col(1).norm(), l.col(2).norm());
  const double det = l.determinant();
  if (!uniform(s) || det <= 0.0) {
    return file_error(path, error_code::value,
                      "node \"" + name + "\" has a " + (det <= 0.0 ? "mirroring or zero" : "non-uniform") +
                          " scale (" + std::to_string(s.x()) + ", " + std::to_string(s.y()) + ", " +
                          std::to_string(s.z()) +
                          "); dancecut reads skeletons with uniform scale only: apply the scale in the "
                          "exporting tool (Blender: Apply > Scale) and export again");
  }
  xform x;
  x.s = std::cbrt(det);
  const Eigen::Matrix3d r = l / x.s;
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3) {
    return file_error(
        path, error_code::value,
        "node \"" + name +
            "\" has a sheared transform; dancecut reads skeletons with rotation, "
            "translation and uniform scale only: apply the transform in the exporting tool and export again");
  }
  x.q = Quaterniond(r).normalized();
  x.t = Vector3d(m.a4, m.b4, m.c4);
  return x;
}

template <class Key>
std::size_t key_before(const Key* keys, unsigned n, double t) {
  // Last key with time <= t (0 when t is before the first).
  const Key* it = std::upper_bound(keys, keys + n, t, [](double v, const Key& k) { return v < k.mTime; });
  return it == keys ? 0 : static_cast<std::size_t>(it - keys) - 1;
}

Vector3d sample_vector(const aiVectorKey* keys, unsigned n, double t) {
  const std::size_t i = key_before(keys, n, t);
  const aiVector3D& a = keys[i].mValue;
  if (i + 1 >= n || t <= keys[i].mTime) return {a.x, a.y, a.z};
  const aiVector3D& b = keys[i + 1].mValue;
  const double u = (t - keys[i].mTime) / (keys[i + 1].mTime - keys[i].mTime);
  return Vector3d(a.x, a.y, a.z) * (1.0 - u) + Vector3d(b.x, b.y, b.z) * u;
}

Quaterniond sample_rotation(const aiQuatKey* keys, unsigned n, double t) {
  const std::size_t i = key_before(keys, n, t);
  const aiQuaternion& a = keys[i].mValue;
  const Quaterniond qa = Quaterniond(a.w, a.x, a.y, a.z).normalized();
  if (i + 1 >= n || t <= keys[i].mTime) return qa;
  const aiQuaternion& b = keys[i + 1].mValue;
  const double u = (t - keys[i].mTime) / (keys[i + 1].mTime - keys[i].mTime);
  return qa.slerp(u, Quaterniond(b.w, b.x, b.y, b.z).normalized()).normalized();
}

double ticks_per_second(const aiAnimation* a) { return a->mTicksPerSecond > 0 ? a->mTicksPerSecond : 1.0; }

// Key times of every channel of an animation, sorted, duplicates (within 1e-6 ticks relative) merged.
std::vector<double> key_times(const aiAnimation* a) {
  std::vector<double> t;
  for (unsigned c = 0; c < a->mNumChannels; ++c) {
    const aiNodeAnim* ch = a->mChannels[c];
    for (unsigned k = 0; k < ch->mNumPositionKeys; ++k) t.push_back(ch->mPositionKeys[k].mTime);
    for (unsigned k = 0; k < ch->mNumRotationKeys; ++k) t.push_back(ch->mRotationKeys[k].mTime);
    for (unsigned k = 0; k < ch->mNumScalingKeys; ++k) t.push_back(ch->mScalingKeys[k].mTime);
  }
  std::sort(t.begin(), t.end());
  std::vector<double> u;
  for (double v : t) {
    if (u.empty() || v - u.back() > 1e-6 * std::max(1.0, std::abs(v))) u.push_back(v);
  }
  return u;
}

// The key rate (frames per second) of an animation: the smallest gap between key times, snapped to
// a whole rate when within 0.1 %. 0 with fewer than two key times.
double key_rate(const std::vector<double>& times, double tps) {
  double gap = INFINITY;
  for (std::size_t i = 1; i < times.size(); ++i) gap = std::min(gap, times[i] - times[i - 1]);
  if (!std::isfinite(gap) || gap <= 0) return 0.0;
  const double fps = tps / gap;
  const double whole = std::round(fps);
  return std::abs(fps - whole) <= 1e-3 * fps ? whole : fps;
}

animation_info describe(const aiAnimation* a) {
  animation_info i;
  i.name = a->mName.C_Str();
  i.channels = a->mNumChannels;
  const std::vector<double> t = key_times(a);
  if (!t.empty()) i.duration_s = (t.back() - t.front()) / ticks_per_second(a);
  i.key_fps = key_rate(t, ticks_per_second(a));
  return i;
}

void index_nodes(const aiNode* n, std::map<std::string, const aiNode*>& by_name,
                 std::vector<std::string>& duplicates) {
  if (!by_name.emplace(n->mName.C_Str(), n).second) duplicates.emplace_back(n->mName.C_Str());
  for (unsigned i = 0; i < n->mNumChildren; ++i) index_nodes(n->mChildren[i], by_name, duplicates);
}

bool contains_any(const aiNode* n, const std::set<const aiNode*>& s) {
  if (s.count(n)) return true;
  for (unsigned i = 0; i < n->mNumChildren; ++i) {
    if (contains_any(n->mChildren[i], s)) return true;
  }
  return false;
}

// One point of the flat skeleton being built, and its per-frame local values.
struct node_point {
  const aiNode* node = nullptr;
  const aiNodeAnim* channel = nullptr;
  int parent = -1;
  bool leaf = false;
  xform rest_local;
  xform rest_world;
};

// Which animation: an exact name first, else a 0-based index; the first when `wanted` is empty.
result<std::size_t> choose_animation(const std::filesystem::path& path,
                                     const std::vector<animation_info>& animations,
                                     const std::string& wanted) {
  if (wanted.empty()) return std::size_t{0};
  for (std::size_t a = 0; a < animations.size(); ++a) {
    if (animations[a].name == wanted) return a;
  }
  if (std::all_of(wanted.begin(), wanted.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
      wanted.size() < 10) {
    const std::size_t i = std::stoul(wanted);
    if (i < animations.size()) return i;
  }
  std::string names;
  for (std::size_t a = 0; a < animations.size(); ++a) {
    names += (a ? ", " : "") + std::to_string(a) + " \"" + animations[a].name + "\"";
  }
  return file_error(path, error_code::usage,
                    "--animation \"" + wanted + "\" is not in the file; its animations are " + names);
}

// The animated part of the scene: which nodes the animation moves, the skeleton's root (their
// lowest common ancestor) and the static transform above it.
struct scene_skeleton {
  std::set<std::string> not_skeleton;  // cameras and lights are animated nodes, not joints
  std::map<const aiNode*, const aiNodeAnim*> channel_of;
  std::set<const aiNode*> animated;
  const aiNode* root = nullptr;
  xform above;  // the static transform above the root, baked into it
};

std::vector<const aiNode*> ancestors_of(const aiNode* n) {
  std::vector<const aiNode*> chain;
  for (; n != nullptr; n = n->mParent) chain.push_back(n);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

result<scene_skeleton> find_scene_skeleton(const std::filesystem::path& path, const aiScene* scene,
                                           const aiAnimation* anim, const std::string& anim_name) {
  scene_skeleton k;
  std::map<std::string, const aiNode*> by_name;
  std::vector<std::string> duplicates;
  index_nodes(scene->mRootNode, by_name, duplicates);
  for (unsigned i = 0; i < scene->mNumCameras; ++i) k.not_skeleton.insert(scene->mCameras[i]->mName.C_Str());
  for (unsigned i = 0; i < scene->mNumLights; ++i) k.not_skeleton.insert(scene->mLights[i]->mName.C_Str());
  for (unsigned c = 0; c < anim->mNumChannels; ++c) {
    const aiNodeAnim* ch = anim->mChannels[c];
    const auto it = by_name.find(ch->mNodeName.C_Str());
    if (it == by_name.end() || k.not_skeleton.count(ch->mNodeName.C_Str())) continue;
    k.channel_of[it->second] = ch;
    k.animated.insert(it->second);
  }
  if (k.animated.empty()) {
    return file_error(path, error_code::value,
                      "animation \"" + anim_name +
                          "\" moves no node of the scene: the file has no skeleton dancecut can read");
  }
  std::vector<const aiNode*> common = ancestors_of(*k.animated.begin());
  for (const aiNode* n : k.animated) {
    const std::vector<const aiNode*> c = ancestors_of(n);
    std::size_t i = 0;
    while (i < common.size() && i < c.size() && common[i] == c[i]) ++i;
    common.resize(i);
  }
  if (common.empty()) return file_error(path, error_code::internal, "animated nodes share no ancestor");
  k.root = common.back();
  if (k.root == scene->mRootNode && !k.animated.count(k.root)) {
    std::vector<std::string> tops;
    for (unsigned i = 0; i < k.root->mNumChildren; ++i) {
      if (contains_any(k.root->mChildren[i], k.animated))
        tops.emplace_back(k.root->mChildren[i]->mName.C_Str());
    }
    if (tops.size() > 1) {
      std::string list;
      for (std::size_t i = 0; i < tops.size() && i < 6; ++i)
        list += (i ? ", " : "") + ("\"" + tops[i] + "\"");
      if (tops.size() > 6) list += ", ...";
      return file_error(path, error_code::value,
                        "animation \"" + anim_name + "\" moves " + std::to_string(tops.size()) +
                            " separate node trees (roots " + list +
                            "); dancecut reads one skeleton with one root: export one character per file");
    }
  }
  if (!duplicates.empty()) {
    return file_error(path, error_code::value,
                      "two nodes are named \"" + duplicates.front() +
                          "\"; joint names must be unique: rename them and export again");
  }
  for (std::size_t i = 0; i + 1 < common.size(); ++i) {
    auto x = decompose(common[i]->mTransformation, path, common[i]->mName.C_Str());
    if (!x) return x.error();
    k.above = compose(k.above, *x);
  }
  return k;
}

// Flat depth-first order over the kept nodes: animated ones, their ancestors below the root, and
// transform-only nodes (no mesh, camera or light), children in file order.
result<std::vector<node_point>> flatten_nodes(const std::filesystem::path& path, const scene_skeleton& k) {
  std::vector<node_point> pts;
  std::vector<std::pair<const aiNode*, int>> stack{{k.root, -1}};
  while (!stack.empty()) {
    auto [n, parent] = stack.back();
    stack.pop_back();
    node_point p;
    p.node = n;
    p.parent = parent;
    const auto ch = k.channel_of.find(n);
    if (ch != k.channel_of.end()) p.channel = ch->second;
    auto local = decompose(n->mTransformation, path, n->mName.C_Str());
    if (!local) return local.error();
    p.rest_local = *local;
    p.rest_world = parent < 0 ? compose(k.above, p.rest_local)
                              : compose(pts[static_cast<std::size_t>(parent)].rest_world, p.rest_local);
    const int index = static_cast<int>(pts.size());
    pts.push_back(p);
    std::vector<const aiNode*> kids;
    for (unsigned i = 0; i < n->mNumChildren; ++i) {
      const aiNode* c = n->mChildren[i];
      const bool plain = c->mNumMeshes == 0 && !k.not_skeleton.count(c->mName.C_Str());
      if (plain || contains_any(c, k.animated)) kids.push_back(c);
    }
    pts.back().leaf = kids.empty() && parent >= 0;
    // Pushed in reverse so children come out in file order.
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.emplace_back(*it, index);
  }
  return pts;
}

// Per frame and point, the world-aligned local translation and Euler angles (see motion_file.h).
struct sampled_frames {
  std::size_t num_frames = 0;
  std::vector<Vector3d> translation;  // t' per frame and point
  std::vector<std::array<double, 3>> euler;
};

result<sampled_frames> sample_frames(const std::filesystem::path& path, const std::vector<node_point>& pts,
                                     const xform& above, double t0, double dt, std::size_t num_frames) {
  const std::size_t np = pts.size();
  sampled_frames out;
  out.num_frames = num_frames;
  out.translation.resize(num_frames * np);
  out.euler.resize(num_frames * np);
  std::vector<xform> world(np);
  std::vector<Quaterniond> aligned(np);
  for (std::size_t f = 0; f < num_frames; ++f) {
    const double t = t0 + static_cast<double>(f) * dt;
    for (std::size_t i = 0; i < np; ++i) {
      const node_point& p = pts[i];
      xform local = p.rest_local;
      if (const aiNodeAnim* c = p.channel) {
        if (c->mNumPositionKeys > 0) local.t = sample_vector(c->mPositionKeys, c->mNumPositionKeys, t);
        if (c->mNumRotationKeys > 0) local.q = sample_rotation(c->mRotationKeys, c->mNumRotationKeys, t);
        if (c->mNumScalingKeys > 0) {
          const Vector3d s = sample_vector(c->mScalingKeys, c->mNumScalingKeys, t);
          if (!uniform(s) || s.minCoeff() <= 0) {
            return file_error(
                path, error_code::value,
                "node \"" + std::string(p.node->mName.C_Str()) + "\" has a non-uniform or mirroring scale (" +
                    std::to_string(s.x()) + ", " + std::to_string(s.y()) + ", " + std::to_string(s.z()) +
                    ") at frame " + std::to_string(f) +
                    "; dancecut reads skeletons with uniform scale only: bake the scale out in the "
                    "exporting tool and export again");
          }
          local.s = (s.x() + s.y() + s.z()) / 3.0;
        }
      }
      world[i] =
          p.parent < 0 ? compose(above, local) : compose(world[static_cast<std::size_t>(p.parent)], local);
      aligned[i] = (world[i].q * p.rest_world.q.conjugate()).normalized();
      Vector3d tr;
      Quaterniond lq;
      if (p.parent < 0) {
        tr = world[i].t;
        lq = aligned[i];
      } else {
        const std::size_t q = static_cast<std::size_t>(p.parent);
        tr = aligned[q].conjugate() * (world[i].t - world[q].t);
        lq = aligned[q].conjugate() * aligned[i];
      }
      out.translation[f * np + i] = tr;
      const std::array<double, 3> ref = f == 0 ? std::array<double, 3>{0, 0, 0} : out.euler[(f - 1) * np + i];
      out.euler[f * np + i] = euler_from_matrix(lq.normalized().toRotationMatrix(), 2, 0, 1, ref);
    }
  }
  return out;
}

// The motion: rest offsets (world-space bone vectors at rest), position channels only on joints
// whose translation moves off their offset (and the root), then the channel values.
motion build_motion(const std::filesystem::path& path, const std::vector<node_point>& pts,
                    const sampled_frames& fr, double fps) {
  const std::size_t np = pts.size();
  const std::size_t num_frames = fr.num_frames;
  double extent = 0.0;
  std::vector<Vector3d> offset(np, Vector3d::Zero());
  for (std::size_t i = 0; i < np; ++i) {
    if (pts[i].parent >= 0)
      offset[i] = pts[i].rest_world.t - pts[static_cast<std::size_t>(pts[i].parent)].rest_world.t;
    extent = std::max(extent, offset[i].norm());
  }
  const double moved_tolerance = 1e-6 * std::max(extent, 1e-9);
  motion m;
  m.source = path.string();
  m.frame_time_s = 1.0 / fps;
  m.num_frames = num_frames;
  std::vector<int> with_position(np, 0);
  const std::vector<channel> rot = {channel::z_rotation, channel::x_rotation, channel::y_rotation};
  const std::vector<channel> pos_rot = {channel::x_position, channel::y_position, channel::z_position,
                                        channel::z_rotation, channel::x_rotation, channel::y_rotation};
  for (std::size_t i = 0; i < np; ++i) {
    const node_point& p = pts[i];
    if (p.leaf) {
      m.skeleton.add_point(p.node->mName.C_Str(), p.parent, {offset[i].x(), offset[i].y(), offset[i].z()},
                           true, {});
      continue;
    }
    bool moves = p.parent < 0;
    for (std::size_t f = 0; f < num_frames && !moves; ++f)
      moves = (fr.translation[f * np + i] - offset[i]).norm() > moved_tolerance;
    with_position[i] = moves ? 1 : 0;
    // The root's position channels add to its OFFSET (BVH); its OFFSET is 0, the channels carry it.
    const Vector3d o = p.parent < 0 ? Vector3d::Zero() : offset[i];
    m.skeleton.add_point(p.node->mName.C_Str(), p.parent, {o.x(), o.y(), o.z()}, false,
                         moves ? pos_rot : rot);
  }
  const std::size_t nc = m.skeleton.num_channels();
  m.values.resize(num_frames * nc);
  for (std::size_t f = 0; f < num_frames; ++f) {
    double* row = m.values.data() + f * nc;
    for (std::size_t i = 0; i < np; ++i) {
      if (pts[i].leaf) continue;
      double* v = row + m.skeleton.channel_begin[i];
      if (with_position[i]) {
        const Vector3d& tr = fr.translation[f * np + i];
        *v++ = tr.x();
        *v++ = tr.y();
        *v++ = tr.z();
      }
      const auto& e = fr.euler[f * np + i];
      *v++ = e[0];
      *v++ = e[1];
      *v++ = e[2];
    }
  }
  return m;
}

}  // namespace

result<motion> read_with_assimp(const std::filesystem::path& path, const motion_read_options& options,
                                motion_file_info* info) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return file_error(
        path, error_code::io,
        std::filesystem::exists(path, ec) ? "is not a regular file" : "cannot open: no such file");
  }
  if (options.fps != 0.0 && !(options.fps >= 1.0 && options.fps <= 1000.0)) {
    return file_error(path, error_code::usage,
                      "--fps is " + std::to_string(options.fps) +
                          "; expected 1 to 1000 frames per second (0 = the key rate)");
  }
  Assimp::Importer importer;
  // One node per FBX joint, not assimp's "$AssimpFbx$" pivot helpers.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  const aiScene* scene = importer.ReadFile(path.string(), 0);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    return file_error(path, error_code::syntax,
                      std::string("assimp cannot read it: ") + importer.GetErrorString() +
                          " (expected an FBX, glTF 2.0 or Collada file with a skeletal animation)");
  }
  std::vector<animation_info> animations;
  for (unsigned a = 0; a < scene->mNumAnimations; ++a) animations.push_back(describe(scene->mAnimations[a]));
  if (animations.empty()) {
    return file_error(
        path, error_code::value,
        "holds no animation (" + std::to_string(scene->mNumMeshes) +
            " meshes); dancecut needs a skeletal animation: export the take with its animation");
  }
  const result<std::size_t> chosen_or = choose_animation(path, animations, options.animation);
  if (!chosen_or) return chosen_or.error();
  const std::size_t chosen = *chosen_or;
  const aiAnimation* anim = scene->mAnimations[chosen];
  result<scene_skeleton> k = find_scene_skeleton(path, scene, anim, animations[chosen].name);
  if (!k) return k.error();
  result<std::vector<node_point>> pts = flatten_nodes(path, *k);
  if (!pts) return pts.error();

  // Sampling times: the key rate unless --fps.
  const double tps = ticks_per_second(anim);
  const std::vector<double> times = key_times(anim);
  double fps = options.fps > 0 ? options.fps : animations[chosen].key_fps;
  if (fps == 0.0) fps = 30.0;  // a single pose: one frame, at a nominal 30 fps
  if (fps > 1000.0) {
    return file_error(path, error_code::usage,
                      "animation \"" + animations[chosen].name + "\" has keys " + std::to_string(1.0 / fps) +
                          " s apart (" + std::to_string(fps) + " fps); give the sample rate with --fps");
  }
  const double dt = tps / fps;
  const double t0 = times.empty() ? 0.0 : times.front();
  const double span = times.empty() ? 0.0 : times.back() - times.front();
  const std::size_t num_frames = static_cast<std::size_t>(std::floor(span / dt + 1e-3)) + 1;
  result<sampled_frames> frames = sample_frames(path, *pts, k->above, t0, dt, num_frames);
  if (!frames) return frames.error();
  motion m = build_motion(path, *pts, *frames, fps);
  if (info != nullptr) {
    info->animations = std::move(animations);
    info->animation = chosen;
    info->sample_fps = fps;
  }
  return m;
}

}  // namespace dancecut::detail
