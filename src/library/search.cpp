// Unit search (include/dancecut/library/search.h).
#include "dancecut/library/search.h"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <queue>

namespace dancecut {

namespace {

// Keys are held as int8 in steps of 1/64 leg length (+-1.98 legs: the wrists and toes stay within
// 1.6 leg lengths of the hips): a quarter of the memory traffic of float32, the scan's bottleneck.
// The error (1/128 leg, about 7 mm on a 90 cm leg) only matters for the order of the candidates,
// which the refine stage re-ranks on the float32 trajectories.
constexpr float k_key_step = 1.0f / 64.0f;

void quantise(std::span<const float> key, std::int8_t* out) {
  for (std::size_t i = 0; i < k_key_floats; ++i) {
    const float v = i < key.size() ? std::round(key[i] / k_key_step) : 0.0f;
    out[i] = static_cast<std::int8_t>(std::clamp(v, -127.0f, 127.0f));
  }
}

// Squared distance over one key in key steps; eight independent partial sums, so the compiler
// vectorises the loop.
std::int32_t key_distance2(const std::int8_t* a, const std::int8_t* b) {
  static_assert(k_key_floats % 16 == 0);
  std::int32_t acc[16] = {};
  for (std::size_t i = 0; i < k_key_floats; i += 16) {
    for (std::size_t k = 0; k < 16; ++k) {
      const std::int32_t d = static_cast<std::int32_t>(a[i + k]) - static_cast<std::int32_t>(b[i + k]);
      acc[k] += d * d;
    }
  }
  std::int32_t t = 0;
  for (std::int32_t v : acc) t += v;
  return t;
}

struct candidate {
  std::int32_t d2;
  std::size_t row;
  bool mirrored;
};
bool worse(const candidate& a, const candidate& b) {  // max-heap on distance, then row
  return a.d2 != b.d2 ? a.d2 < b.d2 : a.row < b.row;
}

}  // namespace

double pose_distance(std::span<const float> a, std::span<const float> b) {
  if (a.size() != b.size() || a.empty()) return std::numeric_limits<double>::infinity();
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = static_cast<double>(a[i]) - static_cast<double>(b[i]);
    s += d * d;
  }
  // Per point: the mean over samples and points of the squared 3-D distance.
  return std::sqrt(s / static_cast<double>(a.size() / 3));
}

double foot_distance(std::string_view left_a, std::string_view right_a, std::string_view left_b,
                     std::string_view right_b) {
  const std::size_t n = std::max(left_a.size(), left_b.size());
  const auto at = [](std::string_view s, std::size_t i) { return i < s.size() && s[i] == 'x' ? 1 : 0; };
  int diff = 0, total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int a = at(left_a, i) + at(right_a, i), b = at(left_b, i) + at(right_b, i);
    diff += std::abs(a - b);
    total += a + b;
  }
  return total > 0 ? static_cast<double>(diff) / total : 0.0;
}

pose_source pose_lookup(const library_db& db) {
  sqlite3* h = db.handle();
  return [h](std::int64_t id) {
    refine_data out;
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(h, "SELECT pose, left_feet, right_feet FROM descriptors WHERE segment_id = ?", -1,
                           &s, nullptr) != SQLITE_OK)
      return out;
    sqlite3_bind_int64(s, 1, id);
    if (sqlite3_step(s) == SQLITE_ROW) {
      const std::size_t n = static_cast<std::size_t>(sqlite3_column_bytes(s, 0)) / sizeof(float);
      out.pose.resize(n);
      if (n > 0) std::memcpy(out.pose.data(), sqlite3_column_blob(s, 0), n * sizeof(float));
      const auto text = [&](int c) {
        const unsigned char* t = sqlite3_column_text(s, c);
        return t ? std::string(reinterpret_cast<const char*>(t)) : std::string();
      };
      out.left_feet = text(1);
      out.right_feet = text(2);
    }
    sqlite3_finalize(s);
    return out;
  };
}

result<unit_index> unit_index::load(const library_db& db) {
  unit_index ix;
  sqlite3* h = db.handle();
  sqlite3_stmt* s = nullptr;
  const auto fail = [&]() {
    error e = make_error(error_code::io, std::string("cannot read the descriptors: ") + sqlite3_errmsg(h));
    e.file = db.path().string();
    sqlite3_finalize(s);
    return e;
  };
  if (sqlite3_prepare_v2(h, "SELECT COUNT(*) FROM descriptors", -1, &s, nullptr) != SQLITE_OK) return fail();
  if (sqlite3_step(s) == SQLITE_ROW) ix.reserve(static_cast<std::size_t>(sqlite3_column_int64(s, 0)));
  sqlite3_finalize(s);
  s = nullptr;
  if (sqlite3_prepare_v2(
          h,
          "SELECT d.segment_id, s.take_id, d.counts, d.symmetric_share, d.steps_per_count, d.travel, "
          "d.search_key FROM descriptors d JOIN segments s ON s.id = d.segment_id ORDER BY d.segment_id",
          -1, &s, nullptr) != SQLITE_OK)
    return fail();
  int rc;
  while ((rc = sqlite3_step(s)) == SQLITE_ROW) {
    const std::size_t n = static_cast<std::size_t>(sqlite3_column_bytes(s, 6)) / sizeof(float);
    if (n != k_key_floats) continue;  // written by another descriptor version
    std::vector<float> key(n);
    std::memcpy(key.data(), sqlite3_column_blob(s, 6), n * sizeof(float));
    ix.add(sqlite3_column_int64(s, 0), sqlite3_column_int64(s, 1), sqlite3_column_int(s, 2),
           static_cast<float>(sqlite3_column_double(s, 3)), static_cast<float>(sqlite3_column_double(s, 4)),
           static_cast<float>(sqlite3_column_double(s, 5)), key);
  }
  if (rc != SQLITE_DONE) return fail();
  sqlite3_finalize(s);
  return ix;
}

void unit_index::reserve(std::size_t n) {
  ids_.reserve(n);
  takes_.reserve(n);
  counts_.reserve(n);
  symmetric_.reserve(n);
  steps_.reserve(n);
  travel_.reserve(n);
  keys_.reserve(n * k_key_floats);
}

void unit_index::add(std::int64_t segment_id, std::int64_t take_id, int counts, float symmetric_share,
                     float steps_per_count, float travel, std::span<const float> key) {
  ids_.push_back(segment_id);
  takes_.push_back(take_id);
  counts_.push_back(static_cast<std::int16_t>(std::clamp(counts, 0, 32767)));
  symmetric_.push_back(symmetric_share);
  steps_.push_back(steps_per_count);
  travel_.push_back(travel);
  const std::size_t at = keys_.size();
  keys_.resize(at + k_key_floats, 0.0f);
  std::copy_n(key.begin(), std::min(key.size(), k_key_floats),
              keys_.begin() + static_cast<std::ptrdiff_t>(at));
}

std::size_t unit_index::memory_bytes() const {
  return ids_.capacity() * 8 + takes_.capacity() * 8 + counts_.capacity() * 2 +
         (symmetric_.capacity() + steps_.capacity() + travel_.capacity()) * 4 + keys_.capacity();
}

std::vector<search_hit> unit_index::search(const unit_descriptor& query, const search_filters& f,
                                           const pose_source& poses) const {
  const std::vector<float> qpose_m = f.mirror ? mirror_pose(query.pose) : std::vector<float>();
  std::int8_t qkey[k_key_floats], qkey_m[k_key_floats];
  quantise(search_key(query.pose, query.counts), qkey);
  quantise(f.mirror ? search_key(qpose_m, query.counts) : std::vector<float>(), qkey_m);
  const int want_counts = f.counts ? *f.counts : query.counts;
  const std::size_t keep = std::max(f.limit, poses ? std::max(f.refine, f.limit) : f.limit);
  std::vector<candidate> heap;
  heap.reserve(keep + 1);
  const float inf = std::numeric_limits<float>::infinity();
  const auto bound = [](const std::optional<double>& v, float none) {
    return v ? static_cast<float>(*v) : none;
  };
  const float steps_lo = bound(f.min_steps_per_count, -inf), steps_hi = bound(f.max_steps_per_count, inf);
  const float travel_lo = bound(f.min_travel, -inf), travel_hi = bound(f.max_travel, inf);
  for (std::size_t r = 0; r < ids_.size(); ++r) {
    if (!f.any_length && counts_[r] != want_counts) continue;
    if (f.symmetric && ((symmetric_[r] >= 0.5f) != *f.symmetric)) continue;
    if (steps_[r] < steps_lo || steps_[r] > steps_hi || travel_[r] < travel_lo || travel_[r] > travel_hi)
      continue;
    if (ids_[r] == f.exclude_segment || (f.exclude_take != 0 && takes_[r] == f.exclude_take)) continue;
    const std::int8_t* k = &keys_[r * k_key_floats];
    candidate c{key_distance2(qkey, k), r, false};
    if (f.mirror) {
      const std::int32_t dm = key_distance2(qkey_m, k);
      if (dm < c.d2) c = {dm, r, true};
    }
    if (heap.size() < keep) {
      heap.push_back(c);
      std::push_heap(heap.begin(), heap.end(), worse);
    } else if (worse(c, heap.front())) {
      std::pop_heap(heap.begin(), heap.end(), worse);
      heap.back() = c;
      std::push_heap(heap.begin(), heap.end(), worse);
    }
  }
  std::vector<search_hit> hits;
  hits.reserve(heap.size());
  const double key_points = static_cast<double>(k_key_floats / 3);
  for (const candidate& c : heap) {
    search_hit h;
    h.segment_id = ids_[c.row];
    h.take_id = takes_[c.row];
    h.counts = counts_[c.row];
    h.distance = std::sqrt(static_cast<double>(c.d2) / key_points) * static_cast<double>(k_key_step);
    h.mirrored = c.mirrored;
    if (poses && h.counts == query.counts) {
      const refine_data p = poses(h.segment_id);
      const double d = pose_distance(query.pose, p.pose);
      if (std::isfinite(d)) {
        const double feet =
            k_foot_weight_leg * foot_distance(query.left_feet, query.right_feet, p.left_feet, p.right_feet);
        h.distance = d + feet;
        h.mirrored = false;
        h.refined = true;
        if (f.mirror) {
          const double dm = pose_distance(qpose_m, p.pose) + feet;
          if (dm < h.distance) h.distance = dm, h.mirrored = true;
        }
      }
    }
    hits.push_back(h);
  }
  std::sort(hits.begin(), hits.end(), [](const search_hit& a, const search_hit& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.segment_id < b.segment_id;
  });
  if (hits.size() > f.limit) hits.resize(f.limit);
  return hits;
}

}  // namespace dancecut
