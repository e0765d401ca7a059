#include "dancecut/io/positions.h"

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>

namespace dancecut {
namespace {

void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

template <class T>
void append_le(std::string& out, T v) {
  static_assert(std::endian::native == std::endian::little,
                "the .npy writer assumes a little-endian machine");
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

// A CSV field: quoted (quotes doubled) when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& v) {
  if (v.find_first_of(",\"\r\n") == std::string::npos) return v;
  std::string q = "\"";
  for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::string positions_npy(const poses& p, bool float32) {
  std::string header = std::string("{'descr': '") + (float32 ? "<f4" : "<f8") +
                       "', 'fortran_order': False, 'shape': (" + std::to_string(p.num_frames) + ", " +
                       std::to_string(p.num_points) + ", 3), }";
  // magic (6) + version (2) + header length (2) + header + '\n', a multiple of 64.
  const std::size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header.push_back('\n');
  std::string out("\x93NUMPY\x01\x00", 8);
  append_le(out, static_cast<std::uint16_t>(header.size()));
  out += header;
  out.reserve(out.size() + p.positions.size() * 3 * (float32 ? 4 : 8));
  for (const Eigen::Vector3d& v : p.positions) {
    for (int k = 0; k < 3; ++k) {
      if (float32)
        append_le(out, static_cast<float>(v[k]));
      else
        append_le(out, v[k]);
    }
  }
  return out;
}

std::string positions_points_json(const motion& m, const poses& p, int frame_base) {
  nlohmann::ordered_json j;
  j["format"] = "dancecut-points";
  j["version"] = 1;
  j["source"] = m.source;
  j["frame_time_s"] = m.frame_time_s;
  j["fps"] = m.fps();
  j["first_frame"] = static_cast<long long>(p.first_frame) + frame_base;
  j["frame_base"] = frame_base;
  j["shape"] = {p.num_frames, p.num_points, 3};
  j["units"] = "file units (the motion file's own: see dancecut info for the guess)";
  nlohmann::ordered_json pts = nlohmann::ordered_json::array();
  const skeleton& s = m.skeleton;
  for (std::size_t i = 0; i < s.num_points(); ++i) {
    pts.push_back({{"name", s.names[i]}, {"parent", s.parents[i]}, {"end_site", s.end_site[i] != 0}});
  }
  j["points"] = pts;
  return j.dump(2) + "\n";
}

void write_positions_csv(std::ostream& out, const motion& m, const poses& p, int frame_base) {
  std::string line = "frame,time_s";
  for (std::size_t i = 0; i < p.num_points; ++i) {
    for (const char* axis : {"_x", "_y", "_z"}) line += "," + csv_field(m.skeleton.names[i] + axis);
  }
  out << line << "\n";
  for (std::size_t f = 0; f < p.num_frames; ++f) {
    const std::size_t frame = p.first_frame + f;
    line = std::to_string(static_cast<long long>(frame) + frame_base);
    line += ",";
    append_number(line, static_cast<double>(frame) * m.frame_time_s);
    for (std::size_t i = 0; i < p.num_points; ++i) {
      const Eigen::Vector3d& v = p.position(f, i);
      for (int k = 0; k < 3; ++k) {
        line += ",";
        append_number(line, v[k]);
      }
    }
    out << line << "\n";
  }
}

}  // namespace dancecut
