# sins-sim: the sensor simulator as a command-line tool. Plain C++ (no Qt).
file(GLOB SINS_SIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sins-sim ${SINS_SIM_APP_SOURCES})
sins_target_options(sins-sim)
target_link_libraries(sins-sim PRIVATE sins_core sins_wire)
install(TARGETS sins-sim RUNTIME DESTINATION bin)
