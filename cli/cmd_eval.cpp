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
#include <sstream>

#include "common.h"
#include "dancecut/bvh/reader.h"
#include "dancecut/core/content_hash.h"
#include "dancecut/eval/annotators.h"
#include "dancecut/core/format.h"
#include "dancecut/core/input_file.h"
#include "dancecut/eval/evaluate.h"
#include "dancecut/eval/kind_recall.h"
#include "dancecut/eval/truth.h"
#include "dancecut/io/annotations.h"
#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/segment/segmentation.h"
#include "dancecut/segment/segments_json.h"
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
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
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

void run_eval(const eval_cli& o) {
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
  // A truth tagged with a take's content hash scores only that take.
  const auto check_take = [&](const std::string& input, const std::string& hash) {
    for (const truth_file& t : truth_files) {
      if (!t.content_hash.empty() && !hash.empty() && t.content_hash != hash) {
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
    check_take(inputs.front(), unwrap(file_content_hash(inputs.front())));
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
      check_take(path, p.content_hash);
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
      ->required()
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  sub->add_option("--level", o->level,
                  "For a CSV truth: all (every annotator, the default), majority, any, or every (all three)");
  add_tempo_options(*sub, o->tempo);
  add_method_options(*sub, o->methods);
  add_analysis_options(*sub, o->analysis);
  sub->add_flag("--no-trim", o->no_trim, "Also score the first and last count (left out by default)");
  sub->add_option("--format", o->format, "text (default) or json (default when -o ends in .json)");
  sub->add_option("-o,--output", o->output, "Output file (default: standard output); written atomically");
  sub->callback([o] { run_eval(*o); });
}

}  // namespace dancecut::cli
