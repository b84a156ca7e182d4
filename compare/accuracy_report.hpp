#pragma once
// The tables and figures of `vgas accuracy` (compare/accuracy_command.cpp runs the study): the
// markdown report and the CSV of every run, each observable's error against wall time (its .dat
// file and its figure: the own error, and beside it the distance to the reference), and the error
// budgets at each level's default (compare/accuracy_budget.hpp).
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "compare/accuracy_budget.hpp"
#include "compare/commands.hpp"
#include "compare/csv_table.hpp"

namespace vgas::compare {

class AccuracyReport {
 public:
  // The report of the sweeps, against their reference (the particle run with the most cycles):
  // each level's table, rows and curves in the order of the levels, then the error budgets.
  AccuracyReport(const AccuracyOptions& options, const std::vector<LevelSweep>& sweeps);

  // accuracy.csv, accuracy_<observable>.dat and the figures into the output folder; an observable
  // with no finite error gets a line of the report instead of a figure.
  void write_tables_and_figures();

  const std::string& markdown() const { return md_; }

 private:
  // One observable's figure: its gnuplot blocks (one per knob), the plot commands of its two
  // panels, its points with a finite own error and with a distance to the reference, and the
  // range of the errors on both panels.
  struct Figure {
    std::string data, plot, reference_plot;
    int points = 0, reference_points = 0;
    double y_min = INFINITY, y_max = 0.0;
  };

  void add_level(const LevelSweep& sweep);
  void add_budgets(const std::vector<LevelSweep>& sweeps);
  void add_knob(const std::string& level, const Knob& knob, const std::vector<KnobRun>& runs, int knob_index);
  void add_run(const std::string& level, const Knob& knob, const KnobRun& run, const Result& finest);
  void add_curves(const std::string& level, const Knob& knob, int knob_index);
  void add_convergence(const Knob& knob, const std::vector<KnobRun>& runs);
  void draw(const std::string& observable, const Figure& figure);

  const AccuracyOptions& options_;
  const Result* reference_;  // nullptr: the particles were not run
  CsvTable csv_;
  std::string md_;
  std::map<std::string, Figure> figures_;  // per observable
  int block_ = 0;        // the knob's block in every .dat file
  int level_index_ = 0;  // the level's place: its curves' dash
};

}  // namespace vgas::compare
