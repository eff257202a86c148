#include "calibration_store.h"

static const uint8_t kMagic[4] = {'S', 'C', 'A', 'L'};

/* The record's floats sit where a CALIBRATION payload has them (offset 4): the wire header's
 * field helpers serve both. */
static void encode(const sins_wire_calibration_t* cal, uint8_t* rec) {
  memcpy(rec, kMagic, 4);
  sins_wire_put_calibration_(rec + 4, cal);
  sins_put_u32le(rec + 52, sins_crc32(rec, 52));
}

void sins_fw_calibration_identity(sins_wire_calibration_t* cal) {
  int i;
  for (i = 0; i < 3; ++i)
    cal->hard_iron_uT[i] = 0.0f;
  for (i = 0; i < 9; ++i)
    cal->soft_iron[i] = (i % 4 == 0) ? 1.0f : 0.0f;
}

int sins_fw_calibration_save(const sins_fw_hal_t* hal, const sins_wire_calibration_t* cal) {
  uint8_t rec[SINS_FW_CAL_RECORD_SIZE], back[SINS_FW_CAL_RECORD_SIZE];
  encode(cal, rec);
  if (hal->store(hal->ctx, rec, sizeof rec) != 0 || hal->load(hal->ctx, back, sizeof back) != 0)
    return 0;
  return memcmp(rec, back, sizeof rec) == 0;
}

int sins_fw_calibration_load(const sins_fw_hal_t* hal, sins_wire_calibration_t* cal) {
  uint8_t rec[SINS_FW_CAL_RECORD_SIZE];
  sins_fw_calibration_identity(cal);
  if (hal->load(hal->ctx, rec, sizeof rec) != 0 || memcmp(rec, kMagic, 4) != 0 ||
      sins_get_u32le(rec + 52) != sins_crc32(rec, 52))
    return 0;
  sins_wire_parse_calibration_body(rec, cal);
  return 1;
}
