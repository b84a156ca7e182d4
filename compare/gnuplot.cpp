#include "compare/gnuplot.hpp"

#include <fmt/format.h>

#include <atomic>
#include <filesystem>
#include <fstream>

#include "compare/interrupt.hpp"
#include "core/io/child_process.hpp"
#include "core/io/output_file.hpp"
#include "core/io/result_io.hpp"

namespace vgas::compare {
namespace {

std::atomic<int> figures_not_drawn{0};

std::string tail_of(const std::string& path, std::size_t bytes) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return {};
  const auto size = static_cast<std::size_t>(in.tellg());
  const std::size_t n = std::min(size, bytes);
  std::string out(n, '\0');
  in.seekg(static_cast<std::streamoff>(size - n));
  in.read(out.data(), static_cast<std::streamsize>(n));
  return out;
}

// A PNG ends with its IEND chunk (length 0, "IEND", CRC AE 42 60 82).
bool complete_png(const std::string& path) {
  return tail_of(path, 12) == std::string("\0\0\0\0IEND\xAE\x42\x60\x82", 12);
}

// gnuplot's SVG ends with "</svg>" and a newline.
bool complete_svg(const std::string& path) {
  std::string t = tail_of(path, 64);
  while (!t.empty() && (t.back() == '\n' || t.back() == ' ' || t.back() == '\r')) t.pop_back();
  return t.size() >= 6 && t.compare(t.size() - 6, 6, "</svg>") == 0;
}

}  // namespace

std::string gp_quote(const std::string& text) {
  std::string out;
  bool open = false;  // inside a single-quoted run
  for (unsigned char c : text) {
    // gnuplot's '' escape misparses at a string's start and in pairs (''''): a quote, like a
    // control character, is a double-quoted piece of its own ("'" or "\012").
    if (c < 0x20 || c == 0x7f || c == '\'') {
      out += open ? "'." : out.empty() ? "" : ".";
      out += c == '\'' ? std::string("\"'\"") : fmt::format("\"\\{:03o}\"", c);
      open = false;
      continue;
    }
    if (!open) out += out.empty() ? "'" : ".'";
    open = true;
    out += static_cast<char>(c);
  }
  if (out.empty()) return "''";
  return open ? out + "'" : out;
}

std::string gp_comment(const std::string& text) {
  std::string out = text;
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return out;
}

std::string argument_path(const std::string& path) { return !path.empty() && path.front() == '-' ? "./" + path : path; }

std::function<bool()> signal_since_now() {
  const int at_start = signals_received();
  return [at_start] { return signals_received() != at_start; };
}

int failed_figures() { return figures_not_drawn.load(); }

void report_failed_figure(const std::string& file, const std::string& why) {
  ++figures_not_drawn;
  fmt::print(stderr, "vgas: figure {} not drawn: {}\n", file, why);
}

bool render_figure(const std::string& stem, const std::string& commands, int width, int height) {
  const std::filesystem::path p(stem);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  const std::string png = stem + ".png", svg = stem + ".svg", log = stem + ".gnuplot.log";
  // Run by hand, the script writes the figures' own names; vgas passes temporaries as ARG1, ARG2.
  std::string script = fmt::format(
      "# vgas figure; run `gnuplot {}.gp` to redraw\nset encoding utf8\n"
      "vgas_png = {}\nvgas_svg = {}\nif (ARGC >= 2) {{ vgas_png = ARG1; vgas_svg = ARG2 }}\n",
      gp_comment(p.filename().string()), gp_quote(png), gp_quote(svg));
  script += fmt::format("set terminal pngcairo size {},{} enhanced font 'Sans,11'\nset output vgas_png\n", width, height);
  script += commands + "\nunset multiplot\nset output\n";
  script += fmt::format("reset\nset terminal svg size {},{} enhanced font 'Sans,11'\nset output vgas_svg\n", width, height);
  script += commands + "\nunset multiplot\nset output\n";
  write_text_file_atomic(stem + ".gp", script);

  std::string why;
  {
    AtomicOutput png_out(png), svg_out(svg);  // removed unless committed
    const ChildOutcome run = run_child({"gnuplot", "-c", argument_path(stem + ".gp"), argument_path(png_out.temp_path()),
                                        argument_path(svg_out.temp_path())},
                                       log, signal_since_now());
    if (run.interrupted) why = "interrupted";
    else if (!run.succeeded()) why = "gnuplot " + run.describe();
    else if (!complete_png(png_out.temp_path())) why = "gnuplot wrote an incomplete PNG (a full disk?)";
    else if (!complete_svg(svg_out.temp_path())) why = "gnuplot wrote an incomplete SVG (a full disk?)";
    else {
      png_out.commit();
      svg_out.commit();
      std::error_code ignored;
      std::filesystem::remove(log, ignored);
      return true;
    }
  }
  // A figure of earlier data under the figure's name would be taken for this one's: removed.
  std::error_code ignored;
  for (const std::string& f : {png, svg}) std::filesystem::remove(f, ignored);
  report_failed_figure(png, why + "; its script " + stem + ".gp, data and log " + log + " are kept");
  return false;
}

}  // namespace vgas::compare
