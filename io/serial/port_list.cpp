#include "io/serial/port_list.hpp"

#include <QSerialPortInfo>

namespace sins::io {

QString SerialPortDescription::displayText() const {
  QString text = port_name;
  if (!description.isEmpty())
    text += QStringLiteral(" \u2014 ") + description;
  if (usb_vendor_id >= 0 && usb_product_id >= 0) {
    text += QStringLiteral(" (%1:%2)")
                .arg(usb_vendor_id, 4, 16, QLatin1Char('0'))
                .arg(usb_product_id, 4, 16, QLatin1Char('0'));
  }
  return text;
}

QList<SerialPortDescription> availableSerialPorts() {
  QList<SerialPortDescription> ports;
  for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
    SerialPortDescription d;
    d.port_name = info.portName();
    d.system_path = info.systemLocation();
    d.description = info.description();
    d.manufacturer = info.manufacturer();
    if (info.hasVendorIdentifier())
      d.usb_vendor_id = info.vendorIdentifier();
    if (info.hasProductIdentifier())
      d.usb_product_id = info.productIdentifier();
    ports.push_back(d);
  }
  return ports;
}

}  // namespace sins::io
