# The reference firmware built for the host: the portable core (sins_firmware) and the
# register-level sensor models (sins_sensor_models) that the tests drive it with. The same C
# files are cross-compiled for the Cortex-M4 port (ports/qemu-mps2-an386/Makefile).
# Strict C99 with the project's warnings and sanitizers (sins_target_options).
function(sins_firmware_c_target target)
  sins_target_options(${target})
  set_target_properties(${target} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
endfunction()

file(GLOB SINS_FIRMWARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.c)
add_library(sins_firmware STATIC ${SINS_FIRMWARE_SOURCES})
sins_firmware_c_target(sins_firmware)
target_include_directories(sins_firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core
                                                ${PROJECT_SOURCE_DIR}/io/wire)

file(GLOB SINS_SENSOR_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/*.c)
add_library(sins_sensor_models STATIC ${SINS_SENSOR_MODEL_SOURCES})
sins_firmware_c_target(sins_sensor_models)
target_include_directories(sins_sensor_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/models)
target_link_libraries(sins_sensor_models PUBLIC sins_firmware)

# The Arduino sketch compiled and run on the host against a minimal Arduino API stub whose pins
# and SPI bus lead to the sensor models (tests/firmware/firmware_arduino_test.cpp).
add_library(sins_arduino_sketch STATIC ports/arduino/host_stub/sketch_on_host.cpp
                                       ports/arduino/host_stub/arduino_stub.cpp)
sins_target_options(sins_arduino_sketch)
target_include_directories(sins_arduino_sketch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ports/arduino/host_stub)
target_link_libraries(sins_arduino_sketch PUBLIC sins_sensor_models)
