#include "compare/csv_table.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/io/result_io.hpp"

namespace vgas::compare {

CsvTable& CsvTable::row(std::vector<std::string> cells) {
  rows_.push_back(std::move(cells));
  return *this;
}

std::string CsvTable::num(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "NaN"; }

std::string CsvTable::text() const {
  auto line = [](const std::vector<std::string>& cells) {
    std::string s;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const bool quote = cells[i].find_first_of(",\"\n") != std::string::npos;
      std::string c = cells[i];
      if (quote) {
        std::string q = "\"";
        for (char ch : c) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
        c = q + "\"";
      }
      s += (i ? "," : "") + c;
    }
    return s + "\n";
  };
  std::string out = line(header_);
  for (auto& r : rows_) out += line(r);
  return out;
}

std::string CsvTable::gnuplot_text() const {
  std::string out = "#";
  for (auto& h : header_) out += " " + h;
  out += "\n";
  for (auto& r : rows_) {
    for (std::size_t i = 0; i < r.size(); ++i) out += (i ? " " : "") + (r[i].empty() ? std::string("NaN") : r[i]);
    out += "\n";
  }
  return out;
}

void CsvTable::write(const std::string& path) const { write_text_file_atomic(path, text()); }

}  // namespace vgas::compare
