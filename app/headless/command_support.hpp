#pragma once
// Shared plumbing of the headless commands: the option parser with --help and one-line errors on
// stderr. Output files: io::OutputTransaction (io/file), all or nothing.
#include <QCommandLineParser>
#include <QString>
#include <QStringList>

#include <optional>
#include <string>
#include <string_view>

namespace sins::headless {

/// Prints "sins-studio <command>: <message>" on stderr and returns kExitError.
int fail(const QString& command, const QString& message);
int fail(const QString& command, const std::string& message);

/// Parses args (command name first) with a -h/--help option added. Returns an exit code when the
/// command must stop now (help printed: 0; bad arguments: 1 with the message), else nullopt.
/// `usage` is the first help line ("--input FILE --out FILE [...]").
std::optional<int> parseCommandLine(QCommandLineParser& parser, const QStringList& args,
                                    const QString& command, const QString& usage);

/// Appends `value` with `decimals` digits after the point (fast fixed-point formatting; NaN/Inf
/// written as nan/inf; large magnitudes fall back to exponent notation).
void appendFixed(std::string& out, double value, int decimals);

}  // namespace sins::headless
