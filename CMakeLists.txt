cmake_minimum_required(VERSION 3.25)
project(Underglass VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Paint-on-glass animation with physically simulated media")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(UG_WERROR "Treat warnings in our own code as errors" OFF)
option(UG_BUILD_TESTS "Build the Qt Test suites" ON)
option(UG_BUILD_BENCHMARKS "Build the benchmarks (tests/benchmarks)" ON)
option(UG_BUILD_GUI "Build the widget library and the GUI" ON)

include(GNUInstallDirs)
include(cmake/Underglass.cmake)

find_package(Threads REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Test Concurrent LinguistTools)
find_package(PkgConfig REQUIRED)
# OpenColorIO's CMake package is broken on Debian 12: use its pkg-config file.
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc video videoio calib3d)

set(CMAKE_AUTOMOC OFF)

add_subdirectory(sim)
add_subdirectory(core)
add_subdirectory(input)
if(UG_BUILD_GUI)
    add_subdirectory(ui)
endif()
add_subdirectory(app)
add_subdirectory(resources)
add_subdirectory(translations)

if(UG_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
add_subdirectory(packaging)
