# ug::input — every input device behind one interface (InputSource), sessions, FTIR tracking,
# USB discovery. Knows nothing of the document: links Qt Core/Gui, OpenCV and libusb only.
add_library(ugInput STATIC
    Contact.h Contact.cpp
    Footprint.h Footprint.cpp
    ContactJson.h ContactJson.cpp
    VelocityEstimator.h VelocityEstimator.cpp
    PointerClock.h
    InputSource.h InputSource.cpp
    InputSourceFactory.h
    InputSourceInfo.h
    InputRegistry.h InputRegistry.cpp
    InputRouter.h InputRouter.cpp
    FootprintFeatures.h FootprintFeatures.cpp
    FootprintClassifier.h FootprintClassifier.cpp
    ToolMapper.h ToolMapper.cpp
    FtirSettings.h FtirSettings.cpp
    FtirCalibration.h FtirCalibration.cpp
    VariantValue.h VariantValue.cpp
    FtirCornerCalibrator.h FtirCornerCalibrator.cpp
    FtirCapture.h FtirCapture.cpp
    FtirTracker.h FtirTracker.cpp
    UsbDeviceInfo.h UsbDeviceInfo.cpp
    UsbDeviceClassifier.h UsbDeviceClassifier.cpp
    UsbScan.h UsbScan.cpp
    UsbDiscovery.h UsbDiscovery.cpp
    SessionHeader.h SessionHeader.cpp
    SessionCommand.h
    SessionEvent.h
    SessionSink.h
    SessionClock.h
    SessionWriter.h SessionWriter.cpp
    SessionReader.h SessionReader.cpp
    SessionPlayer.h SessionPlayer.cpp
)
add_library(ug::input ALIAS ugInput)
ug_expose_headers(ugInput input)
set_target_properties(ugInput PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
# FtirTracker's interface takes cv::Mat: opencv_core is public, the rest private.
target_link_libraries(ugInput
    PUBLIC Qt6::Core Qt6::Gui opencv_core
    PRIVATE opencv_imgproc opencv_video opencv_videoio opencv_calib3d PkgConfig::LIBUSB)
ug_compile_options(ugInput)
ug_strict_qt(ugInput)

# The sources are Qt plugins, built static: link ug::input_plugins (which imports them all)
# and InputRegistry lists them from their metadata before instantiating any.
function(ug_input_plugin name)
    cmake_parse_arguments(P "" "" "SOURCES;LIBS" ${ARGN})
    add_library(${name} STATIC ${P_SOURCES})
    set_target_properties(${name} PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
    target_compile_definitions(${name} PRIVATE QT_STATICPLUGIN)
    target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/plugins)
    target_link_libraries(${name} PUBLIC ugInput ${P_LIBS})
    ug_compile_options(${name})
    ug_strict_qt(${name})
endfunction()

ug_input_plugin(ugInputMousePlugin SOURCES
    plugins/mouse/MouseSource.h plugins/mouse/MouseSource.cpp
    plugins/mouse/MousePlugin.h plugins/mouse/MousePlugin.cpp plugins/mouse/mouse.json)
ug_input_plugin(ugInputTabletPlugin SOURCES
    plugins/tablet/TabletSource.h plugins/tablet/TabletSource.cpp
    plugins/tablet/TabletPlugin.h plugins/tablet/TabletPlugin.cpp plugins/tablet/tablet.json)
ug_input_plugin(ugInputTouchPlugin SOURCES
    plugins/touch/TouchSource.h plugins/touch/TouchSource.cpp
    plugins/touch/TouchPlugin.h plugins/touch/TouchPlugin.cpp plugins/touch/touch.json)
ug_input_plugin(ugInputFtirPlugin SOURCES
    plugins/ftir/FtirSource.h plugins/ftir/FtirSource.cpp
    plugins/ftir/FtirPlugin.h plugins/ftir/FtirPlugin.cpp plugins/ftir/ftir.json
    LIBS opencv_core)

# Q_IMPORT_PLUGIN must be compiled into the executable: an object library guarantees it.
add_library(ugInputPlugins OBJECT plugins/ImportPlugins.cpp)
add_library(ug::input_plugins ALIAS ugInputPlugins)
target_link_libraries(ugInputPlugins PUBLIC ugInputMousePlugin ugInputTabletPlugin ugInputTouchPlugin ugInputFtirPlugin)
ug_compile_options(ugInputPlugins)
