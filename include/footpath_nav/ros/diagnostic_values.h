// Key/value pairs of a diagnostic_msgs/DiagnosticStatus, as the nodelets' ~status topics write them.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>

#include <diagnostic_msgs/DiagnosticStatus.h>

namespace footpath_nav {

inline void addValue(diagnostic_msgs::DiagnosticStatus& status, const std::string& key, const std::string& value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  kv.value = value;
  status.values.push_back(kv);
}

// Bytes as MB (2^20) with two decimals: the unit the soak tools read.
inline void addMegabytes(diagnostic_msgs::DiagnosticStatus& status, const std::string& key, std::size_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", bytes / 1048576.0);
  addValue(status, key, text);
}

}  // namespace footpath_nav
