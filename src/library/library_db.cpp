// The library's SQLite file (include/dancecut/library/library_db.h, docs/formats/library-sqlite.md).
#include "dancecut/library/library_db.h"

#include <sqlite3.h>

#include <bit>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>
#include <utility>

#include "dancecut/core/content_hash.h"

namespace dancecut {

static_assert(std::endian::native == std::endian::little, "pose blobs are little-endian float32");

namespace {

// The tables of the current schema version (docs/formats/library-sqlite.md documents every
// column; version 2 added takes.cut_source and takes.segments_document).
constexpr const char* k_schema = R"sql(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS takes(
  id INTEGER PRIMARY KEY,
  path TEXT NOT NULL UNIQUE,
  content_hash TEXT NOT NULL,
  size_bytes INTEGER NOT NULL,
  frames INTEGER NOT NULL,
  fps REAL NOT NULL,
  duration_s REAL NOT NULL,
  skeleton_signature TEXT NOT NULL,
  joint_convention TEXT NOT NULL,
  body_height REAL NOT NULL,
  leg_length REAL NOT NULL,
  unit_guess TEXT NOT NULL,
  up_axis TEXT NOT NULL,
  bpm REAL NOT NULL,
  tempo_source TEXT NOT NULL,
  tempo_description TEXT NOT NULL,
  tempo_confidence REAL,
  phase_confidence REAL,
  count0_s REAL NOT NULL,
  phrase_length INTEGER NOT NULL,
  num_counts INTEGER NOT NULL,
  parameters TEXT NOT NULL,
  parameters_hash TEXT NOT NULL,
  analysis_parameters TEXT NOT NULL,
  status TEXT NOT NULL CHECK (status IN ('ok', 'failed')),
  error TEXT NOT NULL,
  dancecut_version TEXT NOT NULL,
  cut_source TEXT NOT NULL DEFAULT 'automatic' CHECK (cut_source IN ('automatic', 'edited', 'file')),
  segments_document TEXT NOT NULL DEFAULT '',
  phrase_offset INTEGER NOT NULL DEFAULT 0,
  count_times BLOB NOT NULL DEFAULT x'');
CREATE TABLE IF NOT EXISTS segments(
  id INTEGER PRIMARY KEY,
  take_id INTEGER NOT NULL REFERENCES takes(id) ON DELETE CASCADE,
  position INTEGER NOT NULL,
  start_count INTEGER NOT NULL,
  end_count INTEGER NOT NULL,
  counts INTEGER NOT NULL,
  start_label TEXT NOT NULL,
  end_label TEXT NOT NULL,
  start_frame INTEGER NOT NULL,
  end_frame INTEGER NOT NULL,
  start_s REAL NOT NULL,
  end_s REAL NOT NULL,
  cues TEXT NOT NULL,
  score REAL NOT NULL,
  dancecut_version TEXT NOT NULL,
  UNIQUE (take_id, position));
CREATE TABLE IF NOT EXISTS descriptors(
  segment_id INTEGER PRIMARY KEY REFERENCES segments(id) ON DELETE CASCADE,
  counts INTEGER NOT NULL,
  bpm REAL NOT NULL,
  symmetric_share REAL NOT NULL,
  left_feet TEXT NOT NULL,
  right_feet TEXT NOT NULL,
  landings INTEGER NOT NULL,
  steps_per_count REAL NOT NULL,
  energy REAL NOT NULL,
  travel REAL NOT NULL,
  turn_deg REAL NOT NULL,
  level REAL NOT NULL,
  pose BLOB NOT NULL,
  pose_mirror BLOB NOT NULL,
  search_key BLOB NOT NULL,
  first_pose BLOB NOT NULL,
  first_velocity BLOB NOT NULL,
  first_root_velocity BLOB NOT NULL,
  first_root_height REAL NOT NULL,
  first_left_planted INTEGER NOT NULL,
  first_right_planted INTEGER NOT NULL,
  last_pose BLOB NOT NULL,
  last_velocity BLOB NOT NULL,
  last_root_velocity BLOB NOT NULL,
  last_root_height REAL NOT NULL,
  last_left_planted INTEGER NOT NULL,
  last_right_planted INTEGER NOT NULL,
  dancecut_version TEXT NOT NULL);
CREATE INDEX IF NOT EXISTS segments_take ON segments(take_id);
CREATE INDEX IF NOT EXISTS descriptors_counts ON descriptors(counts);
)sql";

error db_error(sqlite3* db, const std::filesystem::path& path, std::string what) {
  const int code = db ? sqlite3_errcode(db) : SQLITE_ERROR;
  std::string msg = what + ": " + (db ? sqlite3_errmsg(db) : "out of memory");
  if (code == SQLITE_BUSY || code == SQLITE_LOCKED)
    msg +=
        " (another process is writing this library and held it past the busy timeout; run again when it has "
        "finished)";
  else if (code == SQLITE_FULL)
    msg += " (the disk is full; the take being written was rolled back, the library holds only whole takes)";
  else if (code == SQLITE_READONLY)
    msg += " (the file or its folder is read-only)";
  return with_file(make_error(error_code::io, std::move(msg)), path.string());
}

// A prepared statement, finalised on scope exit.
class stmt {
 public:
  stmt(sqlite3* db, const char* sql) { rc_ = sqlite3_prepare_v2(db, sql, -1, &s_, nullptr); }
  ~stmt() { sqlite3_finalize(s_); }
  stmt(const stmt&) = delete;
  stmt& operator=(const stmt&) = delete;
  bool ok() const { return rc_ == SQLITE_OK; }
  sqlite3_stmt* get() const { return s_; }
  void bind(int i, std::int64_t v) { sqlite3_bind_int64(s_, i, v); }
  void bind(int i, int v) { sqlite3_bind_int64(s_, i, v); }
  void bind(int i, double v) { sqlite3_bind_double(s_, i, v); }
  void bind(int i, std::string_view v) {
    sqlite3_bind_text(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
  }
  void bind(int i, const std::string& v) { bind(i, std::string_view(v)); }
  void bind(int i, const char* v) { bind(i, std::string_view(v)); }
  void bind(int i, const std::optional<double>& v) {
    if (v)
      bind(i, *v);
    else
      sqlite3_bind_null(s_, i);
  }
  template <class T>
  void bind_blob(int i, std::span<const T> v) {
    if (v.empty())
      sqlite3_bind_zeroblob(s_, i, 0);  // a null pointer would bind NULL, not an empty blob
    else
      sqlite3_bind_blob(s_, i, v.data(), static_cast<int>(v.size_bytes()), SQLITE_TRANSIENT);
  }
  int step() { return sqlite3_step(s_); }
  void reset() {
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
  }
  std::int64_t i64(int c) const { return sqlite3_column_int64(s_, c); }
  double f64(int c) const { return sqlite3_column_double(s_, c); }
  std::optional<double> opt(int c) const {
    if (sqlite3_column_type(s_, c) == SQLITE_NULL) return std::nullopt;
    return f64(c);
  }
  std::string text(int c) const {
    const unsigned char* t = sqlite3_column_text(s_, c);
    return t ? std::string(reinterpret_cast<const char*>(t),
                           static_cast<std::size_t>(sqlite3_column_bytes(s_, c)))
             : std::string();
  }
  // A blob column as little-endian values of T (the library's float32 poses, float64 times).
  template <class T>
  std::vector<T> values(int c) const {
    const void* p = sqlite3_column_blob(s_, c);
    const std::size_t n = static_cast<std::size_t>(sqlite3_column_bytes(s_, c)) / sizeof(T);
    std::vector<T> v(n);
    if (n > 0) std::memcpy(v.data(), p, n * sizeof(T));
    return v;
  }
  std::vector<double> doubles(int c) const { return values<double>(c); }
  std::vector<float> floats(int c) const { return values<float>(c); }

 private:
  sqlite3_stmt* s_ = nullptr;
  int rc_ = SQLITE_ERROR;
};

status exec(sqlite3* db, const std::filesystem::path& path, const char* sql, const char* what) {
  char* err = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    sqlite3_free(err);
    return db_error(db, path, what);
  }
  return ok_status();
}

constexpr const char* k_take_columns =
    "id, path, content_hash, size_bytes, frames, fps, duration_s, skeleton_signature, joint_convention, "
    "body_height, leg_length, unit_guess, up_axis, bpm, tempo_source, tempo_description, tempo_confidence, "
    "phase_confidence, count0_s, phrase_length, num_counts, parameters, parameters_hash, "
    "analysis_parameters, "
    "status, error, dancecut_version, cut_source, segments_document, phrase_offset, count_times";
// A version-1 file read in place (read-only: it cannot be migrated): its takes' cuts were all made
// by the method.
constexpr const char* k_take_columns_v1 =
    "id, path, content_hash, size_bytes, frames, fps, duration_s, skeleton_signature, joint_convention, "
    "body_height, leg_length, unit_guess, up_axis, bpm, tempo_source, tempo_description, tempo_confidence, "
    "phase_confidence, count0_s, phrase_length, num_counts, parameters, parameters_hash, "
    "analysis_parameters, "
    "status, error, dancecut_version, 'automatic', '', 0, x''";

// Version 1 -> 2: where each take's cut came from, the segments document of a cut given by file
// (kept on re-index while the take is unchanged), and the count grid (for compose --db; a
// version-1 take has none until it is indexed again).
constexpr const char* k_migrate_1_to_2 = R"sql(
ALTER TABLE takes ADD COLUMN cut_source TEXT NOT NULL DEFAULT 'automatic'
  CHECK (cut_source IN ('automatic', 'edited', 'file'));
ALTER TABLE takes ADD COLUMN segments_document TEXT NOT NULL DEFAULT '';
ALTER TABLE takes ADD COLUMN phrase_offset INTEGER NOT NULL DEFAULT 0;
ALTER TABLE takes ADD COLUMN count_times BLOB NOT NULL DEFAULT x'';
UPDATE meta SET value = '2' WHERE key = 'schema_version';
)sql";

take_record read_take(const stmt& s) {
  take_record t;
  int c = 0;
  t.id = s.i64(c++);
  t.path = s.text(c++);
  t.content_hash = s.text(c++);
  t.size_bytes = s.i64(c++);
  t.frames = s.i64(c++);
  t.fps = s.f64(c++);
  t.duration_s = s.f64(c++);
  t.skeleton_signature = s.text(c++);
  t.joint_convention = s.text(c++);
  t.body_height = s.f64(c++);
  t.leg_length = s.f64(c++);
  t.unit_guess = s.text(c++);
  t.up_axis = s.text(c++);
  t.bpm = s.f64(c++);
  t.tempo_source = s.text(c++);
  t.tempo_description = s.text(c++);
  t.tempo_confidence = s.opt(c++);
  t.phase_confidence = s.opt(c++);
  t.count0_s = s.f64(c++);
  t.phrase_length = static_cast<int>(s.i64(c++));
  t.num_counts = static_cast<int>(s.i64(c++));
  t.parameters = s.text(c++);
  t.parameters_hash = s.text(c++);
  t.analysis_parameters = s.text(c++);
  t.status = s.text(c++);
  t.error = s.text(c++);
  t.dancecut_version = s.text(c++);
  t.cut_source = s.text(c++);
  t.segments_document = s.text(c++);
  t.phrase_offset = static_cast<int>(s.i64(c++));
  t.count_times = s.doubles(c++);
  return t;
}

constexpr const char* k_segment_columns =
    "s.id, s.take_id, s.position, s.start_count, s.end_count, s.start_label, s.end_label, s.start_frame, "
    "s.end_frame, s.start_s, s.end_s, s.cues, s.score, s.dancecut_version, d.counts, d.bpm, "
    "d.symmetric_share, "
    "d.left_feet, d.right_feet, d.landings, d.steps_per_count, d.energy, d.travel, d.turn_deg, d.level, "
    "d.pose, "
    "d.pose_mirror, d.first_pose, d.first_velocity, d.first_root_velocity, d.first_root_height, "
    "d.first_left_planted, d.first_right_planted, d.last_pose, d.last_velocity, d.last_root_velocity, "
    "d.last_root_height, d.last_left_planted, d.last_right_planted";

segment_record read_segment(const stmt& s, bool with_descriptors) {
  segment_record r;
  int c = 0;
  r.id = s.i64(c++);
  r.take_id = s.i64(c++);
  r.position = static_cast<int>(s.i64(c++));
  r.start_count = s.i64(c++);
  r.end_count = s.i64(c++);
  r.start_label = s.text(c++);
  r.end_label = s.text(c++);
  r.start_frame = s.i64(c++);
  r.end_frame = s.i64(c++);
  r.start_s = s.f64(c++);
  r.end_s = s.f64(c++);
  r.cues = s.text(c++);
  r.score = s.f64(c++);
  r.dancecut_version = s.text(c++);
  unit_descriptor& u = r.descriptor;
  u.counts = static_cast<int>(s.i64(c++));
  u.bpm = s.f64(c++);
  u.symmetric_share = s.f64(c++);
  u.left_feet = s.text(c++);
  u.right_feet = s.text(c++);
  u.landings = static_cast<int>(s.i64(c++));
  u.steps_per_count = s.f64(c++);
  u.energy = s.f64(c++);
  u.travel = s.f64(c++);
  u.turn_deg = s.f64(c++);
  u.level = s.f64(c++);
  if (!with_descriptors) return r;
  u.pose = s.floats(c++);
  u.pose_mirror = s.floats(c++);
  for (join_descriptor* j : {&u.first, &u.last}) {
    j->pose = s.floats(c++);
    j->velocity = s.floats(c++);
    const std::vector<float> rv = s.floats(c++);
    for (std::size_t i = 0; i < 3 && i < rv.size(); ++i) j->root_velocity[i] = rv[i];
    j->root_height = static_cast<float>(s.f64(c++));
    j->left_planted = s.i64(c++) != 0;
    j->right_planted = s.i64(c++) != 0;
  }
  return r;
}

}  // namespace

std::string fnv1a64_hex(std::string_view bytes) {
  // The digits of core's FNV-1a hash, without its "fnv1a64:" prefix: the parameters' and the
  // skeleton's fingerprints stay what earlier libraries stored.
  return std::string(content_hash_digits(content_hash(bytes, hash_algorithm::fnv1a64)));
}

std::string skeleton_signature(const skeleton& s) {
  std::string text;
  for (std::size_t i = 0; i < s.num_points(); ++i) {
    text += s.names[i];
    text += '\x1f' + std::to_string(s.parents[i]) + '\x1f';
    for (std::size_t c = 0; c < s.channel_count[i]; ++c)
      text += static_cast<char>('0' + static_cast<int>(s.channels[s.channel_begin[i] + c]));
    text += '\x1e';
  }
  return fnv1a64_hex(text);
}

library_db::library_db(library_db&& o) noexcept
    : db_(std::exchange(o.db_, nullptr)), path_(std::move(o.path_)), take_columns_(o.take_columns_) {}
library_db& library_db::operator=(library_db&& o) noexcept {
  if (this != &o) {
    if (db_) sqlite3_close(db_);
    db_ = std::exchange(o.db_, nullptr);
    path_ = std::move(o.path_);
    take_columns_ = o.take_columns_;
  }
  return *this;
}
library_db::~library_db() { close(); }
void library_db::close() {
  if (db_) sqlite3_close(db_);
  db_ = nullptr;
}

namespace {

error not_sqlite(const std::filesystem::path& path) {
  return with_file(
      make_error(error_code::io, "is not an SQLite file (is it a library written by dancecut index?)"),
      path.string());
}

error not_a_library(const std::filesystem::path& path) {
  return with_file(make_error(error_code::value,
                              "is an SQLite file but no dancecut library (no meta table with format "
                              "dancecut-library); give a new file to --db"),
                   path.string());
}

// The number of tables in the file and whether one is `meta`; a file that is no SQLite database
// is said as such.
result<std::pair<int, bool>> list_tables(sqlite3* db, const std::filesystem::path& path) {
  int tables = 0;
  bool has_meta = false;
  stmt s(db, "SELECT name FROM sqlite_master WHERE type = 'table'");
  if (!s.ok()) {
    if (sqlite3_errcode(db) == SQLITE_NOTADB) return not_sqlite(path);
    return db_error(db, path, "cannot read the library");
  }
  int rc;
  while ((rc = s.step()) == SQLITE_ROW) {
    ++tables;
    if (s.text(0) == "meta") has_meta = true;
  }
  if (rc != SQLITE_DONE) {
    if (sqlite3_errcode(db) == SQLITE_NOTADB) return not_sqlite(path);
    return db_error(db, path, "cannot read the library");
  }
  return std::pair{tables, has_meta};
}

// One step per version, in one transaction: a failed migration leaves the version-1 file.
status migrate_1_to_2(sqlite3* db, const std::filesystem::path& path) {
  if (status s = exec(db, path, "BEGIN IMMEDIATE", "cannot start upgrading the library"); !s) return s;
  if (status s = exec(db, path, k_migrate_1_to_2, "cannot upgrade the library from schema version 1"); !s) {
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    return s;
  }
  return exec(db, path, "COMMIT", "cannot upgrade the library from schema version 1");
}

// Switching a new file to WAL takes a lock that SQLite's busy handler does not wait for: a second
// writer creating the same file at the same moment gets SQLITE_BUSY at once. Retried within the
// busy timeout, as for every other statement.
status set_wal(sqlite3* db, const std::filesystem::path& path, int busy_timeout_ms) {
  status wal = ok_status();
  for (int waited_ms = 0;; waited_ms += 20) {
    wal = exec(db, path, "PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL; PRAGMA foreign_keys = ON;",
               "cannot set the WAL journal");
    const int code = sqlite3_errcode(db);
    if (wal || (code != SQLITE_BUSY && code != SQLITE_LOCKED) || waited_ms >= busy_timeout_ms) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return wal;
}

}  // namespace

// Is it a dancecut library, and which schema? Version 1 is upgraded for writing, read as it is
// otherwise; any other version is refused.
status library_db::check_schema(mode m) {
  const std::filesystem::path& path = path_;
  result<std::string> f = meta("format");
  result<std::string> v = meta("schema_version");
  if (!f) return std::move(f).take_error();
  if (!v) return std::move(v).take_error();
  if (*f != "dancecut-library") return not_a_library(path);
  const std::string& version = *v;
  if (version == "1" && m == mode::read_write) return migrate_1_to_2(db_, path);
  if (version == "1") {
    take_columns_ = k_take_columns_v1;  // read as it is; the next index run upgrades it
    return ok_status();
  }
  if (version != std::to_string(k_library_schema_version)) {
    // Any other number comes from another (newer, or unreleased) dancecut.
    return with_file(make_error(error_code::value,
                                "library schema version " + version + ", this dancecut reads versions 1 to " +
                                    std::to_string(k_library_schema_version) +
                                    " only; use the dancecut that wrote it, or index the takes again into "
                                    "a new file"),
                     path.string());
  }
  return ok_status();
}

// The tables and the meta rows of a new library, in one transaction.
status library_db::create_schema() {
  const std::filesystem::path& path = path_;
  if (status s = exec(db_, path, "BEGIN IMMEDIATE", "cannot start the library"); !s) return s;
  if (status s = exec(db_, path, k_schema, "cannot create the library's tables"); !s) return s;
  std::string points;
  for (role r : k_descriptor_points) points += (points.empty() ? "" : ",") + std::string(role_name(r));
  const std::pair<const char*, std::string> rows[] = {
      {"format", "dancecut-library"},
      {"schema_version", std::to_string(k_library_schema_version)},
      {"descriptor_version", std::to_string(k_descriptor_version)},
      {"pose_points", points},
      {"pose_samples_per_count", std::to_string(k_samples_per_count)}};
  for (const auto& [key, value] : rows) {
    if (status s = set_meta(key, value); !s) return s;
  }
  return exec(db_, path, "COMMIT", "cannot create the library");
}

result<library_db> library_db::open(const std::filesystem::path& path, mode m, int busy_timeout_ms) {
  library_db lib;
  lib.path_ = path;
  lib.take_columns_ = k_take_columns;
  std::error_code ec;
  if (m == mode::read_only && !std::filesystem::exists(path, ec)) {
    return with_file(
        make_error(error_code::io,
                   "no library here; build one with `dancecut index FOLDER --db " + path.string() + "`"),
        path.string());
  }
  if (std::filesystem::is_directory(path, ec)) {
    return with_file(make_error(error_code::io, "is a folder; --db expects a library file (library.sqlite)"),
                     path.string());
  }
  const int flags =
      m == mode::read_only ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  if (sqlite3_open_v2(path.string().c_str(), &lib.db_, flags | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK)
    return db_error(lib.db_, path, "cannot open the library");
  sqlite3_busy_timeout(lib.db_, busy_timeout_ms);

  result<std::pair<int, bool>> listed = list_tables(lib.db_, path);
  if (!listed) return std::move(listed).take_error();
  const auto [tables, has_meta] = *listed;
  if (tables > 0 && !has_meta) return not_a_library(path);
  if (tables > 0) {
    if (status s = lib.check_schema(m); !s) return std::move(s).take_error();
  } else if (m == mode::read_only) {
    return with_file(
        make_error(error_code::value, "is an empty file, not a library; build one with dancecut index"),
        path.string());
  }
  if (m == mode::read_write) {
    if (status s = set_wal(lib.db_, path, busy_timeout_ms); !s) return std::move(s).take_error();
    if (tables == 0) {
      if (status s = lib.create_schema(); !s) return std::move(s).take_error();
    }
  } else {
    (void)exec(lib.db_, path, "PRAGMA foreign_keys = ON;", "");
  }
  return lib;
}

result<std::string> library_db::meta(std::string_view key) const {
  stmt s(db_, "SELECT value FROM meta WHERE key = ?");
  if (!s.ok()) return db_error(db_, path_, "cannot read the meta table");
  s.bind(1, key);
  const int rc = s.step();
  if (rc == SQLITE_ROW) return s.text(0);
  if (rc == SQLITE_DONE) return std::string();
  return db_error(db_, path_, "cannot read the meta table");
}

status library_db::set_meta(std::string_view key, std::string_view value) {
  stmt s(db_,
         "INSERT INTO meta(key, value) VALUES (?, ?) ON CONFLICT(key) DO UPDATE SET value = excluded.value");
  if (!s.ok()) return db_error(db_, path_, "cannot write the meta table");
  s.bind(1, key);
  s.bind(2, value);
  if (s.step() != SQLITE_DONE) return db_error(db_, path_, "cannot write the meta table");
  return ok_status();
}

result<std::vector<take_record>> library_db::takes() const {
  const std::string sql = std::string("SELECT ") + take_columns_ + " FROM takes ORDER BY path";
  stmt s(db_, sql.c_str());
  if (!s.ok()) return db_error(db_, path_, "cannot read the takes");
  std::vector<take_record> out;
  int rc;
  while ((rc = s.step()) == SQLITE_ROW) out.push_back(read_take(s));
  if (rc != SQLITE_DONE) return db_error(db_, path_, "cannot read the takes");
  return out;
}

result<std::optional<take_record>> library_db::take_by_path(std::string_view path) const {
  const std::string sql = std::string("SELECT ") + take_columns_ + " FROM takes WHERE path = ?";
  stmt s(db_, sql.c_str());
  if (!s.ok()) return db_error(db_, path_, "cannot read the takes");
  s.bind(1, path);
  const int rc = s.step();
  if (rc == SQLITE_ROW) return std::optional<take_record>(read_take(s));
  if (rc == SQLITE_DONE) return std::optional<take_record>();
  return db_error(db_, path_, "cannot read the takes");
}

result<std::optional<take_record>> library_db::take_by_id(std::int64_t id) const {
  const std::string sql = std::string("SELECT ") + take_columns_ + " FROM takes WHERE id = ?";
  stmt s(db_, sql.c_str());
  if (!s.ok()) return db_error(db_, path_, "cannot read the takes");
  s.bind(1, id);
  const int rc = s.step();
  if (rc == SQLITE_ROW) return std::optional<take_record>(read_take(s));
  if (rc == SQLITE_DONE) return std::optional<take_record>();
  return db_error(db_, path_, "cannot read the takes");
}

namespace {

// The takes row's values in k_take_columns order; a NULL id lets SQLite choose one.
void bind_take(stmt& s, const take_record& t, std::int64_t take_id) {
  int c = 1;
  if (take_id != 0)
    s.bind(c, take_id);
  else
    sqlite3_bind_null(s.get(), c);
  ++c;
  s.bind(c++, t.path);
  s.bind(c++, t.content_hash);
  s.bind(c++, t.size_bytes);
  s.bind(c++, t.frames);
  s.bind(c++, t.fps);
  s.bind(c++, t.duration_s);
  s.bind(c++, t.skeleton_signature);
  s.bind(c++, t.joint_convention);
  s.bind(c++, t.body_height);
  s.bind(c++, t.leg_length);
  s.bind(c++, t.unit_guess);
  s.bind(c++, t.up_axis);
  s.bind(c++, t.bpm);
  s.bind(c++, t.tempo_source);
  s.bind(c++, t.tempo_description);
  s.bind(c++, t.tempo_confidence);
  s.bind(c++, t.phase_confidence);
  s.bind(c++, t.count0_s);
  s.bind(c++, t.phrase_length);
  s.bind(c++, t.num_counts);
  s.bind(c++, t.parameters);
  s.bind(c++, t.parameters_hash);
  s.bind(c++, t.analysis_parameters);
  s.bind(c++, t.status);
  s.bind(c++, t.error);
  s.bind(c++, t.dancecut_version);
  s.bind(c++, t.cut_source);
  s.bind(c++, t.segments_document);
  s.bind(c++, t.phrase_offset);
  s.bind_blob(c++, std::span<const double>(t.count_times));
}

constexpr const char* k_insert_segment =
    "INSERT INTO segments(take_id, position, start_count, end_count, counts, start_label, end_label, "
    "start_frame, end_frame, start_s, end_s, cues, score, dancecut_version) "
    "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)";

void bind_segment(stmt& seg, const segment_record& r, std::int64_t take_id, const std::string& version) {
  int c = 1;
  seg.bind(c++, take_id);
  seg.bind(c++, r.position);
  seg.bind(c++, r.start_count);
  seg.bind(c++, r.end_count);
  seg.bind(c++, r.end_count - r.start_count);
  seg.bind(c++, r.start_label);
  seg.bind(c++, r.end_label);
  seg.bind(c++, r.start_frame);
  seg.bind(c++, r.end_frame);
  seg.bind(c++, r.start_s);
  seg.bind(c++, r.end_s);
  seg.bind(c++, r.cues);
  seg.bind(c++, r.score);
  seg.bind(c++, version);
}

constexpr const char* k_insert_descriptor =
    "INSERT INTO descriptors(segment_id, counts, bpm, symmetric_share, left_feet, right_feet, landings, "
    "steps_per_count, energy, travel, turn_deg, level, pose, pose_mirror, search_key, first_pose, "
    "first_velocity, first_root_velocity, first_root_height, first_left_planted, first_right_planted, "
    "last_pose, last_velocity, last_root_velocity, last_root_height, last_left_planted, "
    "last_right_planted, "
    "dancecut_version) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
    "?, ?, ?)";

void bind_descriptor(stmt& des, const unit_descriptor& u, std::span<const float> key, std::int64_t segment_id,
                     const std::string& version) {
  int c = 1;
  des.bind(c++, segment_id);
  des.bind(c++, u.counts);
  des.bind(c++, u.bpm);
  des.bind(c++, u.symmetric_share);
  des.bind(c++, u.left_feet);
  des.bind(c++, u.right_feet);
  des.bind(c++, u.landings);
  des.bind(c++, u.steps_per_count);
  des.bind(c++, u.energy);
  des.bind(c++, u.travel);
  des.bind(c++, u.turn_deg);
  des.bind(c++, u.level);
  des.bind_blob<float>(c++, u.pose);
  des.bind_blob<float>(c++, u.pose_mirror);
  des.bind_blob<float>(c++, key);
  for (const join_descriptor* j : {&u.first, &u.last}) {
    des.bind_blob<float>(c++, j->pose);
    des.bind_blob<float>(c++, j->velocity);
    des.bind_blob<float>(c++, std::span<const float>(j->root_velocity));
    des.bind(c++, static_cast<double>(j->root_height));
    des.bind(c++, j->left_planted ? 1 : 0);
    des.bind(c++, j->right_planted ? 1 : 0);
  }
  des.bind(c++, version);
}

}  // namespace

// One transaction: the take's old rows (found by path) go, its new rows come with the same id.
result<std::int64_t> library_db::write_take(const take_record& t, std::span<const segment_record> segments) {
  if (status s = exec(db_, path_, "BEGIN IMMEDIATE", "cannot start writing a take"); !s)
    return std::move(s).take_error();
  const auto fail = [&](const char* what) -> error {
    error e = db_error(db_, path_, std::string(what) + " (" + t.path + ")");
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    return e;
  };
  std::int64_t take_id = 0;
  {
    stmt q(db_, "SELECT id FROM takes WHERE path = ?");
    if (!q.ok()) return fail("cannot read the takes");
    q.bind(1, t.path);
    const int rc = q.step();
    if (rc == SQLITE_ROW)
      take_id = q.i64(0);
    else if (rc != SQLITE_DONE)
      return fail("cannot read the takes");
  }
  if (take_id != 0) {
    stmt d1(db_, "DELETE FROM descriptors WHERE segment_id IN (SELECT id FROM segments WHERE take_id = ?)");
    stmt d2(db_, "DELETE FROM segments WHERE take_id = ?");
    stmt d3(db_, "DELETE FROM takes WHERE id = ?");
    for (stmt* d : {&d1, &d2, &d3}) {
      if (!d->ok()) return fail("cannot replace the take");
      d->bind(1, take_id);
      if (d->step() != SQLITE_DONE) return fail("cannot replace the take");
    }
  }
  {
    const std::string sql = std::string("INSERT INTO takes(") + k_take_columns +
                            ") VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
                            "?, ?, ?, ?, ?, ?, ?, ?)";
    stmt s(db_, sql.c_str());
    if (!s.ok()) return fail("cannot write the take");
    bind_take(s, t, take_id);
    if (s.step() != SQLITE_DONE) return fail("cannot write the take");
    take_id = sqlite3_last_insert_rowid(db_);
  }
  stmt seg(db_, k_insert_segment);
  stmt des(db_, k_insert_descriptor);
  if (!seg.ok() || !des.ok()) return fail("cannot write the segments");
  for (const segment_record& r : segments) {
    bind_segment(seg, r, take_id, t.dancecut_version);
    if (seg.step() != SQLITE_DONE) return fail("cannot write a segment");
    seg.reset();
    const std::vector<float> key = search_key(r.descriptor.pose, r.descriptor.counts);
    bind_descriptor(des, r.descriptor, key, sqlite3_last_insert_rowid(db_), t.dancecut_version);
    if (des.step() != SQLITE_DONE) return fail("cannot write a descriptor");
    des.reset();
  }
  if (sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr) != SQLITE_OK)
    return fail("cannot commit the take");
  return take_id;
}

result<std::vector<segment_record>> library_db::segments_of(std::int64_t take_id,
                                                            bool with_descriptors) const {
  const std::string sql =
      std::string("SELECT ") + k_segment_columns +
      " FROM segments s JOIN descriptors d ON d.segment_id = s.id WHERE s.take_id = ? ORDER BY "
      "s.position";
  stmt s(db_, sql.c_str());
  if (!s.ok()) return db_error(db_, path_, "cannot read the segments");
  s.bind(1, take_id);
  std::vector<segment_record> out;
  int rc;
  while ((rc = s.step()) == SQLITE_ROW) out.push_back(read_segment(s, with_descriptors));
  if (rc != SQLITE_DONE) return db_error(db_, path_, "cannot read the segments");
  return out;
}

result<std::optional<segment_record>> library_db::segment_by_id(std::int64_t id,
                                                                bool with_descriptors) const {
  const std::string sql = std::string("SELECT ") + k_segment_columns +
                          " FROM segments s JOIN descriptors d ON d.segment_id = s.id WHERE s.id = ?";
  stmt s(db_, sql.c_str());
  if (!s.ok()) return db_error(db_, path_, "cannot read the segments");
  s.bind(1, id);
  const int rc = s.step();
  if (rc == SQLITE_ROW) return std::optional<segment_record>(read_segment(s, with_descriptors));
  if (rc == SQLITE_DONE) return std::optional<segment_record>();
  return db_error(db_, path_, "cannot read the segments");
}

result<library_db::totals> library_db::count() const {
  stmt s(
      db_,
      "SELECT (SELECT COUNT(*) FROM takes WHERE status = 'ok'), (SELECT COUNT(*) FROM takes WHERE status = "
      "'failed'), (SELECT COUNT(*) FROM segments), (SELECT COALESCE(SUM(duration_s), 0) FROM takes WHERE "
      "status "
      "= 'ok')");
  if (!s.ok() || s.step() != SQLITE_ROW) return db_error(db_, path_, "cannot count the library");
  totals t;
  t.takes_ok = s.i64(0);
  t.takes_failed = s.i64(1);
  t.segments = s.i64(2);
  t.hours = s.f64(3) / 3600.0;
  return t;
}

}  // namespace dancecut
