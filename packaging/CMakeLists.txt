# Debian package (CPack DEB). The packaging issue completes the desktop integration.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME sins-studio)
set(CPACK_PACKAGE_VENDOR "SINS Studio developers")
set(CPACK_PACKAGE_CONTACT "SINS Studio developers <sins-studio@example.invalid>")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
include(CPack)
