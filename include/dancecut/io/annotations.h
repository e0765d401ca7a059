// Beat and boundary time files in the forms other tools read and write: one reader for every
// command that takes beats or boundaries (`--beats`, `eval --truth`), and the writers `tempo` uses
// (docs/formats/annotations.md).
//
// Forms read (the first line that is not blank or a '#' comment decides):
//  - Audacity label track (Audacity's "Export Labels", Sonic Visualiser's label export): lines
//    "start<TAB>end[<TAB>label]", times in seconds; the start is the time, the label is kept.
//    Audacity's spectral-selection lines (starting with '\') are skipped.
//  - CSV with a header row (recognised by a ',' and a first field that is not a number): the time
//    column is the one named time_s, time, seconds, sec, start_s, start, onset_time, onset, beat_s
//    or beat_time (any case; the first of these found); a column named label or name is kept as
//    the label; other columns are ignored. librosa users write `pd.DataFrame({"time": t}).to_csv`.
//  - One number a line (seconds), as `synth --beats-out` writes; a second field after a space,
//    tab or comma is ignored (so "1.5,0.8" is the beat at 1.5 s).
// A UTF-8 byte order mark and CR line ends are accepted.
#pragma once

#include <filesystem>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/eval/truth.h"

namespace dancecut {

enum class time_list_form { plain, csv, audacity };

// "one number a line", "CSV", "Audacity label track".
std::string_view time_list_form_name(time_list_form f);

struct time_list {
  time_list_form form = time_list_form::plain;
  std::vector<double> times_s;      // in file order
  std::vector<std::string> labels;  // per time: the Audacity label or the CSV label column, else ""
  std::vector<int> lines;           // per time: its 1-based line in the file
  std::string time_column;          // CSV: the header's name of the time column
};

// Parses `text` (`source` names it in messages). Fails with error_code::syntax (source:line, what
// was found, which forms are expected) on a line whose time is not a finite number, a CSV header
// with no time column (its columns listed) or a row with too few fields; error_code::value when
// no time is found. Does not require the times to increase (callers say what they need).
result<time_list> parse_time_list(std::string_view text, std::string_view source);

// Reads a file through read_input_file (error_code::io when it cannot be read) and parses it.
result<time_list> read_time_list(const std::filesystem::path& path);

// True when the first line that is not blank or a comment has the look of an Audacity label track
// ("number<TAB>number...") or of a CSV header with a time column whose other columns are only
// index, label, name, end, end_s, strength, confidence, beat or unnamed: the forms `eval --truth`
// reads as time boundaries instead of its count list and annotators' vote CSV (eval/truth.h).
bool is_time_table(std::string_view text);

// A truth file for `eval --truth` in every form: a time table (is_time_table: an Audacity label
// track or a CSV of times) as time boundaries (truth_entry::time_s, in file order, a repeated time
// merged), the "# annotator:" and "# content_hash:" comments kept; anything else through
// read_truth_file (a count list, or the annotators' vote CSV). Fails as read_time_list or
// read_truth_file.
result<truth_file> read_truth_any_form(const std::filesystem::path& path);

// Writers, with `labels` empty or one per time:
// an Audacity label track, one point label per time ("t<TAB>t<TAB>label"), times with 6 decimals;
void write_audacity_labels(std::ostream& out, std::span<const double> times_s,
                           std::span<const std::string> labels);
// a CSV: header "index,time_s,label[,VALUE_COLUMN]", one row per time (index from 0, numbers in
// their shortest round-trip form, the label quoted when it holds a comma or a quote), with a
// fourth column named `value_column` holding `values` when both are given (one value per time).
void write_times_csv(std::ostream& out, std::span<const double> times_s, std::span<const std::string> labels,
                     std::string_view value_column = {}, std::span<const double> values = {});

}  // namespace dancecut
