#pragma once
#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

namespace sins::headless {

/// One headless command: its name, a one-line summary and its entry point, which receives the
/// command name followed by the command's own arguments.
struct Command {
  QString name;
  QString summary;
  std::function<int(const QStringList& args)> run;
};

/// Every headless command, in the order --help lists them.
const std::vector<Command>& commands();

}  // namespace sins::headless
