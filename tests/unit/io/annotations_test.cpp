// The one reader of beat and boundary time files (io/annotations.h): the three forms, what each
// keeps, the refusals with file:line, and the writers read back by the reader.
#include "dancecut/io/annotations.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace dancecut {
namespace {

TEST(time_list, one_number_a_line_with_comments_blank_lines_bom_and_crlf) {
  auto l = parse_time_list("\xEF\xBB\xBF# beats\n0.5\r\n\n1.0 extra\n1.5,0.9\n", "b.txt");
  ASSERT_TRUE(l) << l.error().describe();
  EXPECT_EQ(l->form, time_list_form::plain);
  EXPECT_EQ(l->times_s, (std::vector<double>{0.5, 1.0, 1.5}));
  EXPECT_EQ(l->lines, (std::vector<int>{2, 4, 5}));
}

TEST(time_list, audacity_label_track_keeps_labels_and_skips_spectral_lines) {
  auto l = parse_time_list("0.500000\t0.500000\t1.1\n\\\t100.0\t2000.0\n1.000000\t1.250000\tchorus start\n",
                           "l.txt");
  ASSERT_TRUE(l) << l.error().describe();
  EXPECT_EQ(l->form, time_list_form::audacity);
  EXPECT_EQ(l->times_s, (std::vector<double>{0.5, 1.0}));
  EXPECT_EQ(l->labels, (std::vector<std::string>{"1.1", "chorus start"}));
  EXPECT_EQ(l->lines, (std::vector<int>{1, 3}));
}

TEST(time_list, csv_with_a_header_finds_the_time_column_by_name) {
  // librosa / pandas: an unnamed index column first, then "time".
  auto l = parse_time_list(",time\n0,0.25\n1,0.75\n", "onsets.csv");
  ASSERT_TRUE(l) << l.error().describe();
  EXPECT_EQ(l->form, time_list_form::csv);
  EXPECT_EQ(l->time_column, "time");
  EXPECT_EQ(l->times_s, (std::vector<double>{0.25, 0.75}));
  // Our own tempo CSV: index,time_s,label,strength; time_s preferred over start.
  auto t = parse_time_list("index,start,time_s,label\n0,9,1.5,\"1,1\"\n1,9,2.0,1.2\n", "t.csv");
  ASSERT_TRUE(t) << t.error().describe();
  EXPECT_EQ(t->times_s, (std::vector<double>{1.5, 2.0}));
  EXPECT_EQ(t->labels, (std::vector<std::string>{"1,1", "1.2"}));
}

TEST(time_list, refusals_name_the_file_and_line) {
  auto bad = parse_time_list("0.5\nabc\n", "b.txt");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().code, error_code::syntax);
  EXPECT_EQ(bad.error().line, 2);
  EXPECT_NE(bad.error().message.find("Audacity"), std::string::npos) << bad.error().message;
  auto no_col = parse_time_list("bar,beat_number\n1,2\n", "c.csv");
  ASSERT_FALSE(no_col);
  EXPECT_NE(no_col.error().message.find("bar, beat_number"), std::string::npos) << no_col.error().message;
  auto short_row = parse_time_list("a,time_s\n1\n", "c.csv");
  ASSERT_FALSE(short_row);
  EXPECT_EQ(short_row.error().line, 2);
  auto bad_label = parse_time_list("0.5\t0.5\tx\nnope\t1\n", "l.txt");
  ASSERT_FALSE(bad_label);
  EXPECT_EQ(bad_label.error().line, 2);
  auto empty = parse_time_list("# nothing\n\n", "e.txt");
  ASSERT_FALSE(empty);
  EXPECT_EQ(empty.error().code, error_code::value);
  EXPECT_FALSE(parse_time_list("time_s\n", "h.csv"));  // a header and no row
  auto missing = read_time_list("/nonexistent/beats.txt");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, error_code::io);
}

TEST(time_list, the_writers_read_back_as_written) {
  const std::vector<double> t = {0.1, 0.6000000000000001, 1.1};
  const std::vector<std::string> labels = {"1.1", "1.2", "a \"quoted\", label"};
  std::ostringstream aud, csv;
  write_audacity_labels(aud, t, labels);
  write_times_csv(csv, t, labels, "strength", std::vector<double>{0.5, 1.0, 0.25});
  EXPECT_EQ(aud.str().substr(0, 22), "0.100000\t0.100000\t1.1\n");
  auto a = parse_time_list(aud.str(), "a.txt");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->form, time_list_form::audacity);
  EXPECT_EQ(a->labels, labels);
  EXPECT_NEAR(a->times_s[1], t[1], 1e-6);
  auto c = parse_time_list(csv.str(), "c.csv");
  ASSERT_TRUE(c) << c.error().describe() << "\n" << csv.str();
  EXPECT_EQ(c->form, time_list_form::csv);
  EXPECT_EQ(c->times_s, t);  // shortest round-trip text: exact
  EXPECT_EQ(c->labels, labels);
  EXPECT_EQ(csv.str().substr(0, 28), "index,time_s,label,strength\n");
}

TEST(time_list, is_time_table_tells_the_forms_eval_reads_as_times) {
  EXPECT_TRUE(is_time_table("# x\n1.5\t1.5\tlabel\n"));
  EXPECT_TRUE(is_time_table("index,time_s,label\n0,1.5,1.1\n"));
  EXPECT_FALSE(is_time_table("16\n24\n"));                         // a count list
  EXPECT_FALSE(is_time_table("12.5s\n"));                          // a time in a truth list
  EXPECT_FALSE(is_time_table("count,a1,a2\n0,1,0\n"));             // annotators' votes
  EXPECT_FALSE(is_time_table("0,1,0\n1,0,0\n"));                   // votes without a header
  EXPECT_FALSE(is_time_table("count,time_s,a1,a2\n0,0.5,1,0\n"));  // votes beside a time column
  EXPECT_FALSE(is_time_table("time_s,dancer1\n0.5,1\n"));
}

}  // namespace
}  // namespace dancecut
