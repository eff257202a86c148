#include "app/headless/command_support.hpp"

#include <QTextStream>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>

#include "app/headless/headless.hpp"

namespace sins::headless {

int fail(const QString& command, const QString& message) {
  QTextStream(stderr) << "sins-studio " << command << ": " << message << "\n";
  return kExitError;
}

int fail(const QString& command, const std::string& message) {
  return fail(command, QString::fromStdString(message));
}

std::optional<int> parseCommandLine(QCommandLineParser& parser, const QStringList& args,
                                    const QString& command, const QString& usage) {
  const QCommandLineOption help({QStringLiteral("h"), QStringLiteral("help")},
                                QStringLiteral("Show this help."));
  parser.addOption(help);
  if (!parser.parse(args))
    return fail(command, parser.errorText());
  if (parser.isSet(help)) {
    QTextStream(stdout) << "Usage: sins-studio --headless " << command << " " << usage << "\n"
                        << parser.helpText().section(QLatin1Char('\n'), 1);
    return kExitOk;
  }
  if (!parser.positionalArguments().isEmpty())
    return fail(command, QStringLiteral("unexpected argument '%1' (see --help)")
                             .arg(parser.positionalArguments().front()));
  return std::nullopt;
}

void appendFixed(std::string& out, double value, int decimals) {
  static constexpr double kPow10[] = {1.0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10};
  if (!std::isfinite(value)) {
    out += std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
    return;
  }
  decimals = std::clamp(decimals, 0, 10);
  const double scaled = std::abs(value) * kPow10[decimals];
  char buf[64];
  if (scaled >= 9.0e15) {  // beyond exact integers: let to_chars choose
    const auto r = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, r.ptr);
    return;
  }
  auto units = static_cast<std::uint64_t>(std::llround(scaled));
  const auto scale = static_cast<std::uint64_t>(kPow10[decimals]);
  const std::uint64_t whole = units / scale;
  std::uint64_t frac = units % scale;
  if (value < 0 && units != 0)
    out += '-';
  const auto r = std::to_chars(buf, buf + sizeof buf, whole);
  out.append(buf, r.ptr);
  if (decimals == 0)
    return;
  out += '.';
  char digits[16];
  for (int i = decimals - 1; i >= 0; --i) {
    digits[i] = static_cast<char>('0' + frac % 10);
    frac /= 10;
  }
  out.append(digits, static_cast<std::size_t>(decimals));
}

}  // namespace sins::headless
