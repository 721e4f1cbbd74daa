# Executables. Thin: parsing and wiring only; the work is in ug::core, ug::input, ug::ui.
set(UG_CLI_SOURCES
    cli/main.cpp cli/CliCommand.h cli/CliUtil.h cli/CliUtil.cpp
    cli/NewCommand.cpp cli/InfoCommand.cpp
)
foreach(extra TrackCommand.cpp ReplayCommand.cpp ExportCommand.cpp)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/${extra})
        list(APPEND UG_CLI_SOURCES cli/${extra})
    endif()
endforeach()
add_executable(underglass-cli ${UG_CLI_SOURCES})
target_link_libraries(underglass-cli PRIVATE ug::core Qt6::Core)
if(TARGET ug::input)
    target_link_libraries(underglass-cli PRIVATE ug::input)
endif()
target_compile_definitions(underglass-cli PRIVATE UG_VERSION="${PROJECT_VERSION}")
ug_compile_options(underglass-cli)
ug_strict_qt(underglass-cli)
install(TARGETS underglass-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(UG_BUILD_GUI AND TARGET ug::ui)
    add_executable(underglass gui/main.cpp)
    target_link_libraries(underglass PRIVATE ug::ui Qt6::Widgets)
    target_compile_definitions(underglass PRIVATE UG_VERSION="${PROJECT_VERSION}")
    ug_compile_options(underglass)
    ug_strict_qt(underglass)
    install(TARGETS underglass RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
