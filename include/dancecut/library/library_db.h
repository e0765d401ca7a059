// A library of choreography units in one SQLite file (docs/formats/library-sqlite.md): the takes
// indexed, their segments and each segment's descriptors (descriptor.h). Readable with the sqlite3
// shell or Python's sqlite3 module; this class is dancecut's own reader and writer.
//
//   auto db = library_db::open("library.sqlite", library_db::mode::read_write);
//   db->write_take(take, segments);          // one transaction: the take's old rows are replaced
//   auto takes = db->takes();                 // every take, by path
//   auto segs = db->segments_of(take_id);     // with their descriptors
//
// Safety: WAL journal, one transaction per take (a crash or kill leaves whole takes only), and a
// busy timeout so a second writer waits for the first (then fails with a clear message).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/library/descriptor.h"

struct sqlite3;

namespace dancecut {

// Version of the file's tables (meta table, key "schema_version"). A version-1 file is upgraded
// in place when opened read_write and read as it is when opened read_only.
inline constexpr int k_library_schema_version = 2;

// takes.cut_source: where a take's boundaries came from.
inline constexpr const char* k_cut_automatic = "automatic";  // the segmentation method's
inline constexpr const char* k_cut_edited = "edited";        // a segments file edited by hand (view --edit)
inline constexpr const char* k_cut_file = "file";            // a segments file the method wrote, given back

// One row of `takes`.
struct take_record {
  std::int64_t id = 0;       // set by the library
  std::string path;          // as indexed (the folder given + the file's relative path)
  std::string content_hash;  // the digits of the file's content hash (core/content_hash.h; either algorithm)
  std::int64_t size_bytes = 0;
  std::int64_t frames = 0;
  double fps = 0.0;
  double duration_s = 0.0;
  std::string skeleton_signature;  // skeleton_signature(): joint names, hierarchy and channels
  std::string joint_convention;    // body_roles::convention
  double body_height = 0.0;        // file units
  double leg_length = 0.0;         // file units
  std::string unit_guess;          // body_measures::unit_guess
  std::string up_axis;             // "x", "y" or "z"
  double bpm = 0.0;
  std::string tempo_source;  // tempo_source::kind: "manual", "beats", "estimated", ...
  std::string tempo_description;
  std::optional<double> tempo_confidence, phase_confidence;
  double count0_s = 0.0;
  int phrase_length = 8;
  int num_counts = 0;
  std::string parameters;           // JSON: the options the take was analysed with (the skip key)
  std::string parameters_hash;      // fnv1a64_hex(parameters)
  std::string analysis_parameters;  // JSON: every feature and segmentation parameter used
  std::string status = "ok";        // "ok" or "failed"
  std::string error;                // the failure's message when failed
  std::string dancecut_version;
  std::string cut_source = k_cut_automatic;  // k_cut_automatic, k_cut_edited or k_cut_file
  std::string segments_document;             // the dancecut-segments JSON of a cut given by file, else empty
  int phrase_offset = 0;                     // count_grid::phrase_offset
  std::vector<double> count_times;  // every count's time, s (count_grid::times_s); empty in version-1 rows
};

// One row of `segments` with its row of `descriptors`.
struct segment_record {
  std::int64_t id = 0;  // set by the library
  std::int64_t take_id = 0;
  int position = 0;  // 0-based order in the take
  std::int64_t start_count = 0, end_count = 0;
  std::string start_label, end_label;           // "P.C" phrase labels (count_grid::label)
  std::int64_t start_frame = 0, end_frame = 0;  // end inclusive (the clip writer's convention)
  double start_s = 0.0, end_s = 0.0;
  std::string cues;  // cue names of the starting boundary, comma separated
  double score = 0.0;
  std::string dancecut_version;
  unit_descriptor descriptor;
};

// 64-bit FNV-1a of `bytes` as 16 hex digits (change detection, not security).
std::string fnv1a64_hex(std::string_view bytes);
// A hash of the skeleton's joint names, parents and channels: takes with the same signature share
// one skeleton layout.
std::string skeleton_signature(const skeleton& s);

class library_db {
 public:
  enum class mode { read_only, read_write };

  // Opens (read_write: creates when missing) a library. Fails with error_code::io when the file
  // cannot be opened or is not SQLite, error_code::value when it is no dancecut library or its
  // schema version is not this dancecut's (the message says which and what to do).
  static result<library_db> open(const std::filesystem::path& path, mode m, int busy_timeout_ms = 60000);

  library_db(library_db&& o) noexcept;
  library_db& operator=(library_db&& o) noexcept;
  library_db(const library_db&) = delete;
  library_db& operator=(const library_db&) = delete;
  ~library_db();

  const std::filesystem::path& path() const { return path_; }
  // Closes the file now (the destructor does otherwise); the object is then unusable.
  void close();

  // A value of the meta table; empty when absent.
  result<std::string> meta(std::string_view key) const;
  status set_meta(std::string_view key, std::string_view value);

  // Every take, sorted by path.
  result<std::vector<take_record>> takes() const;
  result<std::optional<take_record>> take_by_path(std::string_view path) const;
  result<std::optional<take_record>> take_by_id(std::int64_t id) const;

  // Writes a take and its segments in one transaction, replacing the rows of a take with the same
  // path (the take keeps its id; its segments get new ones). Returns the take's id. Fails with
  // error_code::io (nothing written) when the file is busy past the timeout, full or read-only.
  result<std::int64_t> write_take(const take_record& take, std::span<const segment_record> segments);

  // The take's segments in order, with descriptors when `with_descriptors`.
  result<std::vector<segment_record>> segments_of(std::int64_t take_id, bool with_descriptors = true) const;
  result<std::optional<segment_record>> segment_by_id(std::int64_t id, bool with_descriptors = true) const;

  // Counts of rows: takes (ok), takes (failed), segments.
  struct totals {
    std::int64_t takes_ok = 0, takes_failed = 0, segments = 0;
    double hours = 0.0;
  };
  result<totals> count() const;

  sqlite3* handle() const { return db_; }

 private:
  status check_schema(mode m);  // open(): the file's format and schema version (upgrades version 1)
  status create_schema();       // open(): the tables and meta rows of a new file
  library_db() = default;
  sqlite3* db_ = nullptr;
  std::filesystem::path path_;
  const char* take_columns_ = nullptr;  // the takes columns to read (set by open for the file's version)
};

}  // namespace dancecut
