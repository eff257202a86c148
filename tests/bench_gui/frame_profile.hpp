#pragma once
// Where the GUI thread's time goes in one frame: each plot's data update + paint + flush apart,
// the 3-D view, a one-pixel flush (the window composition alone) and a whole-window repaint.
// Wall time and GUI-thread CPU time per item, averaged over `rounds`; printed, never asserted.
namespace sins::ui {
class MainWindow;
}

namespace sins::benchgui {

void printFrameProfile(sins::ui::MainWindow& window, int rounds);

}  // namespace sins::benchgui
