// `vgas paper`: the paper's figures and REPORT.md (docs/paper.md explains how to read them).
#include <fmt/core.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <filesystem>
#include <memory>

#include "compare/commands.hpp"
#include "compare/csv_table.hpp"
#include "compare/gnuplot.hpp"
#include "compare/interrupt.hpp"
#include "compare/levels.hpp"
#include "compare/paper_claims.hpp"
#include "compare/paper_overlays.hpp"
#include "compare/paper_plan.hpp"
#include "compare/paper_report.hpp"
#include "compare/scan.hpp"
#include "compare/scan_mpi.hpp"
#include "compare/scan_outputs.hpp"
#include "compare/snapshot_figure.hpp"
#include "core/io/result_io.hpp"
#include "core/io/scene_io.hpp"

namespace vgas::compare {
namespace {

// "N disks", or "N_sim simulated disks for N" where a snapshot holds DSMC's simulated disks.
std::string drawn_disks(const Snapshot& shot, const Scene& scene) {
  const std::size_t real = static_cast<std::size_t>(scene.disk_count());
  return shot.x.size() == real ? fmt::format("{} disks", real) : fmt::format("{} simulated disks for {}", shot.x.size(), real);
}

namespace fs = std::filesystem;

// Fig. 1: r(v) of Eq. (1) with r0 = 0.95, v0 = 0.3 m/s, and the constant laws for reference.
std::string draw_restitution_figure(const std::string& dir) {
  const VelocityDependentRestitution law{0.95, 0.3};
  std::string data = "# v (m/s) r(v)\n";
  for (int i = 0; i <= 400; ++i) {
    const double v = std::pow(10.0, -4 + 5.0 * i / 400);
    data += fmt::format("{:.6g} {:.6g}\n", v, law(v));
  }
  const std::string stem = dir + "/fig1_restitution";
  write_text_file_atomic(stem + ".dat", data);
  render_figure(stem, fmt::format("set title 'Fig. 1: r(v), r0 = 0.95, v0 = 0.3 m/s'\nset logscale x\nset xlabel 'impact speed v (m/s)'\n"
                                  "set ylabel 'r'\nset yrange [0.4:1.02]\nset grid\nset arrow from 0.3, graph 0 to 0.3, graph 1 nohead dt 2\n"
                                  "plot {} using 1:2 with lines lw 2 title 'r(v), Eq. (1)', 0.95 dt 2 title 'r = 0.95', 0.7 dt 3 title 'r = 0.7'\n",
                                  gp_quote(stem + ".dat")));
  return stem + ".png";
}

// Every figure file of the report, by the paper's figure id ("1", "2b", "3", ...).
using FigureFiles = std::map<std::string, std::vector<std::string>>;

// The scans' resumable stores, one per scan (rank 0 only: the other ranks run the points it hands
// out), and one pool of tasks over every point of every scan.
std::vector<std::unique_ptr<ScanStore>> open_stores(const PaperPlan& plan, const std::vector<Scene>& bases,
                                                    const std::string& data_dir, bool writer) {
  std::vector<std::unique_ptr<ScanStore>> stores;
  for (std::size_t i = 0; i < plan.scans.size(); ++i)
    stores.push_back(writer ? std::make_unique<ScanStore>(data_dir + "/" + plan.scans[i].id + ".h5", bases[i]) : nullptr);
  return stores;
}

std::vector<ScanTask> paper_tasks(const PaperPlan& plan, const std::vector<Scene>& bases,
                                  const std::vector<std::unique_ptr<ScanStore>>& stores) {
  std::vector<ScanTask> tasks;
  for (std::size_t i = 0; i < plan.scans.size(); ++i)
    for (const ScanPoint& p : scan_grid(plan.scans[i].levels, plan.scans[i].layers, plan.scans[i].frequencies))
      tasks.push_back({&bases[i], stores[i].get(), p});
  return tasks;
}

// A scan's points and fits, with its CSV summaries; its incomplete points added to `incomplete`.
ScanData summarise_scan(const PaperScan& s, ScanStore& store, const std::string& data_dir, std::vector<std::string>& incomplete) {
  ScanData d;
  d.points = store.results();
  for (auto& [k, r] : d.points)
    if (!r.complete) {
      auto why = r.messages.find("stopped");
      incomplete.push_back(fmt::format("{} {}: {}", s.id, k, why != r.messages.end() ? why->second : "not complete"));
    }
  std::vector<Result> all;
  for (auto& [k, r] : d.points) all.push_back(r);
  d.fits = fit_exponents(all);
  store.set_fits(d.fits);
  write_points_csv(d.points, data_dir + "/" + s.id + ".csv");
  write_fits_csv(d.fits, data_dir + "/" + s.id + "_fits.csv");
  return d;
}

// A scan's own figures: Fig. 3's snapshots, or the scan's P(n) and theta(n) for Figs. 2 and 4.
void draw_scan(const PaperScan& s, const ScanData& d, const std::string& fig_dir, FigureFiles& figure_files) {
  if (s.is_snapshot_scan()) {
    for (auto& [k, r] : d.points)
      for (std::size_t j = 0; j < r.snapshots.size() && j < 1; ++j) {
        const std::string stem = fmt::format("{}/{}_{}_snapshot", fig_dir, s.id, r.level);
        draw_snapshot(r.snapshots[j], r.scene, stem,
                      fmt::format("Fig. 3{}: {} level, {}, n = 3, f = 30 Hz, {}, piston lowest", s.id.back(), r.level,
                                  drawn_disks(r.snapshots[j], r.scene), s.id == scan_id::fig3a ? "r(v)" : "r = 0.7"));
        figure_files["3"].push_back(stem + ".png");
      }
  } else if (!s.is_check_scan()) {
    const ScanFigures f = draw_scan_figures(d.points, d.fits, fig_dir + "/" + s.id, s.id + " (" + s.scene_file + ")");
    for (auto& fig : s.figures)
      for (auto& file : f.files)
        if (((fig[0] == '2' || fig == "3.1") && file.find("_P.png") != std::string::npos) ||
            (fig[0] == '4' && file.find("_theta.png") != std::string::npos))
          figure_files[fig].push_back(file);
  }
}

// The levels overlaid: P(n) and theta(n) per scan, the Fig. 3 profiles.
void draw_overlays(const PaperPlan& plan, PaperScans& scans, const std::string& fig_dir, FigureFiles& figure_files) {
  for (const PaperScan& s : plan.scans) {
    if (s.is_snapshot_scan() || s.is_check_scan()) continue;
    const ScanData& d = scans[s.id];
    const std::string title = fmt::format("{} ({})", s.id, s.scene_file);
    const std::string fig = s.figures.front();
    if (auto f = draw_pressure_overlay(d, fig_dir + "/" + s.id, title); !f.empty()) figure_files[fig].push_back(f);
    if (auto f = draw_exponent_overlay(d, fig_dir + "/" + s.id, title); !f.empty())
      for (auto& g : s.figures)
        if (g[0] == '4') figure_files[g].push_back(f);
  }
  if (auto f = draw_profile_overlay(scans, fig_dir); !f.empty()) figure_files["3"].push_back(f);
}

// The report's first line: resolution, levels, points, wall time and where it ran.
std::string report_heading(const PaperOptions& o, const PaperPlan& plan, const ScanSummary& summary, double wall) {
  return fmt::format("Resolution: **{}** ({}); levels: {}; {} points ({} reused from earlier runs, {} failed); "
                     "wall time {:.0f} s on {}.",
                     o.resolution == PaperOptions::Resolution::full ? "full" : "quick", fmt::join(plan.run_overrides, ", "),
                     fmt::join(o.levels, ", "), summary.requested, summary.skipped, summary.failed, wall,
                     mpi_world().size > 1 ? fmt::format("{} MPI ranks x {} threads", mpi_world().size, o.common.threads)
                                          : fmt::format("{} threads", o.common.threads));
}

}  // namespace

int run_paper(const PaperOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const PaperPlan plan = paper_plan(o);
  const std::string data_dir = o.out_dir + "/data", fig_dir = o.out_dir + "/figures";
  fs::create_directories(data_dir);
  fs::create_directories(fig_dir);

  // One pool over every point of every scan; each scan has its own resumable store.
  // Under MPI only rank 0 opens the stores; the other ranks run the points it hands out.
  const bool writer = mpi_world().writer();
  const std::vector<Scene> bases = paper_base_scenes(plan);
  const std::vector<std::unique_ptr<ScanStore>> stores = open_stores(plan, bases, data_dir, writer);
  const std::vector<ScanTask> tasks = paper_tasks(plan, bases, stores);
  InterruptGuard interrupt;
  if (!writer) return serve_scan_tasks(tasks, solver_for, o.common.threads, interrupt.flag());
  Progress progress = Progress::for_stderr(o.common.quiet, "paper");
  const ScanSummary summary = execute_tasks(tasks, solver_for, o.common.threads, progress, interrupt.flag());
  if (interrupt.fired()) {
    fmt::print("interrupted: finished points are in {}; rerun the same command to resume\n", data_dir);
    return 1;
  }

  // Fits, summaries and figures per scan, then the levels overlaid.
  PaperScans scans;
  ReportContext ctx;
  FigureFiles figure_files;
  figure_files["1"].push_back(draw_restitution_figure(fig_dir));
  for (std::size_t i = 0; i < plan.scans.size(); ++i) {
    const PaperScan& s = plan.scans[i];
    ScanData d = summarise_scan(s, *stores[i], data_dir, ctx.incomplete);
    draw_scan(s, d, fig_dir, figure_files);
    scans[s.id] = std::move(d);
  }
  draw_overlays(plan, scans, fig_dir, figure_files);

  const std::vector<Claim> claims = evaluate_claims(scans, o.levels);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ctx.levels = o.levels;
  ctx.quick = o.resolution != PaperOptions::Resolution::full;
  ctx.failures = summary.failures;
  for (auto& [fig, files] : figure_files)
    for (auto& f : files) ctx.figures[fig].push_back(fs::relative(f, o.out_dir).string());
  ctx.heading = report_heading(o, plan, summary, wall);
  const std::string md = paper_report(claims, ctx);
  write_text_file_atomic(o.out_dir + "/REPORT.md", md);
  fmt::print("{}\nreport: {}/REPORT.md\n", md, o.out_dir);
  return 0;
}

}  // namespace vgas::compare
