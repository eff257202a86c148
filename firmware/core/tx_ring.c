#include "tx_ring.h"

void sins_fw_tx_ring_init(sins_fw_tx_ring_t* ring) {
  ring->head = ring->tail = ring->used = 0;
}

int sins_fw_tx_ring_put(sins_fw_tx_ring_t* ring, const uint8_t* data, size_t n) {
  size_t i;
  if (n > SINS_FW_TX_RING_SIZE - ring->used)
    return 0;
  for (i = 0; i < n; ++i) {
    ring->buf[ring->head] = data[i];
    ring->head = (ring->head + 1u) % SINS_FW_TX_RING_SIZE;
  }
  ring->used += n;
  return 1;
}

void sins_fw_tx_ring_drain(sins_fw_tx_ring_t* ring, const sins_fw_hal_t* hal) {
  while (ring->used > 0) {
    const size_t contiguous = SINS_FW_TX_RING_SIZE - ring->tail;
    const size_t chunk = ring->used < contiguous ? ring->used : contiguous;
    const size_t taken = hal->uart_write(hal->ctx, ring->buf + ring->tail, chunk);
    if (taken == 0)
      return;
    ring->tail = (ring->tail + taken) % SINS_FW_TX_RING_SIZE;
    ring->used -= taken;
  }
}
