// The per-frame feature table (features_csv.h): one row per frame with as many fields as the
// header, with and without a count grid; the count columns name the count nearest each count's
// frame; the reference pose's row is marked not analysed and left blank; the landing flags are
// the features' landings.
#include "dancecut/features/features_csv.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "dancecut/features/feature_set.h"
#include "dancecut/segment/count_grid.h"
#include "dancecut/synth/dancer.h"

namespace dancecut {
namespace {

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',')
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

std::vector<std::vector<std::string>> table(const feature_set& f, const count_grid* grid) {
  std::ostringstream out;
  write_features_csv(out, f, grid);
  std::istringstream in(out.str());
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(fields(line));
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return static_cast<std::size_t>(it - header.begin());
}

TEST(write_features_csv, one_row_per_frame_as_wide_as_the_header) {
  synth_options so;
  so.choreography.num_phrases = 1;
  result<synth_dance> d = synthesize_dance(so);
  ASSERT_TRUE(d);
  result<feature_set> f = extract_features(d->dance);
  ASSERT_TRUE(f) << f.error().describe();
  result<count_grid> g =
      count_grid::from_tempo(so.bpm, so.start_s, d->dance.frame_time_s, d->dance.num_frames);
  ASSERT_TRUE(g);
  const count_grid* with_grid = &*g;
  for (const count_grid* grid : {static_cast<const count_grid*>(nullptr), with_grid}) {
    const auto rows = table(*f, grid);
    ASSERT_EQ(rows.size(), f->num_frames + 1);
    const std::vector<std::string>& header = rows[0];
    EXPECT_EQ(header[0], "frame");
    EXPECT_EQ(header[1], "time_s");
    EXPECT_EQ(std::count(header.begin(), header.end(), "count"), grid ? 1 : 0);
    for (std::size_t i = 1; i < rows.size(); ++i) ASSERT_EQ(rows[i].size(), header.size()) << "row " << i;
    // The reference pose (frame 0 of a synthetic dance) is not analysed: its values are blank.
    const std::size_t analysed = column(header, "analysed");
    const std::size_t elbow = column(header, "left_elbow_deg");
    ASSERT_GT(f->first_frame, 0u);
    EXPECT_EQ(rows[1][analysed], "0");
    EXPECT_EQ(rows[1][elbow], "");
    EXPECT_EQ(rows[f->first_frame + 1][analysed], "1");
    EXPECT_NE(rows[f->first_frame + 1][elbow], "");
    // The landing flags are the features' landings.
    const std::size_t landing = column(header, "left_landing");
    std::size_t flagged = 0;
    for (std::size_t i = 1; i < rows.size(); ++i) flagged += rows[i][landing] == "1";
    EXPECT_EQ(flagged, f->left_foot.landings.size());
    if (grid) {
      // Count k's frame carries k and its label.
      const std::size_t count = column(header, "count"), label = column(header, "label");
      for (std::size_t k = 0; k < grid->size(); k += 5) {
        const auto fr = static_cast<std::size_t>(grid->frame(k));
        EXPECT_EQ(rows[fr + 1][count], std::to_string(k));
        EXPECT_EQ(rows[fr + 1][label], grid->label(k));
      }
      EXPECT_NE(std::find(header.begin(), header.end(), "arm_shape_change_leg"), header.end());
    }
  }
}

}  // namespace
}  // namespace dancecut
