/* Byte-at-a-time frame receiver for firmware (the device's side of the command link), C99, no
 * allocation: about 270 bytes of state. Same rules as the host decoder (docs/protocol.md,
 * "Receiver rules"): sync, version, length, CRC; after a bad candidate it resumes at the byte
 * after the false sync.
 *
 *   sins_wire_rx_t rx; sins_wire_rx_init(&rx);
 *   on each received byte b:
 *     if (sins_wire_rx_push(&rx, b)) {
 *       handle(sins_wire_rx_type(&rx), sins_wire_rx_payload(&rx), sins_wire_rx_length(&rx));
 *       sins_wire_rx_consume(&rx);
 *     }
 */
#ifndef SINS_WIRE_RX_H
#define SINS_WIRE_RX_H

#include "sins_wire.h" /* same folder: the three headers travel together */

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  uint8_t buf[SINS_WIRE_MAX_FRAME];
  size_t used;          /* bytes held */
  size_t frame_size;    /* > 0 while a complete, valid frame sits at buf[0] */
  uint32_t crc_errors;  /* candidates with a bad CRC */
  uint32_t bad_headers; /* false syncs: bad version or length */
  uint32_t dropped;     /* bytes discarded while searching */
} sins_wire_rx_t;

static inline void sins_wire_rx_init(sins_wire_rx_t* rx) {
  memset(rx, 0, sizeof *rx);
}

static inline void sins_wire_rx_drop_(sins_wire_rx_t* rx, size_t n) {
  memmove(rx->buf, rx->buf + n, rx->used - n);
  rx->used -= n;
  rx->dropped += (uint32_t)n;
}

/* Looks at the held bytes: 1 if a valid frame starts at buf[0], 0 if more bytes are needed. */
static inline int sins_wire_rx_scan_(sins_wire_rx_t* rx) {
  while (rx->used > 0) {
    size_t len, size;
    int expected;
    if (rx->buf[0] != SINS_WIRE_SYNC0 || (rx->used > 1 && rx->buf[1] != SINS_WIRE_SYNC1)) {
      sins_wire_rx_drop_(rx, 1);
      continue;
    }
    if (rx->used < SINS_WIRE_HEADER_SIZE)
      return 0;
    len = sins_get_u16le(rx->buf + 4);
    expected = sins_wire_payload_length(rx->buf[3]);
    if (rx->buf[2] != SINS_WIRE_VERSION || len > SINS_WIRE_MAX_PAYLOAD ||
        (expected >= 0 && len != (size_t)expected)) {
      ++rx->bad_headers;
      sins_wire_rx_drop_(rx, 1);
      continue;
    }
    size = SINS_WIRE_OVERHEAD + len;
    if (rx->used < size)
      return 0;
    if (sins_crc32(rx->buf, SINS_WIRE_HEADER_SIZE + len) !=
        sins_get_u32le(rx->buf + SINS_WIRE_HEADER_SIZE + len)) {
      ++rx->crc_errors;
      sins_wire_rx_drop_(rx, 1);
      continue;
    }
    rx->frame_size = size;
    return 1;
  }
  return 0;
}

/* Adds one byte; returns 1 when a complete valid frame is ready (call consume after handling
 * it, before the next push). */
static inline int sins_wire_rx_push(sins_wire_rx_t* rx, uint8_t byte) {
  if (rx->frame_size > 0)
    return 1; /* previous frame not consumed yet */
  rx->buf[rx->used++] = byte;
  return sins_wire_rx_scan_(rx);
}

static inline uint8_t sins_wire_rx_type(const sins_wire_rx_t* rx) {
  return rx->buf[3];
}
static inline uint16_t sins_wire_rx_length(const sins_wire_rx_t* rx) {
  return sins_get_u16le(rx->buf + 4);
}
static inline const uint8_t* sins_wire_rx_payload(const sins_wire_rx_t* rx) {
  return rx->buf + SINS_WIRE_HEADER_SIZE;
}

/* Releases the current frame; returns 1 if the bytes after it already form another frame. */
static inline int sins_wire_rx_consume(sins_wire_rx_t* rx) {
  size_t n = rx->frame_size;
  if (n == 0)
    return 0;
  memmove(rx->buf, rx->buf + n, rx->used - n);
  rx->used -= n;
  rx->frame_size = 0;
  return sins_wire_rx_scan_(rx);
}

#ifdef __cplusplus
}
#endif

#endif /* SINS_WIRE_RX_H */
