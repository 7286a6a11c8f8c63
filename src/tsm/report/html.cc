#include "tsm/report/html.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "tsm/common/format.h"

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
         "3px 8px;text-align:right}th{background:#f0f0f0}td:first-child{text-align:left}"
         ".flag{color:#b00;font-weight:bold}"
         ".fig svg{max-width:100%;height:auto}pre{background:#f7f7f7;padding:1em;overflow-x:auto}";
}

std::string Head(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
         Escape(title) + "</title><style>" + Style() + "</style></head><body>\n";
}

}  // namespace tsm::html
