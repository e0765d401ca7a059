// PMX bones, VMD bone keys, and their evaluation onto the flat skeleton (dancecut/io/mmd.h).
// Formats: the PMX 2.0/2.1 specification (PMX仕様.txt, shipped with PMXEditor) and the VMD layout
// as three.js' mmd-parser reads it (bone frame: name[15], frame u32, position 3f, rotation 4f,
// interpolation[64]; curve of axis a: x1 = b[a], y1 = b[a + 4], x2 = b[a + 8], y2 = b[a + 12]).
#include "dancecut/io/mmd.h"

#include <iconv.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "dancecut/core/atomic_file.h"
#include "dancecut/skeleton/euler.h"
#include "dancecut/skeleton/forward_kinematics.h"

namespace dancecut {
namespace {

result<std::string> slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return error{error_code::io, path.string(), 0, 0, "cannot open"};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Converts between encodings with glibc's iconv; invalid bytes fail.
result<std::string> convert(const std::string& text, const char* from, const char* to) {
  iconv_t cd = iconv_open(to, from);
  if (cd == reinterpret_cast<iconv_t>(-1))
    return make_error(error_code::internal, std::string("iconv has no ") + from + " -> " + to);
  std::string out(text.size() * 4 + 8, '\0');
  char* in_p = const_cast<char*>(text.data());
  std::size_t in_left = text.size();
  char* out_p = out.data();
  std::size_t out_left = out.size();
  const std::size_t r = iconv(cd, &in_p, &in_left, &out_p, &out_left);
  iconv_close(cd);
  if (r == static_cast<std::size_t>(-1))
    return make_error(error_code::syntax, std::string("not valid ") + from + " text");
  out.resize(out.size() - out_left);
  return out;
}

// A little-endian reader over a file's bytes; the first failure is kept.
class reader {
 public:
  reader(const std::string& data, const std::filesystem::path& path) : d_(data), path_(path) {}
  bool ok() const { return err_.empty(); }
  std::size_t pos() const { return p_; }
  const std::string& failure() const { return err_; }
  template <class T>
  T get(const char* what) {
    T v{};
    if (!need(sizeof(T), what)) return v;
    std::memcpy(&v, d_.data() + p_, sizeof(T));
    p_ += sizeof(T);
    return v;
  }
  std::string bytes(std::size_t n, const char* what) {
    if (!need(n, what)) return {};
    std::string s = d_.substr(p_, n);
    p_ += n;
    return s;
  }
  void skip(std::size_t n, const char* what) {
    if (need(n, what)) p_ += n;
  }
  // A PMX index of `size` bytes (1, 2 or 4), signed.
  int index(int size, const char* what) {
    if (size == 1) return get<std::int8_t>(what);
    if (size == 2) return get<std::int16_t>(what);
    return get<std::int32_t>(what);
  }
  error fail() const { return error{error_code::syntax, path_.string(), 0, 0, err_}; }

 private:
  bool need(std::size_t n, const char* what) {
    if (!ok()) return false;
    if (d_.size() - p_ < n) {
      err_ = std::string("cut short at byte ") + std::to_string(p_) + " reading " + what + " (" +
             std::to_string(n) + " bytes needed, " + std::to_string(d_.size() - p_) + " left)";
      return false;
    }
    return true;
  }
  const std::string& d_;
  const std::filesystem::path& path_;
  std::size_t p_ = 0;
  std::string err_;
};

template <class T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

// "Vocaloid Motion Data 0002" padded to 30 bytes; bone records are 111 bytes.
constexpr std::size_t k_vmd_magic_size = 30;
constexpr const char* k_vmd_magic = "Vocaloid Motion Data 0002";

// A string cut at its first NUL.
std::string until_nul(const std::string& s) { return s.substr(0, s.find('\0')); }

// Cubic Bezier from (0, 0) to (1, 1) with control points (x1, y1), (x2, y2) in 0..127: y at x.
double bezier_y(double x, std::uint8_t bx1, std::uint8_t by1, std::uint8_t bx2, std::uint8_t by2) {
  const double x1 = bx1 / 127.0, y1 = by1 / 127.0, x2 = bx2 / 127.0, y2 = by2 / 127.0;
  auto curve = [](double t, double a, double b) {
    const double s = 1.0 - t;
    return 3.0 * s * s * t * a + 3.0 * s * t * t * b + t * t * t;
  };
  // x(t) is monotonic for control points in [0, 1]: bisection to 1e-9.
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (curve(mid, x1, x2) < x ? lo : hi) = mid;
  }
  return curve(0.5 * (lo + hi), y1, y2);
}

}  // namespace

std::array<std::uint8_t, 64> vmd_linear_interpolation() {
  std::array<std::uint8_t, 64> b{};
  // Per axis a: x1 = b[a], y1 = b[a + 4], x2 = b[a + 8], y2 = b[a + 12]; the other 48 bytes repeat
  // the 16 shifted, as MMD writes them.
  for (int a = 0; a < 4; ++a) {
    b[static_cast<std::size_t>(a)] = 20;
    b[static_cast<std::size_t>(a + 4)] = 20;
    b[static_cast<std::size_t>(a + 8)] = 107;
    b[static_cast<std::size_t>(a + 12)] = 107;
  }
  for (std::size_t row = 1; row < 4; ++row) {
    for (std::size_t k = 0; k < 16; ++k) b[row * 16 + k] = k + row < 16 ? b[k + row] : 0;
  }
  return b;
}

result<std::vector<pmx_bone>> read_pmx_bones(const std::filesystem::path& path) {
  auto data = slurp(path);
  if (!data) return data.error();
  reader r(*data, path);
  if (r.bytes(4, "the PMX magic") != "PMX ") {
    return error{error_code::syntax, path.string(), 0, 0, "not a PMX model (expected \"PMX \" at byte 0)"};
  }
  const float version = r.get<float>("the version");
  if (r.ok() && !(version >= 2.0f && version < 2.2f)) {
    return error{error_code::syntax, path.string(), 0, 0,
                 "PMX version " + std::to_string(version) + "; expected 2.0 or 2.1"};
  }
  const std::uint8_t nglobals = r.get<std::uint8_t>("the globals count");
  std::array<std::uint8_t, 8> g{};
  for (std::size_t i = 0; i < nglobals; ++i) {
    const std::uint8_t v = r.get<std::uint8_t>("the globals");
    if (i < 8) g[i] = v;
  }
  if (!r.ok()) return r.fail();
  if (nglobals < 8 || g[0] > 1)
    return error{error_code::syntax, path.string(), 0, 0, "PMX globals: expected 8, text encoding 0 or 1"};
  for (std::size_t i = 2; i < 8; ++i) {
    if (g[i] != 1 && g[i] != 2 && g[i] != 4) {
      return error{error_code::syntax, path.string(), 0, 0,
                   "PMX index size " + std::to_string(g[i]) + "; expected 1, 2 or 4"};
    }
  }
  const int vertex_size = g[2], texture_size = g[3], bone_size = g[5];
  const int additional_uv = g[1];
  auto text = [&](const char* what) -> std::string {
    const std::int32_t n = r.get<std::int32_t>(what);
    if (!r.ok() || n < 0) return {};
    const std::string raw = r.bytes(static_cast<std::size_t>(n), what);
    if (g[0] == 1) return raw;
    auto u = convert(raw, "UTF-16LE", "UTF-8");
    return u ? *u : std::string();
  };
  auto count = [&](const char* what) -> std::size_t {
    const std::int32_t n = r.get<std::int32_t>(what);
    return n > 0 ? static_cast<std::size_t>(n) : 0;
  };
  for (const char* what : {"the model name", "the English model name", "the comment", "the English comment"})
    text(what);
  const std::size_t vertices = count("the vertex count");
  for (std::size_t v = 0; v < vertices && r.ok(); ++v) {
    r.skip(32 + 16 * static_cast<std::size_t>(additional_uv), "a vertex");
    const std::uint8_t w = r.get<std::uint8_t>("a vertex weight type");
    const std::size_t b = static_cast<std::size_t>(bone_size);
    switch (w) {
      case 0:
        r.skip(b, "a BDEF1 weight");
        break;
      case 1:
        r.skip(2 * b + 4, "a BDEF2 weight");
        break;
      case 2:
      case 4:
        r.skip(4 * b + 16, "a BDEF4 weight");
        break;
      case 3:
        r.skip(2 * b + 4 + 36, "an SDEF weight");
        break;
      default:
        return error{
            error_code::syntax, path.string(), 0, 0,
            "vertex " + std::to_string(v) + ": weight type " + std::to_string(w) + "; expected 0 to 4"};
    }
    r.skip(4, "a vertex edge scale");
  }
  r.skip(count("the face index count") * static_cast<std::size_t>(vertex_size), "the faces");
  const std::size_t textures = count("the texture count");
  for (std::size_t t = 0; t < textures && r.ok(); ++t) text("a texture path");
  const std::size_t materials = count("the material count");
  for (std::size_t m = 0; m < materials && r.ok(); ++m) {
    text("a material name");
    text("a material English name");
    r.skip(16 + 12 + 4 + 12 + 1 + 16 + 4, "a material's colours");
    r.skip(2 * static_cast<std::size_t>(texture_size) + 1, "a material's textures");
    const std::uint8_t toon_shared = r.get<std::uint8_t>("a material's toon flag");
    r.skip(toon_shared ? 1 : static_cast<std::size_t>(texture_size), "a material's toon");
    text("a material's memo");
    r.skip(4, "a material's face count");
  }
  const std::size_t nbones = count("the bone count");
  std::vector<pmx_bone> bones;
  for (std::size_t i = 0; i < nbones && r.ok(); ++i) {
    pmx_bone b;
    b.name = text("a bone name");
    b.english_name = text("a bone English name");
    for (double& c : b.position) c = r.get<float>("a bone position");
    b.parent = r.index(bone_size, "a bone parent");
    r.skip(4, "a bone layer");
    b.flags = r.get<std::uint16_t>("bone flags");
    if (b.flags & 0x0001)
      r.skip(static_cast<std::size_t>(bone_size), "a bone tail index");
    else
      r.skip(12, "a bone tail offset");
    if (b.flags & 0x0300) {
      b.grant_parent = r.index(bone_size, "a grant parent");
      b.grant_ratio = r.get<float>("a grant ratio");
    }
    if (b.flags & 0x0400) r.skip(12, "a fixed axis");
    if (b.flags & 0x0800) r.skip(24, "local axes");
    if (b.flags & 0x2000) r.skip(4, "an external parent key");
    if (b.flags & 0x0020) {
      b.ik_target = r.index(bone_size, "an IK target");
      r.skip(8, "IK loop count and limit");
      const std::size_t links = count("an IK link count");
      for (std::size_t k = 0; k < links && r.ok(); ++k) {
        b.ik_links.push_back(r.index(bone_size, "an IK link"));
        if (r.get<std::uint8_t>("an IK link limit flag")) r.skip(24, "IK link limits");
      }
    }
    bones.push_back(std::move(b));
  }
  if (!r.ok()) return r.fail();
  for (std::size_t i = 0; i < bones.size(); ++i) {
    if (bones[i].parent >= static_cast<int>(bones.size()) || bones[i].parent == static_cast<int>(i)) {
      return error{error_code::syntax, path.string(), 0, 0,
                   "bone " + std::to_string(i) + " (" + bones[i].name + ") has parent " +
                       std::to_string(bones[i].parent) + "; expected -1 or another of the " +
                       std::to_string(bones.size()) + " bones"};
    }
  }
  return bones;
}

status write_pmx_bones(const std::filesystem::path& path, const std::string& model_name,
                       const std::vector<pmx_bone>& bones) {
  std::string out = "PMX ";
  put(out, 2.0f);
  put<std::uint8_t>(out, 8);
  for (int v : {0, 0, 4, 4, 4, 4, 4, 4}) put(out, static_cast<std::uint8_t>(v));  // UTF-16LE, 4-byte indices
  auto text = [&](const std::string& s) -> status {
    auto u = convert(s, "UTF-8", "UTF-16LE");
    if (!u) return u.error();
    put(out, static_cast<std::int32_t>(u->size()));
    out += *u;
    return ok_status();
  };
  for (const std::string& s :
       {model_name, std::string(), std::string("written by dancecut"), std::string()}) {
    if (auto s2 = text(s); !s2) return s2;
  }
  for (int i = 0; i < 4; ++i) put<std::int32_t>(out, 0);  // vertices, faces, textures, materials
  put(out, static_cast<std::int32_t>(bones.size()));
  for (const pmx_bone& b : bones) {
    if (auto s = text(b.name); !s) return s;
    if (auto s = text(b.english_name); !s) return s;
    for (double c : b.position) put(out, static_cast<float>(c));
    put<std::int32_t>(out, b.parent);
    put<std::int32_t>(out, 0);  // layer
    const std::uint16_t flags = static_cast<std::uint16_t>(b.flags & ~(0x0001 | 0x0400 | 0x0800 | 0x2000));
    put(out, flags);
    for (int k = 0; k < 3; ++k) put(out, 0.0f);  // tail offset
    if (flags & 0x0300) {
      put<std::int32_t>(out, b.grant_parent);
      put(out, static_cast<float>(b.grant_ratio));
    }
    if (flags & 0x0020) {
      put<std::int32_t>(out, b.ik_target);
      put<std::int32_t>(out, 40);
      put(out, 2.0f);
      put(out, static_cast<std::int32_t>(b.ik_links.size()));
      for (int l : b.ik_links) {
        put<std::int32_t>(out, l);
        put<std::uint8_t>(out, 0);
      }
    }
  }
  for (int i = 0; i < 3; ++i) put<std::int32_t>(out, 0);  // morphs, display frames, rigid bodies
  put<std::int32_t>(out, 0);                              // joints
  return write_file_atomically(path, out);
}

result<vmd_motion> read_vmd(const std::filesystem::path& path) {
  auto data = slurp(path);
  if (!data) return data.error();
  reader r(*data, path);
  const std::string magic = until_nul(r.bytes(k_vmd_magic_size, "the VMD magic"));
  if (magic != k_vmd_magic) {
    return error{error_code::syntax, path.string(), 0, 0,
                 "not a VMD motion (expected \"" + std::string(k_vmd_magic) +
                     "\" at byte 0; the old \"0001\" format is not read)"};
  }
  vmd_motion v;
  auto name = [&](std::size_t n, const char* what) -> result<std::string> {
    const std::string raw = until_nul(r.bytes(n, what));
    auto u = convert(raw, "CP932", "UTF-8");
    if (!u)
      return error{error_code::syntax, path.string(), 0, 0,
                   std::string(what) + " at byte " + std::to_string(r.pos() - n) + " is not Shift-JIS"};
    return u;
  };
  auto model = name(20, "the model name");
  if (!model) return model.error();
  v.model_name = *model;
  const std::uint32_t n = r.get<std::uint32_t>("the bone key count");
  if (r.ok() && static_cast<std::size_t>(n) * 111 > data->size() - r.pos()) {
    return error{error_code::syntax, path.string(), 0, 0,
                 std::to_string(n) + " bone keys announced, the file holds room for " +
                     std::to_string((data->size() - r.pos()) / 111)};
  }
  v.keys.reserve(n);
  for (std::uint32_t k = 0; k < n && r.ok(); ++k) {
    vmd_key key;
    auto bone = name(15, "a bone name");
    if (!bone) return bone.error();
    key.bone = *bone;
    key.frame = r.get<std::uint32_t>("a frame number");
    for (float& c : key.translation) c = r.get<float>("a translation");
    for (float& c : key.rotation) c = r.get<float>("a rotation");
    const std::string b = r.bytes(64, "an interpolation");
    if (b.size() == 64) std::memcpy(key.interpolation.data(), b.data(), 64);
    for (float c : key.translation) {
      if (!std::isfinite(c))
        return error{error_code::value, path.string(), 0, 0,
                     "key " + std::to_string(k) + " has a NaN or infinite translation"};
    }
    for (float c : key.rotation) {
      if (!std::isfinite(c))
        return error{error_code::value, path.string(), 0, 0,
                     "key " + std::to_string(k) + " has a NaN or infinite rotation"};
    }
    v.keys.push_back(std::move(key));
  }
  if (!r.ok()) return r.fail();
  return v;
}

status write_vmd(const std::filesystem::path& path, const vmd_motion& v) {
  std::string out(k_vmd_magic);
  out.resize(k_vmd_magic_size, '\0');
  auto name = [&](const std::string& s, std::size_t n, const char* what) -> status {
    auto sj = convert(s, "UTF-8", "CP932");
    if (!sj)
      return error{error_code::value, path.string(), 0, 0,
                   std::string(what) + " \"" + s + "\" has no Shift-JIS form"};
    if (sj->size() > n) {
      return error{error_code::value, path.string(), 0, 0,
                   std::string(what) + " \"" + s + "\" is " + std::to_string(sj->size()) +
                       " bytes in Shift-JIS; VMD holds " + std::to_string(n)};
    }
    std::string field = *sj;
    field.resize(n, '\0');
    out += field;
    return ok_status();
  };
  if (auto s = name(v.model_name, 20, "the model name"); !s) return s;
  put(out, static_cast<std::uint32_t>(v.keys.size()));
  for (const vmd_key& k : v.keys) {
    if (auto s = name(k.bone, 15, "bone name"); !s) return s;
    put(out, k.frame);
    for (float c : k.translation) put(out, c);
    for (float c : k.rotation) put(out, c);
    out.append(reinterpret_cast<const char*>(k.interpolation.data()), 64);
  }
  for (int i = 0; i < 4; ++i) put<std::uint32_t>(out, 0);  // morph, camera, light, self-shadow keys
  return write_file_atomically(path, out);
}

result<motion> read_vmd_motion(const std::filesystem::path& vmd_path, const std::filesystem::path& pmx_path) {
  auto bones = read_pmx_bones(pmx_path);
  if (!bones) return bones.error();
  auto v = read_vmd(vmd_path);
  if (!v) return v.error();
  const std::size_t nb = bones->size();
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < nb; ++i) index.emplace((*bones)[i].name, static_cast<int>(i));
  std::vector<std::vector<const vmd_key*>> keys(nb);
  std::uint32_t last = 0;
  for (const vmd_key& k : v->keys) {
    const auto it = index.find(k.bone);
    if (it == index.end()) continue;
    keys[static_cast<std::size_t>(it->second)].push_back(&k);
    last = std::max(last, k.frame);
  }
  std::size_t keyed = 0;
  for (auto& k : keys) {
    std::stable_sort(k.begin(), k.end(),
                     [](const vmd_key* a, const vmd_key* b) { return a->frame < b->frame; });
    keyed += k.empty() ? 0 : 1;
  }
  if (keyed == 0) {
    return error{
        error_code::value, vmd_path.string(), 0, 0,
        "no key of the motion (made for \"" + v->model_name + "\") names a bone of " + pmx_path.string()};
  }
  // Depth-first order, parents first, children in bone order.
  std::vector<std::vector<int>> children(nb);
  std::vector<int> roots;
  for (std::size_t i = 0; i < nb; ++i) {
    const int p = (*bones)[i].parent;
    (p < 0 ? roots : children[static_cast<std::size_t>(p)]).push_back(static_cast<int>(i));
  }
  std::vector<int> order, point_of(nb, -1);
  std::vector<int> stack(roots.rbegin(), roots.rend());
  while (!stack.empty()) {
    const int b = stack.back();
    stack.pop_back();
    if (point_of[static_cast<std::size_t>(b)] >= 0) continue;
    point_of[static_cast<std::size_t>(b)] = static_cast<int>(order.size());
    order.push_back(b);
    const auto& c = children[static_cast<std::size_t>(b)];
    for (auto it = c.rbegin(); it != c.rend(); ++it) stack.push_back(*it);
  }
  if (order.size() != nb)
    return error{error_code::syntax, pmx_path.string(), 0, 0, "the bone parents form a loop"};
  auto rh = [](const std::array<double, 3>& p) { return Eigen::Vector3d(p[0], p[1], -p[2]); };
  motion m;
  m.source = vmd_path.string();
  m.frame_time_s = 1.0 / 30.0;
  m.num_frames = static_cast<std::size_t>(last) + 1;
  const std::vector<channel> rot = {channel::z_rotation, channel::x_rotation, channel::y_rotation};
  const std::vector<channel> pos_rot = {channel::x_position, channel::y_position, channel::z_position,
                                        channel::z_rotation, channel::x_rotation, channel::y_rotation};
  std::vector<std::uint8_t> translated(nb, 0);
  for (int b : order) {
    const pmx_bone& bone = (*bones)[static_cast<std::size_t>(b)];
    const bool root = bone.parent < 0;
    const Eigen::Vector3d off =
        root ? rh(bone.position)
             : rh(bone.position) - rh((*bones)[static_cast<std::size_t>(bone.parent)].position);
    bool moves = root;
    for (const vmd_key* k : keys[static_cast<std::size_t>(b)])
      moves |= k->translation != std::array<float, 3>{0, 0, 0};
    translated[static_cast<std::size_t>(b)] = moves;
    const bool leaf =
        children[static_cast<std::size_t>(b)].empty() && !root && keys[static_cast<std::size_t>(b)].empty();
    const int parent = root ? -1 : point_of[static_cast<std::size_t>(bone.parent)];
    m.skeleton.add_point(bone.name, parent, {off.x(), off.y(), off.z()}, leaf,
                         leaf ? std::vector<channel>{} : (moves ? pos_rot : rot));
  }
  const std::size_t nc = m.skeleton.num_channels();
  m.values.assign(m.num_frames * nc, 0.0);
  for (int b : order) {
    const std::size_t p = static_cast<std::size_t>(point_of[static_cast<std::size_t>(b)]);
    if (m.skeleton.channel_count[p] == 0) continue;
    const auto& ks = keys[static_cast<std::size_t>(b)];
    const bool root = m.skeleton.parents[p] < 0;
    std::array<double, 3> prev{0, 0, 0};
    std::size_t k = 0;
    for (std::size_t f = 0; f < m.num_frames; ++f) {
      Eigen::Vector3d t = Eigen::Vector3d::Zero();
      Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
      if (!ks.empty()) {
        while (k + 1 < ks.size() && ks[k + 1]->frame <= f) ++k;
        const vmd_key& a = *ks[k];
        auto tv = [](const vmd_key& x) {
          return Eigen::Vector3d(x.translation[0], x.translation[1], -x.translation[2]);
        };
        auto qv = [](const vmd_key& x) {
          return Eigen::Quaterniond(x.rotation[3], -x.rotation[0], -x.rotation[1], x.rotation[2])
              .normalized();
        };
        if (f <= a.frame || k + 1 >= ks.size()) {
          t = tv(a);
          q = qv(a);
        } else {
          const vmd_key& c = *ks[k + 1];
          const double x = (static_cast<double>(f) - a.frame) / (static_cast<double>(c.frame) - a.frame);
          const auto& ip = c.interpolation;  // the curves into the later key
          auto w = [&](std::size_t axis) {
            return bezier_y(x, ip[axis], ip[axis + 4], ip[axis + 8], ip[axis + 12]);
          };
          const Eigen::Vector3d ta = tv(a), tc = tv(c);
          for (std::size_t ax = 0; ax < 3; ++ax)
            t[static_cast<Eigen::Index>(ax)] =
                ta[static_cast<Eigen::Index>(ax)] + (tc - ta)[static_cast<Eigen::Index>(ax)] * w(ax);
          q = qv(a).slerp(w(3), qv(c)).normalized();
        }
      }
      double* out = m.values.data() + f * nc + m.skeleton.channel_begin[p];
      if (translated[static_cast<std::size_t>(b)]) {
        // Roots add to their OFFSET (0 added at rest); other joints replace it: OFFSET + translation.
        const auto& off = m.skeleton.offsets[p];
        for (std::size_t ax = 0; ax < 3; ++ax)
          *out++ = (root ? 0.0 : off[ax]) + t[static_cast<Eigen::Index>(ax)];
      }
      const std::array<double, 3> e = euler_from_matrix(q.toRotationMatrix(), 2, 0, 1, prev);
      prev = e;
      for (double a : e) *out++ = a;
    }
  }
  return m;
}

status write_vmd_clip(const std::filesystem::path& path, const motion& m, frame_range range,
                      const std::string& model_name) {
  if (range.begin >= range.end || range.end > m.num_frames) {
    return error{error_code::range, path.string(), 0, 0,
                 "frames " + std::to_string(range.begin) + " to " + std::to_string(range.end) +
                     " of a motion of " + std::to_string(m.num_frames) + " frames"};
  }
  const skeleton& s = m.skeleton;
  vmd_motion v;
  v.model_name = model_name;
  const auto linear = vmd_linear_interpolation();
  for (std::size_t f = range.begin; f < range.end; ++f) {
    const std::span<const double> row = m.frame(f);
    for (std::size_t p = 0; p < s.num_points(); ++p) {
      if (s.end_site[p]) continue;
      vmd_key k;
      k.bone = s.names[p];
      k.frame = static_cast<std::uint32_t>(f - range.begin);
      k.interpolation = linear;
      Eigen::Vector3d t = Eigen::Vector3d::Zero();
      for (std::size_t c = 0; c < s.channel_count[p]; ++c) {
        const channel ch = s.channels[s.channel_begin[p] + c];
        if (is_rotation(ch)) continue;
        const auto ax = static_cast<std::size_t>(channel_axis(ch));
        const double val = row[s.channel_begin[p] + c];
        t[static_cast<Eigen::Index>(ax)] = s.parents[p] < 0 ? val : val - s.offsets[p][ax];
      }
      Eigen::Quaterniond q = local_rotation(s, row, p);
      q.normalize();
      // Back to MMD's left-handed axes.
      k.translation = {static_cast<float>(t.x()), static_cast<float>(t.y()), static_cast<float>(-t.z())};
      k.rotation = {static_cast<float>(-q.x()), static_cast<float>(-q.y()), static_cast<float>(q.z()),
                    static_cast<float>(q.w())};
      v.keys.push_back(std::move(k));
    }
  }
  return write_vmd(path, v);
}

}  // namespace dancecut
