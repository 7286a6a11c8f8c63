#include "tsm/report/gains_export.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tsm/common/error.h"
#include "tsm/control/law_registry.h"
#include "tsm/json/json_text.h"
#include "tsm/spec/gains_spec.h"

namespace tsm {
namespace {

// The shortest decimal that reads back as `v` (nlohmann's Grisu2), always
// with a '.' so that every YAML schema and C++ read it as a floating-point
// number: 16.0, 0.2, 1.0e-05.
std::string Exact(double v) {
  std::string text = nlohmann::json(v).dump();
  const size_t e = text.find_first_of("eE");
  if (e != std::string::npos && text.find('.') == std::string::npos) text.insert(e, ".0");
  return text;
}

// `text` safe inside a // comment: printable ASCII only, no line splice.
std::string CommentText(const std::string& text) {
  std::string out = text;
  for (char& c : out) {
    if (c < 0x20 || c > 0x7e || c == '\\') c = '?';
  }
  return out;
}

// Words YAML 1.1 reads as a boolean or null when unquoted.
bool YamlSpecialWord(const std::string& word) {
  std::string lower = word;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* w : {"y", "n", "yes", "no", "on", "off", "true", "false", "null"}) {
    if (lower == w) return true;
  }
  return false;
}

// "gains of spec S (law L), tuned by tsm-tune V, from F".
std::string Provenance(const GainsExport& e) {
  std::string out = "Gains of spec \"" + e.spec + "\" (law " + e.gains.law + ")";
  if (!e.tuned_by.empty()) out += ", tuned by tsm-tune " + e.tuned_by;
  return out + ", from " + e.source;
}

// The law's descriptor, which must exist (the gains were read with it).
const LawDescriptor& LawOf(const GainsExport& e) {
  const LawDescriptor* law = FindLaw(e.gains.law);
  if (law == nullptr) throw InvalidArgument("law", "\"" + e.gains.law + "\" is not registered");
  return *law;
}

void CheckJoints(const GainsExport& e) {
  if (static_cast<int>(e.joints.size()) != e.gains.beta.size()) {
    throw InvalidArgument("joints", "expected " + std::to_string(e.gains.beta.size()) +
                                        " names (one per joint), got " +
                                        std::to_string(e.joints.size()));
  }
}

}  // namespace

std::vector<std::string> DefaultJointNames(int dof) {
  std::vector<std::string> names;
  for (int i = 0; i < dof; ++i) names.push_back("joint" + std::to_string(i + 1));
  return names;
}

bool IsIdentifier(const std::string& name) {
  auto alpha = [](unsigned char c) { return std::isalpha(c) || c == '_'; };
  if (name.empty() || !alpha(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(), [&](char c) {
    return alpha(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c));
  });
}

bool IsCppKeyword(const std::string& name) {
  // std: a namespace of that name would clash with the standard library's.
  static const std::string kKeywords =
      " alignas alignof and and_eq asm auto bitand bitor bool break case catch char char8_t "
      "char16_t char32_t class compl concept const consteval constexpr constinit const_cast "
      "continue co_await co_return co_yield decltype default delete do double dynamic_cast else "
      "enum explicit export extern false float for friend goto if inline int long mutable "
      "namespace new noexcept not not_eq nullptr operator or or_eq private protected public "
      "register reinterpret_cast requires return short signed sizeof static static_assert "
      "static_cast struct switch template this thread_local throw true try typedef typeid "
      "typename union unsigned using virtual void volatile wchar_t while xor xor_eq std ";
  return !name.empty() && name.find(' ') == std::string::npos &&
         kKeywords.find(" " + name + " ") != std::string::npos;
}

std::string CppIdentifier(const std::string& name) {
  std::string out;
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    const char mapped = std::isalnum(u) && u < 0x80 ? c : '_';
    if (mapped == '_' && !out.empty() && out.back() == '_') continue;  // no "__" (reserved)
    out += mapped;
  }
  if (out.empty() || !std::isalpha(static_cast<unsigned char>(out[0]))) {
    out = "tsm_" + (out.empty() || out[0] != '_' ? out : out.substr(1));
  }
  if (IsCppKeyword(out)) out += "_gains";
  return out;
}

std::string GainsYaml(const GainsExport& e, const std::string& controller) {
  if (!IsIdentifier(controller)) {
    throw InvalidArgument(
        "controller", "\"" + controller + "\": expected a name matching [A-Za-z_][A-Za-z0-9_]*");
  }
  CheckJoints(e);
  YAML::Emitter out;
  out << YAML::Comment(Provenance(e) + "; exported by tsm-tune " TSM_VERSION);
  out << YAML::BeginMap << YAML::Key << controller << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "ros__parameters" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "joints" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const std::string& joint : e.joints) {
    if (!IsIdentifier(joint) || YamlSpecialWord(joint)) out << YAML::DoubleQuoted;
    out << joint;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "law" << YAML::Value << e.gains.law;
  for (const std::string& name : GainNames(e.gains.law)) {
    out << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginSeq;
    const Vec& values = e.gains.Get(name);
    for (int i = 0; i < values.size(); ++i) out << Exact(values(i));
    out << YAML::EndSeq;
  }
  out << YAML::EndMap << YAML::EndMap << YAML::EndMap;
  if (!out.good()) throw std::logic_error("YAML emitter: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

std::string GainsFlatJson(const GainsExport& e) {
  CheckJoints(e);
  nlohmann::ordered_json out = {{"spec", e.spec}, {"law", e.gains.law}, {"joints", e.joints}};
  for (const std::string& name : GainNames(e.gains.law)) {
    const Vec& values = e.gains.Get(name);
    out[name] = std::vector<double>(values.data(), values.data() + values.size());
  }
  return JsonText(out, 2) + "\n";
}

std::string GainsCppHeader(const GainsExport& e, const std::string& ns) {
  const LawDescriptor& law = LawOf(e);
  if (law.cpp_expression.empty()) {
    std::string supported;
    for (const LawDescriptor& d : Laws()) {
      if (!d.cpp_expression.empty()) supported += (supported.empty() ? "" : ", ") + d.name;
    }
    throw InvalidArgument("law", e.gains.law +
                                     " has no C++ form of r(s) to export; --format cpp "
                                     "supports " +
                                     supported);
  }
  if (CppIdentifier(ns) != ns) {
    throw InvalidArgument("namespace", "\"" + ns +
                                           "\": expected a C++ identifier of letters, digits "
                                           "and single '_', starting with a letter, no keyword");
  }
  CheckJoints(e);
  const int n = static_cast<int>(e.joints.size());
  std::ostringstream h;
  h << "#pragma once\n"
    << "// Generated by tsm-tune " TSM_VERSION " (tsm-tune export --format cpp); do not edit.\n"
    << "// " << CommentText(Provenance(e)) << ".\n"
    << "// Reaching law r(s) = " << CommentText(law.formula) << ", eqs. "
    << CommentText(law.equations) << ".\n"
    << "// Joints, in this order:";
  for (size_t j = 0; j < e.joints.size(); ++j) {
    h << (j == 0 ? " " : ", ") << CommentText(e.joints[j]);
  }
  h << ".\n"
    << "//\n"
    << "// OuterLoop computes, per joint, the acceleration command v of the\n"
    << "// inverse-dynamics TSM law, eq. (24) of Yu, Yu, Shirinzadeh & Man,\n"
    << "// Automatica 41 (2005) 1957-1964:\n"
    << "//   s = q_err + beta sig(qdot_err)^gamma                   (eq. 13)\n"
    << "//   v = qddot_d - r(s) - sig(qdot_err)^(2 - gamma) / (beta gamma)\n"
    << "// with q_err = q - q_d [rad], qdot_err = qdot - qdot_d [rad/s], qddot_d\n"
    << "// [rad/s^2] and sig(x)^a = |x|^a sign(x), 0 at x = 0. The torque of\n"
    << "// eq. (24) is tau = M0(q) v + C0(q, qdot) qdot + G0(q): the caller (the\n"
    << "// robot's own dynamics library) multiplies v by M0 and adds C0 qdot + G0.\n"
    << "#include <cmath>\n\n"
    << "namespace " << ns << " {\n\n"
    << "constexpr int kDof = " << n << ";\n";
  for (const std::string& name : GainNames(e.gains.law)) {
    const Vec& values = e.gains.Get(name);
    h << "constexpr double " << name << "[kDof] = {";
    for (int i = 0; i < values.size(); ++i) h << (i == 0 ? "" : ", ") << Exact(values(i));
    h << "};\n";
  }
  h << "\n"
    << "/// sig(x)^a = |x|^a sign(x), eq. (12); 0 at x = 0.\n"
    << "inline double sig(double x, double a) {\n"
    << "  if (x == 0.0) return 0.0;\n"
    << "  return std::copysign(std::pow(std::fabs(x), a), x);\n"
    << "}\n"
    << "/// sign(x), with sign(0) = 0.\n"
    << "inline double sign(double x) { return static_cast<double>((x > 0.0) - (x < 0.0)); }\n"
    << "/// sat(x) = x for |x| <= 1, sign(x) otherwise.\n"
    << "inline double sat(double x) { return x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x); }\n\n"
    << "/// The reaching term r(s) of joint i: " << CommentText(law.formula) << ".\n"
    << "inline double ReachingTerm(int i, double s) { return " << law.cpp_expression << "; }\n\n"
    << "/// v[i] of eq. (24) for every joint i < kDof (arrays of kDof values).\n"
    << "inline void OuterLoop(const double* q_err, const double* qdot_err, const double* qddot_d,\n"
    << "                      double* v) {\n"
    << "  for (int i = 0; i < kDof; ++i) {\n"
    << "    const double s = q_err[i] + beta[i] * sig(qdot_err[i], gamma[i]);  // eq. (13)\n"
    << "    const double equivalent = sig(qdot_err[i], 2.0 - gamma[i]) / (beta[i] * gamma[i]);\n"
    << "    v[i] = qddot_d[i] - ReachingTerm(i, s) - equivalent;  // eq. (24)\n"
    << "  }\n"
    << "}\n\n"
    << "}  // namespace " << ns << "\n";
  return h.str();
}

namespace {

// The joint names of the spec's plant (a URDF arm's own, joint1 … jointN
// for the built-in models).
std::vector<std::string> JointNames(const ProblemSpec& spec) {
  std::vector<std::string> names;
  for (const JointInfo& j : spec.plant->joints()) names.push_back(j.name);
  return names;
}

void CheckName(const std::string& format, const std::string& name, const std::string& field) {
  if (format != "yaml" && format != "json" && format != "cpp")
    throw InvalidArgument("format", "expected yaml, json or cpp, found \"" + format + "\"");
  if (name.empty()) return;
  if (format == "json") throw InvalidArgument(field, "not used by --format json");
  const bool ok = format == "cpp" ? CppIdentifier(name) == name : IsIdentifier(name);
  if (ok) return;
  throw InvalidArgument(
      field,
      "\"" + name + "\": expected " +
          (format == "cpp" ? std::string("a C++ namespace name: letters, digits and single "
                                         "'_', starting with a letter, not a keyword")
                           : std::string("a controller name matching [A-Za-z_][A-Za-z0-9_]*")));
}

}  // namespace

std::string ExportGains(const GainsDocument& doc, const std::string& format,
                        const ProblemSpec* spec, const std::string& name,
                        const std::string& name_field) {
  CheckName(format, name, name_field);
  const StoredGains stored =
      spec ? ReadGains(doc, spec->dof,
                       "the spec " + spec->file + " has " + std::to_string(spec->dof) + " joints")
           : ReadGains(doc);
  const std::filesystem::path file = doc.source;
  GainsExport e;
  e.gains = stored.gains;
  e.joints = spec ? JointNames(*spec) : DefaultJointNames(static_cast<int>(e.gains.beta.size()));
  e.spec = !stored.spec.empty() ? stored.spec : spec ? spec->name : file.stem().stem().string();
  e.source = file.filename().string();
  e.tuned_by = stored.version;
  if (format == "yaml") return GainsYaml(e, name.empty() ? "tsm_controller" : name);
  if (format == "json") return GainsFlatJson(e);
  return GainsCppHeader(e, name.empty() ? CppIdentifier(e.spec) : name);
}

}  // namespace tsm
