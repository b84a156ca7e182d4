#include "compare/paper_report.hpp"

#include "compare/commands.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace vgas::compare {
namespace {

// Table cells must not break the markdown row: | is escaped.
std::string cell(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '|') out += '\\';
    out += ch;
  }
  return out;
}

}  // namespace

std::string summary_cell(const std::vector<Claim>& claims, const std::string& id, const std::string& level) {
  int rows = 0, agree = 0, disagree = 0;
  for (const Claim& c : claims)
    if (c.id == id && c.level == level) {
      if (c.verdict == Verdict::not_decidable) return "not decidable";
      ++rows;
      agree += c.verdict == Verdict::agrees;
      disagree += c.verdict == Verdict::disagrees;
    }
  if (rows == 0) return "n/a";
  if (disagree > 0) return rows == 1 ? "DISAGREES" : fmt::format("DISAGREES ({} of {})", disagree, rows);
  if (agree == rows) return rows == 1 ? "agrees" : fmt::format("agrees ({})", rows);
  return "not measured";
}

std::string paper_report(const std::vector<Claim>& claims, const ReportContext& ctx) {
  int agree = 0, disagree = 0, unmeasured = 0, undecidable = 0;
  for (const Claim& c : claims)
    (c.verdict == Verdict::agrees          ? agree
     : c.verdict == Verdict::disagrees     ? disagree
     : c.verdict == Verdict::not_decidable ? undecidable
                                           : unmeasured)++;

  std::string md = "# vgas paper report: McNamara & Falcon, Phys. Rev. E 71, 031302 (2005)\n\n" + ctx.heading + "\n\n";
  if (!ctx.incomplete.empty())
    md += fmt::format("{} {} incomplete (the list at the end).\n\n", ctx.incomplete.size(),
                      ctx.incomplete.size() == 1 ? "point is" : "points are");
  md += fmt::format("Rows: {} agree, {} disagree, {} not measured, {} not decidable by simulation. A criterion marked [judgement] reads a qualitative word of "
                    "the paper; docs/paper.md gives every criterion's reasoning.{}\n\n",
                    agree, disagree, unmeasured, undecidable,
                    ctx.quick ? " At quick resolution the error bars are wide and the grid coarse: a verdict there is indicative; "
                                "`vgas paper --full` uses the paper's grid."
                              : "");

  // Summary: one row per claim object that produced a row at some level.
  md += "## Summary\n\n| claim | figure | the paper says |";
  for (auto& l : ctx.levels) md += " " + l + " |";
  md += "\n|---|---|---|";
  for (std::size_t i = 0; i < ctx.levels.size(); ++i) md += "---|";
  md += "\n";
  for (const ClaimSpec& spec : paper_claim_table()) {
    const bool any = std::any_of(claims.begin(), claims.end(), [&](const Claim& c) { return c.id == spec.id; });
    if (!any) continue;
    md += fmt::format("| {} | {} | {} |", spec.id, spec.figure, cell(spec.paper));
    const bool level_free = spec.scans.empty() || !spec.undecidable.empty();
    for (auto& l : ctx.levels) md += fmt::format(" {} |", summary_cell(claims, spec.id, level_free ? "-" : l));
    md += "\n";
  }
  md += "\nn/a: the claim does not apply at that level or its scans were not run there (docs/paper.md, \"What is run\").\n";

  md += "\n## Disagreements and their likely cause\n\n";
  bool none = true;
  for (const Claim& c : claims) {
    if (c.verdict != Verdict::disagrees) continue;
    none = false;
    const ClaimSpec* spec = find_claim_spec(c.id);
    std::string cause = "not established";
    if (spec)
      if (auto it = spec->likely_cause.find(c.level); it != spec->likely_cause.end()) cause = it->second;
    md += fmt::format("- **{}** ({}): {} — measured: {}. Likely cause: {}.\n", c.id, c.level, c.statement, c.measured, cause);
  }
  if (none) md += "None.\n";

  md += "\n## Every claim\n\n| claim | figure | level | the paper says | criterion | vgas measured | verdict |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const Claim& c : claims)
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", c.id, c.figure, c.level, cell(c.statement), cell(c.criterion),
                      cell(c.measured), verdict_text(c.verdict));

  md += "\n## Figures\n\n";
  for (auto& [fig, files] : ctx.figures)
    for (auto& f : files) md += fmt::format("- Fig. {}: [{}]({})\n", fig, f.substr(f.find_last_of('/') + 1), f);
  md += "\nData: `data/<scan>.h5` (HDF5, one group per point; docs/hdf5-layout.md), `data/<scan>.csv` and "
        "`data/<scan>_fits.csv`. Figures: `figures/*.png|svg` with their gnuplot scripts (`.gp`) and data (`.dat`); "
        "`*_levels_*` overlay the levels.\n";
  if (!ctx.incomplete.empty()) {
    md += "\n## Incomplete points\n\nThese stopped before their target; the claims read their values as they are, and a "
          "rerun computes them again.\n\n";
    for (auto& f : ctx.incomplete) md += "- " + f + "\n";
  }
  if (!ctx.failures.empty()) {
    md += "\n## Points that failed\n\n";
    for (auto& f : ctx.failures) md += "- " + f + "\n";
  }
  return md;
}

std::string claim_table_markdown() {
  std::string md =
      "| claim | figure | the paper says | criterion | written before its numbers | scans |\n|---|---|---|---|---|---|\n";
  for (const ClaimSpec& c : paper_claim_table()) {
    std::string scans;
    for (auto& s : c.scans) scans += (scans.empty() ? "" : ", ") + s;
    const std::string criterion = c.undecidable.empty() ? c.criterion : "not decidable by simulation: " + c.undecidable;
    md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", c.id, c.figure, cell(c.paper), cell(criterion),
                      !c.undecidable.empty() ? "-" : c.before_numbers ? "yes" : "no (docs/paper.md says why)",
                      scans.empty() ? "-" : scans);
  }
  return md;
}

}  // namespace vgas::compare
