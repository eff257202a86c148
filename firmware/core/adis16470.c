#include "adis16470.h"

static void transfer_word(adis16470_t* imu, uint16_t out, uint16_t* in) {
  uint8_t tx[2], rx[2];
  tx[0] = (uint8_t)(out >> 8);
  tx[1] = (uint8_t)(out & 0xFFu);
  imu->hal->spi_transfer(imu->hal->ctx, SINS_FW_SPI_IMU, tx, rx, 2);
  imu->hal->delay_us(imu->hal->ctx, ADIS16470_STALL_US);
  if (in)
    *in = (uint16_t)((rx[0] << 8) | rx[1]);
}

uint16_t adis16470_read_register(adis16470_t* imu, uint8_t address) {
  uint16_t value = 0;
  transfer_word(imu, (uint16_t)((address & 0x7Fu) << 8), NULL);
  transfer_word(imu, 0, &value); /* the answer comes with the next word */
  return value;
}

void adis16470_write_register(adis16470_t* imu, uint8_t address, uint16_t value) {
  transfer_word(imu, (uint16_t)(((ADIS16470_WRITE_BIT | address) << 8) | (value & 0xFFu)), NULL);
  transfer_word(imu, (uint16_t)(((ADIS16470_WRITE_BIT | (address + 1u)) << 8) | (value >> 8)),
                NULL);
}

adis16470_status_t adis16470_init(adis16470_t* imu, const sins_fw_hal_t* hal) {
  imu->hal = hal;
  imu->dec_rate = 0;
  imu->burst32 = 0;
  imu->failed_register = 0;
  imu->checksum_errors = 0;
  adis16470_write_register(imu, ADIS16470_REG_GLOB_CMD, ADIS16470_GLOB_CMD_SOFTWARE_RESET);
  hal->delay_us(hal->ctx, ADIS16470_RESET_US);
  imu->prod_id = adis16470_read_register(imu, ADIS16470_REG_PROD_ID);
  return imu->prod_id == SINS_WIRE_ADIS16470_PROD_ID ? ADIS16470_OK : ADIS16470_NOT_FOUND;
}

static int write_and_verify(adis16470_t* imu, uint8_t address, uint16_t value) {
  adis16470_write_register(imu, address, value);
  if (adis16470_read_register(imu, address) == value)
    return 1;
  imu->failed_register = address;
  return 0;
}

adis16470_status_t adis16470_configure(adis16470_t* imu, uint16_t dec_rate, int burst32,
                                       uint16_t filt_ctrl) {
  const uint16_t msc =
      (uint16_t)(ADIS16470_MSC_CTRL_DEFAULT | (burst32 ? ADIS16470_MSC_BURST32 : 0u));
  if (!write_and_verify(imu, ADIS16470_REG_DEC_RATE, dec_rate) ||
      !write_and_verify(imu, ADIS16470_REG_FILT_CTRL, filt_ctrl) ||
      !write_and_verify(imu, ADIS16470_REG_MSC_CTRL, msc))
    return ADIS16470_READBACK_ERROR;
  imu->dec_rate = dec_rate;
  imu->burst32 = burst32 ? 1 : 0;
  return ADIS16470_OK;
}

uint16_t adis16470_burst_checksum(const uint8_t* words_be, unsigned data_words) {
  uint16_t sum = 0;
  unsigned i;
  for (i = 0; i < 2u * data_words; ++i)
    sum = (uint16_t)(sum + words_be[i]);
  return sum;
}

static uint16_t word_at(const uint8_t* p, unsigned index) {
  return (uint16_t)((p[2u * index] << 8) | p[2u * index + 1u]);
}

adis16470_status_t adis16470_read_burst(adis16470_t* imu, sins_wire_imu_t* out) {
  /* Command word, then the burst words; the first word in is the answer to whatever came before. */
  uint8_t tx[2u + 2u * ADIS16470_BURST32_WORDS] = {0};
  uint8_t rx[sizeof tx];
  const unsigned words = imu->burst32 ? ADIS16470_BURST32_WORDS : ADIS16470_BURST16_WORDS;
  const uint8_t* w = rx + 2;
  int i;
  tx[0] = (uint8_t)(ADIS16470_BURST_CMD >> 8);
  tx[1] = (uint8_t)(ADIS16470_BURST_CMD & 0xFFu);
  imu->hal->spi_transfer(imu->hal->ctx, SINS_FW_SPI_IMU, tx, rx, 2u + 2u * words);
  imu->hal->delay_us(imu->hal->ctx, ADIS16470_STALL_US);
  if (adis16470_burst_checksum(w, words - 1u) != word_at(w, words - 1u)) {
    ++imu->checksum_errors;
    return ADIS16470_CHECKSUM_ERROR;
  }
  out->diag_stat = word_at(w, 0);
  if (imu->burst32) {
    for (i = 0; i < 3; ++i) {
      out->gyro[i] = (int32_t)(((uint32_t)word_at(w, 2u + 2u * (unsigned)i) << 16) |
                               word_at(w, 1u + 2u * (unsigned)i));
      out->accel[i] = (int32_t)(((uint32_t)word_at(w, 8u + 2u * (unsigned)i) << 16) |
                                word_at(w, 7u + 2u * (unsigned)i));
    }
    out->temp_out = (int16_t)word_at(w, 13);
    out->data_cntr = word_at(w, 14);
  } else {
    for (i = 0; i < 3; ++i) {
      out->gyro[i] = (int16_t)word_at(w, 1u + (unsigned)i);
      out->accel[i] = (int16_t)word_at(w, 4u + (unsigned)i);
    }
    out->temp_out = (int16_t)word_at(w, 7);
    out->data_cntr = word_at(w, 8);
  }
  return ADIS16470_OK;
}
