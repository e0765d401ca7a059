// Recall of truth boundaries by the kind of change at them (docs/evaluation.md).
//
// A synthetic truth labels every unit start with what changes there ("changes: feet,level",
// docs/formats/truth.md). Phrase starts are found by rule 1 for free (every 8th count), so the
// score that says whether a method sees a kind of change counts only the unit starts *inside*
// phrases: recall per kind of change, exact and within one count.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace dancecut {

// A truth boundary with the kinds of change at it ("figure,feet"; empty when not labelled).
struct labelled_boundary {
  std::int64_t count = 0;
  std::string changes;
};

struct kind_recall {
  std::string kind;          // a change kind ("feet"), or "all" for every inner unit start
  std::size_t truth = 0;     // inner unit starts with this kind of change
  std::size_t hits = 0;      // of them, predicted on the exact count
  std::size_t hits_pm1 = 0;  // of them, predicted within one count
  double recall() const { return truth ? static_cast<double>(hits) / static_cast<double>(truth) : 0.0; }
  double recall_pm1() const {
    return truth ? static_cast<double>(hits_pm1) / static_cast<double>(truth) : 0.0;
  }
};

// Splits "a,b" into its kinds ("none" and empty give nothing).
std::vector<std::string> split_changes(std::string_view changes);

// Recall of the inner unit starts (counts c with (c - phrase_offset) mod phrase_counts != 0)
// by kind, "all" first, then the kinds in order of first appearance. `predicted` need not be
// sorted. A boundary with several kinds counts under each.
std::vector<kind_recall> recall_by_kind(std::span<const labelled_boundary> truth,
                                        std::span<const std::int64_t> predicted, int phrase_counts = 8,
                                        int phrase_offset = 0);

// Adds b's tallies into a (same kinds; kinds missing in a are appended).
void accumulate(std::vector<kind_recall>& a, const std::vector<kind_recall>& b);

}  // namespace dancecut
