/* The reference firmware on QEMU's mps2-an386 (Cortex-M4): the stream on UART0, a console on
 * UART1. QEMU has no ADIS16470 or RM3100, so this board's SPI is served by the register-level
 * models (firmware/models), fed from the simulator's motion; everything else is the firmware as
 * it runs on hardware. The console prints, once a second, the frames sent so far (a host checks
 * them against what it decoded). */
#include "motion_feed.h"
#include "mps2_an386.h"
#include "sins_fw.h"

static sensor_board_t g_board;
static motion_feed_t g_motion;
static sins_fw_t g_fw;
static uint8_t g_flash[SINS_WIRE_MAX_FRAME]; /* RAM stands in for a flash page */
static size_t g_flash_used;

/* ---- Clock: TIMER1 free-running at 25 MHz, extended to a microsecond count ---- */

static uint32_t g_last_ticks_value = 0xFFFFFFFFu;
static uint32_t g_us, g_tick_rest;

static uint32_t board_micros(void* ctx) {
  const uint32_t value = TIMER1->value;
  const uint32_t ticks = g_last_ticks_value - value + g_tick_rest; /* counts down */
  (void)ctx;
  g_last_ticks_value = value;
  g_us += ticks / (MPS2_SYSCLK_HZ / 1000000u);
  g_tick_rest = ticks % (MPS2_SYSCLK_HZ / 1000000u);
  return g_us;
}

static void board_delay_us(void* ctx, uint32_t us) {
  const uint32_t start = board_micros(ctx);
  while (board_micros(ctx) - start < us) {
  }
}

/* ---- SPI: the sensor models on the chip selects ---- */

static void board_spi(void* ctx, sins_fw_spi_device_t device, const uint8_t* tx, uint8_t* rx,
                      size_t n) {
  (void)ctx;
  sensor_board_spi(&g_board, device, tx, rx, n);
}

static int board_mag_drdy(void* ctx) {
  (void)ctx;
  return sensor_board_mag_drdy(&g_board);
}

/* ---- UART0: the stream ---- */

static size_t board_uart_write(void* ctx, const uint8_t* data, size_t n) {
  size_t i = 0;
  (void)ctx;
  while (i < n && !(UART0->state & UART_STATE_TX_FULL))
    UART0->data = data[i++];
  return i;
}

static size_t board_uart_read(void* ctx, uint8_t* data, size_t cap) {
  size_t n = 0;
  (void)ctx;
  while (n < cap && (UART0->state & UART_STATE_RX_FULL))
    data[n++] = (uint8_t)UART0->data;
  return n;
}

static int board_store(void* ctx, const uint8_t* data, size_t n) {
  (void)ctx;
  if (n > sizeof g_flash)
    return -1;
  memcpy(g_flash, data, n);
  g_flash_used = n;
  return 0;
}

static int board_load(void* ctx, uint8_t* data, size_t n) {
  (void)ctx;
  if (n != g_flash_used)
    return -1;
  memcpy(data, g_flash, n);
  return 0;
}

/* ---- Console (UART1) ---- */

static void console_put(const char* s) {
  for (; *s; ++s) {
    while (UART1->state & UART_STATE_TX_FULL) {
    }
    UART1->data = (uint8_t)*s;
  }
}

static void console_field(const char* name, uint32_t v) {
  char digits[11];
  int n = 0;
  console_put(" ");
  console_put(name);
  console_put("=");
  do {
    digits[n++] = (char)('0' + v % 10u);
    v /= 10u;
  } while (v > 0);
  while (n > 0) {
    const char c[2] = {digits[--n], 0};
    console_put(c);
  }
}

static void console_stats(const sins_fw_t* fw, uint32_t t_us) {
  const sins_fw_stats_t* s = &fw->stats;
  console_put("stats");
  console_field("t_us", t_us);
  console_field("last_sample_t_us", s->last_sample_t_us);
  console_field("imu", s->imu_frames);
  console_field("mag", s->mag_frames);
  console_field("info", s->info_frames);
  console_field("ack", s->ack_frames);
  console_field("cal", s->calibration_frames);
  console_field("dropped", s->tx_dropped);
  console_field("missed", s->missed_samples);
  console_field("checksum", s->burst_checksum_errors);
  console_field("stalls", s->drdy_timeouts);
  console_field("commands", s->commands);
  console_field("rx_crc", s->rx_crc_errors);
  console_put("\n");
}

/* ---- Interrupts: they only wake the loop from WFI ---- */

void timer0_irq_handler(void) {
  TIMER0->intstatus = 1u;
}

void uart0_rx_irq_handler(void) {
  UART0->intstatus = UART_INT_RX;
}

int main(void) {
  static const sins_fw_hal_t hal = {0,
                                    board_spi,
                                    board_mag_drdy,
                                    board_micros,
                                    board_delay_us,
                                    board_uart_write,
                                    board_uart_read,
                                    board_store,
                                    board_load};
  sins_fw_config_t config;
  sensor_feed_t feed;
  uint32_t next_stats_us;

  TIMER1->reload = 0xFFFFFFFFu;
  TIMER1->value = 0xFFFFFFFFu;
  TIMER1->ctrl = TIMER_CTRL_EN;
  UART0->bauddiv = MPS2_SYSCLK_HZ / 921600u;
  UART0->ctrl = UART_CTRL_TX_EN | UART_CTRL_RX_EN | UART_CTRL_RX_IRQ;
  UART1->bauddiv = MPS2_SYSCLK_HZ / 115200u;
  UART1->ctrl = UART_CTRL_TX_EN;
  TIMER0->reload = MPS2_SYSCLK_HZ / 2000u - 1u; /* wake at the sensor's 2000 SPS */
  TIMER0->ctrl = TIMER_CTRL_EN | TIMER_CTRL_IRQ;
  NVIC_ISER0 = (1u << IRQ_TIMER0) | (1u << IRQ_UART0_RX);

  motion_feed_init(&g_motion, (const uint8_t*)MOTION_ADDR, MOTION_MAX_BYTES);
  feed = motion_feed_callbacks(&g_motion);
  sensor_board_init(&g_board, &feed, board_micros(0));
  console_put("sins-fw mps2-an386: sensor time 0 at");
  console_field("t_us", g_board.start_us);
  console_put("\n");

  sins_fw_default_config(&config);
  config.device_serial = 0x00AB0386u;
  /* 200 Hz IMU32: an emulated CPU on a busy CI machine cannot be trusted to serve 2000 Hz. */
  config.dec_rate = 9;
  config.imu32 = 1;
  sins_fw_init(&g_fw, &hal, &config);
  console_put("sins-fw: flags");
  console_field("value", g_fw.flags);
  console_put("\n");

  next_stats_us = board_micros(0) + 1000000u;
  for (;;) {
    uint32_t edge_us = 0;
    const uint32_t now = board_micros(0);
    if (sensor_board_advance(&g_board, now, &edge_us) > 0)
      sins_fw_imu_data_ready(&g_fw, edge_us);
    sins_fw_poll(&g_fw);
    if ((int32_t)(now - next_stats_us) >= 0) {
      console_stats(&g_fw, now);
      next_stats_us += 1000000u;
    }
#ifndef SINS_PORT_SPIN
    if (!(UART0->state & UART_STATE_RX_FULL))
      __asm volatile("wfi");
#endif
  }
}
