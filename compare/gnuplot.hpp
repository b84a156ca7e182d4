#pragma once
// Figures through gnuplot (docs/architecture.md): data files and a script beside every figure, so anyone can
// restyle them; rendered to PNG (pngcairo) and SVG.
#include <string>

namespace vgas::compare {

// Writes STEM.gp (the `commands` once for PNG, once for SVG) and runs gnuplot on it. Returns false
// (and leaves the script, its log and no PNG or SVG) when gnuplot is missing or fails.
bool render_figure(const std::string& stem, const std::string& commands, int width = 900, int height = 650);

// Quotes a path for a gnuplot script.
std::string gp_quote(const std::string& path);

}  // namespace vgas::compare
