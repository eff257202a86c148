/* The magnetometer calibration as one record in the HAL's persistent storage: magic, the twelve
 * floats (little endian, as on the wire) and a CRC-32, so a blank or torn record is detected. */
#ifndef SINS_FW_CALIBRATION_STORE_H
#define SINS_FW_CALIBRATION_STORE_H

#include "sins_fw_hal.h"
#include "sins_wire.h"

#ifdef __cplusplus
extern "C" {
#endif

#define SINS_FW_CAL_RECORD_SIZE 56u /* magic 4 + 12 floats 48 + CRC 4 */

/* Writes the record and reads it back: 1 if the store holds exactly it, 0 on a storage error. */
int sins_fw_calibration_save(const sins_fw_hal_t* hal, const sins_wire_calibration_t* cal);
/* 1 and *cal filled when a valid record is stored, 0 (and identity / zero) otherwise. */
int sins_fw_calibration_load(const sins_fw_hal_t* hal, sins_wire_calibration_t* cal);
void sins_fw_calibration_identity(sins_wire_calibration_t* cal);

#ifdef __cplusplus
}
#endif

#endif /* SINS_FW_CALIBRATION_STORE_H */
