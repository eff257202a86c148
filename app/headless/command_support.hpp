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

/// Most characters writeFixed writes for one value.
inline constexpr int kMaxFixedChars = 32;
/// Writes `value` at p with `decimals` (0-10) digits after the point, rounded half away from zero
/// (fast fixed-point formatting through std::to_chars for the integer part; NaN/Inf written as
/// nan/inf; magnitudes beyond 9e15 units fall back to to_chars' shortest round trip). Returns
/// the end; at most kMaxFixedChars characters.
char* writeFixed(char* p, double value, int decimals);
/// writeFixed appended to a string.
void appendFixed(std::string& out, double value, int decimals);

}  // namespace sins::headless
