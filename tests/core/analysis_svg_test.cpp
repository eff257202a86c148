// The Allan plot SVG: a well-formed document with both panels, one trace per axis, decade
// labels and fitted lines, and no NaN leaking into coordinates.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/analysis/allan_svg.hpp"
#include "tests/core/analysis_noise_gen.hpp"

namespace sins::analysis {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}

TEST(AnalysisSvg, PlotHasTracesTicksAndFits) {
  std::array<std::vector<double>, 6> axes;
  for (int i = 0; i < 6; ++i) {
    testing::NoiseModel m;
    m.white_per_sqrt_s = i < 3 ? 1e-4 : 6e-4;
    m.markov_std = i < 3 ? 4e-5 : 1.4e-4;
    m.markov_correlation_s = 30.0;
    axes[static_cast<std::size_t>(i)] = testing::generateRate(m, 60000, 0.01, 9u + i);
  }
  std::vector<ImuSample> samples(60000);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    samples[k].t_s = 0.01 * static_cast<double>(k);
    for (int i = 0; i < 3; ++i) {
      samples[k].gyro_body_rad_s[i] = axes[static_cast<std::size_t>(i)][k];
      samples[k].acc_body_m_s2[i] = axes[static_cast<std::size_t>(i + 3)][k];
    }
  }
  const Characterization c = characterize(samples);
  ASSERT_TRUE(c.ok) << c.error;
  const std::string svg = allanPlotSvg(c);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_EQ(count(svg, "<svg"), 1u);
  EXPECT_EQ(count(svg, "</svg>"), 1u);
  EXPECT_EQ(count(svg, "<g "), count(svg, "</g>"));
  EXPECT_EQ(count(svg, "stroke-width=\"2\" points="), 6u);  // one trace per axis
  EXPECT_GE(count(svg, "stroke-dasharray"), 12u);           // at least -1/2 and flat per axis
  EXPECT_NE(svg.find(">0.01<"), std::string::npos);         // tau decade label
  EXPECT_NE(svg.find(">100<"), std::string::npos);
  EXPECT_NE(svg.find("deg/h"), std::string::npos);
  EXPECT_NE(svg.find(">gz<"), std::string::npos);
  EXPECT_NE(svg.find(">az<"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);

  EXPECT_EQ(allanPlotSvg(Characterization{}), "");
}

}  // namespace
}  // namespace sins::analysis
