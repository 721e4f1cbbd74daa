# ug::input suites (label `input`), plus ug_ftir_synth, the synthetic FTIR video writer the
# tracker test runs at test time.
add_library(ugFtirSynth STATIC SyntheticFtirScene.h SyntheticFtirScene.cpp)
target_link_libraries(ugFtirSynth PUBLIC Qt6::Core opencv_core PRIVATE opencv_imgproc opencv_videoio)
ug_compile_options(ugFtirSynth)
ug_strict_qt(ugFtirSynth)

add_executable(ug_ftir_synth ug_ftir_synth.cpp)
target_link_libraries(ug_ftir_synth PRIVATE ugFtirSynth Qt6::Core)
ug_compile_options(ug_ftir_synth)
ug_strict_qt(ug_ftir_synth)

ug_add_test(NAME test_input_sources SOURCES test_input_sources.cpp
    LIBS ug::input ug::input_plugins Qt6::Gui LABELS input TIMEOUT 60)
ug_add_test(NAME test_input_session SOURCES test_input_session.cpp
    LIBS ug::input ug::input_plugins LABELS input TIMEOUT 60)
ug_add_test(NAME test_input_ftir SOURCES test_input_ftir.cpp
    LIBS ug::input ug::input_plugins ugFtirSynth opencv_imgproc LABELS input TIMEOUT 120)
target_compile_definitions(test_input_ftir PRIVATE UG_FTIR_SYNTH="$<TARGET_FILE:ug_ftir_synth>")
add_dependencies(test_input_ftir ug_ftir_synth)
ug_add_test(NAME test_input_usb SOURCES test_input_usb.cpp
    LIBS ug::input LABELS input TIMEOUT 60)
