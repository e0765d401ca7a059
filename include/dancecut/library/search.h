// Searching a library for units like a query unit (docs/formats/library-sqlite.md, "Search").
//
//   auto db = library_db::open("library.sqlite", library_db::mode::read_only);
//   auto index = unit_index::load(*db);                  // every unit's search key in memory
//   search_filters f;  f.limit = 10;  f.mirror = true;
//   auto hits = index->search(query_descriptor, f, pose_lookup(*db));
//
// Two stages. The scan compares the query's search key (search_key(): the wrists and toes at 8
// fractions of the unit, 96 values, held as int8) with every unit passing the filters, keeping the best
// `refine` candidates; those are then ranked by the whole pose trajectory (every point at 4
// samples per count) plus k_foot_weight_leg x foot_distance when they have the query's number of
// counts. Pose distances are root mean square differences in leg lengths. With `mirror`, each unit is
// compared with the query and with the query's mirror image, and the smaller distance counts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dancecut/core/error.h"
#include "dancecut/library/descriptor.h"
#include "dancecut/library/library_db.h"

namespace dancecut {

struct search_filters {
  std::optional<int> counts;      // only units of this length (default: the query's)
  bool any_length = false;        // no length filter at all (ranked by the key alone)
  std::optional<bool> symmetric;  // true: symmetric_share >= 0.5; false: < 0.5
  std::optional<double> min_steps_per_count, max_steps_per_count;
  std::optional<double> min_travel, max_travel;  // body heights
  bool mirror = false;                           // also match the query's mirror image
  std::size_t limit = 10;
  std::int64_t exclude_segment = 0;  // leave this unit out (the query itself); 0 = none
  std::int64_t exclude_take = 0;     // leave this take's units out; 0 = none
  std::size_t refine = 256;          // candidates re-ranked on the whole trajectory
};

struct search_hit {
  std::int64_t segment_id = 0;
  std::int64_t take_id = 0;
  int counts = 0;
  double distance = 0.0;  // leg lengths, RMS
  bool mirrored = false;  // the query's mirror image matched
  bool refined = false;   // distance from the whole trajectory (else from the search key)
};

// What the refine stage compares: a unit's pose trajectory and foot patterns.
struct refine_data {
  std::vector<float> pose;            // empty when the unit is unknown
  std::string left_feet, right_feet;  // unit_descriptor's patterns
};
// The refine data of a unit by id.
using pose_source = std::function<refine_data(std::int64_t segment_id)>;
// Reads them from the library's descriptors table.
pose_source pose_lookup(const library_db& db);

// Weight of the foot-rhythm distance in the refined distance, leg lengths: a different step
// pattern (foot_distance 1) counts as much as every point being half a leg length away. Chosen on
// synthetic dances of other seeds than the test's (docs/library.md): feet move little relative to
// the hips, so without it two figures with the same arms and other steps were nearer than the
// same figure danced at another tempo.
inline constexpr double k_foot_weight_leg = 0.5;

// How different two units' foot rhythms are, 0..1, whichever foot steps: per half count the
// number of landings (either foot), sum |a - b| over sum (a + b); 0 when neither has landings.
double foot_distance(std::string_view left_a, std::string_view right_a, std::string_view left_b,
                     std::string_view right_b);

// The search keys and filter columns of every unit, in memory: 126 bytes per unit (the key as
// 96 int8 values in steps of 1/64 leg length, ids and filter columns).
class unit_index {
 public:
  // Every unit of the library.
  static result<unit_index> load(const library_db& db);
  // Appends one unit (for tests and benchmarks that build an index without a file).
  void add(std::int64_t segment_id, std::int64_t take_id, int counts, float symmetric_share,
           float steps_per_count, float travel, std::span<const float> key);
  void reserve(std::size_t n);

  std::size_t size() const { return ids_.size(); }
  std::size_t memory_bytes() const;

  // The best `filters.limit` units for the query, nearest first (ties by segment id). `poses` may
  // be empty: then every distance comes from the key.
  std::vector<search_hit> search(const unit_descriptor& query, const search_filters& filters,
                                 const pose_source& poses = {}) const;

 private:
  std::vector<std::int64_t> ids_, takes_;
  std::vector<std::int16_t> counts_;
  std::vector<float> symmetric_, steps_, travel_;
  std::vector<std::int8_t> keys_;  // size() * k_key_floats, in steps of 1/64 leg length
};

// RMS distance between two pose arrays of equal length (leg lengths); infinity when they differ in length.
double pose_distance(std::span<const float> a, std::span<const float> b);

}  // namespace dancecut
