// Plots and the self-contained HTML report of an evaluation suite.
//
// Every plot is a standalone SVG (usable in papers as is) and the same SVG is
// inlined into DIR/report.html, so the report needs no network and no other
// file to render. Plots, after the paper's figures: the trajectories in the
// horizontal plane (north up, equal axes) with true paths, tracker tracks and
// the safety circle at each CPA; course and speed over time, desired (LOS
// guidance) versus commanded (after the SB-MPC modification) versus measured;
// and a heat-map of the SB-MPC cost of every candidate behaviour over time
// with the chosen one marked.
#pragma once

#include <string>
#include <vector>

#include "pelorus/eval/json.hpp"
#include "pelorus/eval/metrics.hpp"
#include "pelorus/eval/recording.hpp"

namespace pelorus::eval {

std::string trajectory_svg(const RunRecording& rec, const RunMetrics& m, const std::string& title);
std::string course_svg(const RunRecording& rec, const std::string& title);
std::string speed_svg(const RunRecording& rec, const std::string& title);
/// Empty string when the recording has no diagnostics.
std::string cost_heatmap_svg(const RunRecording& rec, const std::string& title);

/// Names (relative to the output folder) of the plot files of a run, in
/// report order; those that exist are inlined.
std::vector<std::string> plot_files(const std::string& run_name);

/// Writes DIR/plots/<run>_*.svg and, with `png` in a build with librsvg (png_available()), a
/// PNG of each (2x the SVG size) rendered in this process (`pelorus eval` renders in a child
/// process instead, see eval_png_main). Returns the files written (relative to DIR).
std::vector<std::string> write_run_plots(const std::string& out_dir, const std::string& run_name,
                                         const RunRecording& rec, const RunMetrics& m,
                                         bool png = false);

/// Writes DIR/report.html from the summary (array of per-run JSON objects).
/// Plot files are looked up relative to out_dir. With `campaign` (campaign_json()),
/// its table comes right after the summary line.
void write_report(const std::string& out_dir, const Json& summary, const std::string& title,
                  const std::string& file_name = "report.html", const Json* campaign = nullptr);

/// Escapes text for XML/HTML content and attributes.
std::string xml_escape(const std::string& s);

}  // namespace pelorus::eval
