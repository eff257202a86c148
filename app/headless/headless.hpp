#pragma once
// `sins-studio --headless <command> ...`: the GUI's pipeline from the command line.
// Exit codes: 0 success, 1 error (one line on stderr), 2 quality check failed.
#include <QStringList>

namespace sins::headless {

inline constexpr int kExitOk = 0;
inline constexpr int kExitError = 1;
inline constexpr int kExitQualityFailed = 2;

/// Runs one headless command. `args` holds the command name first, then its options.
/// Needs a QCoreApplication (never a QGuiApplication: no display is touched).
int run(const QStringList& args);

/// The list of commands with a one-line summary each, for --help.
QString commandsHelp();

}  // namespace sins::headless
