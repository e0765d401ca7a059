#include "dancecut/io/motion_file.h"

#include <algorithm>
#include <cctype>
#include <fstream>

#include "dancecut/bvh/reader.h"
#include "dancecut/io/mmd.h"
#include "io/detail/assimp_reader.h"

namespace dancecut {

std::string_view motion_format_name(motion_format f) {
  switch (f) {
    case motion_format::bvh:
      return "bvh";
    case motion_format::fbx:
      return "fbx";
    case motion_format::gltf:
      return "gltf";
    case motion_format::collada:
      return "collada";
    case motion_format::vmd:
      return "vmd";
  }
  return "bvh";
}

motion_format motion_format_of(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".bvh") return motion_format::bvh;
  if (ext == ".fbx") return motion_format::fbx;
  if (ext == ".gltf" || ext == ".glb") return motion_format::gltf;
  if (ext == ".dae") return motion_format::collada;
  if (ext == ".vmd") return motion_format::vmd;
  // No known extension: look at the first bytes.
  std::ifstream in(path, std::ios::binary);
  char head[512] = {};
  in.read(head, sizeof head);
  const std::string_view h(head, static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  if (h.starts_with("glTF")) return motion_format::gltf;
  if (h.starts_with("Vocaloid Motion Data")) return motion_format::vmd;
  if (h.starts_with("Kaydara FBX Binary") || h.find("FBXHeaderExtension") != std::string_view::npos)
    return motion_format::fbx;
  if (h.find("<COLLADA") != std::string_view::npos) return motion_format::collada;
  if (h.find("\"asset\"") != std::string_view::npos && h.find("\"version\"") != std::string_view::npos)
    return motion_format::gltf;
  return motion_format::bvh;
}

result<motion> read_motion(const std::filesystem::path& path, const motion_read_options& options,
                           motion_file_info* info) {
  const motion_format format = motion_format_of(path);
  if (info != nullptr) *info = motion_file_info{format, {}, 0, 0.0};
  if (format != motion_format::vmd && !options.model.empty()) {
    return error{error_code::usage, path.string(), 0, 0,
                 "--model gives the PMX model of a VMD motion; this is a " +
                     std::string(motion_format_name(format)) + " file"};
  }
  if (format == motion_format::vmd) {
    if (options.model.empty()) {
      return error{error_code::usage, path.string(), 0, 0,
                   "a VMD motion holds no skeleton: give the PMX model it is made for with --model FILE.pmx"};
    }
    if (options.fps != 0.0 || (!options.animation.empty() && options.animation != "0")) {
      return error{error_code::usage, path.string(), 0, 0,
                   "a VMD motion is one animation at 30 fps: --fps and --animation do not apply"};
    }
    auto m = read_vmd_motion(path, options.model);
    if (m && info != nullptr) {
      info->animations.push_back(animation_info{"", m->duration_s(), 30.0, m->skeleton.num_joints()});
      info->sample_fps = 30.0;
    }
    return m;
  }
  if (format != motion_format::bvh) return detail::read_with_assimp(path, options, info);
  if (!options.animation.empty() && options.animation != "0") {
    return error{error_code::usage, path.string(), 0, 0,
                 "--animation \"" + options.animation + "\": a BVH file holds one motion (index 0)"};
  }
  if (options.fps != 0.0) {
    return error{error_code::usage, path.string(), 0, 0,
                 "--fps resamples keyed animation (FBX, glTF, Collada); a BVH file has its own Frame Time"};
  }
  bvh_read_options ro;
  ro.threads = options.threads;
  auto m = read_bvh_file(path, ro);
  if (m && info != nullptr) {
    info->animations.push_back(animation_info{"", m->duration_s(), m->fps(), m->skeleton.num_joints()});
    info->sample_fps = m->fps();
  }
  return m;
}

}  // namespace dancecut
