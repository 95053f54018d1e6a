// Point-cloud readers (PCD ascii/binary/binary_compressed, KITTI .bin, nuScenes .pcd.bin,
// PLY), voxel downsampling and cropping. Inputs are written byte by byte here, so the
// expected values never come from the code under test.
#include "shared_data.hpp"

#include "mot3d/io/errors.hpp"
#include "mot3d/pointcloud/interleaved.hpp"
#include "mot3d/pointcloud/pointcloud.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <fstream>
#include <limits>

namespace mot3d::pointcloud {
namespace {

using io::ParseError;

class PointCloudFiles : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::temp_dir("pointcloud"); }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  std::string write(const std::string& name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary) << bytes;
    return path(name);
  }
  static std::string floats(std::initializer_list<float> v) {
    std::string s;
    for (float f : v) s.append(reinterpret_cast<const char*>(&f), sizeof f);
    return s;
  }
  std::string dir_;
};

void expect_error(const std::function<void()>& fn, const std::string& path, const std::string& fragment) {
  try {
    fn();
    FAIL() << "expected ParseError for " << path;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST_F(PointCloudFiles, KittiBinReadsXyzIntensity) {
  const auto p = write("000000.bin", floats({1.5f, -2.0f, 0.25f, 0.7f, 10.0f, 20.0f, -1.0f, 0.0f}));
  const PointCloud c = read_point_cloud(p);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_TRUE(c.has_intensity);
  EXPECT_FLOAT_EQ(c.x[0], 1.5f);
  EXPECT_FLOAT_EQ(c.y[0], -2.0f);
  EXPECT_FLOAT_EQ(c.z[0], 0.25f);
  EXPECT_FLOAT_EQ(c.intensity[0], 0.7f);
  EXPECT_FLOAT_EQ(c.x[1], 10.0f);
  EXPECT_FLOAT_EQ(c.z[1], -1.0f);
}

TEST_F(PointCloudFiles, KittiBinTruncatedEmptyMissing) {
  const auto t = write("t.bin", floats({1, 2, 3, 4, 5, 6}));  // 24 bytes: 1.5 points
  expect_error([&] { read_kitti_bin(t); }, t, "not a multiple of 16");
  const auto e = write("e.bin", "");
  expect_error([&] { read_kitti_bin(e); }, e, "empty");
  const auto m = path("missing.bin");
  expect_error([&] { read_kitti_bin(m); }, m, "cannot open");
}

TEST_F(PointCloudFiles, NonFinitePointsAreDroppedAndCounted) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const auto p = write("n.bin", floats({nan, 0, 0, 1, 1, 2, 3, 4, 0, inf, 0, 1, 5, 6, 7, nan}));
  const PointCloud c = read_kitti_bin(p);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.dropped_non_finite, 2u);
  EXPECT_FLOAT_EQ(c.x[0], 1.0f);
  EXPECT_FLOAT_EQ(c.x[1], 5.0f);
  EXPECT_FLOAT_EQ(c.intensity[1], 0.0f) << "a NaN intensity on a valid point reads as 0";
}

TEST_F(PointCloudFiles, NuScenesBinHasFiveFloats) {
  const auto p = write("a.pcd.bin", floats({1, 2, 3, 40, 7, 4, 5, 6, 50, 8}));
  EXPECT_EQ(point_cloud_format_from_name(p), PointCloudFormat::NuScenesBin);
  const PointCloud c = read_point_cloud(p);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_FLOAT_EQ(c.x[1], 4.0f);
  EXPECT_FLOAT_EQ(c.intensity[1], 50.0f);
  const auto t = write("t.pcd.bin", floats({1, 2, 3, 4, 5, 6, 7, 8}));
  expect_error([&] { read_point_cloud(t); }, t, "not a multiple of 20");
}

const char* kAsciiHeader =
    "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\n"
    "TYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n";

TEST_F(PointCloudFiles, PcdAscii) {
  const auto p = write("a.pcd", std::string(kAsciiHeader) + "1 2 3 0.5\n-4 5.5 -6 1\nnan nan nan 0\n");
  const PointCloud c = read_point_cloud(p);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.dropped_non_finite, 1u);
  EXPECT_FLOAT_EQ(c.x[1], -4.0f);
  EXPECT_FLOAT_EQ(c.y[1], 5.5f);
  EXPECT_FLOAT_EQ(c.intensity[0], 0.5f);
}

TEST_F(PointCloudFiles, PcdWithoutIntensity) {
  const auto p = write("xyz.pcd",
                       "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\n"
                       "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n7 8 9\n");
  const PointCloud c = read_pcd(p);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_FALSE(c.has_intensity);
  EXPECT_FLOAT_EQ(c.z[0], 9.0f);
  EXPECT_FLOAT_EQ(c.intensity[0], 0.0f);
}

TEST_F(PointCloudFiles, PcdBinaryWithAnExtraField) {
  // x y z, an unused uint8 'ring' padded... and intensity as uint16: offsets 0,4,8,12,13.
  std::string body;
  for (int i = 0; i < 2; ++i) {
    body += floats({1.0f + i, 2.0f, 3.0f});
    body += static_cast<char>(9);
    const std::uint16_t inten = static_cast<std::uint16_t>(200 + i);
    body.append(reinterpret_cast<const char*>(&inten), 2);
  }
  const auto p = write("b.pcd",
                       "VERSION 0.7\nFIELDS x y z ring intensity\nSIZE 4 4 4 1 2\nTYPE F F F U U\nCOUNT 1 1 1 1 1\n"
                       "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA binary\n" + body);
  const PointCloud c = read_pcd(p);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_FLOAT_EQ(c.x[1], 2.0f);
  EXPECT_FLOAT_EQ(c.intensity[0], 200.0f);
  EXPECT_FLOAT_EQ(c.intensity[1], 201.0f);
}

TEST_F(PointCloudFiles, PcdTruncatedMalformedEmptyMissing) {
  const auto bin = write("tb.pcd",
                         "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 4\nHEIGHT 1\n"
                         "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA binary\n" + floats({1, 2, 3, 4, 5}));
  expect_error([&] { read_pcd(bin); }, bin, "truncated");
  const auto asc = write("ta.pcd", std::string(kAsciiHeader) + "1 2 3 0.5\n");
  expect_error([&] { read_pcd(asc); }, asc, "truncated");
  const auto bad = write("bad.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWHAT\n");
  expect_error([&] { read_pcd(bad); }, bad, "PCD");
  const auto empty = write("e.pcd", "");
  expect_error([&] { read_pcd(empty); }, empty, "empty");
  expect_error([&] { read_pcd(path("none.pcd")); }, path("none.pcd"), "cannot open");
}

TEST_F(PointCloudFiles, PcdWriterRoundTripsAllEncodings) {
  PointCloud src;
  for (int i = 0; i < 500; ++i) src.push_back(0.01f * i, -0.5f * i, 3.25f, static_cast<float>(i % 7));
  for (auto enc : {PcdEncoding::Ascii, PcdEncoding::Binary, PcdEncoding::BinaryCompressed}) {
    const auto p = path("rt" + std::to_string(static_cast<int>(enc)) + ".pcd");
    write_pcd(p, src, enc);
    const PointCloud c = read_pcd(p);
    ASSERT_EQ(c.size(), 500u);
    for (std::size_t i = 0; i < 500; i += 37) {
      EXPECT_NEAR(c.x[i], 0.01f * i, 1e-5f);
      EXPECT_NEAR(c.y[i], -0.5f * i, 1e-4f);
      EXPECT_FLOAT_EQ(c.intensity[i], static_cast<float>(i % 7));
    }
  }
  // binary_compressed is really compressed: far smaller than 500 * 16 bytes of floats.
  std::ifstream in(path("rt2.pcd"), std::ios::binary | std::ios::ate);
  EXPECT_LT(static_cast<long>(in.tellg()), 500 * 16);
}

TEST_F(PointCloudFiles, PlyAsciiAndBinary) {
  const auto a = write("a.ply",
                       "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                       "property float z\nproperty float intensity\nend_header\n1 2 3 0.25\n4 5 6 0.5\n");
  const PointCloud ca = read_point_cloud(a);
  ASSERT_EQ(ca.size(), 2u);
  EXPECT_FLOAT_EQ(ca.y[1], 5.0f);
  EXPECT_FLOAT_EQ(ca.intensity[1], 0.5f);
  const auto b = write("b.ply",
                       "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                       "property float z\nend_header\n" + floats({-1, -2, -3, 7, 8, 9}));
  const PointCloud cb = read_point_cloud(b);
  ASSERT_EQ(cb.size(), 2u);
  EXPECT_FALSE(cb.has_intensity);
  EXPECT_FLOAT_EQ(cb.x[0], -1.0f);
  EXPECT_FLOAT_EQ(cb.z[1], 9.0f);
  const auto bad = write("bad.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n");
  expect_error([&] { read_point_cloud(bad); }, bad, "PLY");
}

TEST_F(PointCloudFiles, UnknownExtension) {
  const auto p = write("cloud.xyz", "1 2 3\n");
  expect_error([&] { read_point_cloud(p); }, p, "unknown point cloud format");
}

TEST(PointCloudInterleaved, FourFloatsAPointAndAPartialRecordIgnored) {
  const pointcloud::PointCloud c = pointcloud::from_xyzi({1, 2, 3, 0.5f, -4, 5, -6, 1, 7, 8});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.x[1], -4);
  EXPECT_EQ(c.y[1], 5);
  EXPECT_EQ(c.z[1], -6);
  EXPECT_EQ(c.intensity[0], 0.5f);
  EXPECT_EQ(pointcloud::from_xyzi({}).size(), 0u);
}

TEST(PointCloudFilters, VoxelCentroidsInFirstSeenOrder) {
  PointCloud c;
  c.push_back(0.1f, 0.1f, 0.1f, 1.0f);
  c.push_back(5.2f, 0.0f, 0.0f, 4.0f);  // another voxel
  c.push_back(0.3f, 0.5f, 0.7f, 3.0f);  // same 1 m voxel as the first
  c.push_back(-0.5f, 0.0f, 0.0f, 0.0f); // negative side: its own voxel
  const PointCloud v = voxel_downsample(c, 1.0f);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_FLOAT_EQ(v.x[0], 0.2f);
  EXPECT_FLOAT_EQ(v.y[0], 0.3f);
  EXPECT_FLOAT_EQ(v.z[0], 0.4f);
  EXPECT_FLOAT_EQ(v.intensity[0], 2.0f);
  EXPECT_FLOAT_EQ(v.x[1], 5.2f);
  EXPECT_FLOAT_EQ(v.x[2], -0.5f);
  EXPECT_EQ(voxel_downsample(c, 0.0f).size(), 4u) << "leaf 0 keeps every point";

  // A NaN or a coordinate beyond the key range (possible in a cloud built in memory) is
  // dropped, not aliased onto another voxel (3e38 m and 2^21 m used to land on the origin's)
  // nor cast with undefined behaviour (the sanitizer build checks the casts).
  PointCloud odd = c;
  odd.push_back(3e38f, 0.5f, 0.5f, 9.0f);
  odd.push_back(2097152.5f, 0.5f, 0.5f, 9.0f);
  odd.push_back(0.5f, std::numeric_limits<float>::quiet_NaN(), 0.5f, 9.0f);
  const PointCloud v2 = voxel_downsample(odd, 1.0f);
  ASSERT_EQ(v2.size(), 3u);
  EXPECT_FLOAT_EQ(v2.intensity[0], 2.0f) << "the origin's voxel keeps only its own points";
}

// Against a plain reference (std::map on the floored indices), on a random cloud with
// points on both sides of every axis and on voxel boundaries, run at several sizes in a row
// because the hash table is reused between calls.
TEST(PointCloudFilters, VoxelMatchesAReferenceAcrossCallsOfDifferentSizes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-30.0f, 30.0f);
  for (const std::size_t n : {20000u, 37u, 5000u, 1u}) {
    PointCloud c;
    for (std::size_t i = 0; i < n; ++i) {
      const float q = (i % 5 == 0) ? 0.5f * std::round(u(rng)) : u(rng);  // every fifth on a boundary
      c.push_back(q, u(rng) * 0.2f, u(rng) * 0.05f, static_cast<float>(i % 7));
    }
    std::map<std::array<long, 3>, std::pair<std::size_t, std::array<double, 5>>> ref;  // first index, sums
    for (std::size_t i = 0; i < n; ++i) {
      const std::array<long, 3> k{static_cast<long>(std::floor(c.x[i] / 0.5f)), static_cast<long>(std::floor(c.y[i] / 0.5f)),
                                  static_cast<long>(std::floor(c.z[i] / 0.5f))};
      auto [it, fresh] = ref.emplace(k, std::make_pair(i, std::array<double, 5>{}));
      auto& s = it->second.second;
      s[0] += c.x[i], s[1] += c.y[i], s[2] += c.z[i], s[3] += c.intensity[i], s[4] += 1;
    }
    std::vector<std::pair<std::size_t, std::array<double, 5>>> expected;
    for (const auto& [k, v] : ref) expected.push_back(v);
    std::sort(expected.begin(), expected.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    const PointCloud v = voxel_downsample(c, 0.5f);
    ASSERT_EQ(v.size(), expected.size()) << n << " points";
    for (std::size_t j = 0; j < v.size(); ++j) {
      const auto& s = expected[j].second;
      EXPECT_NEAR(v.x[j], s[0] / s[4], 1e-5) << j;
      EXPECT_NEAR(v.y[j], s[1] / s[4], 1e-5) << j;
      EXPECT_NEAR(v.z[j], s[2] / s[4], 1e-5) << j;
      EXPECT_NEAR(v.intensity[j], s[3] / s[4], 1e-5) << j;
    }
  }
}

TEST(PointCloudFilters, CropByRangeAndHeight) {
  PointCloud c;
  c.push_back(1, 0, 0, 0);    // range 1
  c.push_back(3, 4, 0, 0);    // range 5
  c.push_back(0, -10, 0, 0);  // range 10
  c.push_back(3, 4, 9, 0);    // range 5, too high
  CropBox box;
  box.min_range_m = 2;
  box.max_range_m = 8;
  box.max_z_m = 2;
  const PointCloud k = crop(c, box);
  ASSERT_EQ(k.size(), 1u);
  EXPECT_FLOAT_EQ(k.y[0], 4.0f);
  EXPECT_FLOAT_EQ(k.z[0], 0.0f);
}

TEST(PointCloudFilters, CropSplitIsTheCropCutAtOneHeight) {
  PointCloud c;
  c.push_back(3, 4, -1.5f, 7);   // range 5, ground
  c.push_back(3, 4, -1.2f, 8);   // on the cut: above
  c.push_back(3, 4, 0.5f, 9);    // range 5, structure
  c.push_back(1, 0, 0.5f, 1);    // range 1: cropped
  c.push_back(0, -6, -1.4f, 2);  // range 6, ground
  c.push_back(3, 4, 9, 3);       // too high
  c.has_intensity = true;
  CropBox box;
  box.min_range_m = 2;
  box.max_range_m = 8;
  box.max_z_m = 2;
  const HeightSplit s = crop_split(c, box, -1.2f);
  ASSERT_EQ(s.above.size(), 2u);
  ASSERT_EQ(s.below.size(), 2u);
  EXPECT_FLOAT_EQ(s.above.z[0], -1.2f);
  EXPECT_FLOAT_EQ(s.above.intensity[1], 9.0f);
  EXPECT_FLOAT_EQ(s.below.y[1], -6.0f);
  EXPECT_FLOAT_EQ(s.below.intensity[0], 7.0f);
  EXPECT_TRUE(s.above.has_intensity && s.below.has_intensity);
  // Together they are crop()'s points.
  EXPECT_EQ(s.above.size() + s.below.size(), crop(c, box).size());
}

TEST(PointCloudRealData, UdacityFrameReads) {
  MOT3D_REQUIRE_SHARED("data/lidar_pcd/udacity_data_1/0000000000.pcd");
  const PointCloud c = read_point_cloud(test::shared_path("data/lidar_pcd/udacity_data_1/0000000000.pcd"));
  EXPECT_EQ(c.size() + c.dropped_non_finite, 119978u) << "the header says POINTS 119978";
  EXPECT_TRUE(c.has_intensity);
  // An HDL-64 about 1.7 m above the road: the low 5% of returns are ground near -1.7 m
  // (a few reflections lie far below, so no min/max check).
  std::vector<float> z = c.z;
  std::nth_element(z.begin(), z.begin() + z.size() / 20, z.end());
  EXPECT_GT(z[z.size() / 20], -2.5f);
  EXPECT_LT(z[z.size() / 20], -1.0f);
}

}  // namespace
}  // namespace mot3d::pointcloud
