#pragma once
// The log-log Allan deviation plot as a standalone SVG document (plain text, no graphics
// library): two panels, gyroscopes in deg/h and accelerometers in ug, one trace per axis with its
// one-sigma band, and the fitted slope lines (-1/2 white noise, flat 0.664 B, +1/2 random walk)
// dashed in the axis colour. Decade ticks and labels on both axes.
#include <string>

#include "core/analysis/characterization.hpp"

namespace sins::analysis {

/// SVG text of the plot for a successful characterisation (`c.ok`); an empty string otherwise.
std::string allanPlotSvg(const Characterization& c);

}  // namespace sins::analysis
