#pragma once
// The drop figure's data file of a trajectory, as the plot command makes it:
// the run summary written and read back as ResultsInfo, then the figure's
// data and its header and rows parsed, for tests that check its columns.

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rotordrop/analysis/DropMetrics.h"
#include "rotordrop/analysis/GnuplotFigures.h"
#include "rotordrop/analysis/RunSummary.h"

namespace rotordrop::test {

struct FigureData {
  ResultsInfo info;
  std::string header;                      // the column list
  std::vector<std::vector<double>> rows;  // one per sample
};

/// `scratch_name` names the summary file written (and removed) in the build folder.
inline FigureData figureDataOf(const ModelDescription& model, const Trajectory& trajectory,
                               const std::string& scratch_name) {
  std::ostringstream summary;
  writeRunSummaryJson(summary, model, trajectory, computeDropMetrics(model, trajectory));
  const std::string path = std::string(ROTORDROP_BINARY_DIR) + "/" + scratch_name + ".json";
  { std::ofstream(path) << summary.str(); }
  FigureData result;
  result.info = readResultsInfo(path);
  std::remove(path.c_str());
  std::ostringstream data;
  writeFigureData(data, result.info, trajectory);
  std::istringstream lines(data.str());
  std::string comment, row;
  std::getline(lines, comment);
  std::getline(lines, result.header);
  while (std::getline(lines, row)) {
    std::istringstream values(row);
    result.rows.emplace_back();
    for (double v; values >> v;) result.rows.back().push_back(v);
  }
  return result;
}

}  // namespace rotordrop::test
