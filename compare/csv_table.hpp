#pragma once
// A small CSV table written atomically (the quick-look summaries beside the HDF5 files).
#include <string>
#include <vector>

namespace vgas::compare {

class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> header) : header_(std::move(header)) {}
  CsvTable& row(std::vector<std::string> cells);
  std::string text() const;
  void write(const std::string& path) const;
  // Whitespace-separated text for gnuplot (NaN written as "NaN"; header as a comment).
  std::string gnuplot_text() const;
  static std::string num(double v);  // %.6g, "NaN" when not finite

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace vgas::compare
