// BVH reader: a line-based hierarchy parser and a fast, optionally parallel, MOTION parser.
//
// The MOTION block is nearly all of a file's bytes. Each value goes through a fast path for plain
// decimals ("-12.345678": at most 19 digits, no exponent) that is exact whenever the digits fit in
// 53 bits and there are at most 22 of them after the point: the integer mantissa and the power of
// ten are both exact doubles, and one IEEE division rounds correctly (Clinger 1990; fast_float's
// fast path rests on the same fact). Anything else (exponents, longer mantissas, "inf", "nan") goes
// to std::from_chars, which is exact for every input. On large files the block is split at line
// ends into one chunk per thread: a cheap first pass counts the rows of each chunk, and each
// thread then parses its chunk straight into its place in the one frames x channels array.
#include "dancecut/bvh/reader.h"

#include "dancecut/core/format.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "dancecut/core/input_file.h"

namespace dancecut {

namespace {

constexpr std::array<double, 23> k_pow10 = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                            1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                            1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// Asks for transparent huge pages on a large, not yet touched buffer. On this kind of machine (a
// VM, THP in "madvise" mode) first-touch page faults cost more than parsing: a 100 MB file plus its
// 80 MB motion array is 45,000 faults with 4 KB pages and under 100 with 2 MB pages.
void advise_huge_pages(const void* p, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  if (bytes < 2 * huge) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(p) + huge - 1) & ~(huge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(huge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
inline bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Shows a piece of input in a message: printable ASCII as is, other bytes as \xNN, at most 32 chars.
std::string quote(std::string_view s) {
  std::string out = "'";
  std::size_t n = 0;
  for (char ch : s) {
    if (++n > 32) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7f) {
      out += ch;
    } else {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out + "'";
}

// The token starting at p (up to blank or line end), for messages.
std::string_view token_at(const char* p, const char* end) {
  const char* q = p;
  while (q < end && !is_blank(*q) && *q != '\n') ++q;
  if (q == p && q < end) ++q;
  return {p, static_cast<std::size_t>(q - p)};
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

std::optional<channel> parse_channel(std::string_view s) {
  static constexpr std::array<std::string_view, 6> names = {"Xposition", "Yposition", "Zposition",
                                                            "Xrotation", "Yrotation", "Zrotation"};
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (iequals(s, names[i])) return static_cast<channel>(i);
  }
  return std::nullopt;
}

// Parses one number at p (no leading blanks). On success advances p and returns true.
// Accepts an optional sign ('+' or '-'), then anything std::from_chars accepts.
inline bool parse_number(const char*& p, const char* end, double& out) {
  const char* s = p;
  bool negative = false;
  if (s < end && (*s == '-' || *s == '+')) {
    negative = *s == '-';
    ++s;
  }
  // Fast path: digits [. digits], at most 19 significant digits, followed by a separator.
  {
    const char* q = s;
    std::uint64_t mantissa = 0;
    int digits = 0;
    while (q < end && is_digit(*q)) {
      mantissa = mantissa * 10 + static_cast<std::uint64_t>(*q - '0');
      ++q;
      ++digits;
    }
    int fraction = 0;
    if (q < end && *q == '.') {
      ++q;
      while (q < end && is_digit(*q)) {
        mantissa = mantissa * 10 + static_cast<std::uint64_t>(*q - '0');
        ++q;
        ++fraction;
      }
    }
    const int total = digits + fraction;
    if (total > 0 && total <= 19 && fraction <= 22 && mantissa <= (std::uint64_t{1} << 53) &&
        (q == end || is_blank(*q) || *q == '\n')) {
      double v = static_cast<double>(mantissa) / k_pow10[static_cast<std::size_t>(fraction)];
      out = negative ? -v : v;
      p = q;
      return true;
    }
  }
  // General path. from_chars takes no '+', so it starts after a '+' (a "+-1" stays an error).
  const char* start = (p < end && *p == '+') ? p + 1 : p;
  if (start < end && (*start == '+' || (*p == '+' && *start == '-'))) return false;
  double v = 0.0;
  auto r = std::from_chars(start, end, v, std::chars_format::general);
  if (r.ec != std::errc() && r.ec != std::errc::result_out_of_range) return false;
  if (r.ec == std::errc::result_out_of_range) {
    // Too large (then reported as not finite by the caller) or too small for a double: read it
    // as a long double (x87: range 1e+-4932) and narrow, giving +-inf, a denormal or +-0.
    long double wide = 0.0L;
    const auto rw = std::from_chars(start, end, wide, std::chars_format::general);
    if (rw.ec == std::errc()) {
      v = static_cast<double>(wide);
    } else {  // beyond even that: the exponent's sign says which way
      const std::string_view token(start, static_cast<std::size_t>(r.ptr - start));
      const auto e = token.find_first_of("eE");
      const bool tiny = e != std::string_view::npos && e + 1 < token.size() && token[e + 1] == '-';
      v = tiny ? 0.0 : HUGE_VAL;
      if (*start == '-') v = -v;
    }
  }
  out = v;
  p = r.ptr;
  return true;
}

struct located_error {
  int line = 0;
  int column = 0;
  error_code code = error_code::syntax;
  std::string message;
};

// ---------------------------------------------------------------------------------------------
// Hierarchy
// ---------------------------------------------------------------------------------------------

struct line_view {
  std::string_view text;  // without the line end; leading blanks kept
  int number = 0;         // 1-based
};

class line_reader {
 public:
  line_reader(const char* begin, const char* end, int first_line) : p_(begin), end_(end), line_(first_line) {}
  bool next(line_view& out) {
    if (p_ >= end_) return false;
    const char* nl = static_cast<const char*>(std::memchr(p_, '\n', static_cast<std::size_t>(end_ - p_)));
    const char* stop = nl ? nl : end_;
    out.text = std::string_view(p_, static_cast<std::size_t>(stop - p_));
    out.number = line_;
    p_ = nl ? nl + 1 : end_;
    ++line_;
    return true;
  }
  const char* position() const { return p_; }
  int line() const { return line_; }

 private:
  const char* p_;
  const char* end_;
  int line_;
};

struct word {
  std::string_view text;
  int column = 0;  // 1-based
};

std::vector<word> split_words(std::string_view line) {
  std::vector<word> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && !is_blank(line[j])) ++j;
    words.push_back({line.substr(i, j - i), static_cast<int>(i + 1)});
    i = j;
  }
  return words;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

struct pending_node {
  std::string name;
  int parent = -1;
  bool end_site = false;
  bool has_offset = false;
  bool has_channels = false;
  bool has_children = false;
  std::array<double, 3> offset{};
  std::vector<channel> channels;
  int line = 0;
};

struct hierarchy_result {
  std::vector<pending_node> nodes;
  const char* motion_begin = nullptr;  // first byte after the MOTION line
  int motion_line = 0;                 // line number of the line after MOTION
};

class hierarchy_parser {
 public:
  hierarchy_parser(const char* begin, const char* end) : lines_(begin, end, 1) {}

  std::optional<located_error> run(hierarchy_result& out) {
    line_view lv;
    bool seen_hierarchy = false;
    while (lines_.next(lv)) {
      auto words = split_words(lv.text);
      if (words.empty()) continue;
      const std::string_view first = words[0].text;
      if (!seen_hierarchy) {
        if (!iequals(first, "HIERARCHY")) {
          return err(lv.number, words[0].column,
                     "expected 'HIERARCHY' at the start of a BVH file, found " + quote(lv.text));
        }
        seen_hierarchy = true;
        if (words.size() > 1) return unexpected(lv.number, words[1], "the end of the line after HIERARCHY");
        continue;
      }
      if (iequals(first, "ROOT") || iequals(first, "JOINT")) {
        if (auto e = open_joint(lv, words)) return e;
      } else if (iequals(first, "End")) {
        if (words.size() < 2 || !iequals(words[1].text, "Site")) {
          return err(lv.number, words[0].column, "expected 'End Site', found " + quote(trim(lv.text)));
        }
        if (auto e = expect_no_pending(lv.number, words[0].column)) return e;
        if (stack_.empty()) return err(lv.number, words[0].column, "'End Site' outside any joint block");
        if (nodes_.size() >= k_bvh_max_points) return too_many_points(lv.number, words[0].column);
        pending_ = pending_node{};
        pending_->end_site = true;
        pending_->parent = stack_.back();
        pending_->name = nodes_[static_cast<std::size_t>(stack_.back())].name + "_End";
        pending_->line = lv.number;
        std::size_t next = 2;
        if (next < words.size() && words[next].text == "{") {
          if (auto e = open_block(lv.number, words[next].column)) return e;
          ++next;
        }
        if (next < words.size()) return unexpected(lv.number, words[next], "'{' or the end of the line");
      } else if (first == "{") {
        if (auto e = open_block(lv.number, words[0].column)) return e;
        if (words.size() > 1) return unexpected(lv.number, words[1], "the end of the line after '{'");
      } else if (first == "}") {
        if (pending_) return err(lv.number, words[0].column, "expected '{' to open " + describe_pending() + ", found '}'");
        if (stack_.empty()) return err(lv.number, words[0].column, "unbalanced braces: '}' with no open joint block");
        stack_.pop_back();
        if (words.size() > 1) return unexpected(lv.number, words[1], "the end of the line after '}'");
      } else if (iequals(first, "OFFSET")) {
        if (auto e = parse_offset(lv, words)) return e;
      } else if (iequals(first, "CHANNELS")) {
        if (auto e = parse_channels(lv, words)) return e;
      } else if (iequals(first, "MOTION")) {
        if (pending_) return err(lv.number, words[0].column, "expected '{' to open " + describe_pending() + ", found MOTION");
        if (!stack_.empty()) {
          const auto& open = nodes_[static_cast<std::size_t>(stack_.back())];
          return err(lv.number, words[0].column,
                     "unbalanced braces: MOTION reached with " + std::to_string(stack_.size()) +
                         " joint block(s) still open (innermost: '" + open.name + "' from line " +
                         std::to_string(open.line) + "); expected '}'");
        }
        if (nodes_.empty()) return err(lv.number, words[0].column, "MOTION before any ROOT: the hierarchy is empty");
        out.nodes = std::move(nodes_);
        out.motion_begin = lines_.position();
        out.motion_line = lines_.line();
        return std::nullopt;
      } else {
        return err(lv.number, words[0].column,
                   "unexpected " + quote(first) +
                       "; expected ROOT, JOINT, End Site, OFFSET, CHANNELS, '{', '}' or MOTION");
      }
    }
    const int last = std::max(1, lines_.line() - 1);
    if (!seen_hierarchy) return err(1, 1, "empty file: expected a BVH file starting with 'HIERARCHY'");
    if (pending_) return err(last, 0, "truncated hierarchy: the file ends before '{' opens " + describe_pending());
    if (!stack_.empty()) {
      const auto& open = nodes_[static_cast<std::size_t>(stack_.back())];
      return err(last, 0,
                 "truncated hierarchy: the file ends inside joint '" + open.name + "' (opened at line " +
                     std::to_string(open.line) + "); expected '}' and then MOTION");
    }
    if (nodes_.empty()) return err(last, 0, "truncated hierarchy: no ROOT found; expected 'ROOT <name>'");
    return err(last, 0, "truncated file: the hierarchy ends without a MOTION section");
  }

 private:
  static std::optional<located_error> err(int line, int column, std::string message) {
    return located_error{line, column, error_code::syntax, std::move(message)};
  }
  static std::optional<located_error> unexpected(int line, const word& w, std::string_view expected) {
    return err(line, w.column, "unexpected " + quote(w.text) + "; expected " + std::string(expected));
  }
  std::optional<located_error> too_many_points(int line, int column) const {
    return located_error{line, column, error_code::value,
                         "more than " + std::to_string(k_bvh_max_points) +
                             " joints and End Sites; expected at most that many (docs/bvh_format.md, Limits)"};
  }
  std::string describe_pending() const {
    return pending_->end_site ? "the End Site of '" + nodes_[static_cast<std::size_t>(pending_->parent)].name + "'"
                              : "joint '" + pending_->name + "'";
  }
  std::optional<located_error> expect_no_pending(int line, int column) {
    if (pending_) return err(line, column, "expected '{' to open " + describe_pending());
    return std::nullopt;
  }

  std::optional<located_error> open_joint(const line_view& lv, const std::vector<word>& words) {
    const bool is_root = iequals(words[0].text, "ROOT");
    if (auto e = expect_no_pending(lv.number, words[0].column)) return e;
    if (is_root && !stack_.empty()) {
      return err(lv.number, words[0].column,
                 "ROOT inside joint '" + nodes_[static_cast<std::size_t>(stack_.back())].name +
                     "'; expected JOINT, End Site or '}'");
    }
    if (!is_root && stack_.empty()) return err(lv.number, words[0].column, "JOINT outside any ROOT block; expected ROOT");
    if (!stack_.empty() && nodes_[static_cast<std::size_t>(stack_.back())].end_site) {
      return err(lv.number, words[0].column, "an End Site cannot have child joints");
    }
    // The name is the rest of the line: names may hold spaces and ':' ("mixamorig:Hips").
    std::string_view rest = trim(lv.text.substr(static_cast<std::size_t>(words[0].column - 1) + words[0].text.size()));
    bool opens = false;
    if (!rest.empty() && rest.back() == '{') {
      rest = trim(rest.substr(0, rest.size() - 1));
      opens = true;
    }
    if (rest.empty()) return err(lv.number, words[0].column, "expected a joint name after " + std::string(words[0].text));
    if (rest.size() > k_bvh_max_name_bytes) {
      return located_error{lv.number, static_cast<int>(rest.data() - lv.text.data()) + 1, error_code::value,
                           "joint name of " + std::to_string(rest.size()) + " bytes (" + quote(rest) +
                               "); expected at most " + std::to_string(k_bvh_max_name_bytes) + " bytes"};
    }
    if (nodes_.size() >= k_bvh_max_points) return too_many_points(lv.number, words[0].column);
    // Roles and --joints find joints by name: a second joint of the same name would be invisible.
    const auto [seen, fresh] = name_lines_.try_emplace(std::string(rest), lv.number);
    if (!fresh) {
      return located_error{lv.number, static_cast<int>(rest.data() - lv.text.data()) + 1, error_code::value,
                           "joint name " + quote(rest) + " is already used at line " + std::to_string(seen->second) +
                               "; expected every ROOT and JOINT to have its own name"};
    }
    pending_ = pending_node{};
    pending_->name = std::string(rest);
    pending_->parent = stack_.empty() ? -1 : stack_.back();
    pending_->line = lv.number;
    if (opens) return open_block(lv.number, static_cast<int>(lv.text.rfind('{') + 1));
    return std::nullopt;
  }

  std::optional<located_error> open_block(int line, int column) {
    if (!pending_) return err(line, column, "unexpected '{': expected ROOT, JOINT or End Site before it");
    if (pending_->parent >= 0) {
      auto& parent = nodes_[static_cast<std::size_t>(pending_->parent)];
      parent.has_children = true;
    }
    nodes_.push_back(std::move(*pending_));
    pending_.reset();
    stack_.push_back(static_cast<int>(nodes_.size() - 1));
    return std::nullopt;
  }

  pending_node* current(const line_view& lv, const word& w, std::optional<located_error>& e) {
    if (pending_) {
      e = err(lv.number, w.column, "expected '{' to open " + describe_pending() + ", found " + quote(w.text));
      return nullptr;
    }
    if (stack_.empty()) {
      e = err(lv.number, w.column, quote(w.text) + " outside any joint block");
      return nullptr;
    }
    auto& node = nodes_[static_cast<std::size_t>(stack_.back())];
    if (node.has_children) {
      e = err(lv.number, w.column, quote(w.text) + " of joint '" + node.name + "' after its child joints; expected it before them");
      return nullptr;
    }
    return &node;
  }

  std::optional<located_error> parse_offset(const line_view& lv, const std::vector<word>& words) {
    std::optional<located_error> e;
    pending_node* node = current(lv, words[0], e);
    if (!node) return e;
    if (node->has_offset) return err(lv.number, words[0].column, "second OFFSET in joint '" + node->name + "'");
    if (words.size() != 4) {
      return err(lv.number, words[0].column,
                 "OFFSET needs 3 numbers (x y z), found " + std::to_string(words.size() - 1));
    }
    for (std::size_t i = 0; i < 3; ++i) {
      const word& w = words[i + 1];
      const char* p = w.text.data();
      const char* end = p + w.text.size();
      double v = 0.0;
      if (!parse_number(p, end, v) || p != end) {
        return err(lv.number, w.column, "expected a number in OFFSET, found " + quote(w.text));
      }
      if (!std::isfinite(v)) return located_error{lv.number, w.column, error_code::value, "OFFSET value " + quote(w.text) + " is not finite"};
      node->offset[i] = v;
    }
    node->has_offset = true;
    return std::nullopt;
  }

  std::optional<located_error> parse_channels(const line_view& lv, const std::vector<word>& words) {
    std::optional<located_error> e;
    pending_node* node = current(lv, words[0], e);
    if (!node) return e;
    if (node->has_channels) return err(lv.number, words[0].column, "second CHANNELS in joint '" + node->name + "'");
    if (words.size() < 2) return err(lv.number, words[0].column, "expected a channel count after CHANNELS");
    int count = -1;
    auto r = std::from_chars(words[1].text.data(), words[1].text.data() + words[1].text.size(), count);
    if (r.ec != std::errc() || r.ptr != words[1].text.data() + words[1].text.size() || count < 0 || count > 6) {
      return err(lv.number, words[1].column, "expected a channel count from 0 to 6, found " + quote(words[1].text));
    }
    const std::size_t listed = words.size() - 2;
    if (listed != static_cast<std::size_t>(count)) {
      return err(lv.number, words[1].column,
                 "CHANNELS says " + std::to_string(count) + " but lists " + std::to_string(listed) + " channel name(s)");
    }
    for (std::size_t i = 0; i < listed; ++i) {
      const word& w = words[i + 2];
      auto c = parse_channel(w.text);
      if (!c) {
        return err(lv.number, w.column,
                   "unknown channel " + quote(w.text) +
                       "; expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation");
      }
      if (std::find(node->channels.begin(), node->channels.end(), *c) != node->channels.end()) {
        return err(lv.number, w.column, "channel " + quote(w.text) + " listed twice");
      }
      node->channels.push_back(*c);
    }
    node->has_channels = true;
    return std::nullopt;
  }

  line_reader lines_;
  std::unordered_map<std::string, int> name_lines_;  // ROOT/JOINT name -> its line
  std::vector<pending_node> nodes_;
  std::vector<int> stack_;
  std::optional<pending_node> pending_;
};

// ---------------------------------------------------------------------------------------------
// MOTION rows
// ---------------------------------------------------------------------------------------------

struct chunk {
  const char* begin = nullptr;
  const char* end = nullptr;
  int first_line = 0;
  std::size_t first_row = 0;
  std::size_t rows = 0;   // counted rows (lines with content)
  int lines = 0;          // '\n' count
};

// Counts lines and non-blank lines in [begin, end).
void count_rows(chunk& c) {
  const char* p = c.begin;
  std::size_t rows = 0;
  int lines = 0;
  while (p < c.end) {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(c.end - p)));
    const char* stop = nl ? nl : c.end;
    const char* q = p;
    while (q < stop && is_blank(*q)) ++q;
    if (q < stop) ++rows;
    if (!nl) break;
    ++lines;
    p = nl + 1;
  }
  c.rows = rows;
  c.lines = lines;
}

// Parses rows of [c.begin, c.end) into out (rows beyond `capacity` rows are counted, not stored).
// Returns the number of rows seen, or an error.
std::optional<located_error> parse_rows(const chunk& c, std::size_t num_channels, double* out,
                                        std::size_t capacity, std::size_t& rows_seen) {
  const char* p = c.begin;
  const char* const end = c.end;
  int line = c.first_line;
  const char* line_start = p;
  std::size_t row = c.first_row;
  while (p < end) {
    // Start of a line.
    while (p < end && is_blank(*p)) ++p;
    if (p == end) break;
    if (*p == '\n') {
      ++p;
      ++line;
      line_start = p;
      continue;
    }
    std::size_t count = 0;
    double* dst = row < capacity ? out + row * num_channels : nullptr;
    while (true) {
      while (p < end && is_blank(*p)) ++p;
      if (p == end || *p == '\n') break;
      double v = 0.0;
      const char* start = p;
      if (!parse_number(p, end, v)) {
        return located_error{line, static_cast<int>(start - line_start + 1), error_code::syntax,
                             "frame " + std::to_string(row) + ": expected a number, found " + quote(token_at(start, end))};
      }
      if (p < end && !is_blank(*p) && *p != '\n') {
        return located_error{line, static_cast<int>(p - line_start + 1), error_code::syntax,
                             "frame " + std::to_string(row) + ": unexpected " + quote(token_at(p, end)) +
                                 " after the number " + quote(std::string_view(start, static_cast<std::size_t>(p - start)))};
      }
      if (!std::isfinite(v)) {
        return located_error{line, static_cast<int>(start - line_start + 1), error_code::value,
                             "frame " + std::to_string(row) + ": value " + quote(std::string_view(start, static_cast<std::size_t>(p - start))) +
                                 " is not a finite number (NaN and Inf are not allowed)"};
      }
      if (dst && count < num_channels) dst[count] = v;
      ++count;
    }
    if (count != num_channels) {
      return located_error{line, 1, error_code::syntax,
                           "frame " + std::to_string(row) + " has " + std::to_string(count) + " value(s), expected " +
                               std::to_string(num_channels) + " (one per channel in the hierarchy)"};
    }
    ++row;
    if (p < end) {  // at '\n'
      ++p;
      ++line;
      line_start = p;
    }
  }
  rows_seen = row - c.first_row;
  return std::nullopt;
}

// Parses "Frames: N" / "Frame Time: T" (keywords in any case, the colon may touch the number).
struct motion_header {
  std::size_t frames = 0;
  double frame_time_s = 0.0;
  const char* data_begin = nullptr;
  int data_line = 0;
};

// When `t` starts with `keyword` (any letter case; a space in the keyword matches one or more
// blanks: "Frame<TAB>Time:", "Frame  Time:"), returns what follows it.
std::optional<std::string_view> after_keyword(std::string_view t, std::string_view keyword) {
  std::size_t i = 0;
  for (std::size_t k = 0; k < keyword.size(); ++k) {
    if (keyword[k] == ' ') {
      if (i >= t.size() || !is_blank(t[i])) return std::nullopt;
      while (i < t.size() && is_blank(t[i])) ++i;
      continue;
    }
    if (i >= t.size() || !iequals(t.substr(i, 1), keyword.substr(k, 1))) return std::nullopt;
    ++i;
  }
  return t.substr(i);
}

std::optional<located_error> parse_motion_header(const char* begin, const char* end, int first_line,
                                                 motion_header& out) {
  line_reader lines(begin, end, first_line);
  line_view lv;
  int stage = 0;
  while (stage < 2 && lines.next(lv)) {
    std::string_view t = trim(lv.text);
    if (t.empty()) continue;
    const int col = static_cast<int>(t.data() - lv.text.data()) + 1;
    std::string_view keyword = stage == 0 ? "Frames:" : "Frame Time:";
    const std::optional<std::string_view> rest = after_keyword(t, keyword);
    if (!rest) {
      return located_error{lv.number, col, error_code::syntax,
                           "expected '" + std::string(keyword) + "' after " + (stage == 0 ? "MOTION" : "the Frames line") +
                               ", found " + quote(t)};
    }
    std::string_view value = trim(*rest);
    const int vcol = static_cast<int>(value.data() - lv.text.data()) + 1;
    if (stage == 0) {
      unsigned long long n = 0;
      auto r = std::from_chars(value.data(), value.data() + value.size(), n);
      if (value.empty() || r.ec != std::errc() || r.ptr != value.data() + value.size()) {
        return located_error{lv.number, vcol, error_code::syntax,
                             "expected a whole number of frames after 'Frames:', found " + quote(value)};
      }
      out.frames = static_cast<std::size_t>(n);
    } else {
      const char* p = value.data();
      const char* e = p + value.size();
      double v = 0.0;
      if (value.empty() || !parse_number(p, e, v) || p != e) {
        return located_error{lv.number, vcol, error_code::syntax,
                             "expected a number of seconds after 'Frame Time:', found " + quote(value)};
      }
      if (!std::isfinite(v) || v <= 0.0) {
        return located_error{lv.number, vcol, error_code::value,
                             "Frame Time must be a positive number of seconds, found " + quote(value)};
      }
      if (v < k_bvh_min_frame_time_s || v > k_bvh_max_frame_time_s) {
        return located_error{lv.number, vcol, error_code::value,
                             "Frame Time " + quote(value) + " s (" + format_significant(1.0 / v, 4) +
                                 " fps) is outside 0.0005 to 2 s (2000 to 0.5 fps); is it in seconds? "
                                 "(33.3 ms per frame is 'Frame Time: 0.0333')"};
      }
      out.frame_time_s = v;
    }
    ++stage;
  }
  if (stage < 2) {
    return located_error{std::max(first_line - 1, lines.line() - 1), 0, error_code::syntax,
                         stage == 0 ? "truncated file: expected 'Frames: N' after MOTION"
                                    : "truncated file: expected 'Frame Time: T' after the Frames line"};
  }
  out.data_begin = lines.position();
  out.data_line = lines.line();
  return std::nullopt;
}

error to_error(std::string_view source, located_error e) {
  error out;
  out.code = e.code;
  out.file = std::string(source);
  out.line = e.line;
  out.column = e.column;
  out.message = std::move(e.message);
  return out;
}

}  // namespace

result<motion> parse_bvh(std::string_view text, std::string_view source, const bvh_read_options& options) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF &&
      static_cast<unsigned char>(text[1]) == 0xBB && static_cast<unsigned char>(text[2]) == 0xBF) {
    begin += 3;  // UTF-8 byte order mark
  }
  if (begin == end) {
    return to_error(source, {1, 1, error_code::syntax, "empty file: expected a BVH file starting with 'HIERARCHY'"});
  }

  hierarchy_result h;
  {
    hierarchy_parser parser(begin, end);
    if (auto e = parser.run(h)) return to_error(source, std::move(*e));
  }

  motion m;
  m.source = std::string(source);
  for (auto& node : h.nodes) {
    if (!node.has_offset) {
      return to_error(source, {node.line, 0, error_code::syntax,
                               (node.end_site ? "the End Site of '" + h.nodes[static_cast<std::size_t>(node.parent)].name + "'"
                                              : "joint '" + node.name + "'") +
                                   " has no OFFSET; expected 'OFFSET x y z' inside its block"});
    }
    m.skeleton.add_point(std::move(node.name), node.parent, node.offset, node.end_site, node.channels);
  }

  motion_header mh;
  if (auto e = parse_motion_header(h.motion_begin, end, h.motion_line, mh)) return to_error(source, std::move(*e));
  m.frame_time_s = mh.frame_time_s;

  const std::size_t nch = m.skeleton.num_channels();
  if (nch > 0 && mh.frames > k_bvh_max_values / nch) {
    return to_error(source, {h.motion_line, 0, error_code::value,
                             "Frames: " + std::to_string(mh.frames) + " x " + std::to_string(nch) +
                                 " channels is more than " + std::to_string(k_bvh_max_values) +
                                 " values; expected at most that many (docs/bvh_format.md, Limits)"});
  }
  if (nch == 0) {
    // No channels: rows are empty and cannot be counted; the header's count stands. A value
    // there is still an error: it would otherwise be silently dropped.
    chunk all{mh.data_begin, end, mh.data_line, 0, 0, 0};
    std::size_t rows = 0;
    if (auto e = parse_rows(all, 0, nullptr, 0, rows)) return to_error(source, std::move(*e));
    // Each frame is still a line (the writer writes an empty row per frame): a count the text
    // cannot hold would size every later per-frame array from the header alone.
    const auto lines = static_cast<std::size_t>(std::count(mh.data_begin, end, '\n')) + 1;
    if (mh.frames > lines) {
      return to_error(source, {h.motion_line, 0, error_code::value,
                               "the header says Frames: " + std::to_string(mh.frames) + " but only " +
                                   std::to_string(lines) + " line(s) follow; with no channels each frame is an empty line"});
    }
    m.num_frames = mh.frames;
    return m;
  }

  // Never allocate more than the text could hold: a row of n values takes at least 2n bytes.
  const std::size_t data_bytes = static_cast<std::size_t>(end - mh.data_begin);
  const std::size_t max_rows = data_bytes / (2 * nch) + 1;
  const std::size_t capacity = std::min(mh.frames, max_rows);
  m.values.reserve(capacity * nch);
  advise_huge_pages(m.values.data(), capacity * nch * sizeof(double));
  m.values.resize(capacity * nch);

  unsigned threads = options.threads;
  if (threads == 0) {
    threads = data_bytes >= options.parallel_min_bytes ? std::max(1u, std::thread::hardware_concurrency()) : 1u;
  }
  threads = std::clamp(threads, 1u, 64u);
  if (data_bytes < 4096) threads = 1;

  std::vector<chunk> chunks(threads);
  {
    const char* p = mh.data_begin;
    for (unsigned t = 0; t < threads; ++t) {
      chunks[t].begin = p;
      const char* target = t + 1 == threads ? end : mh.data_begin + data_bytes * (t + 1) / threads;
      if (target < p) target = p;
      const char* nl = target >= end ? nullptr
                                     : static_cast<const char*>(std::memchr(target, '\n', static_cast<std::size_t>(end - target)));
      p = nl ? nl + 1 : end;
      chunks[t].end = p;
    }
  }

  // Chunk 0 starts parsing at once. Thread t first counts the rows and lines of the chunks
  // before its own (a memchr pass, far cheaper than parsing) to learn where its rows go.
  std::size_t total_rows = 0;
  std::vector<std::optional<located_error>> errors(threads);
  std::vector<std::size_t> seen(threads, 0);
  chunks[0].first_line = mh.data_line;
  auto run_chunk = [&](unsigned t) {
    chunk c = chunks[t];
    if (t > 0) {
      int line = mh.data_line;
      std::size_t row = 0;
      for (unsigned u = 0; u < t; ++u) {
        chunk before = chunks[u];
        count_rows(before);
        line += before.lines;
        row += before.rows;
      }
      c.first_line = line;
      c.first_row = row;
    }
    errors[t] = parse_rows(c, nch, m.values.data(), capacity, seen[t]);
  };
  {
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(run_chunk, t);
    run_chunk(0);
    for (auto& th : pool) th.join();
  }
  for (unsigned t = 0; t < threads; ++t) total_rows += seen[t];
  for (auto& e : errors) {
    if (e) return to_error(source, std::move(*e));
  }
  if (total_rows != mh.frames) {
    return to_error(source, {h.motion_line, 0, error_code::syntax,
                             "the header says Frames: " + std::to_string(mh.frames) + " but the MOTION block has " +
                                 std::to_string(total_rows) + " row(s) of values"});
  }
  m.num_frames = total_rows;
  return m;
}

result<motion> read_bvh_file(const std::filesystem::path& path, const bvh_read_options& options) {
  const std::string name = path.string();
  auto fail = [&](const std::string& why) { return with_file(make_error(error_code::io, why), name); };
  const int fd = ::open(name.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return fail(std::string("cannot open the file: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    ::close(fd);
    return fail(std::string("cannot read the file: ") + std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd);
    return fail("is a folder, expected a BVH file");
  }
  note_input_file(fd, path);  // an output may not replace it (core/input_file.h)
  // A regular file is read with one read() into a buffer of its size that is not zero-filled
  // first (std::string would write every byte twice); pipes and devices grow a string.
  const bool regular = S_ISREG(st.st_mode);
  std::unique_ptr<char[]> buffer;
  std::string grown;
  char* data = nullptr;
  std::size_t capacity = 0;
  if (regular) {
    capacity = static_cast<std::size_t>(std::max<off_t>(st.st_size, 0));
    buffer.reset(new char[std::max<std::size_t>(capacity, 1)]);
    advise_huge_pages(buffer.get(), capacity);
    data = buffer.get();
  } else {
    grown.resize(65536);
    data = grown.data();
    capacity = grown.size();
  }
  std::size_t got = 0;
  while (true) {
    if (got == capacity) {
      if (regular) break;  // exactly the size stat gave: no second buffer
      grown.resize(grown.size() * 2);
      data = grown.data();
      capacity = grown.size();
    }
    const ssize_t n = ::read(fd, data + got, capacity - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      return fail(std::string("cannot read the file: ") + std::strerror(errno));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return parse_bvh(std::string_view(data, got), name, options);
}

}  // namespace dancecut
