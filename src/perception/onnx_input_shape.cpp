#include "footpath_nav/perception/onnx_input_shape.h"

#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>

namespace footpath_nav {
namespace {

// A read-only walk over protobuf's wire format: enough to find ModelProto.graph (7) ->
// GraphProto.input (11) / initializer (5) -> ValueInfoProto.type (2) -> TypeProto.tensor_type (1)
// -> shape (2) -> dim (1) -> dim_value (1).
struct Reader {
  const std::uint8_t *p, *end;
  bool varint(std::uint64_t& v) {
    v = 0;
    for (int shift = 0; p < end && shift < 64; shift += 7) {
      const std::uint8_t b = *p++;
      v |= std::uint64_t(b & 0x7f) << shift;
      if (!(b & 0x80)) return true;
    }
    return false;
  }
  // Next field: its number and, for length-delimited ones, a reader over its bytes.
  bool next(std::uint32_t& field, int& wire, Reader& sub, std::uint64_t& value) {
    std::uint64_t key;
    if (p >= end || !varint(key)) return false;
    field = std::uint32_t(key >> 3), wire = int(key & 7);
    switch (wire) {
      case 0:
        return varint(value);
      case 1:
        if (end - p < 8) return false;
        p += 8;
        return true;
      case 5:
        if (end - p < 4) return false;
        p += 4;
        return true;
      case 2: {
        std::uint64_t n;
        if (!varint(n) || n > std::uint64_t(end - p)) return false;
        sub = Reader{p, p + n};
        p += n;
        return true;
      }
      default:
        return false;  // groups (3, 4) are not used by ONNX
    }
  }
};

std::string stringOf(const Reader& r) {
  return std::string(reinterpret_cast<const char*>(r.p), std::size_t(r.end - r.p));
}

// ValueInfoProto -> (name, dims).
bool valueInfo(Reader r, std::string& name, std::vector<std::int64_t>& dims) {
  std::uint32_t f;
  int w;
  Reader sub{};
  std::uint64_t v;
  bool has_shape = false;
  while (r.next(f, w, sub, v)) {
    if (f == 1 && w == 2) name = stringOf(sub);
    if (f != 2 || w != 2) continue;
    for (Reader type = sub; type.next(f, w, sub, v);) {
      if (f != 1 || w != 2) continue;  // tensor_type
      for (Reader tensor = sub; tensor.next(f, w, sub, v);) {
        if (f != 2 || w != 2) continue;  // shape
        has_shape = true;
        for (Reader shape = sub; shape.next(f, w, sub, v);) {
          if (f != 1 || w != 2) continue;  // dim
          std::int64_t d = -1;
          for (Reader dim = sub; dim.next(f, w, sub, v);)
            if (f == 1 && w == 0) d = std::int64_t(v);
          dims.push_back(d);
        }
      }
    }
  }
  return has_shape;
}

}  // namespace

std::vector<std::int64_t> onnxInputShape(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("cannot read '" + path + "'");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  Reader model{bytes.data(), bytes.data() + bytes.size()};
  std::uint32_t f;
  int w;
  Reader sub{};
  std::uint64_t v;
  while (model.next(f, w, sub, v)) {
    if (f != 7 || w != 2) continue;  // graph
    std::set<std::string> initializers;
    std::vector<std::pair<std::string, std::vector<std::int64_t>>> inputs;
    for (Reader graph = sub; graph.next(f, w, sub, v);) {
      if (w != 2) continue;
      if (f == 5) {  // initializer: TensorProto, name is field 8
        for (Reader t = sub; t.next(f, w, sub, v);)
          if (f == 8 && w == 2) initializers.insert(stringOf(sub));
      } else if (f == 11) {
        std::string name;
        std::vector<std::int64_t> dims;
        if (valueInfo(sub, name, dims)) inputs.emplace_back(name, dims);
      }
    }
    for (const auto& in : inputs)
      if (!initializers.count(in.first)) return in.second;
    return {};
  }
  return {};
}

}  // namespace footpath_nav
