/* UART transmit ring: whole frames in, bytes out to the HAL as fast as the UART takes them. A
 * frame that does not fit is refused whole (counted by the caller), never sent in part. */
#ifndef SINS_FW_TX_RING_H
#define SINS_FW_TX_RING_H

#include "sins_fw_hal.h"

#ifdef __cplusplus
extern "C" {
#endif

/* 4 KiB: 60 ms of the 2000 Hz IMU16 + MAG stream, enough to ride out a slow host read. */
#define SINS_FW_TX_RING_SIZE 4096u

typedef struct {
  uint8_t buf[SINS_FW_TX_RING_SIZE];
  size_t head; /* next byte to write */
  size_t tail; /* next byte to send */
  size_t used;
} sins_fw_tx_ring_t;

void sins_fw_tx_ring_init(sins_fw_tx_ring_t* ring);
/* 1 if the n bytes were queued, 0 (nothing queued) if they do not fit. */
int sins_fw_tx_ring_put(sins_fw_tx_ring_t* ring, const uint8_t* data, size_t n);
/* Hands queued bytes to hal->uart_write until it takes no more. */
void sins_fw_tx_ring_drain(sins_fw_tx_ring_t* ring, const sins_fw_hal_t* hal);

#ifdef __cplusplus
}
#endif

#endif /* SINS_FW_TX_RING_H */
