#include "ui/model/link_status.hpp"

namespace sins::ui {

const char* connectionStateText(ConnectionState state) {
  switch (state) {
    case ConnectionState::kDisconnected:
      return "Disconnected";
    case ConnectionState::kConnecting:
      return "Connecting…";
    case ConnectionState::kConnected:
      return "Connected";
    case ConnectionState::kReconnecting:
      return "Reconnecting…";
    case ConnectionState::kStalled:
      return "Stalled: no data";
    case ConnectionState::kReplaying:
      return "Replaying";
    case ConnectionState::kError:
      return "Error";
  }
  return "Unknown";
}

}  // namespace sins::ui
