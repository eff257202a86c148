/* Compiles sins_wire.h as strict C99 in every build, so the firmware header stays plain C. */
#include "io/wire/sins_wire.h"

/* One use, so the translation unit is not empty and the encoders are type-checked as C. */
size_t sins_wire_c99_check_encode(uint8_t* buf, size_t cap);
size_t sins_wire_c99_check_encode(uint8_t* buf, size_t cap) {
  sins_wire_imu_t s;
  memset(&s, 0, sizeof s);
  return sins_wire_encode_imu16(buf, cap, &s);
}
