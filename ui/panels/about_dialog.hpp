#pragma once
// Help > About: name, version (from sins/version.hpp), Qt version and what the program does.
class QWidget;
class QString;

namespace sins::ui {

QString aboutText();
void showAboutDialog(QWidget* parent);

}  // namespace sins::ui
