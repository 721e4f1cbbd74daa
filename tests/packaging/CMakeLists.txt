# Packaging checks (label `packaging`): the translations are complete, the .ugproj MIME
# type matches projects and only projects, and the DEB installs, runs and removes cleanly.
find_package(Python3 COMPONENTS Interpreter)

# lupdate over the sources into a copy of each .ts: nothing unfinished, vanished or obsolete,
# and every translation keeps the source's %1..%n and markup.
add_test(NAME tst_translations_complete
    COMMAND ${CMAKE_COMMAND} -E env
        LUPDATE=$<TARGET_FILE:Qt6::lupdate> PYTHON=${Python3_EXECUTABLE}
        bash ${CMAKE_CURRENT_SOURCE_DIR}/check_translations.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(tst_translations_complete PROPERTIES LABELS "packaging" TIMEOUT 120)

# The shared-mime-info type, through QMimeDatabase on a database built from our XML.
ug_add_test(NAME tst_mimetype SOURCES tst_mimetype.cpp LIBS Qt6::Core LABELS packaging TIMEOUT 60)
target_compile_definitions(tst_mimetype PRIVATE
    UG_MIME_XML="${PROJECT_SOURCE_DIR}/packaging/underglass-mime.xml")

# cpack -G DEB, lintian, dpkg -i, the installed CLI on the demo, desktop-file-validate,
# appstreamcli validate, dpkg -r. Needs root and dpkg (CI); skipped otherwise.
add_test(NAME tst_deb_install
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.sh ${CMAKE_BINARY_DIR} ${PROJECT_VERSION})
set_tests_properties(tst_deb_install PROPERTIES LABELS "packaging" TIMEOUT 300 SKIP_RETURN_CODE 77
    RUN_SERIAL ON)
