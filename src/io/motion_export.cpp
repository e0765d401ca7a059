#include "dancecut/io/motion_export.h"

#include <assimp/scene.h>

#include <assimp/Exporter.hpp>
#include <memory>
#include <string>
#include <vector>

#include "dancecut/core/atomic_file.h"
#include "dancecut/skeleton/forward_kinematics.h"
#include "io/detail/assimp_scene.h"

namespace dancecut {
namespace {

aiMatrix4x4 translation(const std::array<double, 3>& o) {
  aiMatrix4x4 m;
  aiMatrix4x4::Translation(
      aiVector3D(static_cast<ai_real>(o[0]), static_cast<ai_real>(o[1]), static_cast<ai_real>(o[2])), m);
  return m;
}

}  // namespace

namespace detail {

std::unique_ptr<aiScene> motion_scene(const motion& m, frame_range range) {
  const skeleton& s = m.skeleton;
  auto scene = std::make_unique<aiScene>();
  const std::size_t np = s.num_points();
  std::vector<aiNode*> nodes(np, nullptr);
  std::vector<std::vector<aiNode*>> children(np);
  std::vector<aiNode*> roots;
  for (std::size_t i = 0; i < np; ++i) {
    nodes[i] = new aiNode(s.names[i]);
    nodes[i]->mTransformation = translation(s.offsets[i]);
    if (s.parents[i] < 0)
      roots.push_back(nodes[i]);
    else
      children[static_cast<std::size_t>(s.parents[i])].push_back(nodes[i]);
  }
  auto attach = [](aiNode* parent, const std::vector<aiNode*>& kids) {
    if (kids.empty()) return;
    parent->mNumChildren = static_cast<unsigned>(kids.size());
    parent->mChildren = new aiNode*[kids.size()];
    for (std::size_t k = 0; k < kids.size(); ++k) {
      parent->mChildren[k] = kids[k];
      kids[k]->mParent = parent;
    }
  };
  for (std::size_t i = 0; i < np; ++i) attach(nodes[i], children[i]);
  if (roots.size() == 1) {
    scene->mRootNode = roots.front();
  } else {
    scene->mRootNode = new aiNode("dancecut_roots");
    attach(scene->mRootNode, roots);
  }

  const std::size_t nf = range.end - range.begin;
  auto* anim = new aiAnimation();
  anim->mName =
      aiString(m.source.empty() ? std::string("dancecut") : std::filesystem::path(m.source).stem().string());
  anim->mTicksPerSecond = m.fps();
  anim->mDuration = static_cast<double>(nf > 0 ? nf - 1 : 0);
  std::vector<aiNodeAnim*> channels;
  for (std::size_t i = 0; i < np; ++i) {
    if (s.end_site[i]) continue;
    auto* c = new aiNodeAnim();
    c->mNodeName = aiString(s.names[i]);
    bool has_position = false;
    for (std::size_t k = 0; k < s.channel_count[i]; ++k)
      has_position |= !is_rotation(s.channels[s.channel_begin[i] + k]);
    c->mNumRotationKeys = static_cast<unsigned>(nf);
    c->mRotationKeys = new aiQuatKey[nf];
    if (has_position) {
      c->mNumPositionKeys = static_cast<unsigned>(nf);
      c->mPositionKeys = new aiVectorKey[nf];
    }
    c->mNumScalingKeys = 1;
    c->mScalingKeys = new aiVectorKey[1];
    c->mScalingKeys[0] = aiVectorKey(0.0, aiVector3D(1, 1, 1));
    for (std::size_t f = 0; f < nf; ++f) {
      const std::span<const double> row = m.frame(range.begin + f);
      const double t = static_cast<double>(f);
      const Eigen::Quaterniond q = local_rotation(s, row, i);
      c->mRotationKeys[f] =
          aiQuatKey(t, aiQuaternion(static_cast<ai_real>(q.w()), static_cast<ai_real>(q.x()),
                                    static_cast<ai_real>(q.y()), static_cast<ai_real>(q.z())));
      if (has_position) {
        std::array<double, 3> p = s.offsets[i];
        for (std::size_t k = 0; k < s.channel_count[i]; ++k) {
          const channel ch = s.channels[s.channel_begin[i] + k];
          if (is_rotation(ch)) continue;
          const double v = row[s.channel_begin[i] + k];
          const auto a = static_cast<std::size_t>(channel_axis(ch));
          p[a] = s.parents[i] < 0 ? s.offsets[i][a] + v : v;  // roots add, other joints replace
        }
        c->mPositionKeys[f] = aiVectorKey(
            t,
            aiVector3D(static_cast<ai_real>(p[0]), static_cast<ai_real>(p[1]), static_cast<ai_real>(p[2])));
      }
    }
    channels.push_back(c);
  }
  anim->mNumChannels = static_cast<unsigned>(channels.size());
  anim->mChannels = new aiNodeAnim*[channels.size()];
  for (std::size_t k = 0; k < channels.size(); ++k) anim->mChannels[k] = channels[k];
  scene->mNumAnimations = 1;
  scene->mAnimations = new aiAnimation*[1];
  scene->mAnimations[0] = anim;
  return scene;
}

status export_scene(const aiScene& scene, const std::filesystem::path& path, motion_format format) {
  const char* id = nullptr;
  switch (format) {
    case motion_format::gltf:
      id = "glb2";
      break;
    case motion_format::fbx:
      id = "fbx";
      break;
    case motion_format::collada:
      id = "collada";
      break;
    case motion_format::bvh:
    case motion_format::vmd:
      return error{error_code::usage, path.string(), 0, 0,
                   "assimp writes glTF, FBX or Collada here; BVH is write_bvh_file's, VMD write_vmd_clip's"};
  }
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(&scene, id);
  if (blob == nullptr) {
    return error{error_code::io, path.string(), 0, 0,
                 std::string("assimp's ") + id + " exporter failed: " + exporter.GetErrorString()};
  }
  if (blob->next != nullptr) {
    return error{error_code::internal, path.string(), 0, 0,
                 std::string("assimp's ") + id + " exporter wrote several files"};
  }
  return write_file_atomically(path, std::string_view(static_cast<const char*>(blob->data), blob->size));
}

}  // namespace detail

status write_motion_assimp(const std::filesystem::path& path, const motion& m, frame_range range,
                           motion_format format) {
  if (format == motion_format::bvh || format == motion_format::vmd) {
    return error{error_code::usage, path.string(), 0, 0,
                 "write_motion_assimp writes glTF; BVH is write_bvh_file's, VMD write_vmd_clip's"};
  }
  if (format == motion_format::fbx || format == motion_format::collada) {
    // Measured (tests/unit/io/motion_export_test.cpp): assimp 5.2's own importer refuses what its
    // FBX exporter writes for a skeleton ("FBX-Tokenize ... block offset is out of range") and
    // its Collada exporter's animation ("Unable to resolve library reference ..._matrix-input").
    return error{error_code::usage, path.string(), 0, 0,
                 std::string("assimp's ") + (format == motion_format::fbx ? "FBX" : "Collada") +
                     " exporter writes skeleton animations that assimp itself cannot read back; write glTF "
                     "(.glb, which Blender, three.js and Unity read) or BVH"};
  }
  if (range.begin >= range.end || range.end > m.num_frames) {
    return error{error_code::range, path.string(), 0, 0,
                 "frames " + std::to_string(range.begin) + " to " + std::to_string(range.end) +
                     " of a motion of " + std::to_string(m.num_frames) + " frames"};
  }
  if (!(m.frame_time_s > 0))
    return error{error_code::value, path.string(), 0, 0, "the motion has no frame time"};
  return detail::export_scene(*detail::motion_scene(m, range), path, format);
}

}  // namespace dancecut
