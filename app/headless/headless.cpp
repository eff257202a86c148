#include "app/headless/headless.hpp"

#include <QTextStream>

#include <functional>
#include <vector>

#include "app/headless/command_registry.hpp"

namespace sins::headless {

QString commandsHelp() {
  QString text = QStringLiteral("Headless commands:\n");
  for (const Command& c : commands()) {
    text += QStringLiteral("  %1  %2\n").arg(c.name.leftJustified(12), c.summary);
  }
  text +=
      QStringLiteral("Run 'sins-studio --headless <command> --help' for a command's options.\n");
  return text;
}

int run(const QStringList& args) {
  QTextStream err(stderr);
  if (args.isEmpty()) {
    err << "sins-studio: --headless needs a command\n" << commandsHelp();
    return kExitError;
  }
  const QString& name = args.front();
  for (const Command& c : commands()) {
    if (c.name == name)
      return c.run(args);
  }
  err << "sins-studio: unknown headless command '" << name << "'\n" << commandsHelp();
  return kExitError;
}

}  // namespace sins::headless
