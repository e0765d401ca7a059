// dancecut index PATH... --db library.sqlite [tempo options] [--manifest takes.csv] [--jobs N]
// [--shard I/N] [--quiet]; dancecut index --merge a.sqlite b.sqlite ... --db all.sqlite:
// every take cut once into a library of units (docs/formats/library-sqlite.md, docs/cli.md).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "common.h"
#include "dancecut/core/content_hash.h"
#include "dancecut/core/input_file.h"
#include "dancecut/core/text.h"
#include "dancecut/library/library_db.h"
#include "library_pipeline.h"
#include "options.h"
#include "tempo_options.h"

namespace dancecut::cli {

namespace {

namespace fs = std::filesystem;

struct index_cli {
  std::vector<std::string> paths;
  std::string db;
  std::string manifest;
  std::string shard;
  int jobs = 0;
  bool quiet = false;
  bool merge = false;
  bool automatic = false;                   // --automatic: re-cut takes whose cuts came from a file
  std::vector<std::string> segments_files;  // --segments FILE.json ...
  take_options take;
};

std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) {
  g_interrupted.store(true);
  // A second Ctrl-C ends the process at once; SQLite's journal still keeps whole takes only.
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

// A motion file by its extension (any case): BVH, FBX, glTF (.gltf/.glb) and Collada. A VMD needs
// its model (--model), so a folder's .vmd files are left to be named one by one.
bool is_motion_file(const fs::path& p) {
  const std::string e = ascii_lower(p.extension().string());
  return e == ".bvh" || e == ".fbx" || e == ".gltf" || e == ".glb" || e == ".dae";
}

// Every motion file under the PATHs (a file given by name is taken whatever its extension),
// sorted, once each.
std::vector<std::string> find_takes(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      fs::recursive_directory_iterator it(p, fs::directory_options::skip_permission_denied, ec), end;
      if (ec) die(make_error(error_code::io, p + ": cannot list the folder (" + ec.message() + ")"));
      for (; it != end; it.increment(ec)) {
        if (ec) break;
        if (it->is_regular_file(ec) && is_motion_file(it->path()))
          out.push_back(it->path().lexically_normal().generic_string());
      }
    } else if (fs::exists(p, ec)) {
      out.push_back(fs::path(p).lexically_normal().generic_string());
    } else {
      die_usage(
          p +
          ": no such file or folder; give motion files (BVH, FBX, glTF, Collada, VMD) or folders of them");
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// --shard I/N: the I-th of N contiguous slices of the sorted list.
std::vector<std::string> shard_of(std::vector<std::string> takes, const std::string& spec) {
  if (spec.empty()) return takes;
  long i = -1, n = -1;
  char slash = 0, extra = 0;
  std::istringstream in(spec);
  if (!(in >> i >> slash >> n) || slash != '/' || (in >> extra) || n < 1 || i < 0 || i >= n)
    die_usage("--shard must be I/N with 0 <= I < N (e.g. 0/4 for the first of 4 slices), found \"" + spec +
              "\"");
  const std::size_t total = takes.size();
  const std::size_t a = total * static_cast<std::size_t>(i) / static_cast<std::size_t>(n);
  const std::size_t b = total * static_cast<std::size_t>(i + 1) / static_cast<std::size_t>(n);
  return {takes.begin() + static_cast<std::ptrdiff_t>(a), takes.begin() + static_cast<std::ptrdiff_t>(b)};
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        cell += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        cell += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  cells.push_back(cell);
  for (std::string& s : cells) {
    const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    s = b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  }
  return cells;
}

// One take's row of the manifest.
struct manifest_entry {
  tempo_options tempo;
  std::string segments;  // a segments JSON to use instead of segmenting, or empty
};

// The manifest: per take, the tempo options that override the command line's, and a segments
// file. Keyed by the lexically normal path (relative paths are relative to the manifest's folder).
std::map<std::string, manifest_entry> read_manifest(const std::string& file, const tempo_options& base) {
  std::map<std::string, manifest_entry> out;
  std::istringstream in(unwrap(read_input_file(file, "a manifest (CSV: path and tempo options per take)")));
  const fs::path dir = fs::path(file).parent_path();
  std::string line;
  std::vector<std::string> header;
  int line_no = 0;
  const auto fail = [&](const std::string& what) {
    error e = make_error(error_code::syntax, what);
    e.file = file;
    e.line = line_no;
    die(std::move(e));
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#')
      continue;
    std::vector<std::string> cells = split_csv_line(line);
    if (header.empty()) {
      header = cells;
      if (std::find(header.begin(), header.end(), "path") == header.end())
        fail(
            "the first line must name the columns: path, and any of bpm, start, beats, audio, audio_offset, "
            "phrase, "
            "phrase_offset, segments");
      for (const std::string& h : header) {
        if (h != "path" && h != "bpm" && h != "start" && h != "beats" && h != "audio" &&
            h != "audio_offset" && h != "phrase" && h != "phrase_offset" && h != "segments")
          fail("unknown column \"" + h +
               "\"; expected path, bpm, start, beats, audio, audio_offset, phrase, phrase_offset, segments");
      }
      continue;
    }
    if (cells.size() != header.size())
      fail(std::to_string(cells.size()) + " cells, the header has " + std::to_string(header.size()));
    tempo_options t = base;
    std::string path, segments;
    const auto rel = [&](const std::string& p) { return fs::path(p).is_absolute() ? p : (dir / p).string(); };
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string& h = header[c];
      const std::string& v = cells[c];
      if (v.empty()) continue;
      // The same ranges as the command-line options (cli/tempo_options.h), named by file:line.
      const std::string where = file + ":" + std::to_string(line_no) + ": column " + h;
      const auto number = [&](number_range r) { return parse_number(where, v, r); };
      if (h == "path")
        path = fs::path(rel(v)).lexically_normal().generic_string();
      else if (h == "bpm")
        t.bpm = number({10.0, 1000.0, "BPM"});
      else if (h == "start")
        t.start_s = number({0.0, 86400.0, "s"});
      else if (h == "beats")
        t.beats_path = rel(v);
      else if (h == "audio")
        t.audio_path = rel(v);
      else if (h == "audio_offset")
        t.audio_offset_s = number({-3600.0, 3600.0, "s"});
      else if (h == "phrase")
        t.phrase = static_cast<int>(parse_whole(where, v, 4, 8, "counts"));
      else if (h == "phrase_offset")
        t.phrase_offset = parse_whole(where, v, 0, 63, "counts");
      else if (h == "segments")
        segments = rel(v);
    }
    if (path.empty()) fail("the path cell is empty");
    out[path] = {t, segments};
  }
  return out;
}

struct job {
  std::string path;
  take_options options;
};

struct outcome {
  enum class kind { indexed, replaced, unchanged, failed } what = kind::indexed;
  bool write = true;
  std::string note;  // a warning for stderr (a kept cut dropped), or empty
  analysed_take result;
};

// --segments files: each read once, found by the path it was made from or its content hash.
struct given_cuts {
  std::vector<segments_document> docs;
  std::map<std::string, std::size_t> by_path;  // lexically normal input path -> doc
  std::map<std::string, std::size_t> by_hash;  // content hash -> doc (docs not found by path)
  bool any_fnv1a64 = false;                    // a doc of by_hash was written with the FNV-1a hash
  std::vector<char> used;                      // per doc: matched a take
};

given_cuts read_given_cuts(const std::vector<std::string>& files, const std::vector<std::string>& takes) {
  given_cuts c;
  for (const std::string& f : files) {
    c.docs.push_back(unwrap(read_segments_file(f)));
    c.used.push_back(0);
    const segments_document& d = c.docs.back();
    const std::size_t k = c.docs.size() - 1;
    const std::string p = fs::path(d.input_path).lexically_normal().generic_string();
    const bool by_path = std::binary_search(takes.begin(), takes.end(), p);
    if (by_path && !c.by_path.emplace(p, k).second)
      die_usage("--segments " + f + " and " + c.docs[c.by_path[p]].path + " are both made for " + p +
                "; give one");
    if (!by_path) {
      if (d.content_hash.empty())
        die_usage("--segments " + f + " was made for " + d.input_path +
                  ", which is not among the takes, and records no content hash to find it by; give that "
                  "take, or write the file again with this dancecut");
      c.by_hash.emplace(d.content_hash, k);
      c.any_fnv1a64 = c.any_fnv1a64 || content_hash_algorithm(d.content_hash) == hash_algorithm::fnv1a64;
    }
  }
  return c;
}

std::string format_hms(double s) {
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  return buf;
}

void run_merge(const index_cli& o) {
  if (o.paths.empty())
    die_usage(
        "--merge needs the shard libraries to merge: dancecut index --merge a.sqlite b.sqlite --db "
        "all.sqlite");
  std::vector<library_db> inputs;
  std::string params;
  std::string params_from;
  for (const std::string& p : o.paths) {
    if (fs::weakly_canonical(p) == fs::weakly_canonical(o.db))
      die_usage(p + " is the --db itself; give another output file");
    inputs.push_back(unwrap(library_db::open(p, library_db::mode::read_only)));
    const std::string pj = unwrap(inputs.back().meta("parameters"));
    if (params_from.empty()) {
      params = pj;
      params_from = p;
    } else if (pj != params) {
      die_usage("cannot merge " + p + " with " + params_from +
                ": they were indexed with different parameters; index them again with the same options.\n  " +
                params_from + ": " + params + "\n  " + p + ": " + pj);
    }
  }
  library_db out = unwrap(library_db::open(o.db, library_db::mode::read_write));
  const std::string existing = unwrap(out.meta("parameters"));
  if (!existing.empty() && existing != params)
    die_usage("cannot merge into " + o.db + ": it was indexed with different parameters than " + params_from);
  check(out.set_meta("parameters", params));
  // Every take of every input, in path order, so the merged ids are those of a one-process index.
  struct source {
    std::size_t input;
    take_record take;
  };
  std::vector<source> all;
  for (std::size_t i = 0; i < inputs.size(); ++i)
    for (take_record& t : unwrap(inputs[i].takes())) all.push_back({i, std::move(t)});
  std::stable_sort(all.begin(), all.end(),
                   [](const source& a, const source& b) { return a.take.path < b.take.path; });
  std::size_t merged = 0;
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (k > 0 && all[k].take.path == all[k - 1].take.path) {
      if (all[k].take.content_hash != all[k - 1].take.content_hash)
        die_usage(all[k].take.path + " is in " + o.paths[all[k - 1].input] + " and " + o.paths[all[k].input] +
                  " with different contents; index it once");
      continue;
    }
    const std::vector<segment_record> segs = unwrap(inputs[all[k].input].segments_of(all[k].take.id));
    unwrap(out.write_take(all[k].take, segs));
    ++merged;
  }
  if (!o.quiet)
    std::cout << "merged " << merged << " takes from " << inputs.size() << " libraries into " << o.db << "\n";
}

// What a run did, take by take, in list order.
struct tally {
  std::size_t indexed = 0, replaced = 0, unchanged = 0;
  std::vector<take_record> failures;
  double hours = 0.0;
  std::size_t written = 0;  // takes written (or skipped as unchanged) in list order
  std::optional<error> write_error;
};

// One `dancecut index` run: the takes to do (`work`), the library's known rows, and the given
// cuts. Workers and the calling thread analyse takes in list order (`analyse_all`, `write_all`);
// the calling thread writes them in the same order, so the file's rows and ids do not depend on
// --jobs, and --jobs N runs N threads.
class index_run {
 public:
  index_run(const index_cli& o, std::map<std::string, take_record> known, given_cuts cuts,
            std::vector<job> work)
      : o_(o),
        known_(std::move(known)),
        cuts_(std::move(cuts)),
        work_(std::move(work)),
        done_(work_.size()),
        order_(largest_first(work_)) {}

  // Starts `jobs` - 1 workers (at most one per take after the first): the calling thread is the
  // last of the `jobs` threads (write_all), so --jobs 1 runs on one thread.
  void analyse_all(unsigned jobs) {
    const std::size_t n = std::min<std::size_t>(jobs, std::max<std::size_t>(work_.size(), 1)) - 1;
    running_ = static_cast<unsigned>(n);
    for (std::size_t t = 0; t < n; ++t) threads_.emplace_back([this] { worker(); });
  }

  // Writes each take's rows as soon as it and every take before it are done, analysing takes
  // itself whenever the next one to write is not ready; stops at the first write error or when
  // the analysis stops early (an interrupt). Joins the workers.
  tally write_all(library_db& db) {
    tally out;
    const bool progress = !o_.quiet && ::isatty(STDERR_FILENO) == 1;
    const auto t0 = std::chrono::steady_clock::now();
    for (; out.written < work_.size(); ++out.written) {
      std::optional<outcome> next = take_if_done(out.written);
      while (!next && analyse_one()) next = take_if_done(out.written);
      if (!next) next = wait_for(out.written);
      if (!next) break;
      outcome& r = *next;
      if (!r.note.empty()) std::cerr << "warning: " << r.note << "\n";
      if (r.write) {
        if (result<std::int64_t> w = db.write_take(r.result.take, r.result.segments); !w) {
          out.write_error = w.error();
          g_interrupted.store(true);
          break;
        }
      }
      count(out, r);
      if (progress) show_progress(out, t0);
    }
    // Workers see the flag between takes; one analysing finishes its take first.
    for (std::thread& t : threads_) t.join();
    if (progress) std::fprintf(stderr, "\n");
    return out;
  }

  std::size_t size() const { return work_.size(); }

  // The --segments files that matched no take.
  std::vector<const segments_document*> unmatched_cuts() const {
    std::vector<const segments_document*> out;
    for (std::size_t d = 0; d < cuts_.docs.size(); ++d)
      if (cuts_.used[d] == 0) out.push_back(&cuts_.docs[d]);
    return out;
  }

 private:
  // The takes' analysis order: the largest files first (ties in list order), so the run does not
  // end with one thread on a long take while the others wait. The rows are still written in list
  // order.
  static std::vector<std::size_t> largest_first(const std::vector<job>& work) {
    std::vector<std::uintmax_t> size(work.size(), 0);
    for (std::size_t i = 0; i < work.size(); ++i) {
      std::error_code ec;
      const std::uintmax_t n = std::filesystem::file_size(work[i].path, ec);
      size[i] = ec ? 0 : n;
    }
    std::vector<std::size_t> order(work.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return size[a] > size[b]; });
    return order;
  }

  // Analyses the next take no thread has taken yet; false when none is left or on an interrupt.
  bool analyse_one() {
    if (g_interrupted.load()) return false;
    const std::size_t k = next_.fetch_add(1);
    if (k >= work_.size()) return false;
    const std::size_t i = order_[k];
    outcome r = process(work_[i]);
    {
      std::lock_guard<std::mutex> lock(mu_);
      done_[i] = std::move(r);
    }
    cv_.notify_all();
    return true;
  }

  void worker() {
    while (analyse_one()) {
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      --running_;
    }
    cv_.notify_all();
  }

  // Take i when it is done, else nothing (without waiting).
  std::optional<outcome> take_if_done(std::size_t i) {
    std::lock_guard<std::mutex> lock(mu_);
    std::optional<outcome> r = std::move(done_[i]);
    done_[i].reset();
    return r;
  }

  // Take i once it is done, or nothing when the workers stopped before it.
  std::optional<outcome> wait_for(std::size_t i) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait(lock, [&] { return done_[i].has_value() || running_ == 0; });
    std::optional<outcome> r = std::move(done_[i]);
    done_[i].reset();
    return r;
  }

  // One take: read, matched to a given or kept cut, skipped when unchanged, else analysed.
  outcome process(job j) {
    outcome r;
    std::string bytes;
    try {
      bytes = read_whole_file(j.path);
    } catch (const command_failed& f) {
      r.what = outcome::kind::failed;
      r.result.take.path = j.path;
      r.result.take.status = "failed";
      r.result.take.error = f.err.describe();
      r.result.take.dancecut_version = version_string();
      set_parameters(r, take_parameters_json(j.options));
      return r;
    }
    const std::string full_hash = content_hash(bytes);  // "xxh3_64:" + hex, once per take
    auto it = known_.find(j.path);
    // A row written before XXH3 keeps its FNV-1a digits while the file is unchanged.
    const std::string hash(it != known_.end() && it->second.content_hash != content_hash_digits(full_hash) &&
                                   content_hash_matches(it->second.content_hash, bytes)
                               ? it->second.content_hash
                               : std::string(content_hash_digits(full_hash)));
    choose_cut(j, r, bytes, full_hash, hash, it == known_.end() ? nullptr : &it->second);
    const std::string parameters = take_parameters_json(j.options);
    set_parameters(r, parameters);
    // A row upgraded from schema version 1 has no count grid yet: redo it.
    const bool complete =
        it != known_.end() && (it->second.status != "ok" || !it->second.count_times.empty());
    if (it != known_.end() && it->second.content_hash == hash &&
        it->second.parameters_hash == r.result.take.parameters_hash && complete) {
      r.write = false;
      r.what = it->second.status == "ok" ? outcome::kind::unchanged : outcome::kind::failed;
      r.result.take = it->second;
      set_parameters(r, parameters);
      return r;
    }
    r.result = analyse_take(j.path, bytes, full_hash, j.options);
    set_parameters(r, parameters);
    r.what = r.result.take.status != "ok" ? outcome::kind::failed
             : it != known_.end()         ? outcome::kind::replaced
                                          : outcome::kind::indexed;
    return r;
  }

  // A cut given by --segments (found by content hash), or one given earlier and kept while the
  // take is unchanged (unless --automatic).
  void choose_cut(job& j, outcome& r, std::string_view bytes, const std::string& full_hash,
                  const std::string& hash, const take_record* known) {
    if (!j.options.segments && !cuts_.by_hash.empty()) {
      auto h = cuts_.by_hash.find(full_hash);
      if (h == cuts_.by_hash.end() && cuts_.any_fnv1a64)  // files written before XXH3
        h = cuts_.by_hash.find(content_hash(bytes, hash_algorithm::fnv1a64));
      if (h != cuts_.by_hash.end()) {
        j.options.segments = cuts_.docs[h->second];
        std::lock_guard<std::mutex> lock(cuts_mu_);
        cuts_.used[h->second] = 1;
      }
    }
    if (j.options.segments || !known || known->cut_source == k_cut_automatic || o_.automatic) return;
    if (known->content_hash != hash) {
      r.note = j.path + ": the file changed since its cut was given by file (" + known->cut_source +
               "); it is cut by the method again";
    } else if (result<segments_document> d =
                   parse_segments_json(known->segments_document, o_.db + ": the kept cut of " + j.path)) {
      j.options.segments = std::move(*d);
    } else {
      r.note = d.error().describe() + "; it is cut by the method again";
    }
  }

  // The options that decided the rows (a rerun compares their hash).
  static void set_parameters(outcome& r, const std::string& parameters) {
    r.result.take.parameters = parameters;
    r.result.take.parameters_hash = fnv1a64_hex(parameters);
  }

  static void count(tally& t, const outcome& r) {
    switch (r.what) {
      case outcome::kind::indexed:
        ++t.indexed;
        break;
      case outcome::kind::replaced:
        ++t.replaced;
        break;
      case outcome::kind::unchanged:
        ++t.unchanged;
        break;
      case outcome::kind::failed:
        t.failures.push_back(r.result.take);
        break;
    }
    t.hours += r.result.take.duration_s / 3600.0;
  }

  void show_progress(const tally& t, std::chrono::steady_clock::time_point t0) const {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = el > 0 ? static_cast<double>(t.written + 1) / el : 0.0;
    const double left = rate > 0 ? static_cast<double>(work_.size() - t.written - 1) / rate : 0.0;
    std::fprintf(stderr, "\rindex: %zu/%zu takes, %.2f h of motion, %.1f takes/s, %s left   ", t.written + 1,
                 work_.size(), t.hours, rate, format_hms(left).c_str());
    std::fflush(stderr);
  }

  const index_cli& o_;
  const std::map<std::string, take_record> known_;
  given_cuts cuts_;
  std::mutex cuts_mu_;  // guards cuts_.used
  const std::vector<job> work_;
  std::vector<std::optional<outcome>> done_;
  std::mutex mu_;
  std::condition_variable cv_;
  const std::vector<std::size_t> order_;  // analysis order (largest_first): indices into work_
  std::atomic<std::size_t> next_{0};      // the next place in order_ to analyse
  unsigned running_ = 0;                  // guarded by mu_
  std::vector<std::thread> threads_;
};

// The takes to index, each with its options: the command line's, overridden by its manifest row
// and by a --segments file made for its path.
std::vector<job> plan_jobs(const index_cli& o, const std::vector<std::string>& files,
                           const std::map<std::string, manifest_entry>& manifest, given_cuts& cuts,
                           unsigned jobs) {
  std::vector<job> work;
  for (const std::string& f : files) {
    job j{f, o.take};
    if (auto it = manifest.find(f); it != manifest.end()) {
      j.options.tempo = it->second.tempo;
      if (!it->second.segments.empty()) j.options.segments = unwrap(read_segments_file(it->second.segments));
    }
    if (auto it = cuts.by_path.find(f); it != cuts.by_path.end() && !j.options.segments) {
      j.options.segments = cuts.docs[it->second];
      cuts.used[it->second] = 1;
    }
    work.push_back(std::move(j));
  }
  // --jobs bounds the threads of the whole run (a batch slot of N cores gets N): the workers share
  // them: each take gets its share (its reader and its analysis), the ones left over when there are
  // fewer takes than jobs.
  const std::size_t workers = std::max<std::size_t>(1, std::min<std::size_t>(jobs, work.size()));
  for (job& j : work) j.options.threads = static_cast<unsigned>(std::max<std::size_t>(1, jobs / workers));
  return work;
}

// The summary on stdout, the failures on stderr; exits 130 when interrupted, 1 when a take failed
// or a --segments file matched none.
void finish(const index_cli& o, const index_run& run, const tally& t, library_db& db) {
  const bool interrupted = t.written < run.size();
  if (!o.quiet) {
    std::cout << (interrupted ? "interrupted: " : "") << "indexed " << t.indexed << ", replaced "
              << t.replaced << ", unchanged " << t.unchanged << ", failed " << t.failures.size() << " of "
              << run.size() << " takes into " << o.db;
    if (interrupted)
      std::cout << " (" << run.size() - t.written << " not done; run the same command again to resume)";
    std::cout << "\n";
    std::cout.flush();
  }
  for (const take_record& f : t.failures) std::cerr << "failed: " << f.path << ": " << f.error << "\n";
  if (interrupted) {
    db.close();  // std::exit runs no destructors
    std::exit(130);
  }
  const std::vector<const segments_document*> unmatched = run.unmatched_cuts();
  for (const segments_document* d : unmatched) {
    std::cerr << "failed: --segments " << d->path << ": made for " << d->input_path
              << (d->content_hash.empty() ? "" : " (" + d->content_hash + ")")
              << ", which is none of the takes indexed; give it with its take\n";
  }
  if (!unmatched.empty() && t.failures.empty())
    die(make_error(error_code::internal,
                   std::to_string(unmatched.size()) +
                       " segments file(s) matched no take (listed above); the takes are in " + o.db));
  if (!t.failures.empty())
    die(make_error(error_code::internal, std::to_string(t.failures.size()) + " of " +
                                             std::to_string(run.size()) +
                                             " takes failed (listed above); the others are in " + o.db));
}

void run_index(index_cli& o) {
  if (o.merge) return run_merge(o);
  const unsigned jobs =
      o.jobs > 0 ? static_cast<unsigned>(o.jobs) : std::max(1u, std::thread::hardware_concurrency());
  (void)parse_method(o.take.methods.method_name);
  std::map<std::string, manifest_entry> manifest;
  if (!o.manifest.empty()) manifest = read_manifest(o.manifest, o.take.tempo);
  std::vector<std::string> paths = o.paths;
  if (paths.empty()) {
    if (manifest.empty())
      die_usage("give the takes to index: BVH files or folders (or --manifest takes.csv)");
    for (const auto& [p, t] : manifest) paths.push_back(p);
  }
  const std::vector<std::string> files = shard_of(find_takes(paths), o.shard);

  library_db db = unwrap(library_db::open(o.db, library_db::mode::read_write));
  check(db.set_meta("parameters", take_parameters_json(o.take)));
  std::map<std::string, take_record> known;
  for (take_record& t : unwrap(db.takes())) known.emplace(t.path, std::move(t));
  // Cuts given by file, read before any analysis (a bad file should not cost one): matched to a
  // take by the path they were made from, else by the content hash they record.
  given_cuts cuts = read_given_cuts(o.segments_files, files);
  std::vector<job> work = plan_jobs(o, files, manifest, cuts, jobs);

  index_run run(o, std::move(known), std::move(cuts), std::move(work));
  g_interrupted.store(false);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  run.analyse_all(jobs);
  const tally t = run.write_all(db);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (t.write_error) die(*t.write_error);
  finish(o, run, t, db);
}

}  // namespace

void register_library_commands(CLI::App& app) {
  register_index(app);
  register_search(app);
  register_library(app);
}

void register_index(CLI::App& app) {
  auto o = std::make_shared<index_cli>();
  auto* sub = app.add_subcommand("index",
                                 "Cut every take of a folder once into a library of units (one SQLite file)");
  sub->add_option("paths", o->paths,
                  "Motion files or folders (searched recursively for .bvh, .fbx, .gltf, .glb, .dae); with "
                  "--merge: libraries");
  sub->add_option("--db", o->db, "The library file (created when missing)")->required();
  sub->add_option(
      "--manifest", o->manifest,
      "CSV with a header: path, and any of bpm, start, beats, audio, audio_offset, phrase, phrase_offset, "
      "segments (per-take tempo or cut; paths relative to the manifest)");
  add_whole(*sub, "--jobs", o->jobs, 0, 256, "threads",
            "Threads for the whole run: takes analysed in parallel, each with its share (a take gets more "
            "than one when there are fewer takes than threads; 0 = one per core)");
  sub->add_option("--shard", o->shard, "I/N: index only the I-th of N slices of the sorted take list");
  sub->add_option(
      "--segments", o->segments_files,
      "Segments JSON files (segment --format json, or saved by view --edit) whose boundaries are used "
      "instead of segmenting their takes (found by path or content hash); kept on re-index until the "
      "take changes");
  sub->add_flag("--automatic", o->automatic,
                "Cut every take by the method, also those whose cuts were given by file earlier");
  sub->add_flag("--merge", o->merge, "Merge the libraries given as paths into --db (same parameters only)");
  sub->add_flag("-q,--quiet", o->quiet, "No progress line and no summary (failures still go to stderr)");
  add_tempo_options(*sub, o->take.tempo);
  add_method_options(*sub, o->take.methods);
  add_analysis_options(*sub, o->take.analysis);
  sub->callback([o] { run_index(*o); });
}

}  // namespace dancecut::cli
