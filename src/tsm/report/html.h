#pragma once
// The pieces of the self-contained HTML reports (inline SVG and CSS, open
// offline): escaping, numbers at a fixed number of digits, table rows,
// inlined figures and the shared style sheet.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tsm::html {

/// Significant digits of every number in a report page.
constexpr int kDigits = 4;

/// `s` with &, <, > and " escaped.
std::string Escape(const std::string& s);
/// A number at kDigits; +∞ as &infin; (a time not held, a run that did not complete).
std::string Num(double v);
/// `html` kept on one line (a table cell wraps around it, not inside it).
std::string NoWrap(const std::string& html);
/// `cells` (already HTML) joined by " / ", each kept on one line: a table
/// cell of per-joint values wraps between values, never inside "1.2e-05".
std::string Joined(const std::vector<std::string>& cells);
/// A block of JSON, collapsed under `summary` (already HTML): objects one key
/// per line, arrays of numbers or strings on one line.
std::string JsonBlock(const std::string& summary, const nlohmann::json& j);
/// `html` left-aligned in its (right-aligned) table cell: a column of words.
std::string Text(const std::string& html);
/// One table row of `cells` (already HTML) in `tag` cells.
std::string Row(const std::vector<std::string>& cells, const char* tag = "td");
/// The <svg> element of the file at `path` in a figure div; empty when it has none.
std::string InlineSvg(const std::string& path);
/// The reports' style sheet (the content of a <style> element).
const char* Style();
/// "<!DOCTYPE html>..." up to and including <body>, titled `title` (escaped here).
std::string Head(const std::string& title);

}  // namespace tsm::html
