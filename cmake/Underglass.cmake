# Helpers shared by every target of the project.

# Each library's headers are reachable as <lib/Header.h> only by targets that link the
# library: the folder is exposed through a private include root holding one link, so a
# wrong-way include (sim including core, input including the document) fails to compile.
function(ug_expose_headers target folder)
    set(root "${CMAKE_BINARY_DIR}/include/${folder}")
    file(MAKE_DIRECTORY "${root}")
    if(NOT EXISTS "${root}/${folder}")
        file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}" "${root}/${folder}" SYMBOLIC)
    endif()
    target_include_directories(${target} PUBLIC "$<BUILD_INTERFACE:${root}>")
endfunction()

# Warnings for our own code; errors in CI (UG_WERROR).
function(ug_compile_options target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
    if(UG_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
endfunction()

# Strict Qt for every target that uses Qt.
function(ug_strict_qt target)
    target_compile_definitions(${target} PRIVATE QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII
        QT_NO_KEYWORDS QT_NO_NARROWING_CONVERSIONS_IN_CONNECT QT_NO_URL_CAST_FROM_STRING
        QT_USE_QSTRINGBUILDER)
endfunction()

# A Qt Test suite registered with CTest under the given labels.
# ug_add_test(NAME name SOURCES ... LIBS ... LABELS ... [XVFB] [TIMEOUT s])
function(ug_add_test)
    cmake_parse_arguments(T "XVFB" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
    add_executable(${T_NAME} ${T_SOURCES})
    set_target_properties(${T_NAME} PROPERTIES AUTOMOC ON)
    target_link_libraries(${T_NAME} PRIVATE Qt6::Test ${T_LIBS})
    target_compile_definitions(${T_NAME} PRIVATE
        UG_SOURCE_DIR="${CMAKE_SOURCE_DIR}" UG_BINARY_DIR="${CMAKE_BINARY_DIR}"
        UG_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
    ug_compile_options(${T_NAME})
    ug_strict_qt(${T_NAME})
    if(T_XVFB)
        find_program(XVFB_RUN xvfb-run REQUIRED)
        add_test(NAME ${T_NAME} COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:${T_NAME}>)
    else()
        add_test(NAME ${T_NAME} COMMAND ${T_NAME})
        set_tests_properties(${T_NAME} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
    endif()
    if(NOT T_TIMEOUT)
        set(T_TIMEOUT 300)
    endif()
    set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
endfunction()

# A benchmark program (tests/benchmarks): prints `BENCH <name> <value> <unit>` lines.
function(ug_add_benchmark)
    cmake_parse_arguments(B "" "NAME" "SOURCES;LIBS" ${ARGN})
    add_executable(${B_NAME} ${B_SOURCES})
    set_target_properties(${B_NAME} PROPERTIES AUTOMOC ON)
    target_link_libraries(${B_NAME} PRIVATE Qt6::Test ${B_LIBS})
    ug_compile_options(${B_NAME})
    ug_strict_qt(${B_NAME})
endfunction()
