# resources: profiles.qrc (storage: the default machine profile), ui.qrc (ui: icons, help
# pages), and the translations of every user-visible string of the window (ui, core, app).
#
#   cmake --build build --target update_translations   # lupdate: refresh translations/*.ts
#   (the .qm files are made by lrelease at every build and compiled into hybridcal_ui as :/i18n)
file(GLOB_RECURSE hybridcal_translated_sources CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/ui/*.cpp ${CMAKE_SOURCE_DIR}/ui/*.h
  ${CMAKE_SOURCE_DIR}/core/*.cpp ${CMAKE_SOURCE_DIR}/core/*.h
  ${CMAKE_SOURCE_DIR}/app/*.cpp ${CMAKE_SOURCE_DIR}/app/*.h
  # no translatable strings there, but lupdate must know their namespaces and classes
  ${CMAKE_SOURCE_DIR}/model/*.h ${CMAKE_SOURCE_DIR}/solver/*.h ${CMAKE_SOURCE_DIR}/storage/*.h)
qt_add_translations(hybridcal_ui
  TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/translations/hybridcal_de.ts
  SOURCES ${hybridcal_translated_sources}
  INCLUDE_DIRECTORIES ${CMAKE_SOURCE_DIR}
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations none)

# English needs only the plural forms of its %n strings ("1 pose", "2 poses"): hybridcal_en.ts
# holds just those (lupdate -pluralonly), compiled into :/i18n beside the German .qm.
set(hybridcal_en_ts ${CMAKE_CURRENT_SOURCE_DIR}/translations/hybridcal_en.ts)
qt_add_lupdate(hybridcal_ui_en
  TS_FILES ${hybridcal_en_ts}
  SOURCES ${hybridcal_translated_sources}
  INCLUDE_DIRECTORIES ${CMAKE_SOURCE_DIR}
  OPTIONS -no-obsolete -locations none -pluralonly)
qt_add_translation(hybridcal_en_qm ${hybridcal_en_ts})
qt_add_resources(hybridcal_ui hybridcal_ui_translations_en
  PREFIX /i18n
  BASE ${CMAKE_CURRENT_BINARY_DIR}
  FILES ${hybridcal_en_qm})
