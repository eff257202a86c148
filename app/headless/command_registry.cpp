#include "app/headless/command_registry.hpp"

#include <QTextStream>

#include "app/headless/characterize_command.hpp"
#include "app/headless/headless.hpp"
#include "sins/version.hpp"

namespace sins::headless {
namespace {

int runVersion(const QStringList&) {
  QTextStream(stdout) << kAppName << " " << kVersion << "\n";
  return kExitOk;
}

}  // namespace

const std::vector<Command>& commands() {
  static const std::vector<Command> kCommands = {
      {QStringLiteral("version"), QStringLiteral("print the version"), runVersion},
      {QStringLiteral("characterize"),
       QStringLiteral("IMU noise, Allan deviation and tuning from a static capture"),
       runCharacterize},
  };
  return kCommands;
}

}  // namespace sins::headless
