# lupdate scans the GUI sources for tr() strings (target update_translations rewrites the .ts
# files); lrelease turns the .ts files into .qm files that are compiled into fabricqa_ui as Qt
# resources under :/i18n, so the build tree and the installed program find them the same way.
set(FABRICQA_TS_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/fabricqa_de.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/fabricqa_zh_CN.ts)
# Every ui/ module (viewer, calib, models, ...) is scanned, not only fabricqa_ui's own list, so a
# new module's strings cannot be missed.
file(GLOB_RECURSE FABRICQA_UI_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ui/*.h)
file(GLOB_RECURSE FABRICQA_UI_ALL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ui/*.cpp)
qt_add_translations(fabricqa_ui
  TS_FILES ${FABRICQA_TS_FILES}
  SOURCES ${FABRICQA_UI_ALL_SOURCES} ${FABRICQA_UI_HEADERS} ${PROJECT_SOURCE_DIR}/app/gui/main.cpp
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations none)
