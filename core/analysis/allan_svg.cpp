#include "core/analysis/allan_svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace sins::analysis {
namespace {

constexpr double kPanelWidth = 520.0;
constexpr double kPanelHeight = 400.0;
constexpr double kMarginLeft = 70.0;
constexpr double kMarginRight = 20.0;
constexpr double kMarginTop = 40.0;
constexpr double kMarginBottom = 50.0;
constexpr std::array<const char*, 3> kColors = {"#d62728", "#2ca02c", "#1f77b4"};

std::string fmt(const char* format, double a) {
  char text[64];
  std::snprintf(text, sizeof text, format, a);
  return text;
}

std::string number(double v) {
  return fmt("%.2f", v);
}

// Maps log10(value) ranges onto one panel.
struct Panel {
  double x0 = 0.0;  // left edge of the whole panel in the document
  double decade_x_min = 0.0, decade_x_max = 1.0;
  double decade_y_min = 0.0, decade_y_max = 1.0;
  double px(double tau) const {
    const double w = kPanelWidth - kMarginLeft - kMarginRight;
    return x0 + kMarginLeft + w * (std::log10(tau) - decade_x_min) / (decade_x_max - decade_x_min);
  }
  double py(double v) const {
    const double h = kPanelHeight - kMarginTop - kMarginBottom;
    return kMarginTop + h * (decade_y_max - std::log10(v)) / (decade_y_max - decade_y_min);
  }
};

std::string decadeLabel(int exponent) {
  if (exponent >= -2 && exponent <= 3) {
    const double v = std::pow(10.0, exponent);
    return exponent < 0 ? fmt("%g", v) : fmt("%.0f", v);
  }
  return "1e" + std::to_string(exponent);
}

std::string polyline(const std::vector<std::pair<double, double>>& points, const char* color,
                     const char* extra) {
  std::string s =
      "<polyline fill=\"none\" stroke=\"" + std::string(color) + "\" " + extra + " points=\"";
  for (const auto& [x, y] : points)
    s += number(x) + "," + number(y) + " ";
  s += "\"/>\n";
  return s;
}

std::string drawPanel(const Characterization& c, int first_axis, double x0, const char* title,
                      const char* unit, double scale) {
  // Data range in display units, widened to whole decades.
  double t_lo = std::numeric_limits<double>::infinity(), t_hi = 0.0;
  double v_lo = std::numeric_limits<double>::infinity(), v_hi = 0.0;
  for (int i = 0; i < 3; ++i) {
    for (const AllanPoint& p : c.axes[static_cast<std::size_t>(first_axis + i)].allan.points) {
      t_lo = std::min(t_lo, p.tau_s);
      t_hi = std::max(t_hi, p.tau_s);
      if (p.adev > 0.0) {
        v_lo = std::min(v_lo, std::max(p.adev_low, 0.5 * p.adev) * scale);
        v_hi = std::max(v_hi, p.adev_high * scale);
      }
    }
  }
  if (!(t_hi > 0.0) || !(v_hi > 0.0))
    return {};
  Panel panel;
  panel.x0 = x0;
  panel.decade_x_min = std::floor(std::log10(t_lo));
  panel.decade_x_max = std::max(std::ceil(std::log10(t_hi)), panel.decade_x_min + 1.0);
  panel.decade_y_min = std::floor(std::log10(v_lo));
  panel.decade_y_max = std::max(std::ceil(std::log10(v_hi)), panel.decade_y_min + 1.0);

  const double left = x0 + kMarginLeft, right = x0 + kPanelWidth - kMarginRight;
  const double top = kMarginTop, bottom = kPanelHeight - kMarginBottom;
  std::string s;
  s += "<g font-family=\"sans-serif\" font-size=\"12\">\n";
  s += "<text x=\"" + number((left + right) / 2) +
       "\" y=\"22\" text-anchor=\"middle\" "
       "font-size=\"14\">" +
       std::string(title) + "</text>\n";
  // Grid, ticks and labels at every decade.
  for (int e = static_cast<int>(panel.decade_x_min); e <= static_cast<int>(panel.decade_x_max);
       ++e) {
    const double x = panel.px(std::pow(10.0, e));
    s += "<line x1=\"" + number(x) + "\" y1=\"" + number(top) + "\" x2=\"" + number(x) +
         "\" y2=\"" + number(bottom + 5) + "\" stroke=\"#ccc\"/>\n";
    s += "<text x=\"" + number(x) + "\" y=\"" + number(bottom + 20) + "\" text-anchor=\"middle\">" +
         decadeLabel(e) + "</text>\n";
  }
  for (int e = static_cast<int>(panel.decade_y_min); e <= static_cast<int>(panel.decade_y_max);
       ++e) {
    const double y = panel.py(std::pow(10.0, e));
    s += "<line x1=\"" + number(left - 5) + "\" y1=\"" + number(y) + "\" x2=\"" + number(right) +
         "\" y2=\"" + number(y) + "\" stroke=\"#ccc\"/>\n";
    s += "<text x=\"" + number(left - 8) + "\" y=\"" + number(y + 4) + "\" text-anchor=\"end\">" +
         decadeLabel(e) + "</text>\n";
  }
  s += "<rect x=\"" + number(left) + "\" y=\"" + number(top) + "\" width=\"" +
       number(right - left) + "\" height=\"" + number(bottom - top) +
       "\" fill=\"none\" stroke=\"black\"/>\n";
  s += "<text x=\"" + number((left + right) / 2) + "\" y=\"" + number(kPanelHeight - 12) +
       "\" text-anchor=\"middle\">averaging time tau (s)</text>\n";
  s += "<text transform=\"translate(" + number(x0 + 18) + "," + number((top + bottom) / 2) +
       ") rotate(-90)\" text-anchor=\"middle\">Allan deviation (" + std::string(unit) +
       ")</text>\n";

  const double tau_min = std::pow(10.0, panel.decade_x_min);
  const double tau_max = std::pow(10.0, panel.decade_x_max);
  const double v_min = std::pow(10.0, panel.decade_y_min);
  const double v_max = std::pow(10.0, panel.decade_y_max);
  // Clip a fitted line value*(tau/tau_ref)^slope to the panel.
  auto slopeLine = [&](double value, double tau_ref, double slope, double from, double to,
                       const char* color) {
    std::vector<std::pair<double, double>> pts;
    for (int k = 0; k <= 20; ++k) {
      const double tau = from * std::pow(to / from, k / 20.0);
      const double v = value * scale * std::pow(tau / tau_ref, slope);
      if (v >= v_min && v <= v_max)
        pts.emplace_back(panel.px(tau), panel.py(v));
    }
    return pts.size() >= 2 ? polyline(pts, color, "stroke-width=\"1\" stroke-dasharray=\"6,4\"")
                           : std::string();
  };

  for (int i = 0; i < 3; ++i) {
    const AxisCharacterization& a = c.axes[static_cast<std::size_t>(first_axis + i)];
    const char* color = kColors[static_cast<std::size_t>(i)];
    std::vector<std::pair<double, double>> line, band_hi, band_lo;
    for (const AllanPoint& p : a.allan.points) {
      if (!(p.adev > 0.0))
        continue;
      line.emplace_back(panel.px(p.tau_s), panel.py(p.adev * scale));
      band_hi.emplace_back(panel.px(p.tau_s), panel.py(p.adev_high * scale));
      band_lo.emplace_back(panel.px(p.tau_s), panel.py(std::max(p.adev_low * scale, v_min)));
    }
    s += polyline(band_hi, color, "stroke-width=\"0.5\" stroke-opacity=\"0.4\"");
    s += polyline(band_lo, color, "stroke-width=\"0.5\" stroke-opacity=\"0.4\"");
    s += polyline(line, color, "stroke-width=\"2\"");
    const NoiseReadOff& n = a.noise;
    if (n.white.valid)
      s += slopeLine(n.white.value, 1.0, -0.5, tau_min,
                     n.bias_instability.valid ? n.bias_instability.tau_s * 3 : tau_max, color);
    if (n.bias_instability.valid)
      s += slopeLine(n.bias_instability.value * kBiasInstabilityFactor, 1.0, 0.0,
                     n.bias_instability.tau_s / 4, n.bias_instability.tau_s * 4, color);
    if (n.rate_random_walk.valid)
      s += slopeLine(n.rate_random_walk.value, 3.0, 0.5, n.bias_instability.tau_s / 3, tau_max,
                     color);
    // Legend entry.
    const double ly = top + 16 + 16 * i;
    s += "<line x1=\"" + number(right - 60) + "\" y1=\"" + number(ly - 4) + "\" x2=\"" +
         number(right - 40) + "\" y2=\"" + number(ly - 4) + "\" stroke=\"" + color +
         "\" stroke-width=\"2\"/>\n";
    s += "<text x=\"" + number(right - 35) + "\" y=\"" + number(ly) + "\">" + a.name + "</text>\n";
  }
  s += "</g>\n";
  return s;
}

}  // namespace

std::string allanPlotSvg(const Characterization& c) {
  if (!c.ok)
    return {};
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + number(2 * kPanelWidth) +
       "\" height=\"" + number(kPanelHeight) + "\" viewBox=\"0 0 " + number(2 * kPanelWidth) + " " +
       number(kPanelHeight) + "\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += drawPanel(c, 0, 0.0, "Gyroscopes (dashed: fitted -1/2, 0.664 B, +1/2)", "deg/h",
                 kRadToDeg * kSecondsPerHour);
  s += drawPanel(c, 3, kPanelWidth, "Accelerometers (dashed: fitted -1/2, 0.664 B, +1/2)", "ug",
                 1e6 / kStandardGravity_m_s2);
  s += "</svg>\n";
  return s;
}

}  // namespace sins::analysis
