// The report of `depthcap eval` (OUTDIR/report.md and its PNG plots, plots.h) from
// the results of a run (run.h): one table per experiment, the chosen pose recipe as
// the daemon would take it, and the headline.
#pragma once
#include <string>

#include "app/depthcap/eval/run.h"
#include "lib/core/status.h"

namespace depthcap::app {

// The whole report, Markdown.
std::string FormatReport(const EvalResults& r);

// The chosen pose as PoseRecipe fields (lib/pose/refine.h), one sentence; a pose
// that adds steps the recipe lacks (untaken.h) says which instead.
std::string RecipeText(const PoseVariant& v);

// The last line the CLI prints: action accuracy, p, root-relative MPJPE, PCK@100.
std::string Headline(const EvalResults& r);

// Writes `markdown` as dir/report.md and the plots as dir/confusion.png, error_cdf.png
// and joint_error.png, each atomically, making dir when missing. The first error
// names its file.
Status WriteReport(const std::string& dir, const EvalResults& r, const std::string& markdown);

}  // namespace depthcap::app
