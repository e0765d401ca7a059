// The analysis behind `dancecut index` and `dancecut search --like`: one BVH take read, analysed
// (roles, features, count grid), segmented and described the way every analysing command does it,
// as library rows (include/dancecut/library/library_db.h).
//
// TODO(issue 9): when the analysed-motion API lands in the library, call it here instead of the
// CLI's resolve_tempo (which reports errors by throwing command_failed).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dancecut/library/library_db.h"
#include "dancecut/segment/segments_json.h"
#include "tempo_options.h"

namespace dancecut::cli {

// Everything that decides a take's rows, but the file itself.
struct take_options {
  tempo_options tempo;
  analysis_options analysis;
  method_options methods;
  // Threads for this take (its reader and its analysis; core/parallel.h's thread_budget): a batch
  // running takes side by side gives each its share. 0: every hardware thread.
  unsigned threads = 0;
  // A cut given by file (index --segments, the manifest's segments column, or the edited cut the
  // library kept): its boundaries and count grid are used instead of segmenting and the tempo
  // options. Must be made for the take (check_segments_take).
  std::optional<segments_document> segments;
};

// The options as canonical JSON (the `parameters` column: a rerun skips a take when this and
// the file's content hash are unchanged). Includes the descriptor version, a hash of a --beats
// file's content and, for a cut given by file, its origin and a hash of the document.
std::string take_parameters_json(const take_options& o);

// A take analysed into rows, or the reason it could not be.
struct analysed_take {
  take_record take;                      // status "ok", or "failed" with its error
  std::vector<segment_record> segments;  // empty when failed
  unit_descriptor whole;                 // only from analyse_query: the clip as one unit
};

// The motion of a take whose bytes are `bytes`, read from `path`: a BVH is parsed from those very
// bytes (so they are the bytes hashed), with --fps applied; other formats are read from `path`
// again by their readers (read_motion_file). `threads` as take_options::threads.
motion motion_from_bytes(const std::string& path, const std::string& bytes, unsigned threads = 0);

// Analyses the take whose bytes are `bytes`, read from `path`; `hash` is content_hash(bytes)
// (core/content_hash.h), computed once by the caller (it is a tenth of a take's analysis). Never throws for a
// bad take: the record says "failed" and why (the reader's, the analysis's or the tempo's message). A take
// shorter than one phrase of counts fails too. take.parameters is left to the caller.
analysed_take analyse_take(const std::string& path, const std::string& bytes, const std::string& hash,
                           const take_options& o);

// Analyses a query clip: the span of its whole count grid described as one unit (the clip is the
// unit the user cut). Dies (exit 2) with the reason when the clip cannot be analysed.
unit_descriptor analyse_query(const std::string& path, const take_options& o);

// The library's subcommands (cmd_index.cpp, cmd_search.cpp, cmd_library.cpp).
void register_index(CLI::App& app);
void register_search(CLI::App& app);
void register_library(CLI::App& app);

// The take `t` names in the library: a path as `dancecut library list` shows it, else an id.
// Dies (exit 2) saying how to name a take when there is none.
take_record find_take(const library_db& db, const std::string& t);

// Reads a whole file; dies (exit 2) naming it when it cannot be read.
std::string read_whole_file(const std::string& path);

}  // namespace dancecut::cli
