// sins-sim: simulated ADIS16470 + RM3100 device. The scenarios arrive with the simulator issue;
// until then this prints its usage.
#include <cstdio>
#include <cstring>

#include "sins/version.hpp"

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--version") == 0) {
      std::printf("sins-sim %s\n", sins::kVersion);
      return 0;
    }
  }
  std::printf(
      "usage: sins-sim [--list] [--scenario NAME] [--seed N] [--out FILE] [--pty] [--realtime X]\n"
      "Simulated ADIS16470 IMU + RM3100 magnetometer with ground truth.\n");
  return argc > 1 ? 1 : 0;
}
