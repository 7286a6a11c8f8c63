#include "tsm/io/log_csv.h"

#include <csv.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "tsm/common/error.h"

namespace tsm {
namespace {

/// A column the reader uses: its role ("t", "q of joint 1", ...), the format
/// field that names it, and its 0-based position once resolved.
struct LogUse {
  std::string role, field;
  LogColumn column;
  int position = -1;
};

std::string QuotedText(const std::string& s) { return "\"" + s + "\""; }

/// " (reading FILE)": format errors name the log they were checked for.
std::string ReadingLog(const std::string& path) { return " (reading " + path + ")"; }

/// Checks the format against `joints` and lists the columns in the order
/// t, q, qdot, qddot, tau.
std::vector<LogUse> LogUses(const std::string& path, const LogFormat& format, int joints) {
  if (joints < 1) {
    throw InvalidArgument("joints",
                          "expected at least 1, got " + std::to_string(joints) + ReadingLog(path));
  }
  const LogColumns& c = format.columns;
  std::vector<LogUse> uses = {{"t", "format.columns.t", c.t}};
  const auto add = [&](const char* name, const std::vector<LogColumn>& columns, bool optional) {
    const std::string field = std::string("format.columns.") + name;
    if (columns.size() != static_cast<size_t>(joints) && !(optional && columns.empty())) {
      throw InvalidArgument(field, "expected " + std::to_string(joints) +
                                       " columns (one per joint" +
                                       (optional ? ", or none when not logged" : "") + "), got " +
                                       std::to_string(columns.size()) + ReadingLog(path));
    }
    for (size_t j = 0; j < columns.size(); ++j) {
      uses.push_back({std::string(name) + " of joint " + std::to_string(j + 1),
                      field + "[" + std::to_string(j) + "]", columns[j]});
    }
  };
  add("q", c.q, false);
  add("qdot", c.qdot, true);
  add("qddot", c.qddot, true);
  add("tau", c.tau, false);
  for (const LogUse& u : uses) {
    const bool named = !u.column.name.empty(), indexed = u.column.index >= 0;
    if (named == indexed) {
      throw InvalidArgument(u.field, std::string("set either a name or a 0-based index, ") +
                                         (named ? "not both" : "got neither") + ReadingLog(path));
    }
    if (named && !format.header) {
      throw InvalidArgument(u.field, "the column " + QuotedText(u.column.name) +
                                         " is named, but the format has no header: name it "
                                         "by index" +
                                         ReadingLog(path));
    }
  }

  if (format.tau_scale.size() != 0 && format.tau_scale.size() != joints) {
    throw InvalidArgument("format.tau_scale", "expected " + std::to_string(joints) +
                                                  " factors (one per joint) or " + "none, got " +
                                                  std::to_string(format.tau_scale.size()) +
                                                  ReadingLog(path));
  }
  for (Eigen::Index j = 0; j < format.tau_scale.size(); ++j) {
    const double s = format.tau_scale(j);
    if (!std::isfinite(s) || s == 0.0) {
      throw InvalidArgument("format.tau_scale[" + std::to_string(j) + "]",
                            FormatValue(s) + " must be finite and nonzero" + ReadingLog(path));
    }
  }
  if (format.rows && (format.rows->first < 0 || format.rows->first > format.rows->second)) {
    throw InvalidArgument(
        "format.rows", "expected 0 <= first <= last, got [" + std::to_string(format.rows->first) +
                           ", " + std::to_string(format.rows->second) + "]" + ReadingLog(path));
  }
  return uses;
}

/// One row as libcsv delivered it, with the line it starts on.
struct LogRow {
  long line = 0;
  std::vector<std::string> fields;
};

/// What the libcsv callbacks fill: the row being read, and the rows
/// completed by the last chunk (taken out between chunks, so that no
/// exception crosses the C library).
struct LogRows {
  LogRow current;
  std::vector<LogRow> done;
};

void OnCsvField(void* text, size_t length, void* data) {
  LogRows& rows = *static_cast<LogRows*>(data);
  rows.current.fields.emplace_back(text == nullptr ? "" : static_cast<const char*>(text), length);
}

void OnCsvRow(int /*terminator*/, void* data) {
  LogRows& rows = *static_cast<LogRows*>(data);
  rows.done.push_back(std::move(rows.current));
  rows.current = LogRow();
}

/// The parser's buffers, freed on every way out.
class CsvParser {
 public:
  CsvParser() {
    if (csv_init(&p_, CSV_STRICT | CSV_STRICT_FINI | CSV_APPEND_NULL) != 0) {
      throw std::bad_alloc();
    }
  }
  ~CsvParser() { csv_free(&p_); }
  CsvParser(const CsvParser&) = delete;
  CsvParser& operator=(const CsvParser&) = delete;
  csv_parser* get() { return &p_; }

 private:
  csv_parser p_;
};

bool BlankText(const std::string& text, size_t begin, size_t end) {
  for (size_t i = begin; i < end; ++i) {
    if (text[i] != ' ' && text[i] != '\t' && text[i] != '\r' && text[i] != '\n') return false;
  }
  return true;
}

/// Turns rows into a JointLog, one at a time, checking each.
class JointLogBuilder {
 public:
  JointLogBuilder(std::string path, const LogFormat& format, std::vector<LogUse> uses)
      : path_(std::move(path)), format_(format), uses_(std::move(uses)) {}

  /// False once the rows selected are all read.
  bool Add(const LogRow& row) {
    if (format_.header && header_line_ == 0) {
      Header(row);
      return true;
    }
    const long index = data_rows_++;
    if (format_.rows && index < format_.rows->first) return true;
    if (fields_ < 0) Resolve(row);  // a header-less log: the first row read sets the width
    if (static_cast<int>(row.fields.size()) != fields_) {
      throw Error(row.line, "expected " + std::to_string(fields_) + " fields as " + Reference() +
                                ", got " + std::to_string(row.fields.size()));
    }
    for (const LogUse& u : uses_) values_.push_back(Number(row, u));
    const double t = values_[values_.size() - uses_.size()];
    if (!lines_.empty() && !(t > last_t_)) {
      throw Error(row.line, Column(uses_.front()) + ": time " + FormatValue(t) +
                                " s is not after " + FormatValue(last_t_) + " s at line " +
                                std::to_string(lines_.back()) +
                                "; expected strictly increasing times");
    }
    last_t_ = t;
    lines_.push_back(row.line);
    return !(format_.rows && index >= format_.rows->second);
  }

  JointLog Finish(int joints) {
    if (format_.header && header_line_ == 0) {
      throw Error(0, "no header line (the file is empty); expected the column names");
    }
    if (format_.rows && data_rows_ <= format_.rows->second) {
      throw InvalidArgument("format.rows", "[" + std::to_string(format_.rows->first) + ", " +
                                               std::to_string(format_.rows->second) +
                                               "] is beyond the data rows of " + path_ + " (" +
                                               RowRange() + " after the header)");
    }
    const long samples = static_cast<long>(lines_.size());
    if (samples < 2) {
      throw Error(0, "expected at least 2 data rows" +
                         (format_.rows ? std::string(" in format.rows") : std::string()) +
                         ", got " + std::to_string(samples));
    }
    const int width = static_cast<int>(uses_.size());
    const auto matrix = [&](int first_use) {
      Eigen::MatrixXd m(samples, joints);
      for (long k = 0; k < samples; ++k) {
        for (int j = 0; j < joints; ++j) m(k, j) = values_[k * width + first_use + j];
      }
      return m;
    };
    JointLog log;
    log.file = path_;
    log.t.resize(samples);
    for (long k = 0; k < samples; ++k) log.t(k) = values_[k * width];
    int next = 1;
    const auto take = [&](size_t count) {
      if (count == 0) return Eigen::MatrixXd();
      const Eigen::MatrixXd m = matrix(next);
      next += joints;
      return m;
    };
    log.q = take(format_.columns.q.size());
    log.qdot = take(format_.columns.qdot.size());
    log.qddot = take(format_.columns.qddot.size());
    log.tau = take(format_.columns.tau.size());
    if (format_.tau_scale.size() != 0) {
      log.tau = log.tau * format_.tau_scale.asDiagonal();
    }
    return log;
  }

  /// "FILE: line L: message" (no line for L = 0).
  InvalidArgument Error(long line, const std::string& message) const {
    return InvalidArgument(path_,
                           (line > 0 ? "line " + std::to_string(line) + ": " : "") + message);
  }

 private:
  void Header(const LogRow& row) {
    header_ = row.fields;
    header_line_ = row.line;
    Resolve(row);
  }

  /// Finds each column in `row` (the header, or a header-less log's first
  /// row read), which also sets how many fields every row has.
  void Resolve(const LogRow& row) {
    fields_ = static_cast<int>(row.fields.size());
    for (LogUse& u : uses_) {
      if (u.column.index >= 0) {
        if (u.column.index >= fields_) {
          throw Error(row.line, "column index " + std::to_string(u.column.index) +
                                    " (0-based) for " + u.role + " (" + u.field +
                                    ") is beyond the " + std::to_string(fields_) +
                                    " columns of this row");
        }
        u.position = u.column.index;
        continue;
      }
      std::vector<int> found;
      for (int i = 0; i < fields_; ++i) {
        if (header_[i] == u.column.name) found.push_back(i);
      }
      if (found.size() != 1) {
        std::string names;
        for (const std::string& h : header_) names += (names.empty() ? "" : ", ") + QuotedText(h);
        throw Error(row.line, found.empty()
                                  ? "no column " + QuotedText(u.column.name) + " for " + u.role +
                                        " (" + u.field + ") in the header; it has " + names
                                  : "the column name " + QuotedText(u.column.name) + " for " +
                                        u.role + " appears more than once in the header (columns " +
                                        std::to_string(found[0] + 1) + " and " +
                                        std::to_string(found[1] + 1) + "); name it by index");
      }
      u.position = found.front();
    }
  }

  /// "rows 0 to N-1" of the file, or "no rows".
  std::string RowRange() const {
    return data_rows_ == 0 ? "no rows" : "rows 0 to " + std::to_string(data_rows_ - 1);
  }

  std::string Reference() const {
    return header_line_ > 0 ? "the header (line " + std::to_string(header_line_) + ")"
                            : "the first row read";
  }

  /// `column 3 "q1" (q of joint 1)`: 1-based position, header name, role.
  std::string Column(const LogUse& u) const {
    return "column " + std::to_string(u.position + 1) +
           (header_.empty() ? "" : " " + QuotedText(header_[u.position])) + " (" + u.role + ")";
  }

  double Number(const LogRow& row, const LogUse& u) const {
    const std::string& cell = row.fields[u.position];
    const auto fail = [&](const std::string& what) {
      return Error(row.line, Column(u) + ": expected a finite number, " + what);
    };
    const size_t start = cell.find_first_not_of(" \t");
    if (start == std::string::npos) throw fail("found an empty cell");
    const char* begin = cell.c_str() + start;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    const size_t rest = static_cast<size_t>(end - cell.c_str());
    if (end == begin || cell.find_first_not_of(" \t", rest) != std::string::npos) {
      throw fail("found " + QuotedText(cell));
    }
    if (!std::isfinite(v)) throw fail("found " + QuotedText(cell));
    return v;
  }

  std::string path_;
  const LogFormat& format_;
  std::vector<LogUse> uses_;
  std::vector<std::string> header_;
  long header_line_ = 0;
  int fields_ = -1;             ///< fields per row, once known
  long data_rows_ = 0;          ///< rows after the header seen so far
  std::vector<double> values_;  ///< per selected row, one value per use
  std::vector<long> lines_;     ///< the line of each selected row
  double last_t_ = 0.0;
};

std::string ReadLogText(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InvalidArgument(path, "is a folder; expected a CSV file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InvalidArgument(path, "cannot open the file (does it exist and is it readable?)");
  }
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

JointLog ReadJointLog(const std::string& path, const LogFormat& format, int joints) {
  JointLogBuilder builder(path, format, LogUses(path, format, joints));
  std::string text = ReadLogText(path);
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // a UTF-8 byte-order mark

  CsvParser parser;
  LogRows rows;
  bool more = true;
  const auto take = [&] {
    for (const LogRow& row : rows.done) {
      if (more) more = builder.Add(row);
    }
    rows.done.clear();
  };
  // Fed one line at a time, so that each row knows the line it starts on
  // (blank lines yield no row; a quoted field may span lines).
  long line = 0;
  bool in_row = false;
  for (size_t begin = 0; begin < text.size() && more;) {
    const size_t newline = text.find('\n', begin);
    const size_t end = newline == std::string::npos ? text.size() : newline + 1;
    ++line;
    if (!in_row && !BlankText(text, begin, end)) {
      rows.current.line = line;
      in_row = true;
    }
    const size_t length = end - begin;
    if (csv_parse(parser.get(), text.data() + begin, length, OnCsvField, OnCsvRow, &rows) !=
        length) {
      throw builder.Error(line, std::string("malformed CSV (") +
                                    csv_strerror(csv_error(parser.get())) +
                                    "): a quote inside an unquoted field, or text after a "
                                    "closing quote");
    }
    in_row = in_row && rows.done.empty();
    take();
    begin = end;
  }
  if (more) {
    if (csv_fini(parser.get(), OnCsvField, OnCsvRow, &rows) != 0) {
      throw builder.Error(rows.current.line,
                          "a quoted field is not closed before the end of the file");
    }
    take();
  }
  return builder.Finish(joints);
}

}  // namespace tsm
