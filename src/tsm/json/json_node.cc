#include "tsm/json/json_node.h"

#include <algorithm>
#include <cmath>

namespace tsm {

std::string JsonNode::Describe() const {
  const nlohmann::json& v = *value_;
  std::string dump = v.dump();
  if (dump.size() > 60) dump = dump.substr(0, 57) + "...";
  if (v.is_object()) return "an object";
  if (v.is_array()) return "an array of " + std::to_string(v.size()) + " (" + dump + ")";
  if (v.is_string()) return "the string " + dump;
  if (v.is_boolean()) return "the boolean " + dump;
  if (v.is_null()) return "null";
  return dump;
}

JsonNode JsonNode::FieldNode(const std::string& field) const {
  std::string rest = field.substr(0, field.find('['));
  std::string prefix = path_.empty() ? "" : path_.substr(1) + ".";
  std::replace(prefix.begin(), prefix.end(), '/', '.');
  if (!prefix.empty() && rest.rfind(prefix, 0) == 0) rest = rest.substr(prefix.size());
  JsonNode at = *this;
  for (size_t start = 0; start < rest.size();) {
    const size_t dot = rest.find('.', start);
    const std::string key = rest.substr(start, dot == std::string::npos ? dot : dot - start);
    if (key.empty() || !at.Has(key)) break;
    at = at.At(key);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return at;
}

void JsonNode::Fail(const std::string& message) const { throw SpecError(file_, path_, message); }

void JsonNode::Expected(const std::string& what) const {
  Fail("expected " + what + ", found " + Describe());
}

void JsonNode::RequireKeys(const std::vector<std::string>& allowed) const {
  if (!value_->is_object()) Expected("an object");
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    bool known = false;
    for (const std::string& key : allowed) known = known || key == it.key();
    if (!known) {
      std::string list;
      for (const std::string& key : allowed) list += (list.empty() ? "" : ", ") + key;
      throw SpecError(file_, path_ + "/" + it.key(),
                      "unknown key \"" + it.key() + "\" (allowed here: " + list + ")");
    }
  }
}

void JsonNode::RequireKeys(std::initializer_list<const char*> allowed) const {
  RequireKeys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

bool JsonNode::Has(const std::string& key) const {
  return value_->is_object() && value_->contains(key);
}

JsonNode JsonNode::At(const std::string& key) const {
  if (!value_->is_object()) Expected("an object");
  if (!value_->contains(key)) {
    throw SpecError(file_, path_ + "/" + key, "missing required field \"" + key + "\"");
  }
  return JsonNode((*value_)[key], file_, path_ + "/" + key);
}

std::optional<JsonNode> JsonNode::Find(const std::string& key) const {
  if (!Has(key)) return std::nullopt;
  return At(key);
}

JsonNode JsonNode::Element(size_t i) const {
  return JsonNode((*value_)[i], file_, path_ + "/" + std::to_string(i));
}

size_t JsonNode::ArraySize() const {
  if (!value_->is_array()) Expected("an array");
  return value_->size();
}

double JsonNode::Number() const {
  if (!value_->is_number()) Expected("a number");
  const double v = value_->get<double>();
  if (!std::isfinite(v)) Expected("a finite number");
  return v;
}

long long JsonNode::Integer(long long lo, long long hi) const {
  const double v = Number();
  if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi)) {
    Expected("an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<long long>(v);
}

std::string JsonNode::String() const {
  if (!value_->is_string()) Expected("a string");
  return value_->get<std::string>();
}

std::string JsonNode::Choice(std::initializer_list<const char*> choices) const {
  return Choice(std::vector<std::string>(choices.begin(), choices.end()));
}

std::string JsonNode::Choice(const std::vector<std::string>& choices) const {
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : " | ") + ("\"" + c + "\"");
  if (!value_->is_string()) Expected("one of " + list);
  const std::string v = value_->get<std::string>();
  for (const std::string& c : choices) {
    if (v == c) return v;
  }
  Expected("one of " + list);
}

bool JsonNode::Bool() const {
  if (!value_->is_boolean()) Expected("true or false");
  return value_->get<bool>();
}

Vec JsonNode::PerJoint(int n) const {
  if (value_->is_number()) return Vec::Constant(n, Number());
  const std::string what = std::to_string(n) + " numbers (one per joint) or one number";
  if (!value_->is_array() || static_cast<int>(value_->size()) != n) Expected(what);
  Vec out(n);
  for (int i = 0; i < n; ++i) out(i) = Element(i).Number();
  return out;
}

std::vector<double> JsonNode::Numbers() const {
  if (!value_->is_array()) Expected("an array of numbers");
  std::vector<double> out;
  for (size_t i = 0; i < value_->size(); ++i) out.push_back(Element(i).Number());
  return out;
}

double JsonNode::NumberOr(const std::string& key, double fallback) const {
  const auto node = Find(key);
  return node ? node->Number() : fallback;
}

Vec JsonNode::PerJointOr(const std::string& key, int n, double fallback) const {
  const auto node = Find(key);
  return node ? node->PerJoint(n) : Vec(Vec::Constant(n, fallback));
}

}  // namespace tsm
