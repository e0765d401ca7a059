// dancecut eval: precision, recall and F1 of segmentations against truth (docs/cli/eval.md,
// docs/evaluation.md).
//
//   dancecut eval --truth TRUTH PRED.json [PRED.json ...]       score `dancecut segment` JSON outputs
//   dancecut eval FILE.bvh --truth TRUTH --bpm B --start S --method all   run the methods and score them
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "common.h"
#include "dancecut/bvh/reader.h"
#include "dancecut/core/content_hash.h"
#include "dancecut/core/format.h"
#include "dancecut/core/input_file.h"
#include "dancecut/core/text.h"
#include "dancecut/eval/annotators.h"
#include "dancecut/eval/evaluate.h"
#include "dancecut/eval/kind_recall.h"
#include "dancecut/eval/take_agreement.h"
#include "dancecut/eval/truth.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/io/annotations.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/segment/segments_json.h"
#include "options.h"
#include "tempo_options.h"

namespace dancecut::cli {

namespace {

struct eval_cli {
  std::vector<std::string> inputs;
  std::vector<std::string> truth_paths;  // one per annotator (several are merged)
  std::string level = "";                // all, majority, any, every (default: all for a CSV)
  std::string format;
  std::string output;
  tempo_options tempo;
  analysis_options analysis;
  method_options methods;
  bool no_trim = false;
  bool takes = false;                                   // --takes: score the inputs against each other
  bool keep_phrase_starts = false;                      // --takes: score the phrase starts too
  std::optional<std::int64_t> first_count, last_count;  // --takes: the counts scored
};

// One scored prediction.
struct scored {
  std::string method;
  std::string input;
  std::string level;  // "" for a list truth
  boundary_evaluation ev;
  std::vector<kind_recall> by_kind;  // when the truth labels its changes
};

struct grid_info {
  std::vector<double> times_s;
  std::string description;
  double bpm = 0.0;
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool looks_like_bvh(const std::string& path) {
  const std::string lower = ascii_lower(path);
  if (ends_with(lower, ".bvh")) return true;
  if (ends_with(lower, ".json")) return false;
  if (motion_format_of(path) != motion_format::bvh) return true;  // FBX, glTF, Collada, VMD
  // Only the first word is needed, but a folder or a missing file must fail here with its message.
  const std::string text = unwrap(read_input_file(path, "a BVH file or a prediction JSON file"));
  std::istringstream in(text);
  std::string word;
  in >> word;
  return word == "HIERARCHY" || word == "\xEF\xBB\xBFHIERARCHY";
}

std::vector<method> parse_methods(const std::string& spec) {
  if (spec == "all") return {all_methods().begin(), all_methods().end()};
  std::vector<method> out;
  std::stringstream ss(spec);
  std::string name;
  while (std::getline(ss, name, ',')) {
    if (name.empty()) continue;
    if (name == "all") {
      out.assign(all_methods().begin(), all_methods().end());
      continue;
    }
    out.push_back(parse_method(name));
  }
  if (out.empty()) die_usage("--method is empty; expected a method name, a comma-separated list, or all");
  return out;
}

std::vector<truth_level> levels_for(const truth_file& t, bool merged, const std::string& level) {
  if (!t.annotated && !merged) {
    if (!level.empty() && level != "all")
      die_usage("--level " + level + " needs an annotated CSV truth; " + t.source +
                " is a list of boundaries");
    return {truth_level::all};
  }
  if (level.empty() || level == "all") return {truth_level::all};
  if (level == "every") return {truth_level::all, truth_level::majority, truth_level::any};
  const auto l = truth_level_from_name(level);
  if (!l) die_usage("unknown --level \"" + level + "\"; expected all, majority, any or every");
  return {*l};
}

std::string fixed(double v, int decimals) { return format_fixed(v, decimals); }

// A `dancecut segment --format json` file (or one saved by `view --edit`): its method, its
// boundaries, and the grid to score them on (--bpm/--start or --beats when given, else the file's).
struct prediction_file {
  std::string method;
  std::vector<boundary_point> boundaries;
  grid_info grid;
  std::string content_hash;  // of the take it was made for ("" when the file does not say)
};

prediction_file read_prediction(const std::string& path, const tempo_options& tempo) {
  const segments_document doc = unwrap(read_segments_file(path));
  prediction_file p;
  p.method = doc.method.empty() ? path : doc.method;
  p.content_hash = doc.content_hash;
  if (doc.edited()) p.method = "edited:" + p.method;
  count_grid g;
  if (!tempo.beats_path.empty() || tempo.manual_grid()) {
    if (doc.frame_time_s <= 0.0 || doc.frames == 0) {
      error e = make_error(error_code::missing,
                           "no input.frames / input.frame_time_s to build the --bpm/--beats grid on");
      e.file = path;
      die(e);
    }
    g = tempo.beats_path.empty() ? unwrap(count_grid::from_tempo(*tempo.bpm, *tempo.start_s, doc.frame_time_s,
                                                                 doc.frames, tempo.phrase))
                                 : unwrap(count_grid::from_beats(unwrap(read_beat_file(tempo.beats_path)),
                                                                 doc.frame_time_s, doc.frames, tempo.phrase));
    p.grid.description = tempo.beats_path.empty() ? "--bpm/--start" : "--beats " + tempo.beats_path;
  } else {
    g = unwrap(segments_grid(doc));
    p.grid.description =
        (doc.count_times_s.empty() ? fixed(g.bpm(), 3) + " BPM from " + fixed(g.time_s(0), 3) + " s"
                                   : std::to_string(g.size()) + " counts") +
        " (" + path + ")";
  }
  p.grid.times_s = g.times_s();
  p.grid.bpm = g.bpm();
  for (const segments_boundary& b : doc.boundaries) {
    if (b.count >= g.size()) {
      error e = make_error(error_code::range, "boundary count " + std::to_string(b.count) +
                                                  " is outside the grid's counts 0.." +
                                                  std::to_string(g.size() - 1));
      e.file = path;
      die(e);
    }
    p.boundaries.push_back({static_cast<std::int64_t>(b.count), g.time_s(b.count)});
  }
  return p;
}

void write_agreement_text(std::ostream& out, const annotator_agreement& ag) {
  out << "agreement of " << ag.annotators.size() << " annotators over " << ag.counts
      << " counts: Fleiss' kappa "
      << (std::isnan(ag.fleiss_kappa) ? std::string("undefined (every count rated alike)")
                                      : fixed(ag.fleiss_kappa, 3))
      << ", mean pairwise F1 (exact count) " << fixed(ag.mean_pairwise_f1, 3) << "\n";
  for (const pairwise_agreement& p : ag.pairs) {
    out << "  " << ag.annotators[p.a] << " / " << ag.annotators[p.b] << ": F1 " << fixed(p.f1, 3) << " ("
        << p.both << " common of " << p.a_marks << " and " << p.b_marks << ")\n";
  }
}

void write_text(std::ostream& out, const truth_file& truth, const grid_info& grid,
                const std::vector<scored>& rows, const eval_tolerances& tol, const annotator_agreement* ag) {
  out << "truth: " << truth.source << " ("
      << (truth.annotated ? std::to_string(truth.annotators.size()) + " annotators, CSV" : "list") << ")\n";
  out << "grid: " << grid.description << ", " << grid.times_s.size() << " counts (0.."
      << grid.times_s.size() - 1 << ")\n";
  if (!rows.empty() && rows.front().ev.trimmed) {
    out << "the first count (" << rows.front().ev.first_count << ") and the last count ("
        << rows.front().ev.last_count << ") are left out of the score: every segmentation has them\n";
  }
  if (ag != nullptr) write_agreement_text(out, *ag);
  out << "matching: one-to-one, maximal (as mir_eval.segment.detection); P = precision, R = recall\n\n";
  std::ostringstream head1, head2;
  head1 << std::left << std::setw(18) << "" << std::setw(9) << "" << std::setw(12) << "";
  head2 << std::left << std::setw(18) << "method" << std::setw(9) << "level" << std::setw(12) << "truth/pred";
  for (const tolerance_result& r : rows.front().ev.results) {
    std::string name = r.unit == "count"
                           ? (r.value == 0 ? "exact count" : "+-" + fixed(r.value, 0) + " count")
                           : "+-" + fixed(r.value, r.value == static_cast<int>(r.value) ? 0 : 1) + " s";
    head1 << std::setw(19) << name;
    head2 << std::setw(19) << "P     R     F1";
  }
  out << head1.str() << "\n" << head2.str() << "\n";
  for (const scored& s : rows) {
    std::ostringstream line;
    line << std::left << std::setw(18) << s.method << std::setw(9) << (s.level.empty() ? "-" : s.level)
         << std::setw(12)
         << (std::to_string(s.ev.truth.size()) + "/" + std::to_string(s.ev.predicted.size()));
    for (const tolerance_result& r : s.ev.results) {
      line << std::setw(19)
           << (fixed(r.score.precision, 3) + " " + fixed(r.score.recall, 3) + " " + fixed(r.score.f1, 3));
    }
    out << line.str() << "\n";
  }
  bool kinds = false;
  for (const scored& s : rows) kinds = kinds || s.by_kind.size() > 1;
  if (kinds) {
    out << "\nrecall of the unit starts inside phrases, by the kind of change (the truth's \"changes:\"), hits/truth"
           " exact (+-1 count):\n";
    for (const scored& s : rows) {
      out << std::left << std::setw(18) << s.method;
      for (const kind_recall& k : s.by_kind)
        out << " " << k.kind << " " << k.hits << "/" << k.truth << " (" << k.hits_pm1 << ")";
      out << "\n";
    }
  }
  (void)tol;
}

void write_json(std::ostream& out, const truth_file& truth, const grid_info& grid,
                const std::vector<scored>& rows, const eval_tolerances& tol, const annotator_agreement* ag) {
  nlohmann::ordered_json j;
  j["format"] = "dancecut-eval";
  j["version"] = 1;
  j["truth"] = {{"path", truth.source},
                {"form", truth.annotated ? "annotators" : "list"},
                {"annotators", truth.annotators}};
  j["grid"] = {{"description", grid.description},
               {"bpm", grid.bpm},
               {"counts", grid.times_s.size()},
               {"start_s", grid.times_s.empty() ? 0.0 : grid.times_s.front()}};
  nlohmann::ordered_json left_out = nlohmann::ordered_json::array();
  if (tol.trim_ends && !rows.empty()) left_out = {rows.front().ev.first_count, rows.front().ev.last_count};
  j["trim"] = {
      {"left_out_counts", left_out},
      {"note", tol.trim_ends ? "the first and last count of the grid are left out of truth and predictions: "
                               "every segmentation has them"
                             : "nothing left out (--no-trim)"}};
  auto tols = nlohmann::ordered_json::array();
  for (int c : tol.counts)
    tols.push_back({{"name", count_tolerance_name(c)}, {"unit", "count"}, {"value", c}});
  for (double w : tol.windows_s) tols.push_back({{"name", time_window_name(w)}, {"unit", "s"}, {"value", w}});
  j["tolerances"] = tols;
  if (ag != nullptr) {
    auto pairs = nlohmann::ordered_json::array();
    for (const pairwise_agreement& p : ag->pairs) {
      pairs.push_back({{"a", ag->annotators[p.a]},
                       {"b", ag->annotators[p.b]},
                       {"f1", p.f1},
                       {"a_marks", p.a_marks},
                       {"b_marks", p.b_marks},
                       {"both", p.both}});
    }
    const bool undefined = std::isnan(ag->fleiss_kappa);
    j["agreement"] = {
        {"annotators", ag->annotators},
        {"counts", ag->counts},
        {"fleiss_kappa", undefined ? nlohmann::ordered_json() : nlohmann::ordered_json(ag->fleiss_kappa)},
        {"observed", ag->observed},
        {"expected", ag->expected},
        {"mean_pairwise_f1", ag->mean_pairwise_f1},
        {"pairwise", pairs},
        {"note",
         "over the scored counts; pairwise F1 at the exact count; Fleiss (1971) kappa with "
         "two categories per count (a unit starts here or not)"}};
  }
  j["matching"] =
      "one-to-one maximum matching within the tolerance, |truth - prediction| <= tolerance "
      "(mir_eval.segment.detection)";
  auto res = nlohmann::ordered_json::array();
  for (const scored& s : rows) {
    nlohmann::ordered_json r;
    r["method"] = s.method;
    r["input"] = s.input;
    r["level"] = s.level.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(s.level);
    r["num_truth"] = s.ev.truth.size();
    r["num_predicted"] = s.ev.predicted.size();
    nlohmann::ordered_json sc;
    for (const tolerance_result& t : s.ev.results) {
      sc[t.name] = {{"precision", t.score.precision},
                    {"recall", t.score.recall},
                    {"f1", t.score.f1},
                    {"hits", t.score.hits}};
    }
    r["scores"] = sc;
    r["missed_counts"] = s.ev.missed;
    r["extra_counts"] = s.ev.extra;
    if (s.by_kind.size() > 1) {
      auto kinds = nlohmann::ordered_json::array();
      for (const kind_recall& k : s.by_kind)
        kinds.push_back({{"kind", k.kind}, {"truth", k.truth}, {"hits", k.hits}, {"hits_pm1", k.hits_pm1}, {"recall", k.recall()}});
      r["inner_recall_by_kind"] = kinds;
    }
    res.push_back(r);
  }
  j["results"] = res;
  out << j.dump(2) << "\n";
}

void run_take_agreement(const eval_cli& o);

void run_eval(const eval_cli& o) {
  if (o.takes) {
    run_take_agreement(o);
    return;
  }
  if (o.truth_paths.empty()) die_usage("--truth is required (or --takes to score takes against each other)");
  std::string format = o.format;
  if (format.empty()) format = ends_with(o.output, ".json") ? "json" : "text";
  if (format != "text" && format != "json")
    die_usage("unknown --format \"" + format + "\"; expected text or json");
  // Inputs that are neither BVH nor JSON are more truth files: `--truth a.txt b.txt c.txt PRED.json`.
  std::vector<std::string> truth_paths = o.truth_paths;
  std::vector<std::string> inputs;
  for (const std::string& in : o.inputs) {
    if (!ends_with(in, ".json") && !looks_like_bvh(in))
      truth_paths.push_back(in);
    else
      inputs.push_back(in);
  }
  if (inputs.empty()) die_usage("nothing to score; give PRED.json files, or one FILE.bvh with --method");
  std::vector<truth_file> truth_files;
  for (const std::string& p : truth_paths) truth_files.push_back(unwrap(read_truth_any_form(p)));
  const bool merged = truth_files.size() > 1;
  // Several annotators' files are merged on each prediction's grid (their times need its counts).
  const auto truth_on = [&](const grid_info& g) {
    return merged ? unwrap(merge_annotators(truth_files, g.times_s)) : truth_files.front();
  };
  const std::vector<truth_level> levels = levels_for(truth_files.front(), merged, o.level);
  eval_tolerances tol;
  tol.trim_ends = !o.no_trim;
  // A truth tagged with a take's content hash scores only that take. `hash_as` gives the input's
  // hash in the algorithm the truth records ("" when it cannot be known: a prediction file that
  // records the other algorithm, or none).
  const auto check_take = [&](const std::string& input, const auto& hash_as) {
    for (const truth_file& t : truth_files) {
      if (t.content_hash.empty()) continue;
      const std::string hash = hash_as(content_hash_algorithm(t.content_hash));
      if (!hash.empty() && t.content_hash != hash) {
        error e = make_error(error_code::usage, "annotates the take " + t.content_hash + ", but " + input +
                                                    " is " + hash + "; give the truth made for this take");
        e.file = t.source;
        die(e);
      }
    }
  };
  truth_file truth;  // the truth of the first grid, for the report

  std::vector<scored> rows;
  grid_info grid;
  auto score_all = [&](const std::string& method, const std::string& input,
                       const std::vector<boundary_point>& pred, const grid_info& g) {
    const truth_file t_on = truth_on(g);
    if (truth.source.empty()) truth = t_on;
    for (truth_level l : levels) {
      const std::vector<truth_entry> entries = t_on.boundaries(l);
      const std::vector<boundary_point> t = unwrap(resolve_truth(entries, g.times_s, truth.source));
      scored s;
      s.method = method;
      s.input = input;
      s.level = t_on.annotated ? std::string(truth_level_name(l)) : "";
      s.ev = evaluate_boundaries(t, pred, 0, static_cast<std::int64_t>(g.times_s.size()) - 1, tol);
      std::vector<labelled_boundary> labelled;
      for (const truth_entry& e : entries)
        if (!e.changes.empty() && e.has_count()) labelled.push_back({e.count, e.changes});
      std::vector<std::int64_t> pc;
      for (const boundary_point& b : pred) pc.push_back(b.count);
      if (!labelled.empty()) s.by_kind = recall_by_kind(labelled, pc);
      rows.push_back(std::move(s));
    }
  };

  const bool bvh = looks_like_bvh(inputs.front());
  if (bvh) {
    if (inputs.size() != 1)
      die_usage("give one BVH file (or several segment JSON files), not " + std::to_string(inputs.size()) +
                " inputs");
    check_take(inputs.front(),
               [&](hash_algorithm a) { return unwrap(file_content_hash(inputs.front(), a)); });
    const analysed_dance d = analyse_dance(inputs.front(), o.analysis, o.tempo);
    const feature_set& f = d.features;
    const resolved_tempo& tempo = d.tempo;
    grid.times_s = tempo.grid.times_s();
    grid.bpm = tempo.grid.bpm();
    grid.description = tempo.source.description;
    for (method which : parse_methods(o.methods.method_name)) {
      segment_options so = o.methods.segment;
      so.which = which;
      const segmentation s = unwrap(segment(f, tempo.grid, so));
      std::vector<boundary_point> pred;
      for (const boundary& b : s.boundaries) pred.push_back({static_cast<std::int64_t>(b.count), b.time_s});
      score_all(std::string(method_name(which)), inputs.front(), pred, grid);
    }
  } else {
    for (const std::string& path : inputs) {
      if (looks_like_bvh(path))
        die_usage("mixing BVH and JSON inputs: " + path + "; score one BVH or several JSON files");
      const prediction_file p = read_prediction(path, o.tempo);
      check_take(path, [&](hash_algorithm a) {
        return content_hash_algorithm(p.content_hash) == a ? p.content_hash : std::string();
      });
      if (grid.times_s.empty()) grid = p.grid;
      score_all(p.method, path, p.boundaries, p.grid);
    }
  }
  std::unique_ptr<annotator_agreement> ag;
  if (truth.annotated && truth.annotators.size() >= 2 && !grid.times_s.empty()) {
    const std::int64_t n = static_cast<std::int64_t>(grid.times_s.size());
    ag = std::make_unique<annotator_agreement>(
        measure_agreement(truth, tol.trim_ends ? 1 : 0, tol.trim_ends ? n - 2 : n - 1));
  }
  write_output(o.output, [&](std::ostream& out) {
    if (format == "json")
      write_json(out, truth, grid, rows, tol, ag.get());
    else
      write_text(out, truth, grid, rows, tol, ag.get());
  });
}

// --takes: two or more takes of one choreography on one count grid, cut by the method (BVH
// inputs) or read from segments JSON, scored against each other (eval/take_agreement.h).
struct take_cut {
  std::string name;
  std::string method;
  std::vector<double> times_s;  // the grid's count times
  take_boundaries cut;
};

std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::vector<take_cut> cut_takes(const eval_cli& o, const std::vector<std::string>& inputs,
                                std::vector<std::int64_t>& phrase_starts) {
  std::vector<take_cut> out;
  const bool bvh = looks_like_bvh(inputs.front());
  for (const std::string& in : inputs)
    if (looks_like_bvh(in) != bvh)
      die_usage("mixing BVH and JSON inputs: " + in + "; give takes of one kind");
  if (bvh && !o.tempo.manual_grid() && o.tempo.beats_path.empty())
    die_usage(
        "--takes with BVH inputs needs one count grid for every take: give --bpm and --start, or --beats");
  const std::vector<method> methods = parse_methods(o.methods.method_name);
  if (methods.size() != 1) die_usage("--takes scores one method at a time; give --method NAME");
  phrase_starts.clear();
  for (const std::string& path : inputs) {
    take_cut t;
    t.name = base_name(path);
    count_grid grid;
    if (bvh) {
      const analysed_dance d = analyse_dance(path, o.analysis, o.tempo);
      segment_options so = o.methods.segment;
      so.which = methods.front();
      const segmentation s = unwrap(segment(d.features, d.tempo.grid, so));
      grid = d.tempo.grid;
      t.method = std::string(method_name(so.which));
      for (const boundary& b : s.boundaries) t.cut.counts.push_back(static_cast<std::int64_t>(b.count));
      t.cut.count_scores = s.count_scores;
      t.cut.count_cues = s.count_cues;
      if (t.cut.count_cues.empty()) {  // the fixed-rule methods: the cues of their boundaries
        t.cut.count_cues.assign(grid.size(), 0);
        for (const boundary& b : s.boundaries) t.cut.count_cues[b.count] = b.cues;
      }
    } else {
      const segments_document doc = unwrap(read_segments_file(path));
      if (doc.frames == 0 || !(doc.frame_time_s > 0.0)) {
        die(with_file(
            make_error(error_code::missing,
                       "no input.frames / input.frame_time_s: --takes needs them to put the takes on one "
                       "grid; write the file again with dancecut segment --format json"),
            path));
      }
      const prediction_file p = read_prediction(path, o.tempo);
      grid = unwrap(count_grid::from_beats(p.grid.times_s, doc.frame_time_s, doc.frames, doc.phrase_length,
                                           doc.phrase_offset));
      t.method = p.method;
      for (const boundary_point& b : p.boundaries) t.cut.counts.push_back(b.count);
      t.cut.count_scores = doc.count_scores;
      if (t.cut.count_scores.size() < grid.size()) t.cut.count_scores.clear();
      t.cut.count_cues.assign(grid.size(), 0);
      for (const segments_boundary& b : doc.boundaries)
        if (b.count < grid.size()) t.cut.count_cues[b.count] = b.cues;
    }
    t.cut.name = t.name;
    t.times_s = grid.times_s();
    if (out.empty())
      for (std::size_t k = 0; k < grid.size(); ++k)
        if (grid.is_phrase_start(k)) phrase_starts.push_back(static_cast<std::int64_t>(k));
    out.push_back(std::move(t));
  }
  // One grid: every count the takes share within a quarter of a beat.
  const std::vector<double>& g0 = out.front().times_s;
  for (const take_cut& t : out) {
    const std::size_t n = std::min(g0.size(), t.times_s.size());
    for (std::size_t k = 0; k < n; ++k) {
      const double beat = k + 1 < n ? g0[k + 1] - g0[k] : g0[k] - g0[k - 1];
      if (std::abs(t.times_s[k] - g0[k]) > 0.25 * beat)
        die_usage("the takes are not on one count grid: count " + std::to_string(k) + " is at " +
                  fixed(g0[k], 3) + " s in " + out.front().name + " but " + fixed(t.times_s[k], 3) +
                  " s in " + t.name + "; give --bpm/--start or --beats so every take uses the same counts");
    }
  }
  return out;
}

std::string cue_list(std::uint32_t cues) {
  std::string s;
  for (std::string_view c : cue_names(cues)) s += (s.empty() ? "" : "+") + std::string(c);
  return s.empty() ? "-" : s;
}

void write_take_agreement_text(std::ostream& out, const std::vector<take_cut>& takes,
                               const take_agreement& ag) {
  out << "agreement across " << takes.size() << " takes (method " << takes.front().method << "), counts "
      << ag.options.first_count << ".." << ag.options.last_count
      << (ag.options.left_out.empty() ? "" : ", phrase starts left out") << ": " << ag.counts
      << " counts scored\n";
  for (std::size_t i = 0; i < takes.size(); ++i)
    out << "  " << takes[i].name << ": " << ag.boundaries[i] << " boundaries\n";
  out << "mean pairwise F1: exact count " << fixed(ag.mean_f1_exact, 3) << ", within one count "
      << fixed(ag.mean_f1_pm1, 3) << "; Fleiss' kappa "
      << (std::isnan(ag.fleiss_kappa) ? std::string("undefined") : fixed(ag.fleiss_kappa, 3)) << "\n";
  for (const take_pair_score& p : ag.pairs)
    out << "  " << takes[p.a].name << " / " << takes[p.b].name << ": F1 " << fixed(p.f1_exact, 3) << " ("
        << p.exact.hits << " common of " << p.exact.num_reference << " and " << p.exact.num_estimated
        << "), within one count " << fixed(p.f1_pm1, 3) << "\n";
  out << "marked by every take:";
  for (std::int64_t c : ag.agreed) out << " " << c;
  out << (ag.agreed.empty() ? " none\n" : "\n");
  out << "disagreements (count, takes that marked it; per take: X marked, ~ marked the count next to it, "
         ". not; score; cues there):\n";
  for (const take_disagreement& d : ag.disagreements) {
    out << "  " << std::setw(4) << d.count << "  " << d.marked << "/" << takes.size();
    for (std::size_t i = 0; i < d.takes.size(); ++i) {
      const take_at_count& t = d.takes[i];
      out << "  " << takes[i].name << " "
          << (t.marked      ? "X"
              : t.neighbour ? "~"
                            : ".")
          << " " << (std::isnan(t.score) ? std::string("-") : fixed(t.score, 2)) << " " << cue_list(t.cues);
    }
    out << "\n";
  }
}

void write_take_agreement_json(std::ostream& out, const std::vector<take_cut>& takes,
                               const take_agreement& ag) {
  nlohmann::ordered_json j;
  j["format"] = "dancecut-take-agreement";
  j["version"] = 1;
  j["method"] = takes.front().method;
  auto tk = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < takes.size(); ++i)
    tk.push_back({{"name", takes[i].name}, {"boundaries", ag.boundaries[i]}});
  j["takes"] = tk;
  j["counts"] = {{"first", ag.options.first_count},
                 {"last", ag.options.last_count},
                 {"left_out", ag.options.left_out},
                 {"scored", ag.counts}};
  auto pairs = nlohmann::ordered_json::array();
  for (const take_pair_score& p : ag.pairs)
    pairs.push_back({{"a", takes[p.a].name},
                     {"b", takes[p.b].name},
                     {"f1_exact", p.f1_exact},
                     {"f1_pm1", p.f1_pm1},
                     {"common_exact", p.exact.hits},
                     {"common_pm1", p.pm1.hits}});
  j["pairwise"] = pairs;
  j["mean_f1_exact"] = ag.mean_f1_exact;
  j["mean_f1_pm1"] = ag.mean_f1_pm1;
  j["fleiss_kappa"] =
      std::isnan(ag.fleiss_kappa) ? nlohmann::ordered_json() : nlohmann::ordered_json(ag.fleiss_kappa);
  j["agreed_counts"] = ag.agreed;
  auto dis = nlohmann::ordered_json::array();
  for (const take_disagreement& d : ag.disagreements) {
    auto per = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < d.takes.size(); ++i) {
      const take_at_count& t = d.takes[i];
      auto cues = nlohmann::ordered_json::array();
      for (std::string_view c : cue_names(t.cues)) cues.push_back(std::string(c));
      per.push_back(
          {{"take", takes[i].name},
           {"marked", t.marked},
           {"neighbour_marked", t.neighbour},
           {"score", std::isnan(t.score) ? nlohmann::ordered_json() : nlohmann::ordered_json(t.score)},
           {"cues", cues}});
    }
    dis.push_back({{"count", d.count}, {"marked_by", d.marked}, {"takes", per}});
  }
  j["disagreements"] = dis;
  j["matching"] =
      "pairwise: one take's boundaries the reference of the other's, one-to-one maximum matching "
      "(mir_eval.segment.detection) at the exact count and within one count";
  out << j.dump(2) << "\n";
}

void run_take_agreement(const eval_cli& o) {
  std::string format = o.format;
  if (format.empty()) format = ends_with(o.output, ".json") ? "json" : "text";
  if (format != "text" && format != "json")
    die_usage("unknown --format \"" + format + "\"; expected text or json");
  if (!o.truth_paths.empty()) die_usage("--takes scores the takes against each other; leave out --truth");
  if (o.inputs.size() < 2)
    die_usage("--takes needs at least 2 takes (BVH files, or segments JSON files); got " +
              std::to_string(o.inputs.size()));
  std::vector<std::int64_t> phrase_starts;
  const std::vector<take_cut> takes = cut_takes(o, o.inputs, phrase_starts);
  std::size_t counts = takes.front().times_s.size();
  for (const take_cut& t : takes) counts = std::min(counts, t.times_s.size());
  if (counts < 3) die_usage("the takes share " + std::to_string(counts) + " counts; expected at least 3");
  take_agreement_options ao;
  // The shared grid's first and last counts are every cut's ends (as eval's trim).
  ao.first_count = o.first_count.value_or(o.no_trim ? 0 : 1);
  ao.last_count = o.last_count.value_or(static_cast<std::int64_t>(counts) - (o.no_trim ? 1 : 2));
  if (ao.first_count < 0 || ao.last_count >= static_cast<std::int64_t>(counts) ||
      ao.first_count > ao.last_count)
    die_usage("--first-count " + std::to_string(ao.first_count) + " / --last-count " +
              std::to_string(ao.last_count) + ": expected 0 <= first <= last <= " +
              std::to_string(counts - 1) + " (the counts every take has)");
  if (!o.keep_phrase_starts) ao.left_out = phrase_starts;
  std::vector<take_boundaries> cuts;
  for (const take_cut& t : takes) cuts.push_back(t.cut);
  const take_agreement ag = unwrap(measure_take_agreement(cuts, ao));
  write_output(o.output, [&](std::ostream& out) {
    if (format == "json")
      write_take_agreement_json(out, takes, ag);
    else
      write_take_agreement_text(out, takes, ag);
  });
}

}  // namespace

void register_eval(CLI::App& app) {
  auto o = std::make_shared<eval_cli>();
  auto* sub = app.add_subcommand(
      "eval", "Score segmentations against truth: precision, recall, F1 by count and by time");
  sub->add_option("inputs", o->inputs,
                  "dancecut segment JSON files, or one BVH file to segment with --method");
  sub->add_option("--truth", o->truth_paths,
                  "Truth: one count (or a time with an 's' suffix) per line, or a CSV with one 0/1 column "
                  "per annotator. Several files (--truth a.txt b.txt c.txt, or --truth repeated) are "
                  "annotators: merged for --level and their agreement reported")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  sub->add_option("--level", o->level,
                  "For a CSV truth: all (every annotator, the default), majority, any, or every (all three)");
  add_tempo_options(*sub, o->tempo);
  add_method_options(*sub, o->methods);
  add_analysis_options(*sub, o->analysis);
  sub->add_flag("--no-trim", o->no_trim, "Also score the first and last count (left out by default)");
  sub->add_flag(
      "--takes", o->takes,
      "The inputs (BVH files cut with --method on the --bpm/--start or --beats grid, or segments JSON "
      "files) are takes of one choreography: score their boundaries against each other (pairwise F1 "
      "exact and within one count, Fleiss' kappa, the counts where they disagree and the cues there)");
  sub->add_flag(
      "--keep-phrase-starts", o->keep_phrase_starts,
      "With --takes: score the phrase starts too (left out by default: rule 1 marks them in every take)");
  add_whole(*sub, "--first-count", o->first_count, 0, 1000000, "counts",
            "With --takes: the first count scored (default 1; 0 with --no-trim)");
  add_whole(*sub, "--last-count", o->last_count, 0, 1000000, "counts",
            "With --takes: the last count scored (default: the last count every take has, less one)");
  sub->add_option("--format", o->format, "text (default) or json (default when -o ends in .json)");
  sub->add_option("-o,--output", o->output, "Output file (default: standard output); written atomically");
  sub->callback([o] { run_eval(*o); });
}

}  // namespace dancecut::cli
