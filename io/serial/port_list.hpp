#pragma once
// Serial ports present on this machine, for the connection bar and `monitor --list-ports`.
#include <QList>
#include <QString>

namespace sins::io {

struct SerialPortDescription {
  QString port_name;    ///< e.g. "ttyUSB0"
  QString system_path;  ///< e.g. "/dev/ttyUSB0"
  QString description;  ///< from the USB descriptor when there is one
  QString manufacturer;
  int usb_vendor_id = -1;  ///< -1 when not a USB device
  int usb_product_id = -1;

  /// "ttyUSB0 — FT232R USB UART (0403:6001)".
  QString displayText() const;
};

QList<SerialPortDescription> availableSerialPorts();

}  // namespace sins::io
