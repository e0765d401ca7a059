#include "dancecut/io/annotations.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "dancecut/core/format.h"
#include "dancecut/core/input_file.h"

namespace dancecut {
namespace {

constexpr std::string_view k_forms =
    "one time in seconds a line, a CSV with a header naming its time column (time_s, time, start, onset...), "
    "or an Audacity label track (start<TAB>end<TAB>label)";

// The CSV header names of the time column, in order of preference.
constexpr std::array<std::string_view, 10> k_time_columns = {
    "time_s", "time", "seconds", "sec", "start_s", "start", "onset_time", "onset", "beat_s", "beat_time"};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool parse_number(std::string_view s, double& v) {
  s = trim(s);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc{} && p == s.data() + s.size() && std::isfinite(v);
}

// The file's lines without BOM and CR; `skip` tells blank and comment lines.
struct line_view {
  std::string_view text;
  int number = 0;
};
std::vector<line_view> data_lines(std::string_view text) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::vector<line_view> out;
  std::size_t pos = 0;
  int n = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    std::string_view line =
        text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    ++n;
    const std::string_view t = trim(line);
    if (!t.empty() && t.front() != '#') out.push_back({line, n});
    if (nl == std::string_view::npos) break;
    pos = nl + 1;
  }
  return out;
}

// Splits a CSV line on commas, honouring double quotes ("a,b" is one field, "" a quote).
std::vector<std::string> split_csv(std::string_view line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  for (std::string& f : fields) f = std::string(trim(f));
  return fields;
}

std::vector<std::string_view> split_tabs(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t tab = line.find('\t', pos);
    out.push_back(line.substr(pos, tab == std::string_view::npos ? std::string_view::npos : tab - pos));
    if (tab == std::string_view::npos) break;
    pos = tab + 1;
  }
  return out;
}

bool looks_audacity(std::string_view line) {
  const auto f = split_tabs(trim(line));
  double a = 0.0, b = 0.0;
  return f.size() >= 2 && parse_number(f[0], a) && parse_number(f[1], b);
}

// A CSV header: a comma, and a first field that is not a number. Returns the time column's index
// (npos when the header has none).
bool looks_csv_header(std::string_view line, std::size_t& time_column, std::vector<std::string>& names) {
  if (line.find(',') == std::string_view::npos) return false;
  names = split_csv(line);
  double v = 0.0;
  if (names.empty() || parse_number(names[0], v)) return false;
  time_column = std::string::npos;
  for (std::string_view want : k_time_columns) {
    for (std::size_t i = 0; i < names.size() && time_column == std::string::npos; ++i) {
      if (lower(names[i]) == want) time_column = i;
    }
    if (time_column != std::string::npos) break;
  }
  return true;
}

error syntax_at(std::string_view source, int line, std::string message) {
  error e = make_error(error_code::syntax, std::move(message));
  e.file = std::string(source);
  e.line = line;
  e.column = 1;
  return e;
}

}  // namespace

std::string_view time_list_form_name(time_list_form f) {
  switch (f) {
    case time_list_form::plain:
      return "one number a line";
    case time_list_form::csv:
      return "CSV";
    case time_list_form::audacity:
      return "Audacity label track";
  }
  return "one number a line";
}

bool is_time_table(std::string_view text) {
  const auto lines = data_lines(text);
  if (lines.empty()) return false;
  if (looks_audacity(lines.front().text)) return true;
  std::size_t col = 0;
  std::vector<std::string> names;
  if (!looks_csv_header(lines.front().text, col, names) || col == std::string::npos) return false;
  // A vote CSV (eval/truth.h) may hold a time column too, beside its annotators' columns: a time
  // table's other columns are only these.
  constexpr std::array<std::string_view, 9> k_other = {"",      "index",    "label",      "name", "end",
                                                       "end_s", "strength", "confidence", "beat"};
  for (const std::string& n : names) {
    const std::string l = lower(n);
    const bool time = std::find(k_time_columns.begin(), k_time_columns.end(), l) != k_time_columns.end();
    if (!time && std::find(k_other.begin(), k_other.end(), l) == k_other.end()) return false;
  }
  return true;
}

result<time_list> parse_time_list(std::string_view text, std::string_view source) {
  time_list out;
  const auto lines = data_lines(text);
  if (lines.empty()) {
    return with_file(make_error(error_code::value, "holds no times; expected " + std::string(k_forms)),
                     std::string(source));
  }
  std::size_t time_column = 0, label_column = std::string::npos;
  std::vector<std::string> names;
  std::size_t first = 0;
  if (looks_audacity(lines.front().text)) {
    out.form = time_list_form::audacity;
  } else if (looks_csv_header(lines.front().text, time_column, names)) {
    out.form = time_list_form::csv;
    if (time_column == std::string::npos) {
      std::string listed;
      for (const std::string& n : names) listed += (listed.empty() ? "" : ", ") + n;
      return syntax_at(source, lines.front().number,
                       "a CSV header with no time column (its columns: " + listed +
                           "); name the column of times in seconds time_s, time, start or onset");
    }
    out.time_column = names[time_column];
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string n = lower(names[i]);
      if ((n == "label" || n == "name") && label_column == std::string::npos) label_column = i;
    }
    first = 1;
  }
  for (std::size_t i = first; i < lines.size(); ++i) {
    const std::string_view line = trim(lines[i].text);
    const int n = lines[i].number;
    double t = 0.0;
    std::string label;
    if (out.form == time_list_form::audacity) {
      if (line.front() == '\\') continue;  // a spectral selection ("\<TAB>low<TAB>high") of the label above
      const auto f = split_tabs(line);
      if (f.size() < 2 || !parse_number(f[0], t)) {
        return syntax_at(source, n,
                         "expected an Audacity label line \"start<TAB>end<TAB>label\" (seconds), found \"" +
                             std::string(line.substr(0, 60)) + "\"");
      }
      if (f.size() >= 3) label = std::string(trim(f[2]));
    } else if (out.form == time_list_form::csv) {
      const std::vector<std::string> f = split_csv(line);
      if (f.size() <= time_column || !parse_number(f[time_column], t)) {
        return syntax_at(source, n,
                         "expected a time in seconds in column " + std::to_string(time_column + 1) + " (\"" +
                             out.time_column + "\"), found \"" + std::string(line.substr(0, 60)) + "\"");
      }
      if (label_column < f.size()) label = f[label_column];
    } else {
      const std::size_t end = line.find_first_of(" \t,");
      if (!parse_number(line.substr(0, end), t)) {
        return syntax_at(source, n,
                         "expected a time in seconds, found \"" + std::string(line.substr(0, 60)) +
                             "\"; the forms read are " + std::string(k_forms));
      }
    }
    out.times_s.push_back(t);
    out.labels.push_back(std::move(label));
    out.lines.push_back(n);
  }
  if (out.times_s.empty()) {
    return with_file(make_error(error_code::value, "the " + std::string(time_list_form_name(out.form)) +
                                                       " holds no times; expected " + std::string(k_forms)),
                     std::string(source));
  }
  return out;
}

result<time_list> read_time_list(const std::filesystem::path& path) {
  auto text = read_input_file(path, "a list of times (" + std::string(k_forms) + ")");
  if (!text) return std::move(text).take_error();
  return parse_time_list(*text, path.string());
}

result<truth_file> read_truth_any_form(const std::filesystem::path& path) {
  auto text = read_input_file(
      path, "a truth file (a boundary list, an annotation CSV, a CSV of times or an Audacity label track)");
  if (!text) return std::move(text).take_error();
  if (!is_time_table(*text)) return parse_truth(*text, path.string());
  auto times = parse_time_list(*text, path.string());
  if (!times) return std::move(times).take_error();
  // The comment header (annotator, content hash), read by parse_truth from the comment lines alone
  // (and a count, so that they make a list).
  std::string comments;
  for (std::size_t pos = 0; pos < text->size();) {
    const std::size_t nl = std::min(text->find('\n', pos), text->size());
    const std::string_view line = trim(std::string_view(*text).substr(pos, nl - pos));
    if (!line.empty() && line.front() == '#') comments += std::string(line) + "\n";
    pos = nl + 1;
  }
  auto header = parse_truth(comments + "0\n", path.string());
  truth_file t;
  t.source = path.string();
  if (header) {
    t.annotator = header->annotator;
    t.content_hash = header->content_hash;
  }
  for (std::size_t i = 0; i < times->times_s.size(); ++i) {
    const double v = times->times_s[i];
    if (v < 0.0) {
      return syntax_at(path.string(), times->lines[i],
                       "a boundary time of " + format_number(v) + " s; expected a time >= 0 s");
    }
    const bool seen =
        std::any_of(t.entries.begin(), t.entries.end(), [&](const truth_entry& e) { return e.time_s == v; });
    if (!seen) t.entries.push_back(truth_entry{-1, v, times->lines[i], {}});
  }
  return t;
}

void write_audacity_labels(std::ostream& out, std::span<const double> times_s,
                           std::span<const std::string> labels) {
  char buf[64];
  for (std::size_t i = 0; i < times_s.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.6f\t%.6f\t", times_s[i], times_s[i]);
    out << buf << (i < labels.size() ? labels[i] : std::string()) << "\n";
  }
}

void write_times_csv(std::ostream& out, std::span<const double> times_s, std::span<const std::string> labels,
                     std::string_view value_column, std::span<const double> values) {
  const bool with_values = !value_column.empty() && values.size() == times_s.size();
  out << "index,time_s,label" << (with_values ? "," + std::string(value_column) : std::string()) << "\n";
  for (std::size_t i = 0; i < times_s.size(); ++i) {
    std::string label = i < labels.size() ? labels[i] : std::string();
    if (label.find_first_of(",\"\n") != std::string::npos) {
      std::string q = "\"";
      for (char c : label) q += c == '"' ? std::string("\"\"") : std::string(1, c);
      label = q + "\"";
    }
    out << i << "," << format_number(times_s[i]) << "," << label;
    if (with_values) out << "," << format_number(values[i]);
    out << "\n";
  }
}

}  // namespace dancecut
