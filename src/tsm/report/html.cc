#include "tsm/report/html.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "tsm/common/format.h"
#include "tsm/json/json_text.h"

namespace tsm::html {

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Num(double v) {
  if (std::isinf(v) && v > 0) return "&infin;";
  return Escape(FormatDigits(v, kDigits));
}

std::string NoWrap(const std::string& html) { return "<span class=\"n\">" + html + "</span>"; }

std::string Joined(const std::vector<std::string>& cells) {
  std::string out;
  for (size_t i = 0; i < cells.size(); ++i) out += (i ? " / " : "") + NoWrap(cells[i]);
  return out;
}

std::string Text(const std::string& html) { return "<span class=\"t\">" + html + "</span>"; }

namespace {

bool Flat(const nlohmann::json& j) {
  for (const auto& e : j) {
    if (e.is_structured()) return false;
  }
  return true;
}

// nlohmann's dump puts every array element on its own line: a 7-joint spec
// would fill pages.
void Pretty(const nlohmann::json& j, int depth, std::string& out) {
  const std::string pad(2 * static_cast<size_t>(depth + 1), ' ');
  if (j.is_object() && !j.empty()) {
    out += "{\n";
    size_t i = 0;
    for (const auto& [key, value] : j.items()) {
      out += pad + JsonText(nlohmann::json(key)) + ": ";
      Pretty(value, depth + 1, out);
      out += ++i < j.size() ? ",\n" : "\n";
    }
    out += std::string(2 * static_cast<size_t>(depth), ' ') + "}";
  } else if (j.is_array() && !j.empty() && !Flat(j)) {
    out += "[\n";
    for (size_t i = 0; i < j.size(); ++i) {
      out += pad;
      Pretty(j[i], depth + 1, out);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out += std::string(2 * static_cast<size_t>(depth), ' ') + "]";
  } else if (j.is_array() && !j.empty()) {
    out += "[";
    for (size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + JsonText(j[i]);
    out += "]";
  } else {
    out += JsonText(j);
  }
}

}  // namespace

std::string JsonBlock(const std::string& summary, const nlohmann::json& j) {
  std::string text;
  Pretty(j, 0, text);
  return "<details><summary>" + summary + "</summary>\n<pre>" + Escape(text) + "</pre></details>\n";
}

std::string Row(const std::vector<std::string>& cells, const char* tag) {
  std::string out = "<tr>";
  for (const std::string& c : cells) out += std::string("<") + tag + ">" + c + "</" + tag + ">";
  return out + "</tr>\n";
}

std::string InlineSvg(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  std::string svg = s.str();
  const size_t start = svg.find("<svg");
  return start == std::string::npos ? "" : "<div class=\"fig\">" + svg.substr(start) + "</div>\n";
}

const char* Style() {
  return "body{font-family:Helvetica,Arial,sans-serif;max-width:1200px;margin:2em auto;color:#222}"
         "table{border-collapse:collapse;margin:0.5em 0 1.5em}td,th{border:1px solid #ccc;padding:"
         "3px 8px;text-align:right}th{background:#f0f0f0}td:first-child,th:first-child{"
         "text-align:left}.t{display:block;text-align:left}.n{white-space:nowrap}summary{cursor:"
         "pointer;margin:0.5em 0}"
         ".flag{color:#b00;font-weight:bold}"
         ".fig svg{max-width:100%;height:auto}pre{background:#f7f7f7;padding:1em;overflow-x:auto}";
}

std::string Head(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
         Escape(title) + "</title><style>" + Style() + "</style></head><body>\n";
}

}  // namespace tsm::html
