#pragma once
// The comparison layer's jobs, as the CLI calls them. Each takes plain options (no CLI types).
#include <optional>
#include <string>
#include <vector>

#include "compare/levels.hpp"
#include "compare/theta_precision.hpp"
#include "core/io/output_file.hpp"
#include "core/scene/scene.hpp"

namespace vgas::compare {

struct CommonOptions {
  int threads = 0;     // 0: the machine's cores
  bool quiet = false;
  bool dry_run = false;  // --dry-run: every check, then stop before any work; nothing is written
};

struct ScanOptions {
  CommonOptions common;
  Scene scene;
  std::vector<double> layers, frequencies;
  std::vector<std::string> levels{"particles"};
  std::string out = "scan.h5";
  std::optional<std::string> json;
  // --theta-error E: each stochastic point runs until stderr(X)/X, for every X of theta_of,
  // reaches what theta(X) of its (level, n) sweep needs for a statistical error E
  // (compare/theta_precision.hpp).
  std::optional<double> theta_error;
  std::vector<std::string> theta_of = targetable_theta_observables();  // --theta-of
  bool keep_incomplete = false;  // --keep-incomplete: a stored incomplete point counts as done
};
int run_scan(const ScanOptions& options);
// Every file `vgas scan` writes, with the option or role that names it: checked before any work.
std::vector<PlannedOutput> scan_planned_outputs(const ScanOptions& options);
// The stem of a scan's summaries and figures: the --out path without ".h5" (any other extension
// is kept, so st.h5 and st.hdf5, or --out x.csv, never share or overwrite a summary).
std::string scan_output_stem(const std::string& out);

struct CompareOptions {
  CommonOptions common;
  Scene scene;
  std::vector<std::string> levels = level_names();  // all registered levels
  std::string out_dir = "results/compare";
};
int run_compare(const CompareOptions& options);

struct ClosureOptions {
  CommonOptions common;
  Scene scene;
  std::vector<std::string> levels{"particles"};  // the counting levels measured
  int phase_bins = 16;  // windows of the piston phase, unless the scene's [measure] closure sets them
  std::string out_dir = "results/closure";
};
int run_closure(const ClosureOptions& options);  // docs/closure.md

struct PaperOptions {
  CommonOptions common;
  enum class Resolution { quick, full } resolution = Resolution::quick;
  std::vector<std::string> figures;  // empty: all
  std::vector<std::string> levels = level_names();  // all registered levels
  std::string out_dir = "results/paper";
};
int run_paper(const PaperOptions& options);
std::string claim_table_markdown();  // `vgas paper --claims`: every claim with its criterion
// `vgas paper --plan`: the points, their estimated CPU time per level and the wall time on
// `ranks` x options.common.threads (compare/paper_plan_estimate.hpp); runs nothing.
int run_paper_plan(const PaperOptions& options, int ranks);

struct AccuracyOptions {
  CommonOptions common;
  Scene scene;
  std::vector<std::string> levels = level_names();  // all registered levels
  std::vector<std::string> observables{"P", "T_bed", "profile"};  // compare/accuracy_knobs.hpp
  std::string out_dir = "results/accuracy";
};
int run_accuracy(const AccuracyOptions& options);

struct PlotOptions {
  std::string input;   // a result or scan HDF5 file
  std::string output;  // PNG (and SVG beside it); empty: next to the input
  bool movie = false;  // the movie frames as one animated GIF (STEM_movie.gif, or --out X.gif)
  bool dry_run = false;
};
int run_plot(const PlotOptions& options);

}  // namespace vgas::compare
