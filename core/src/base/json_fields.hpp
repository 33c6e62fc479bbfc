// Strict reading of sidecar JSON: every field required unless the schema says optional,
// every number finite, and every fault reported as mien::Error naming the file, the frame
// (inside a per-frame record) and the field's path, e.g. "frames[12].points[3]".
// Private to core/: the sidecar readers share it.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>
#include <string>

#include "mien/base/error.hpp"

namespace mien::json_fields {

using Json = nlohmann::json;

class Fields {
 public:
  Fields(std::string file, std::optional<int> frame = {}) : file_(std::move(file)), frame_(frame) {}
  Fields at_frame(int frame) const { return Fields(file_, frame); }
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    throw Error({file_, frame_, field}, message);
  }

  const Json& member(const Json& object, const std::string& key, const std::string& path) const {
    if (!object.is_object()) fail(path, "expected an object");
    const auto found = object.find(key);
    if (found == object.end()) fail(join(path, key), "missing");
    return *found;
  }
  bool has(const Json& object, const std::string& key) const {
    return object.is_object() && object.contains(key);
  }

  double number(const Json& value, const std::string& path) const {
    if (value.is_null())
      fail(path, "is null (NaN or infinity cannot be stored; the writer had a non-finite value)");
    if (!value.is_number())
      fail(path, "expected a number, found " + std::string(value.type_name()));
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail(path, "is not finite");
    return x;
  }
  double number(const Json& object, const std::string& key, const std::string& path) const {
    return number(member(object, key, path), join(path, key));
  }
  int integer(const Json& value, const std::string& path) const {
    if (!value.is_number_integer())
      fail(path, "expected an integer, found " + std::string(value.type_name()));
    // Unsigned first: 18446744073709551615 read as int64_t is -1, a valid-looking frame.
    if (value.is_number_unsigned() && value.get<uint64_t>() > 2'000'000'000u)
      fail(path, "is out of range (at most 2000000000)");
    const auto x = value.get<int64_t>();
    if (x < -2'000'000'000 || x > 2'000'000'000)
      fail(path, "is out of range (-2000000000 to 2000000000)");
    return static_cast<int>(x);
  }
  int integer(const Json& object, const std::string& key, const std::string& path) const {
    return integer(member(object, key, path), join(path, key));
  }
  std::string text(const Json& object, const std::string& key, const std::string& path) const {
    const Json& value = member(object, key, path);
    if (!value.is_string())
      fail(join(path, key), "expected a string, found " + std::string(value.type_name()));
    return value.get<std::string>();
  }
  bool boolean(const Json& object, const std::string& key, const std::string& path) const {
    const Json& value = member(object, key, path);
    if (!value.is_boolean())
      fail(join(path, key), "expected true or false, found " + std::string(value.type_name()));
    return value.get<bool>();
  }
  const Json& array(const Json& object, const std::string& key, const std::string& path) const {
    const Json& value = member(object, key, path);
    if (!value.is_array())
      fail(join(path, key), "expected a list, found " + std::string(value.type_name()));
    return value;
  }
  // A list of `size` integers (in int's range), e.g. [first, last] or [width, height].
  std::vector<int> integers(const Json& object, const std::string& key, const std::string& path,
                            int size) const {
    const Json& list = array(object, key, path);
    const std::string where = join(path, key);
    if (static_cast<int>(list.size()) != size)
      fail(where,
           "has " + std::to_string(list.size()) + " values, expected " + std::to_string(size));
    std::vector<int> values;
    for (size_t i = 0; i < list.size(); ++i) values.push_back(integer(list[i], index(where, i)));
    return values;
  }
  // A list of `size` finite numbers (size < 0: any length).
  Eigen::VectorXd vector(const Json& object, const std::string& key, const std::string& path,
                         int size) const {
    const Json& list = array(object, key, path);
    const std::string where = join(path, key);
    if (size >= 0 && static_cast<int>(list.size()) != size)
      fail(where,
           "has " + std::to_string(list.size()) + " values, expected " + std::to_string(size));
    Eigen::VectorXd v(static_cast<Eigen::Index>(list.size()));
    for (size_t i = 0; i < list.size(); ++i)
      v(static_cast<Eigen::Index>(i)) = number(list[i], index(where, i));
    return v;
  }
  // "schema" and "version" must be exactly these.
  void expect_schema(const Json& root, const std::string& schema, int version) const {
    expect_schema_versions(root, schema, version, version);
  }
  // A schema this build reads in versions `oldest` to `newest`: returns the file's version.
  int expect_schema_versions(const Json& root, const std::string& schema, int oldest, int newest) const {
    if (!root.is_object()) fail("", "expected a JSON object at the top level");
    const std::string found = text(root, "schema", "");
    if (found != schema) fail("schema", "is '" + found + "', expected '" + schema + "'");
    const int found_version = integer(root, "version", "");
    if (found_version < oldest || found_version > newest)
      fail("version", "schema version " + std::to_string(found_version) + ", this build reads version " +
                          (oldest == newest ? std::to_string(newest)
                                            : std::to_string(oldest) + " to " + std::to_string(newest)));
    return found_version;
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string index(const std::string& path, size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }

 private:
  std::string file_;
  std::optional<int> frame_;
};

// The deepest nesting of objects and lists a document may have (docs/reliability.md). The
// sidecars need 4; the limit is checked while parsing, because walking, copying or writing
// a document nested 100,000 deep recurses that deep and overflows the stack.
constexpr int kMaxJsonDepth = 64;

// Parses a whole document; a syntax error names the file (`name`) and the byte offset.
inline Json parse_text(const std::string& text, const std::string& name) {
  // `depth` counts the objects and lists already open around the one that starts.
  const Json::parser_callback_t limit_depth = [&](int depth, Json::parse_event_t event, Json&) {
    if (depth >= kMaxJsonDepth &&
        (event == Json::parse_event_t::object_start || event == Json::parse_event_t::array_start))
      throw Error({name, {}, {}}, "nests objects and lists deeper than " +
                                      std::to_string(kMaxJsonDepth) +
                                      " levels: not a file mien wrote");
    return true;
  };
  try {
    return Json::parse(text, limit_depth);
  } catch (const Json::exception& error) {  // parse_error, and out_of_range for numbers like 1e999
    throw Error({name, {}, {}}, std::string("not valid JSON: ") + error.what());
  }
}

inline Json vector_json(const Eigen::VectorXd& v) {
  return Json(std::vector<double>(v.data(), v.data() + v.size()));
}

}  // namespace mien::json_fields
