ug_add_test(NAME tst_export SOURCES tst_export.cpp LIBS ug::core PkgConfig::OIIO LABELS export TIMEOUT 600)
target_compile_definitions(tst_export PRIVATE UG_CLI="$<TARGET_FILE:underglass-cli>"
                                             UG_TEST_SESSION="${PROJECT_SOURCE_DIR}/resources/demo/demo.ugsession")
add_dependencies(tst_export underglass-cli)
# track's CLI tests run it on a synthetic FTIR video (tests/input's writer).
if(TARGET ug_ftir_synth)
    target_compile_definitions(tst_export PRIVATE UG_FTIR_SYNTH="$<TARGET_FILE:ug_ftir_synth>")
    add_dependencies(tst_export ug_ftir_synth)
endif()
# File > Export and the files already there, and the pattern as the format or Browse changes it.
ug_add_test(NAME tst_exportdialog_files SOURCES tst_exportdialog_files.cpp LIBS ug::ui LABELS export ui XVFB TIMEOUT 120)
