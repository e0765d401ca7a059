// Joint positions out (positions.h): the .npy bytes are NumPy format 1.0 (magic, a header dict
// padded to a multiple of 64 bytes, then the values in C order, float64 or float32); the points
// JSON names every point with its parent; the CSV has one column per coordinate, names quoted
// when they need it, and frames numbered from the frame base with times from frame 0.
#include "dancecut/io/positions.h"

#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace dancecut {
namespace {

motion two_points() {
  motion m;
  m.skeleton.add_point("Hips", -1, {0, 0, 0}, false,
                       {channel::x_position, channel::y_position, channel::z_position});
  m.skeleton.add_point("Head, top", 0, {0, 10, 0}, true, {});
  m.frame_time_s = 0.5;
  m.num_frames = 5;
  m.values.assign(15, 0.0);
  m.source = "dance.bvh";
  return m;
}

// Frames 2..4 of the motion, point p of frame f at (f, p, 0.1).
poses some_poses() {
  poses p;
  p.num_frames = 3;
  p.num_points = 2;
  p.first_frame = 2;
  for (std::size_t f = 0; f < 3; ++f)
    for (std::size_t i = 0; i < 2; ++i)
      p.positions.emplace_back(static_cast<double>(f), static_cast<double>(i), 0.1);
  return p;
}

TEST(positions_npy, is_numpy_format_1_with_the_values_in_c_order) {
  const poses p = some_poses();
  for (bool f32 : {false, true}) {
    const std::string npy = positions_npy(p, f32);
    ASSERT_GE(npy.size(), 10u);
    EXPECT_EQ(npy.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
    const std::size_t header_len = static_cast<unsigned char>(npy[8]) | static_cast<unsigned char>(npy[9])
                                                                            << 8;
    EXPECT_EQ((10 + header_len) % 64, 0u);
    const std::string header = npy.substr(10, header_len);
    EXPECT_EQ(header.back(), '\n');
    EXPECT_NE(header.find(f32 ? "'descr': '<f4'" : "'descr': '<f8'"), std::string::npos) << header;
    EXPECT_NE(header.find("'fortran_order': False"), std::string::npos);
    EXPECT_NE(header.find("'shape': (3, 2, 3)"), std::string::npos) << header;
    const std::size_t width = f32 ? 4 : 8;
    ASSERT_EQ(npy.size(), 10 + header_len + 3 * 2 * 3 * width);
    const char* data = npy.data() + 10 + header_len;
    for (std::size_t k = 0; k < 18; ++k) {
      double v = 0.0;
      if (f32) {
        float x;
        std::memcpy(&x, data + 4 * k, 4);
        v = x;
      } else {
        std::memcpy(&v, data + 8 * k, 8);
      }
      const Eigen::Vector3d& want = p.positions[k / 3];
      EXPECT_NEAR(v, want[static_cast<Eigen::Index>(k % 3)], f32 ? 1e-7 : 0.0) << k;
    }
  }
}

TEST(positions_points_json, names_every_point_and_the_frames) {
  const motion m = two_points();
  const nlohmann::json j = nlohmann::json::parse(positions_points_json(m, some_poses(), 1));
  EXPECT_EQ(j["format"], "dancecut-points");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["source"], "dance.bvh");
  EXPECT_DOUBLE_EQ(j["fps"].get<double>(), 2.0);
  EXPECT_EQ(j["first_frame"], 3);  // motion frame 2, counted from 1
  EXPECT_EQ(j["shape"], nlohmann::json::array({3, 2, 3}));
  ASSERT_EQ(j["points"].size(), 2u);
  EXPECT_EQ(j["points"][1]["name"], "Head, top");
  EXPECT_EQ(j["points"][1]["parent"], 0);
  EXPECT_EQ(j["points"][1]["end_site"], true);
  EXPECT_EQ(j["points"][0]["parent"], -1);
}

TEST(write_positions_csv, one_row_per_frame_numbered_from_the_base) {
  const motion m = two_points();
  std::ostringstream out;
  write_positions_csv(out, m, some_poses(), 0);
  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "frame,time_s,Hips_x,Hips_y,Hips_z,\"Head, top_x\",\"Head, top_y\",\"Head, top_z\"");
  std::getline(in, line);
  EXPECT_EQ(line, "2,1,0,0,0.1,0,1,0.1");  // motion frame 2 at 1 s; shortest round-trip numbers
  std::getline(in, line);
  EXPECT_EQ(line, "3,1.5,1,0,0.1,1,1,0.1");
  std::getline(in, line);
  EXPECT_EQ(line.substr(0, 4), "4,2,");
  EXPECT_FALSE(std::getline(in, line));
}

}  // namespace
}  // namespace dancecut
