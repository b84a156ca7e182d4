#include "compare/gnuplot.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>

#include "core/result_io.hpp"

namespace vgas::compare {

std::string gp_quote(const std::string& path) {
  std::string out = "'";
  for (char c : path) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

bool render_figure(const std::string& stem, const std::string& commands, int width, int height) {
  const std::filesystem::path p(stem);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  std::string script = fmt::format("# vgas figure; run `gnuplot {}.gp` to redraw\nset encoding utf8\n", p.filename().string());
  script += fmt::format("set terminal pngcairo size {},{} enhanced font 'Sans,11'\nset output {}\n", width, height,
                        gp_quote(stem + ".png"));
  script += commands + "\nunset multiplot\nset output\n";
  script += fmt::format("reset\nset terminal svg size {},{} enhanced font 'Sans,11'\nset output {}\n", width, height,
                        gp_quote(stem + ".svg"));
  script += commands + "\nunset multiplot\nset output\n";
  write_text_file_atomic(stem + ".gp", script);
  const std::string cmd = fmt::format("gnuplot {} > {} 2>&1", gp_quote(stem + ".gp"), gp_quote(stem + ".gnuplot.log"));
  const int rc = std::system(cmd.c_str());
  if (rc == 0) {
    std::filesystem::remove(stem + ".gnuplot.log");
    return true;
  }
  // gnuplot opens (truncates) each output before it draws: a failed plot left an empty PNG under
  // the figure's name. Remove what it left; the script, the data and the log stay to redraw.
  std::error_code ignored;
  for (const char* ext : {".png", ".svg"}) std::filesystem::remove(stem + ext, ignored);
  return false;
}

}  // namespace vgas::compare
