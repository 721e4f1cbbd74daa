# ug::core — the project document and everything that is not a widget. QtCore/QtGui only.
add_library(ugCore STATIC
    Document.h
    Project.h Project.cpp
    ProjectStore.h ProjectStore.cpp
    CanvasCodec.h CanvasCodec.cpp
    BrushPresetJson.h BrushPresetJson.cpp
    Palette.h Palette.cpp
    ColorConfig.h ColorConfig.cpp
    ToolSettings.h ToolSettings.cpp
    ToolEngine.h ToolEngine.cpp
    FrameSimulation.h FrameSimulation.cpp
    SessionReplayer.h SessionReplayer.cpp
    LiveSessionRecorder.h LiveSessionRecorder.cpp
    Exporter.h Exporter.cpp
    Resimulator.h Resimulator.cpp
    OnionSkin.h OnionSkin.cpp
    Flipbook.h Flipbook.cpp
    Guide.h Guide.cpp
    ProjectFill.h ProjectFill.cpp
    LayerModel.h LayerModel.cpp
    TimelineModel.h TimelineModel.cpp
    Autosaver.h Autosaver.cpp
    commands/CommandIds.h
    commands/StructureCommands.h commands/StructureCommands.cpp
    commands/FrameCommands.h commands/FrameCommands.cpp
    commands/LayerCommands.h commands/LayerCommands.cpp
)
add_library(ug::core ALIAS ugCore)
set_target_properties(ugCore PROPERTIES AUTOMOC ON)
ug_expose_headers(ugCore core)
target_link_libraries(ugCore
    PUBLIC ug::sim ug::input Qt6::Core Qt6::Gui
    PRIVATE Qt6::Concurrent PkgConfig::SQLITE3 PkgConfig::ZSTD PkgConfig::OCIO PkgConfig::OIIO)
ug_compile_options(ugCore)
target_compile_definitions(ugCore PRIVATE UG_VERSION_STRING="${PROJECT_VERSION}")
ug_strict_qt(ugCore)
qt_add_resources(ugCore ugcore_pigments PREFIX /underglass BASE ${CMAKE_SOURCE_DIR}/resources
    FILES ${CMAKE_SOURCE_DIR}/resources/pigments/curtis.json)
qt_add_resources(ugCore ugcore_ocio PREFIX /underglass BASE ${CMAKE_SOURCE_DIR}/resources
    FILES ${CMAKE_SOURCE_DIR}/resources/ocio/config.ocio)
