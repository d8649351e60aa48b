# Desktop integration and the Debian package (cpack -G DEB).
install(FILES fabricqa.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES io.github.fabricqa.FabricQA.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/fabricqa.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

set(CPACK_PACKAGE_NAME fabricqa)
set(CPACK_PACKAGE_VENDOR "FabricQA")
set(CPACK_PACKAGE_CONTACT "FabricQA developers <dev@fabricqa.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "3D grading workstation for fabric wrinkling and pilling")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://fabricqa.invalid")
# The runtime libraries are found by dpkg-shlibdeps from what the binaries actually link.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# A CJK font for the Chinese interface; Mesa for the 3D viewer without a GPU driver.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-qpa-plugins, libgl1-mesa-dri, fonts-noto-cjk | fonts-wqy-microhei")
set(CPACK_STRIP_FILES ON)
include(CPack)
