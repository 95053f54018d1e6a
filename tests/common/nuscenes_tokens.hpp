// Distinct, valid nuScenes tokens for hand-made test databases.
#pragma once

#include "mot3d/io/nuscenes_db.hpp"

#include <cstdio>
#include <string>

namespace mot3d::test {

/// 32 hex digits, different for every (kind, i).
inline std::string token_text(int kind, int i) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%08x%08x%016x", kind, i, kind * 7 + i);
  return buf;
}

inline io::nuscenes::Token token(int kind, int i) {
  io::nuscenes::Token t;
  io::nuscenes::parse_token(token_text(kind, i), t);
  return t;
}

}  // namespace mot3d::test
