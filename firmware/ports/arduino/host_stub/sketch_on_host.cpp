// The Arduino sketch as a host translation unit (an .ino is C++ with Arduino.h included).
#include "../sins_firmware/sins_firmware.ino"
