#include "tsm/report/gnuplot.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "tsm/common/error.h"
#include "tsm/io/atomic_file.h"

namespace tsm {
namespace {

std::string G(double v) { return FormatValue(v); }

std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

void WriteData(const DataTable& data, const std::string& path) {
  std::ofstream out(path);
  char buf[32];
  for (const auto& row : data) {
    for (size_t i = 0; i < row.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%s%.9g", i ? " " : "", row[i]);
      out << buf;
    }
    out << "\n";
  }
  if (!out) throw std::runtime_error("cannot write gnuplot data file " + path);
}

std::string PanelScript(const PlotPanel& p, const std::string& data_path) {
  std::string s = "set title " + Quote(p.title) + "\nset xlabel " + Quote(p.xlabel) +
                  "\nset ylabel " + Quote(p.ylabel) + "\n";
  // Below the plot, off the curves; one series is named by the axis label.
  s += p.series.size() > 1 ? "set key below horizontal\n" : "unset key\n";
  s += p.log_y ? "set logscale y\nset format y '1e%L'\n" : "unset logscale y\nset format y '% g'\n";
  s += p.log_x ? "set logscale x\nset format x '1e%L'\n" : "unset logscale x\nset format x '% g'\n";
  s += p.y_min < p.y_max ? "set yrange [" + G(p.y_min) + ":" + G(p.y_max) + "]\n"
                         : "set autoscale y\n";
  std::string plot = "plot ";
  for (size_t i = 0; i < p.series.size(); ++i) {
    const std::string col = std::to_string(p.series[i].column + 1);
    const std::string y =
        p.log_y ? "(abs($" + col + ") > 0 ? abs($" + col + ") : NaN)" : "($" + col + ")";
    const PlotSeries& series = p.series[i];
    const std::string style =
        series.points ? " with points pt " + std::to_string(series.point_type) + " ps 1.1"
        : p.steps     ? " with steps lw 1.2"
                      : " with lines lw 1.2";
    plot += (i ? ", " : "") + Quote(data_path) + " using " + std::to_string(series.x_column + 1) +
            ":" + y + style + " title " + Quote(series.label);
  }
  for (double h : p.hlines) {
    plot += ", " + G(h) + " with lines dt 2 lc rgb '#888888' notitle";
  }
  return s + plot + "\n";
}

}  // namespace

bool GnuplotAvailable() { return std::system("gnuplot --version > /dev/null 2>&1") == 0; }

void RenderSvg(const Figure& figure, const DataTable& data, const std::string& svg_path) {
  RenderSvg(figure, std::vector<DataTable>{data}, svg_path);
}

void RenderSvg(const Figure& figure, const std::vector<DataTable>& tables,
               const std::string& svg_path) {
  for (const PlotPanel& p : figure.panels) {
    if (p.table < 0 || static_cast<size_t>(p.table) >= tables.size()) {
      throw std::invalid_argument("figure panel reads data table " + std::to_string(p.table) +
                                  " of " + std::to_string(tables.size()));
    }
  }
  CheckWritable(svg_path);
  const std::string stem = svg_path + ".tmp." + std::to_string(getpid());
  const std::string script_path = stem + ".gp", out_path = stem + ".svg";
  std::vector<std::string> data_paths;
  for (size_t t = 0; t < tables.size(); ++t) {
    data_paths.push_back(stem + "." + std::to_string(t) + ".dat");
    WriteData(tables[t], data_paths.back());
  }
  std::string script = "set terminal svg size " + std::to_string(figure.width_px) + "," +
                       std::to_string(figure.height_px) +
                       " dynamic noenhanced font 'Helvetica,11' background rgb 'white'\n";
  script += "set output " + Quote(out_path) + "\nset grid\n";
  script += "set multiplot layout " + std::to_string(figure.rows) + "," +
            std::to_string(figure.cols) + " title " + Quote(figure.title) + "\n";
  for (const PlotPanel& p : figure.panels) {
    script += PanelScript(p, data_paths[static_cast<size_t>(p.table)]);
  }
  script += "unset multiplot\nset output\n";
  {
    std::ofstream out(script_path);
    out << script;
  }
  const int rc =
      std::system(("gnuplot " + Quote(script_path) + " 2> " + Quote(stem + ".log")).c_str());
  std::string log;
  {
    std::ifstream in(stem + ".log");
    std::getline(in, log, '\0');
  }
  for (const std::string& data_path : data_paths) std::filesystem::remove(data_path);
  std::filesystem::remove(script_path);
  std::filesystem::remove(stem + ".log");
  if (rc != 0) {
    std::filesystem::remove(out_path);
    throw std::runtime_error("gnuplot failed for " + svg_path + ": " + log);
  }
  std::filesystem::rename(out_path, svg_path);
}

}  // namespace tsm
