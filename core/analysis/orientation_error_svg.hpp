#pragma once
// The orientation error over time as a standalone SVG document (plain text): total, heading and
// inclination error in degrees against time, the still phases shaded, the moving RMSE in the
// legend. Samples without a reference leave gaps.
#include <string>
#include <vector>

#include "core/analysis/orientation_error.hpp"

namespace sins::analysis {

/// t_s: the time of each per_sample entry of `e` (same length); empty string if there is none.
std::string orientationErrorSvg(const OrientationEvaluation& e, const std::vector<double>& t_s,
                                const std::string& title);

}  // namespace sins::analysis
