#pragma once
// What a scan leaves beside its HDF5 file: CSV summaries (points, fits) and gnuplot figures of
// P(n) at each f and of theta(n), per level.
#include <map>
#include <string>
#include <vector>

#include "compare/exponents.hpp"
#include "core/run/result.hpp"

namespace vgas::compare {

struct ScanFigures {
  std::vector<std::string> files;  // PNGs written
  bool rendered = true;            // false when gnuplot failed (scripts and data are kept)
};

void write_points_csv(const std::map<std::string, Result>& results, const std::string& path);
void write_fits_csv(const std::vector<ExponentFit>& fits, const std::string& path);
// stem_<level>_P.png: P against n, one curve per f; stem_<level>_theta.png: theta(n) of T_total, N_c,
// dI, P (points without a power law are left out, as in the paper).
ScanFigures draw_scan_figures(const std::map<std::string, Result>& results, const std::vector<ExponentFit>& fits,
                              const std::string& stem, const std::string& title);

}  // namespace vgas::compare
