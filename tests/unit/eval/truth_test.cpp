#include "dancecut/eval/truth.h"

#include <gtest/gtest.h>

namespace dancecut {
namespace {

TEST(truth_list, counts_times_comments_and_duplicates) {
  const auto t = parse_truth("# truth\n8\n\n 12 # 2.5\n9.75s\n10.5 s\n8\r\n", "t.txt");
  ASSERT_TRUE(t) << t.error().describe();
  EXPECT_FALSE(t->annotated);
  ASSERT_EQ(t->entries.size(), 4u);  // the second 8 is merged
  EXPECT_EQ(t->entries[0].count, 8);
  EXPECT_EQ(t->entries[0].line, 2);
  EXPECT_EQ(t->entries[1].count, 12);
  EXPECT_FALSE(t->entries[2].has_count());
  EXPECT_DOUBLE_EQ(t->entries[2].time_s, 9.75);
  EXPECT_DOUBLE_EQ(t->entries[3].time_s, 10.5);
  EXPECT_EQ(t->entries[3].line, 6);
}

TEST(truth_list, errors_name_file_line_and_expectation) {
  auto t = parse_truth("8\n12.5\n", "x.txt");
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().code, error_code::syntax);
  EXPECT_EQ(t.error().file, "x.txt");
  EXPECT_EQ(t.error().line, 2);
  EXPECT_NE(t.error().message.find("12.5"), std::string::npos);
  EXPECT_NE(t.error().message.find("expected a count"), std::string::npos);
  EXPECT_NE(t.error().message.find("12.5s"), std::string::npos);  // the hint

  t = parse_truth("8\n-3\n", "x.txt");
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().line, 2);

  t = parse_truth("8\nabc s\n", "x.txt");
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().line, 2);
  EXPECT_NE(t.error().message.find("'s' suffix"), std::string::npos);

  t = parse_truth("# nothing\n\n", "e.txt");
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().code, error_code::missing);
  EXPECT_NE(t.error().describe().find("e.txt"), std::string::npos);
}

TEST(truth_csv, header_with_count_column_and_levels) {
  const char* text =
      "count,d1,d2,d3\n"
      "0,1,1,1\n"
      "1,0,0,0\n"
      "2,1,1,0\n"
      "3,0,1,0\n";
  const auto t = parse_truth(text, "a.csv");
  ASSERT_TRUE(t) << t.error().describe();
  EXPECT_TRUE(t->annotated);
  ASSERT_EQ(t->annotators.size(), 3u);
  EXPECT_EQ(t->annotators[1], "d2");
  auto counts = [](const std::vector<truth_entry>& v) {
    std::vector<std::int64_t> c;
    for (const auto& e : v) c.push_back(e.count);
    return c;
  };
  EXPECT_EQ(counts(t->boundaries(truth_level::all)), (std::vector<std::int64_t>{0}));
  EXPECT_EQ(counts(t->boundaries(truth_level::majority)), (std::vector<std::int64_t>{0, 2}));
  EXPECT_EQ(counts(t->boundaries(truth_level::any)), (std::vector<std::int64_t>{0, 2, 3}));
  EXPECT_EQ(t->boundaries(truth_level::majority)[1].line, 4);
}

TEST(truth_csv, no_header_row_index_is_count) {
  const auto t = parse_truth("0,0\n1,1\n1,0\n", "b.csv");
  ASSERT_TRUE(t) << t.error().describe();
  ASSERT_EQ(t->annotators.size(), 2u);
  const auto all = t->boundaries(truth_level::all);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].count, 1);
  const auto any = t->boundaries(truth_level::any);
  ASSERT_EQ(any.size(), 2u);
  EXPECT_EQ(any[1].count, 2);
  // Even number of annotators: majority needs more than half (2 of 2).
  EXPECT_EQ(t->boundaries(truth_level::majority).size(), 1u);
}

TEST(truth_csv, time_column_ignored) {
  const auto t = parse_truth("count,time_s,a,b\n5,3.1,1,1\n6,3.6,0,1\n", "c.csv");
  ASSERT_TRUE(t) << t.error().describe();
  EXPECT_EQ(t->annotators.size(), 2u);
  ASSERT_EQ(t->boundaries(truth_level::all).size(), 1u);
  EXPECT_EQ(t->boundaries(truth_level::all)[0].count, 5);
}

TEST(truth_csv, errors) {
  auto t = parse_truth("count,a,b\n0,1,2\n", "v.csv");
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().line, 2);
  EXPECT_EQ(t.error().column, 5);
  EXPECT_NE(t.error().message.find("expected 0 or 1"), std::string::npos);
  EXPECT_NE(t.error().message.find("\"b\""), std::string::npos);

  t = parse_truth("count,a,b\n0,1,1\n1,1\n", "v.csv");
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().line, 3);
  EXPECT_NE(t.error().message.find("expected 3"), std::string::npos);

  t = parse_truth("count,a\n0,1\n0,0\n", "v.csv");
  ASSERT_FALSE(t);
  EXPECT_NE(t.error().message.find("twice"), std::string::npos);

  t = parse_truth("count,a\nx,1\n", "v.csv");
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().line, 2);
  EXPECT_EQ(t.error().column, 1);

  t = parse_truth("count,time_s\n0,1\n", "v.csv");
  ASSERT_FALSE(t);
  EXPECT_NE(t.error().message.find("annotator"), std::string::npos);
}

TEST(truth_level, names) {
  EXPECT_EQ(truth_level_name(truth_level::majority), "majority");
  EXPECT_EQ(truth_level_from_name("any"), truth_level::any);
  EXPECT_FALSE(truth_level_from_name("most"));
}

TEST(truth_file, missing_file_is_io_error) {
  const auto t = read_truth_file("/nonexistent/dir/truth.txt");
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().code, error_code::io);
  EXPECT_EQ(t.error().file, "/nonexistent/dir/truth.txt");
}

}  // namespace
}  // namespace dancecut
