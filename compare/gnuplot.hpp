#pragma once
// Figures through gnuplot (docs/architecture.md): data files and a script beside every figure, so anyone can
// restyle them; rendered to PNG (pngcairo) and SVG.
//
// No text reaches gnuplot as code (issue 29): every path, title and label goes into a script
// through gp_quote, and gnuplot runs from an argument vector (core/io/child_process.hpp), never
// through a shell.
#include <functional>
#include <string>

namespace vgas::compare {

// Writes STEM.gp (the `commands` once for PNG, once for SVG) and runs `gnuplot -c STEM.gp` with
// temporary output names; the figures are renamed into place only when gnuplot exited 0 and each
// file is complete (a full disk cut an SVG short while gnuplot still exited 0). Returns false
// (saying why on stderr, counted by failed_figures()) and leaves the script, its log and no PNG or
// SVG when gnuplot is missing, fails, writes a truncated file or is interrupted.
bool render_figure(const std::string& stem, const std::string& commands, int width = 900, int height = 650);

// Figures that could not be drawn since the process started: a command that drew fewer figures
// than it meant to exits 1 (app/main.cpp).
int failed_figures();
// Counts one more figure not drawn and says which on stderr (for renderers other than
// render_figure, e.g. the movie).
void report_failed_figure(const std::string& file, const std::string& why);

// A gnuplot string literal holding `text` exactly, whatever it holds (paths, titles, labels):
// single-quoted, where gnuplot expands neither `backquotes` nor @macros; a quote and a control
// character (a newline would end the command and start another) are joined in as double-quoted
// pieces that hold nothing else ("'", "\012"): gnuplot's own '' escape misparses at a string's
// start and in pairs. Usable wherever gnuplot takes a
// string expression: set output, set title, plot FILE, title, multiplot title.
std::string gp_quote(const std::string& text);

// `text` for a "# ..." comment line of a script: a control character shown as '?' (a newline in a
// file name ended the comment and made the rest of the name a command).
std::string gp_comment(const std::string& text);

// Whether a SIGINT/SIGTERM came after this call: how a child drawing what an interrupted command
// kept is stopped by a new signal only (compare/interrupt.hpp).
std::function<bool()> signal_since_now();

// `path` as a program argument that cannot be taken for an option ("-x.gp" -> "./-x.gp").
std::string argument_path(const std::string& path);

}  // namespace vgas::compare
