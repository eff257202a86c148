// sins-studio entry point. With --headless it runs a command-line pipeline on a QCoreApplication
// (no display, no widgets platform); otherwise it opens the main window.
#include <QApplication>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTextStream>

#include <memory>

#include "app/headless/headless.hpp"
#include "sins/version.hpp"
#include "ui/main_window.hpp"

namespace {

QStringList argumentsOf(int argc, char** argv) {
  QStringList args;
  for (int i = 0; i < argc; ++i)
    args << QString::fromLocal8Bit(argv[i]);
  return args;
}

// Everything after --headless belongs to the headless command.
int indexOfHeadless(const QStringList& args) {
  for (int i = 1; i < args.size(); ++i) {
    if (args[i] == QStringLiteral("--headless"))
      return i;
    if (args[i] == QStringLiteral("--"))
      break;
  }
  return -1;
}

void describeOptions(QCommandLineParser& parser) {
  parser.setApplicationDescription(QStringLiteral(
      "Calibrate and monitor an ADIS16470 + RM3100 strapdown inertial navigation system."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addOption({QStringLiteral("headless"),
                    QStringLiteral("Run <command> without a display; see 'commands' below.")});
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication::setApplicationName(QStringLiteral("sins-studio"));
  QCoreApplication::setOrganizationName(QStringLiteral("SINS Studio"));
  QCoreApplication::setApplicationVersion(QString::fromUtf8(sins::kVersion));

  const QStringList args = argumentsOf(argc, argv);
  const int headless_at = indexOfHeadless(args);
  if (headless_at >= 0) {
    QCoreApplication app(argc, argv);
    QStringList rest = args.mid(headless_at + 1);
    if (rest.isEmpty() || rest.front() == QStringLiteral("--help") ||
        rest.front() == QStringLiteral("-h")) {
      QTextStream(stdout) << "usage: sins-studio --headless <command> [options]\n"
                          << sins::headless::commandsHelp();
      return rest.isEmpty() ? sins::headless::kExitError : sins::headless::kExitOk;
    }
    if (rest.front() == QStringLiteral("--version"))
      rest.front() = QStringLiteral("version");
    return sins::headless::run(rest);
  }

  // Parse before creating the QApplication so --help and --version work with no display.
  QCommandLineParser parser;
  describeOptions(parser);
  if (!parser.parse(args)) {
    QTextStream(stderr) << "sins-studio: " << parser.errorText() << "\n";
    return 1;
  }
  if (parser.isSet(QStringLiteral("version"))) {
    QTextStream(stdout) << sins::kAppName << " " << sins::kVersion << "\n";
    return 0;
  }
  if (parser.isSet(QStringLiteral("help"))) {
    QString help = parser.helpText();
    help.replace(QStringLiteral("<executable_name>"), QStringLiteral("sins-studio"));
    QTextStream(stdout) << help << "\n" << sins::headless::commandsHelp();
    return 0;
  }

  QApplication app(argc, argv);
  sins::ui::MainWindow window;
  window.show();
  return app.exec();
}
