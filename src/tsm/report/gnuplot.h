#pragma once
// Figures drawn by gnuplot (SVG). A figure is a grid of panels; each panel
// plots columns of one data table against its first column.
#include <string>
#include <vector>

namespace tsm {

struct PlotSeries {
  int column = 1;       ///< 0-based column of the data table (column 0 is x)
  std::string label;    ///< legend entry
  int x_column = 0;     ///< the column x is read from (a scatter of two columns)
  bool points = false;  ///< draw markers instead of lines (non-finite values are skipped)
  int point_type = 7;   ///< gnuplot's pt when `points`
};

struct PlotPanel {
  std::string title, xlabel, ylabel;
  std::vector<PlotSeries> series;
  std::vector<double> hlines;       ///< horizontal reference lines (e.g. ±spec band)
  bool log_y = false;               ///< plot |y| on a log scale
  bool log_x = false;               ///< x on a log scale (x <= 0 not drawn)
  bool steps = false;               ///< draw as a staircase (e.g. an empirical CDF)
  double y_min = 0.0, y_max = 0.0;  ///< fixed y range when y_min < y_max
  int table = 0;                    ///< which data table the series read (multi-table figures)
};

struct Figure {
  std::string title;
  int rows = 1, cols = 1;
  int width_px = 1000, height_px = 800;
  std::vector<PlotPanel> panels;  ///< row-major, rows × cols
};

/// A table of numbers: rows of equal length, column 0 is x.
using DataTable = std::vector<std::vector<double>>;

/// Renders `figure` from `data` to `svg_path` (written atomically). Throws
/// std::runtime_error when gnuplot is missing or fails.
void RenderSvg(const Figure& figure, const DataTable& data, const std::string& svg_path);

/// The same with one data table per panel group: panel p reads
/// tables[panels[p].table].
void RenderSvg(const Figure& figure, const std::vector<DataTable>& tables,
               const std::string& svg_path);

/// True when a gnuplot executable is on PATH.
bool GnuplotAvailable();

}  // namespace tsm
