# sins_ui: widgets, plots (behind ui/plot's adapter) and OpenGL views.
# Headers are listed too so that AUTOMOC sees every Q_OBJECT header, also in incremental builds.
file(GLOB_RECURSE SINS_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
add_library(sins_ui STATIC ${SINS_UI_SOURCES})
sins_target_options(sins_ui)
target_include_directories(sins_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sins_ui PUBLIC sins_io Qt6::Widgets Qt6::OpenGLWidgets Qt6::Svg)
