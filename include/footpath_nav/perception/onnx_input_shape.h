// The input shape an ONNX file was exported with, read from its protobuf directly: OpenCV 4.6's
// DNN runs a fully convolutional model at any size without complaint, so a config that does not
// match the export would silently run the model at a size it was never trained or checked at.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace footpath_nav {

// The dims of the graph's first input that is not an initializer (-1 for a symbolic dim), or
// empty when the file holds no readable input shape. Throws std::runtime_error if the file cannot
// be read.
std::vector<std::int64_t> onnxInputShape(const std::string& path);

}  // namespace footpath_nav
