# sins_core: plain C++20 + Eigen. Never include or link Qt here (a CI step builds it without Qt).
# Each module lives in its own folder (math, sim, calib, ahrs, dr, analysis, ...); every .cpp
# below this folder is part of the library.
file(GLOB_RECURSE SINS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sins_core STATIC ${SINS_CORE_SOURCES})
sins_target_options(sins_core)
# Includes are written from the repository root: #include "core/math/rotation.hpp".
target_include_directories(sins_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sins_core PUBLIC Eigen3::Eigen sins_version)
