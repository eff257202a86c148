# sins_io: everything Qt-side between the device and the estimators (serial port, files,
# recording, replay). Byte-level decoding lives in io/wire (plain C++, fuzzable).
# Headers are listed too so that AUTOMOC sees every Q_OBJECT header, also in incremental builds.
file(GLOB_RECURSE SINS_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
list(FILTER SINS_IO_SOURCES EXCLUDE REGEX "/io/wire/")
add_library(sins_io STATIC ${SINS_IO_SOURCES})
sins_target_options(sins_io)
target_include_directories(sins_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sins_io PUBLIC sins_core sins_wire Qt6::Core Qt6::SerialPort)
