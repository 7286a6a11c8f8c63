#include "tsm/io/checksummed_lines.h"

#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

#include "tsm/common/thread_pool.h"
#include "tsm/json/json_node.h"
#include "tsm/json/json_text.h"
#include "tsm/json/spec_error.h"
#include "tsm/robust/sampling.h"

namespace tsm {
namespace checkpoint_lines {
namespace {

/// Why record `r` does not fit `shape`, or "" when it does.
std::string Misfit(const SampleRecord& r, const RecordShape& shape) {
  const auto count = [](size_t n, const char* what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
  };
  if (r.index >= shape.samples) {
    return "sample " + std::to_string(r.index) + " is beyond the study's " +
           std::to_string(shape.samples) + " samples";
  }
  if (r.variants.size() != shape.variants) {
    return "wrong variant count: " + count(r.variants.size(), "variant") + ", the header has " +
           std::to_string(shape.variants);
  }
  for (const VariantRecord& v : r.variants) {
    if (v.joints.size() != shape.joints) {
      return "a variant with " + count(v.joints.size(), "joint") + ", the header has " +
             std::to_string(shape.joints);
    }
    for (const auto& signals : v.envelope) {
      for (const std::vector<int>& bins : signals) {
        if (bins.size() != shape.bins) {
          return "an envelope of " + count(bins.size(), "bin") + ", the header's trace_bins is " +
                 std::to_string(shape.bins);
        }
      }
    }
  }
  if (r.sample.at("link_factors").size() != shape.joints) {
    return "sample.link_factors for another joint count than the header's " +
           count(shape.joints, "joint");
  }
  return "";
}

/// The sample index a line names, if it parses far enough to name one.
std::optional<std::uint64_t> IndexOf(const std::string& line) {
  const nlohmann::json j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (j.is_object() && j.contains("index") && j["index"].is_number_unsigned())
    return j["index"].get<std::uint64_t>();
  return std::nullopt;
}

}  // namespace

RecordShape ShapeOf(const std::string& path, const nlohmann::json& header) {
  const JsonNode config = JsonNode(header, path, "line 1: ").At("config");
  return {
      static_cast<std::uint64_t>(
          config.At("robustness").At("samples").Integer(1, static_cast<long long>(kMaxSamples))),
      config.At("variants").ArraySize(), static_cast<size_t>(config.At("dof").Integer(1, kMaxDof)),
      static_cast<size_t>(config.At("robustness").At("trace_bins").Integer(1, 10000))};
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> CompleteLines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  for (size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
    lines.push_back(text.substr(start, end - start));
  }
  return lines;
}

RejectedLine Rejected(const std::string& path, const std::vector<std::string>& lines, size_t i,
                      const std::string& why) {
  RejectedLine r{path + ": line " + std::to_string(i + 1), IndexOf(lines[i])};
  if (r.index) r.message += " (sample " + std::to_string(*r.index) + ")";
  r.message += ": " + why;
  return r;
}

nlohmann::json ParseHeader(const std::string& path, const std::vector<std::string>& lines) {
  nlohmann::json header;
  try {
    if (!lines.empty()) header = nlohmann::json::parse(lines.front());
  } catch (const nlohmann::json::exception&) {
  }
  const auto format = [&] {  // "" unless a string ("checkpoint": 1 is no header either)
    return header.is_object() && header.contains("checkpoint") && header["checkpoint"].is_string()
               ? header["checkpoint"].get<std::string>()
               : std::string();
  };
  if (format() == "tsm-robust/1") {
    throw SpecError(path, "line 1",
                    "a checkpoint of an earlier tsm-tune (tsm-robust/1, records without "
                    "checksums); run the study into a new folder");
  }
  if (format() != kFormat) {
    throw SpecError(path, "line 1",
                    std::string("expected a robustness checkpoint header {\"checkpoint\": \"") +
                        kFormat + "\", ...}; not a checkpoint of this tool");
  }
  return header;
}

std::optional<SampleRecord> TryParseLine(const std::vector<std::string>& lines, size_t i,
                                         const RecordShape& shape, std::string& why) {
  try {
    SampleRecord r = ParseSampleRecord(lines[i]);
    r.source_line = i + 1;
    why = Misfit(r, shape);
    if (why.empty()) return r;
  } catch (const std::runtime_error& e) {
    why = e.what();
  }
  return std::nullopt;
}

}  // namespace checkpoint_lines

std::string CheckpointText(const CheckpointContent& content) {
  std::string text = JsonText(content.header) + "\n";
  for (const SampleRecord& r : content.records) text += r.line + "\n";
  return text;
}

CheckpointContent ReadCheckpoint(const std::string& path, int threads) {
  return ParseCheckpoint(checkpoint_lines::ReadAll(path), path, threads);
}

CheckpointContent ParseCheckpoint(const std::string& text, const std::string& path, int threads) {
  using namespace checkpoint_lines;
  if (text.empty()) {
    throw SpecError(path, "line 1",
                    "no robustness checkpoint here (missing or empty file): expected a folder "
                    "written by tsm-tune robust");
  }
  const std::vector<std::string> lines = CompleteLines(text);
  CheckpointContent c;
  c.header = ParseHeader(path, lines);
  const RecordShape shape = ShapeOf(path, c.header);
  std::vector<std::uint64_t> line_numbers;
  for (std::uint64_t i = 1; i < lines.size(); ++i) line_numbers.push_back(i);
  struct Parsed {
    std::optional<SampleRecord> record;
    std::string why;
  };
  std::vector<Parsed> parsed(lines.size());
  const std::function<Parsed(std::uint64_t)> parse = [&](std::uint64_t i) {
    Parsed p;
    p.record = TryParseLine(lines, i, shape, p.why);
    return p;
  };
  const std::function<void(std::uint64_t, Parsed &&)> keep = [&](std::uint64_t i, Parsed&& p) {
    parsed[i] = std::move(p);
  };
  ThreadPool pool(threads);
  ForEachIndex(pool, line_numbers, parse, keep);
  std::map<std::uint64_t, SampleRecord> by_index;
  for (size_t i = 1; i < parsed.size(); ++i) {
    if (parsed[i].record) {
      by_index.emplace(parsed[i].record->index, std::move(*parsed[i].record));
    } else {
      c.rejected.push_back(Rejected(path, lines, i, parsed[i].why));
    }
  }
  for (auto& [index, r] : by_index) c.records.push_back(std::move(r));
  return c;
}

}  // namespace tsm
