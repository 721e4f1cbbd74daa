ug_add_test(NAME tst_export SOURCES tst_export.cpp LIBS ug::core PkgConfig::OIIO LABELS export TIMEOUT 600)
target_compile_definitions(tst_export PRIVATE UG_CLI="$<TARGET_FILE:underglass-cli>"
                                             UG_TEST_SESSION="${PROJECT_SOURCE_DIR}/resources/demo/demo.ugsession")
add_dependencies(tst_export underglass-cli)
