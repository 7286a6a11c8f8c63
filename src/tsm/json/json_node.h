#pragma once
// A read-only view of one JSON value that knows its file and JSON path, so
// every complaint names both. Objects are checked for unknown keys: a typo
// must not be ignored silently.
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tsm/common/error.h"
#include "tsm/common/types.h"
#include "tsm/json/spec_error.h"

namespace tsm {

class JsonNode {
 public:
  JsonNode(const nlohmann::json& value, std::string file, std::string path = "")
      : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

  const nlohmann::json& value() const { return *value_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

  /// Throws SpecError("expected an object ...") unless this is an object whose
  /// keys are all in `allowed`.
  void RequireKeys(std::initializer_list<const char*> allowed) const;
  void RequireKeys(const std::vector<std::string>& allowed) const;
  bool Has(const std::string& key) const;
  /// The member `key`; throws "missing required field" when absent.
  JsonNode At(const std::string& key) const;
  std::optional<JsonNode> Find(const std::string& key) const;
  /// Element i of an array.
  JsonNode Element(size_t i) const;
  size_t ArraySize() const;  ///< throws unless an array

  double Number() const;  ///< a finite number
  /// A number that must be an integer in [lo, hi].
  long long Integer(long long lo, long long hi) const;
  std::string String() const;
  /// One of `choices`.
  std::string Choice(std::initializer_list<const char*> choices) const;
  std::string Choice(const std::vector<std::string>& choices) const;
  bool Bool() const;
  /// n numbers, or one number meaning the same value on every joint.
  Vec PerJoint(int n) const;
  /// Any number of numbers (a list).
  std::vector<double> Numbers() const;

  double NumberOr(const std::string& key, double fallback) const;
  Vec PerJointOr(const std::string& key, int n, double fallback) const;

  /// The member that a library field name refers to, as deep as it exists:
  /// "gamma[1]" at /controller is /controller/gamma, "simulation.integrator.dt"
  /// at /simulation is /simulation/integrator/dt; this node when none matches.
  JsonNode FieldNode(const std::string& field) const;

  [[noreturn]] void Fail(const std::string& message) const;
  /// "expected X, found <the value or its type>".
  [[noreturn]] void Expected(const std::string& what) const;

 private:
  std::string Describe() const;
  const nlohmann::json* value_;
  std::string file_, path_;
};

/// Runs `build`, turning an InvalidArgument from a library constructor into
/// a SpecError at the path of the member it names (else `node`'s path).
template <typename F>
auto AtNode(const JsonNode& node, F&& build) -> decltype(build()) {
  try {
    return build();
  } catch (const InvalidArgument& e) {
    node.FieldNode(e.field()).Fail(e.what());
  }
}

}  // namespace tsm
