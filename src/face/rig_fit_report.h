#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "face/rig_fit.h"

// The rig fit's report as a Markdown table a person reads (`mien rig fit --report fit.md`, and
// docs/rigging.md for the default head): per AU the target, the rig before and after.
namespace mien {

struct FitReportRow {
    AuFitReport fit;
    std::string picture;  // relative path of the target-beside-fit picture, or empty
};

// The goal of issue 12 for an AU with a counterpart shape: mean direction cosine ≥ 0.8 over the
// moving region and magnitude within ±30 %.
bool meets_goal(const FitMeasures& m);

void write_fit_report(std::ostream& out, const std::string& title,
                      const std::vector<FitReportRow>& rows);

}  // namespace mien
