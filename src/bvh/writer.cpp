#include "dancecut/bvh/writer.h"

#include <algorithm>
#include <charconv>
#include <sstream>
#include <string>
#include <vector>

#include "dancecut/core/atomic_file.h"
#include "dancecut/core/format.h"

namespace dancecut {

namespace {

// Indentation stops growing at this depth: a tab per level made a 10,000-deep chain (1.9 MB)
// write 252 MB of tabs. Readers ignore indentation, and real skeletons are under 20 deep.
constexpr std::size_t k_max_indent = 32;

void write_hierarchy(std::string& out, const skeleton& s) {
  out += "HIERARCHY\n";
  const std::size_t n = s.num_points();
  std::vector<int> open;  // stack of open points
  auto indent = [&](std::size_t depth) { out.append(std::min(depth, k_max_indent), '\t'); };
  for (std::size_t i = 0; i < n; ++i) {
    const int parent = s.parents[i];
    while (!open.empty() && open.back() != parent) {
      open.pop_back();
      indent(open.size());
      out += "}\n";
    }
    const std::size_t depth = open.size();
    indent(depth);
    if (s.end_site[i]) {
      out += "End Site\n";
    } else {
      out += parent < 0 ? "ROOT " : "JOINT ";
      out += s.names[i];
      out += '\n';
    }
    indent(depth);
    out += "{\n";
    indent(depth + 1);
    out += "OFFSET";
    for (double v : s.offsets[i]) {
      out += ' ';
      append_number(out, v);
    }
    out += '\n';
    if (s.channel_count[i] > 0 || !s.end_site[i]) {
      indent(depth + 1);
      out += "CHANNELS ";
      out += std::to_string(s.channel_count[i]);
      for (std::size_t c = 0; c < s.channel_count[i]; ++c) {
        out += ' ';
        out += channel_name(s.channels[s.channel_begin[i] + c]);
      }
      out += '\n';
    }
    open.push_back(static_cast<int>(i));
  }
  while (!open.empty()) {
    open.pop_back();
    indent(open.size());
    out += "}\n";
  }
}

}  // namespace

status write_bvh(std::ostream& out, const motion& m, frame_range range) {
  if (range.begin > range.end || range.end > m.num_frames) {
    return make_error(error_code::range, "frame range [" + std::to_string(range.begin) + ", " +
                                             std::to_string(range.end) + ") is outside the motion's " +
                                             std::to_string(m.num_frames) + " frames");
  }
  std::string text;
  write_hierarchy(text, m.skeleton);
  text += "MOTION\nFrames: ";
  text += std::to_string(range.end - range.begin);
  text += "\nFrame Time: ";
  append_number(text, m.frame_time_s);
  text += '\n';
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  const std::size_t nch = m.skeleton.num_channels();
  std::string row;
  row.reserve(nch * 12 + 1);
  for (std::size_t f = range.begin; f < range.end; ++f) {
    row.clear();
    const double* v = m.values.data() + f * nch;
    for (std::size_t c = 0; c < nch; ++c) {
      if (c) row += ' ';
      append_number(row, v[c]);
    }
    row += '\n';
    out.write(row.data(), static_cast<std::streamsize>(row.size()));
  }
  if (!out) return make_error(error_code::io, "write failed");
  return ok_status();
}

status write_bvh(std::ostream& out, const motion& m) { return write_bvh(out, m, {0, m.num_frames}); }

result<std::string> to_bvh_string(const motion& m, frame_range range) {
  std::ostringstream out;
  status st = write_bvh(out, m, range);
  if (!st) return std::move(st).take_error();
  return std::move(out).str();
}

status write_bvh_file(const std::filesystem::path& path, const motion& m, frame_range range) {
  return write_file_atomically(path, [&](std::ostream& out) { return write_bvh(out, m, range); });
}

}  // namespace dancecut
