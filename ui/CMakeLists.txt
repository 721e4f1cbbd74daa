# ug::ui — the Qt Widgets application: main window, the OpenGL canvas view, docks, dialogs.
# The only library that links QtWidgets; everything it shows comes from ug::core and ug::input.
add_library(ugUi STATIC
    MainWindow.h MainWindow.cpp
    ProjectSession.h ProjectSession.cpp
    SimulationController.h SimulationController.cpp
    CanvasView.h CanvasView.cpp
    CanvasWindow.h CanvasWindow.cpp
    ToolsDock.h ToolsDock.cpp
    CameraTableDialog.h CameraTableDialog.cpp
    BrushPresetDialog.h BrushPresetDialog.cpp
    FootprintPreview.h FootprintPreview.cpp
    PaletteDock.h PaletteDock.cpp
    PigmentDialog.h PigmentDialog.cpp
    PigmentSwatch.h PigmentSwatch.cpp
    LayersDock.h LayersDock.cpp
    DryingDock.h DryingDock.cpp
    MediumNames.h MediumNames.cpp
    StrokeCommand.h StrokeCommand.cpp
    UndoBudget.h UndoBudget.cpp
    ExportDialog.h ExportDialog.cpp
    NewProjectDialog.h NewProjectDialog.cpp
    ProjectIo.h ProjectIo.cpp
    PaintLibrary.h PaintLibrary.cpp
    PaintLibraryDock.h PaintLibraryDock.cpp
    LanguageSetting.h LanguageSetting.cpp
    FrameRenderer.h FrameRenderer.cpp
    BackgroundRenderer.h BackgroundRenderer.cpp
    ThumbnailCache.h ThumbnailCache.cpp
    TimelineDelegate.h TimelineDelegate.cpp
    TimelineDock.h TimelineDock.cpp
    FrameOperations.h FrameOperations.cpp
    OnionSkinCache.h OnionSkinCache.cpp
    OnionSkinDock.h OnionSkinDock.cpp
    FlipbookCache.h FlipbookCache.cpp
    FlipbookPlayer.h FlipbookPlayer.cpp
    GuidesDock.h GuidesDock.cpp
    RippleRunner.h RippleRunner.cpp
    RippleDiffDialog.h RippleDiffDialog.cpp
)
add_library(ug::ui ALIAS ugUi)
set_target_properties(ugUi PROPERTIES AUTOMOC ON)
ug_expose_headers(ugUi ui)
target_link_libraries(ugUi
    PUBLIC ug::core ug::input ugInputMousePlugin ugInputTabletPlugin ugInputTouchPlugin ugInputFtirPlugin Qt6::Widgets Qt6::OpenGLWidgets Qt6::OpenGL
    PRIVATE Qt6::Concurrent)
# The GL simulation backend for interaction (chosen at run time, CPU fallback).
if(TARGET ug::sim_gl)
    target_link_libraries(ugUi PRIVATE ug::sim_gl)
    target_compile_definitions(ugUi PRIVATE UG_HAVE_SIM_GL)
endif()
ug_compile_options(ugUi)
ug_strict_qt(ugUi)
# The pointer plugins are imported by MainWindow.cpp (Q_IMPORT_PLUGIN), which every GUI
# executable links, so linking ug::ui is enough to get mouse, tablet and touch input.
