/* Compiles sins_wire.h as strict C99 in every build, so the firmware header stays plain C. */
#include "io/wire/sins_wire.h"
#include "io/wire/sins_wire_rx.h"

/* One use, so the translation unit is not empty and the encoders are type-checked as C. */
size_t sins_wire_c99_check_encode(uint8_t* buf, size_t cap);
size_t sins_wire_c99_check_encode(uint8_t* buf, size_t cap) {
  sins_wire_imu_t s;
  memset(&s, 0, sizeof s);
  return sins_wire_encode_imu16(buf, cap, &s);
}

int sins_wire_c99_check_rx(const uint8_t* bytes, size_t n);
int sins_wire_c99_check_rx(const uint8_t* bytes, size_t n) {
  sins_wire_rx_t rx;
  size_t i;
  int frames = 0;
  sins_wire_rx_init(&rx);
  for (i = 0; i < n; ++i) {
    if (sins_wire_rx_push(&rx, bytes[i])) {
      do {
        ++frames;
      } while (sins_wire_rx_consume(&rx));
    }
  }
  return frames;
}
