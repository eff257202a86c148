#include "core/analysis/orientation_error_svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/types/samples.hpp"

namespace sins::analysis {
namespace {

constexpr double kWidth = 960.0, kHeight = 420.0;
constexpr double kLeft = 64.0, kRight = 16.0, kTop = 40.0, kBottom = 48.0;
constexpr std::size_t kMaxPoints = 4000;  // per trace: one point per pixel column is plenty

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

/// A "nice" tick step (1, 2 or 5 x 10^k) for about n ticks over span.
double tickStep(double span, int n) {
  const double raw = span / n;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0})
    if (m * p >= raw)
      return m * p;
  return 10.0 * p;
}

}  // namespace

std::string orientationErrorSvg(const OrientationEvaluation& e, const std::vector<double>& t_s,
                                const std::string& title) {
  if (e.per_sample.empty() || e.per_sample.size() != t_s.size())
    return {};
  const double t0 = t_s.front(), t1 = std::max(t_s.back(), t_s.front() + 1e-3);
  double y_max = 1.0;
  for (const auto& a : e.per_sample)
    if (std::isfinite(a.total_rad))
      y_max = std::max(y_max, a.total_rad * kRadToDeg);
  const double y_step = tickStep(y_max, 5);
  y_max = std::ceil(y_max / y_step) * y_step;
  const double pw = kWidth - kLeft - kRight, ph = kHeight - kTop - kBottom;
  auto x = [&](double t) { return kLeft + (t - t0) / (t1 - t0) * pw; };
  auto y = [&](double deg) { return kTop + ph - std::min(deg, y_max) / y_max * ph; };

  std::string svg;
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kWidth) + "\" height=\"" +
         num(kHeight) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + num(kLeft) + "\" y=\"22\" font-size=\"15\">" + escape(title) + "</text>\n";
  for (const auto& phase : e.phases) {  // still phases shaded
    if (phase.moving)
      continue;
    svg += "<rect x=\"" + num(x(phase.t_start_s)) + "\" y=\"" + num(kTop) + "\" width=\"" +
           num(std::max(1.0, x(phase.t_end_s) - x(phase.t_start_s))) + "\" height=\"" + num(ph) +
           "\" fill=\"#e8e8e8\"/>\n";
  }
  for (double v = 0.0; v <= y_max + 1e-9; v += y_step) {
    svg += "<line x1=\"" + num(kLeft) + "\" x2=\"" + num(kLeft + pw) + "\" y1=\"" + num(y(v)) +
           "\" y2=\"" + num(y(v)) + "\" stroke=\"#cccccc\"/>\n";
    svg += "<text x=\"" + num(kLeft - 6) + "\" y=\"" + num(y(v) + 4) + "\" text-anchor=\"end\">" +
           num(v) + "</text>\n";
  }
  const double t_step = tickStep(t1 - t0, 10);
  for (double t = std::ceil(t0 / t_step) * t_step; t <= t1 + 1e-9; t += t_step) {
    svg += "<line x1=\"" + num(x(t)) + "\" x2=\"" + num(x(t)) + "\" y1=\"" + num(kTop + ph) +
           "\" y2=\"" + num(kTop + ph + 5) + "\" stroke=\"black\"/>\n";
    svg += "<text x=\"" + num(x(t)) + "\" y=\"" + num(kTop + ph + 18) +
           "\" text-anchor=\"middle\">" + num(t) + "</text>\n";
  }
  svg += "<text x=\"" + num(kLeft + pw / 2) + "\" y=\"" + num(kHeight - 8) +
         "\" text-anchor=\"middle\">time, s (still phases shaded)</text>\n";
  svg += "<text transform=\"translate(16," + num(kTop + ph / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">error, deg</text>\n";
  svg += "<rect x=\"" + num(kLeft) + "\" y=\"" + num(kTop) + "\" width=\"" + num(pw) +
         "\" height=\"" + num(ph) + "\" fill=\"none\" stroke=\"black\"/>\n";

  struct Trace {
    const char* name;
    const char* colour;
    double OrientationErrorAngles::*angle;
    double rmse_rad;
  };
  const Trace traces[] = {
      {"total", "#1f77b4", &OrientationErrorAngles::total_rad, e.moving.total_rad},
      {"heading", "#ff7f0e", &OrientationErrorAngles::heading_rad, e.moving.heading_rad},
      {"inclination", "#2ca02c", &OrientationErrorAngles::inclination_rad,
       e.moving.inclination_rad}};
  const std::size_t stride = std::max<std::size_t>(1, e.per_sample.size() / kMaxPoints);
  double legend_x = kLeft + 10;
  for (const Trace& tr : traces) {
    std::string path;
    bool pen_down = false;
    for (std::size_t i = 0; i < e.per_sample.size(); i += stride) {
      const double v = e.per_sample[i].*tr.angle;
      if (!std::isfinite(v)) {
        pen_down = false;
        continue;
      }
      path += (pen_down ? "L" : "M") + num(x(t_s[i])) + "," + num(y(v * kRadToDeg)) + " ";
      pen_down = true;
    }
    svg += "<path d=\"" + path + "\" fill=\"none\" stroke=\"" + tr.colour +
           "\" stroke-width=\"1\"/>\n";
    char label[96];
    std::snprintf(label, sizeof label, "%s (moving RMSE %.2f deg)", tr.name,
                  tr.rmse_rad * kRadToDeg);
    svg += "<line x1=\"" + num(legend_x) + "\" x2=\"" + num(legend_x + 18) + "\" y1=\"" +
           num(kTop + 14) + "\" y2=\"" + num(kTop + 14) + "\" stroke=\"" + tr.colour +
           "\" stroke-width=\"2\"/>\n";
    svg += "<text x=\"" + num(legend_x + 22) + "\" y=\"" + num(kTop + 18) + "\">" + label +
           "</text>\n";
    legend_x += 250;
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace sins::analysis
