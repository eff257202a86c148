#include "io/serial/port_list.hpp"

#include <gtest/gtest.h>

namespace {

TEST(SerialPortDescription, DisplayTextNamesPortDescriptionAndUsbIds) {
  sins::io::SerialPortDescription d;
  d.port_name = QStringLiteral("ttyUSB0");
  d.description = QStringLiteral("FT232R USB UART");
  d.usb_vendor_id = 0x0403;
  d.usb_product_id = 0x6001;
  EXPECT_EQ(d.displayText().toStdString(), "ttyUSB0 \u2014 FT232R USB UART (0403:6001)");
  d.usb_vendor_id = -1;
  d.description.clear();
  EXPECT_EQ(d.displayText().toStdString(), "ttyUSB0");
}

}  // namespace
