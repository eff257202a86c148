# sins_wire: the byte-level wire format (C99 header for firmware) and the plain C++ decoders.
# No Qt: the simulator, the fuzzers and sins_core-only builds use it.
file(GLOB_RECURSE SINS_WIRE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(sins_wire STATIC ${SINS_WIRE_SOURCES})
sins_target_options(sins_wire)
target_include_directories(sins_wire PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sins_wire PUBLIC sins_core)
# The firmware header must stay C99: this file includes it as strict C.
set_source_files_properties(sins_wire_c99_check.c PROPERTIES COMPILE_OPTIONS "-std=c99")
set_target_properties(sins_wire PROPERTIES C_EXTENSIONS OFF)
