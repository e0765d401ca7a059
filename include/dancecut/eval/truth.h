// Truth files: the boundaries a segmentation is scored against (docs/formats/truth.md).
//
// Two forms are read:
//  - a list: one boundary per line, either a 0-based count ("16") or a time in seconds with an
//    `s` suffix ("12.25s", "12.25 s"); '#' starts a comment; blank lines are ignored; counts and
//    times may be mixed; duplicates are merged;
//  - a CSV (recognised by a ',' on its first data line): one row per count, one 0/1 column per
//    annotator, as in Okada et al. 2015's experiment (five dancers marked each of 112 counts).
//    An optional header row names the columns; a column named `count` gives the row's count
//    (otherwise data row i is count i); a column named `time_s` or `time` is ignored. Scored at
//    the levels all / majority / any (truth_level).
// Comment lines "# annotator: NAME" and "# content_hash: HASH" (written by `dancecut view --edit`
// and `--annotate`) are kept in truth_file::annotator and content_hash.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/core/error.h"

namespace dancecut {

// Which counts of an annotated (CSV) truth are boundaries.
enum class truth_level {
  all,       // every annotator marked it (the paper's truth: "all five agreed", section 5.2)
  majority,  // more than half of the annotators marked it
  any,       // at least one annotator marked it
};

// "all", "majority", "any".
std::string_view truth_level_name(truth_level level);
// Parses a level name; empty when unknown.
std::optional<truth_level> truth_level_from_name(std::string_view name);

// One truth boundary of a list file: a count, or a time (exactly one of them is set).
struct truth_entry {
  std::int64_t count = -1;  // 0-based count index, or -1 when the line gave a time
  double time_s = -1.0;     // seconds from motion frame 0, or -1 when the line gave a count
  int line = 0;             // 1-based line in the file (for messages)
  std::string changes;      // the kinds of change the line's comment names after "changes:"
                            // ("feet,level"; `dancecut synth`, docs/formats/truth.md), or empty
  bool has_count() const { return count >= 0; }
};

struct truth_file {
  std::string source;      // path or name, for messages
  bool annotated = false;  // true for the CSV form
  // From the comment header (`# annotator: NAME`, `# content_hash: fnv1a64:...`), as the viewer's
  // annotation and edit modes write them; empty when absent.
  std::string annotator;
  std::string content_hash;
  std::vector<truth_entry> entries;  // list form: in file order, duplicates merged
  // CSV form:
  std::vector<std::string> annotators;           // column names ("a1".. when there is no header)
  std::vector<std::int64_t> row_counts;          // count of each row
  std::vector<std::vector<std::uint8_t>> votes;  // votes[row][annotator], 0 or 1
  std::vector<int> row_lines;                    // 1-based line of each row

  // The boundaries at `level`: the list's entries (level ignored), or the counts of the CSV rows
  // that enough annotators marked, as count entries.
  std::vector<truth_entry> boundaries(truth_level level = truth_level::all) const;
};

// Parses truth text. Fails with error_code::syntax naming source:line (and column for CSV
// cells) with what was found and what was expected (an integer count >= 0, a time with an `s`
// suffix, a 0/1 vote, the header's number of columns); error_code::missing for a file with no
// boundary line and no CSV row.
result<truth_file> parse_truth(std::string_view text, std::string_view source);

// Reads and parses a truth file (error_code::io when it cannot be read).
result<truth_file> read_truth_file(const std::filesystem::path& path);

}  // namespace dancecut
