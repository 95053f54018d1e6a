// PCD and PLY through PCL: the only translation unit of mot3d that includes PCL headers.
// PCL prints its own diagnostics on the console; they are silenced and replaced by one
// ParseError naming the file.
#include "mot3d/io/errors.hpp"
#include "mot3d/io/input_file.hpp"
#include "mot3d/io/limits.hpp"
#include "mot3d/io/atomic_file.hpp"
#include "mot3d/io/output_run.hpp"
#include "mot3d/pointcloud/pointcloud.hpp"
#include "pcd_header.hpp"
#include "ply_header.hpp"
#include "mot3d/strings.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <unistd.h>

namespace mot3d::pointcloud {

using io::ParseError;
using io::require_regular_file;
namespace limits = io::limits;

namespace {

// Once, because readers may run on several threads (the renderer prefetches clouds).
void quiet_pcl() {
  static std::once_flag once;
  std::call_once(once, [] { pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); });
}

std::uintmax_t check_readable(const std::string& path) {
  const std::uintmax_t size = require_regular_file(path);
  if (size == 0) throw ParseError(path, 0, "empty point cloud file (0 bytes)");
  return size;
}

const pcl::PCLPointField* find_field(const pcl::PCLPointCloud2& c, std::initializer_list<const char*> names) {
  for (const char* n : names)
    for (const auto& f : c.fields)
      if (f.name == n) return &f;
  return nullptr;
}

// One scalar of any PCL field type as float.
float load_scalar(const std::uint8_t* p, std::uint8_t type) {
  switch (type) {
    case pcl::PCLPointField::INT8: { std::int8_t v; std::memcpy(&v, p, 1); return v; }
    case pcl::PCLPointField::UINT8: return *p;
    case pcl::PCLPointField::INT16: { std::int16_t v; std::memcpy(&v, p, 2); return v; }
    case pcl::PCLPointField::UINT16: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
    case pcl::PCLPointField::INT32: { std::int32_t v; std::memcpy(&v, p, 4); return static_cast<float>(v); }
    case pcl::PCLPointField::UINT32: { std::uint32_t v; std::memcpy(&v, p, 4); return static_cast<float>(v); }
    case pcl::PCLPointField::FLOAT64: { double v; std::memcpy(&v, p, 8); return static_cast<float>(v); }
    default: { float v; std::memcpy(&v, p, 4); return v; }
  }
}

std::size_t scalar_size(std::uint8_t type) {
  switch (type) {
    case pcl::PCLPointField::INT8:
    case pcl::PCLPointField::UINT8: return 1;
    case pcl::PCLPointField::INT16:
    case pcl::PCLPointField::UINT16: return 2;
    case pcl::PCLPointField::INT32:
    case pcl::PCLPointField::UINT32:
    case pcl::PCLPointField::FLOAT32: return 4;
    case pcl::PCLPointField::FLOAT64: return 8;
    default: return 0;
  }
}

// A field we read must be one known scalar lying inside the point record.
void check_field(const pcl::PCLPointField& f, const pcl::PCLPointCloud2& blob, const std::string& path) {
  const std::size_t size = scalar_size(f.datatype);
  if (size == 0) throw ParseError(path, 0, "field " + quoted_value(f.name) + " has an unsupported type");
  if (static_cast<std::size_t>(f.offset) + size > blob.point_step)
    throw ParseError(path, 0, "field " + quoted_value(f.name) + " lies outside the point record (offset " +
                                  std::to_string(f.offset) + ", point step " + std::to_string(blob.point_step) + ")");
}

PointCloud from_blob(const pcl::PCLPointCloud2& blob, const std::string& path) {
  const auto* fx = find_field(blob, {"x"});
  const auto* fy = find_field(blob, {"y"});
  const auto* fz = find_field(blob, {"z"});
  if (!fx || !fy || !fz) throw ParseError(path, 0, "point cloud has no x, y and z fields");
  const auto* fi = find_field(blob, {"intensity", "i", "scalar_intensity", "reflectance"});
  for (const auto* f : {fx, fy, fz, fi})
    if (f) check_field(*f, blob, path);
  const std::uint64_t n = static_cast<std::uint64_t>(blob.width) * blob.height;
  if (n > limits::kMaxCloudPoints) throw ParseError(path, 0, "more than " + std::to_string(limits::kMaxCloudPoints) + " points");
  if (blob.height > 0 && static_cast<std::uint64_t>(blob.row_step) < static_cast<std::uint64_t>(blob.width) * blob.point_step)
    throw ParseError(path, 0, "row step shorter than width x point step");
  if (blob.data.size() < static_cast<std::uint64_t>(blob.height) * blob.row_step)
    throw ParseError(path, 0, "point data shorter than its header says");
  PointCloud cloud;
  cloud.has_intensity = fi != nullptr;
  cloud.reserve(n);
  for (std::size_t r = 0; r < blob.height; ++r) {
    const std::uint8_t* row = blob.data.data() + r * blob.row_step;
    for (std::size_t c = 0; c < blob.width; ++c) {
      const std::uint8_t* p = row + c * blob.point_step;
      const float x = load_scalar(p + fx->offset, fx->datatype);
      const float y = load_scalar(p + fy->offset, fy->datatype);
      const float z = load_scalar(p + fz->offset, fz->datatype);
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
        ++cloud.dropped_non_finite;
        continue;
      }
      const float i = fi ? load_scalar(p + fi->offset, fi->datatype) : 0.0f;
      cloud.push_back(x, y, z, std::isfinite(i) ? i : 0.0f);
    }
  }
  return cloud;
}

}  // namespace

PointCloud read_pcd(const std::string& path) {
  quiet_pcl();
  const std::uintmax_t size = check_readable(path);
  pcl::PCDReader reader;
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  // Our own check first: PCL trusts the header (a one-byte file or a SIZE that does not
  // match its TYPE crash or over-read inside PCL).
  detail::validate_pcd_header(path, size);
  int rc = 0;
  try {
    rc = reader.read(path, blob, origin, orientation, version);
  } catch (const std::exception& e) {  // PCL throws on some malformed files
    throw ParseError(path, 0, std::string("malformed PCD file: ") + e.what());
  }
  if (rc < 0) throw ParseError(path, 0, "malformed or truncated PCD data (fewer points or bytes than the header says)");
  return from_blob(blob, path);
}

PointCloud read_ply(const std::string& path) {
  quiet_pcl();
  const std::uintmax_t size = check_readable(path);
  // PCL sizes its buffers from the element counts: check them against the file first.
  detail::validate_ply_header(path, size);
  pcl::PLYReader reader;
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  int rc = 0;
  try {
    rc = reader.read(path, blob, origin, orientation, version);
  } catch (const std::exception& e) {
    throw ParseError(path, 0, std::string("malformed PLY file: ") + e.what());
  }
  if (rc < 0) throw ParseError(path, 0, "malformed or truncated PLY file");
  return from_blob(blob, path);
}

void write_pcd(const std::string& path, const PointCloud& cloud, PcdEncoding encoding) {
  quiet_pcl();
  pcl::PointCloud<pcl::PointXYZI> pc;
  pc.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    pc[i].x = cloud.x[i];
    pc[i].y = cloud.y[i];
    pc[i].z = cloud.z[i];
    pc[i].intensity = cloud.intensity[i];
  }
  pc.width = static_cast<std::uint32_t>(cloud.size());
  pc.height = 1;
  // PCL writes by file name, so the temporary + rename is done here (as AtomicFile does).
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  io::register_temporary(temp);
  struct Unregister {
    std::string p;
    ~Unregister() { io::unregister_temporary(p); }
  } unregister{temp};
  pcl::PCDWriter writer;
  int rc = 0;
  switch (encoding) {
    case PcdEncoding::Ascii: rc = writer.writeASCII(temp, pc, 8); break;
    case PcdEncoding::Binary: rc = writer.writeBinary(temp, pc); break;
    case PcdEncoding::BinaryCompressed: rc = writer.writeBinaryCompressed(temp, pc); break;
  }
  std::error_code ec;
  if (rc < 0) {
    std::filesystem::remove(temp, ec);
    throw std::runtime_error("cannot write PCD file " + path);
  }
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    throw std::runtime_error("cannot rename " + temp + " to " + path);
  }
}

}  // namespace mot3d::pointcloud
