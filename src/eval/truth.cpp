#include "dancecut/eval/truth.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>

#include "dancecut/core/input_file.h"
#include "dancecut/core/text.h"

namespace dancecut {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

error syntax_at(std::string_view source, int line, int column, std::string message) {
  error e = make_error(error_code::syntax, std::move(message));
  e.file = std::string(source);
  e.line = line;
  e.column = column;
  return e;
}

// Splits text into lines (LF or CRLF), removing a UTF-8 BOM.
std::vector<std::string_view> split_lines(std::string_view text) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::vector<std::string_view> lines;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    std::string_view line =
        text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    if (nl == std::string_view::npos) break;
    pos = nl + 1;
  }
  return lines;
}

std::string_view strip_comment(std::string_view line) {
  const std::size_t hash = line.find('#');
  return trim(hash == std::string_view::npos ? line : line.substr(0, hash));
}

bool parse_int(std::string_view s, std::int64_t& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc{} && p == s.data() + s.size();
}

bool parse_double(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc{} && p == s.data() + s.size() && std::isfinite(out);
}

std::string quoted(std::string_view s) {
  std::string q = "\"";
  q += s.size() > 40 ? std::string(s.substr(0, 40)) + "..." : std::string(s);
  q += "\"";
  return q;
}

std::vector<std::string_view> split_csv(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t pos = 0;
  while (true) {
    const std::size_t c = line.find(',', pos);
    cells.push_back(trim(line.substr(pos, c == std::string_view::npos ? std::string_view::npos : c - pos)));
    if (c == std::string_view::npos) break;
    pos = c + 1;
  }
  return cells;
}

result<truth_file> parse_list(const std::vector<std::string_view>& lines, std::string_view source) {
  truth_file t;
  t.source = std::string(source);
  std::set<std::int64_t> seen_counts;
  std::set<double> seen_times;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line_no = static_cast<int>(i + 1);
    std::string_view s = strip_comment(lines[i]);
    if (s.empty()) continue;
    truth_entry e;
    e.line = line_no;
    if (const std::size_t c = lines[i].find("changes:"); c != std::string_view::npos && c > lines[i].find('#')) {
      std::string_view rest = trim(lines[i].substr(c + 8));
      e.changes = std::string(rest.substr(0, std::min(rest.find_first_of(" \t;"), rest.size())));
    }
    if (s.back() == 's' || s.back() == 'S') {
      const std::string_view num = trim(s.substr(0, s.size() - 1));
      double v = 0.0;
      if (!parse_double(num, v) || v < 0.0) {
        return syntax_at(
            source, line_no, 1,
            "found " + quoted(s) + "; expected a time in seconds >= 0 with an 's' suffix (\"12.25s\")");
      }
      e.time_s = v;
      if (!seen_times.insert(v).second) continue;
    } else {
      std::int64_t v = 0;
      if (!parse_int(s, v) || v < 0) {
        double d = 0.0;
        const bool looks_like_time = parse_double(s, d);
        return syntax_at(
            source, line_no, 1,
            "found " + quoted(s) + "; expected a count (an integer >= 0) or a time with an 's' suffix" +
                (looks_like_time ? " (write \"" + std::string(s) + "s\" for a time in seconds)" : ""));
      }
      e.count = v;
      if (!seen_counts.insert(v).second) continue;
    }
    t.entries.push_back(e);
  }
  if (t.entries.empty()) {
    error e = make_error(error_code::missing,
                         "no boundary found; expected one count or one time with an 's' suffix per line");
    e.file = std::string(source);
    return e;
  }
  return t;
}

result<truth_file> parse_csv(const std::vector<std::string_view>& lines, std::string_view source) {
  truth_file t;
  t.source = std::string(source);
  t.annotated = true;
  int count_col = -1;
  std::vector<int> skip_cols;
  std::vector<int> vote_cols;
  std::size_t num_cols = 0;
  bool have_layout = false;
  std::set<std::int64_t> seen;
  std::int64_t next_count = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line_no = static_cast<int>(i + 1);
    const std::string_view s = strip_comment(lines[i]);
    if (s.empty()) continue;
    const std::vector<std::string_view> cells = split_csv(s);
    if (!have_layout) {
      have_layout = true;
      num_cols = cells.size();
      bool header = false;
      for (std::string_view c : cells) {
        std::int64_t v = 0;
        if (!parse_int(c, v)) header = true;
      }
      if (header) {
        for (std::size_t c = 0; c < cells.size(); ++c) {
          const std::string name = ascii_lower(cells[c]);
          if (name == "count") {
            count_col = static_cast<int>(c);
          } else if (name == "time_s" || name == "time" || name == "label") {
            skip_cols.push_back(static_cast<int>(c));
          } else {
            vote_cols.push_back(static_cast<int>(c));
            t.annotators.push_back(cells[c].empty() ? "a" + std::to_string(vote_cols.size())
                                                    : std::string(cells[c]));
          }
        }
        if (vote_cols.empty()) {
          return syntax_at(source, line_no, 1,
                           "the header names no annotator column; expected e.g. \"count,dancer1,dancer2\"");
        }
        continue;
      }
      for (std::size_t c = 0; c < cells.size(); ++c) {
        vote_cols.push_back(static_cast<int>(c));
        t.annotators.push_back("a" + std::to_string(c + 1));
      }
    }
    if (cells.size() != num_cols) {
      return syntax_at(source, line_no, 1,
                       "found " + std::to_string(cells.size()) + " columns; expected " +
                           std::to_string(num_cols) + " like the first row");
    }
    // 1-based column of cell c, for messages.
    auto column_of = [&](std::size_t c) {
      std::size_t col = 1, seen_commas = 0;
      for (std::size_t k = 0; k < s.size() && seen_commas < c; ++k) {
        if (s[k] == ',') {
          ++seen_commas;
          col = k + 2;
        }
      }
      return static_cast<int>(col);
    };
    std::int64_t count = next_count;
    if (count_col >= 0) {
      const std::size_t c = static_cast<std::size_t>(count_col);
      if (!parse_int(cells[c], count) || count < 0) {
        return syntax_at(
            source, line_no, column_of(c),
            "found " + quoted(cells[c]) + " in column \"count\"; expected an integer count >= 0");
      }
    }
    if (!seen.insert(count).second) {
      return syntax_at(source, line_no, 1,
                       "count " + std::to_string(count) + " appears twice; expected one row per count");
    }
    next_count = count + 1;
    std::vector<std::uint8_t> row;
    for (int vc : vote_cols) {
      const std::size_t c = static_cast<std::size_t>(vc);
      if (cells[c] != "0" && cells[c] != "1") {
        return syntax_at(source, line_no, column_of(c),
                         "found " + quoted(cells[c]) + " for annotator \"" + t.annotators[row.size()] +
                             "\"; expected 0 or 1");
      }
      row.push_back(cells[c] == "1" ? 1 : 0);
    }
    t.row_counts.push_back(count);
    t.votes.push_back(std::move(row));
    t.row_lines.push_back(line_no);
  }
  if (t.row_counts.empty()) {
    error e = make_error(error_code::missing, "no data row found; expected one row per count with 0/1 votes");
    e.file = std::string(source);
    return e;
  }
  return t;
}

}  // namespace

std::string_view truth_level_name(truth_level level) {
  switch (level) {
    case truth_level::all:
      return "all";
    case truth_level::majority:
      return "majority";
    case truth_level::any:
      return "any";
  }
  return "all";
}

std::optional<truth_level> truth_level_from_name(std::string_view name) {
  if (name == "all") return truth_level::all;
  if (name == "majority") return truth_level::majority;
  if (name == "any") return truth_level::any;
  return std::nullopt;
}

std::vector<truth_entry> truth_file::boundaries(truth_level level) const {
  if (!annotated) return entries;
  std::vector<truth_entry> out;
  const std::size_t n = annotators.size();
  for (std::size_t r = 0; r < row_counts.size(); ++r) {
    std::size_t marks = 0;
    for (std::uint8_t v : votes[r]) marks += v;
    bool is_boundary = false;
    switch (level) {
      case truth_level::all:
        is_boundary = n > 0 && marks == n;
        break;
      case truth_level::majority:
        is_boundary = 2 * marks > n;
        break;
      case truth_level::any:
        is_boundary = marks > 0;
        break;
    }
    if (is_boundary) {
      truth_entry e;
      e.count = row_counts[r];
      e.line = row_lines[r];
      out.push_back(e);
    }
  }
  return out;
}

namespace {

// The value of a "# key: value" comment line, or empty.
std::string header_field(const std::vector<std::string_view>& lines, std::string_view key) {
  for (std::string_view line : lines) {
    std::string_view s = trim(line);
    if (s.empty() || s.front() != '#') continue;
    s = trim(s.substr(1));
    if (s.size() > key.size() && s.substr(0, key.size()) == key && s[key.size()] == ':') {
      return std::string(trim(s.substr(key.size() + 1)));
    }
  }
  return {};
}

result<truth_file> parse_truth_lines(const std::vector<std::string_view>& lines, std::string_view source) {
  for (std::string_view line : lines) {
    const std::string_view s = strip_comment(line);
    if (s.empty()) continue;
    if (s.find(',') != std::string_view::npos) return parse_csv(lines, source);
    break;
  }
  return parse_list(lines, source);
}

}  // namespace

result<truth_file> parse_truth(std::string_view text, std::string_view source) {
  if (text.find('\0') != std::string_view::npos) {
    error e = make_error(error_code::syntax, "found binary data; expected a text truth file");
    e.file = std::string(source);
    return e;
  }
  const std::vector<std::string_view> lines = split_lines(text);
  auto t = parse_truth_lines(lines, source);
  if (!t) return t;
  t->annotator = header_field(lines, "annotator");
  t->content_hash = header_field(lines, "content_hash");
  return t;
}

result<truth_file> read_truth_file(const std::filesystem::path& path) {
  auto text = read_input_file(path, "a truth file (a boundary list or an annotation CSV)");
  if (!text) return std::move(text).take_error();
  return parse_truth(*text, path.string());
}

}  // namespace dancecut
