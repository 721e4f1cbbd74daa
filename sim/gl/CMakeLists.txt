# ug::sim_gl — the GL 4.3 compute backend of ug::sim. QtGui's OpenGL only (context, offscreen
# surface, 4.3 core functions); ug::sim itself stays plain C++.
add_library(ugSimGl STATIC
    GlContext.h GlContext.cpp
    GlStepper.h GlStepper.cpp
    GlBackend.h GlBackend.cpp
    GlCompositor.h GlCompositor.cpp Compositor.glsl.h
    OcioDisplayPass.h OcioDisplayPass.cpp
    ops/Common.glsl.h
    ops/Occupancy.glsl.h
    ops/WaterVelocity.glsl.h
    ops/RelaxDivergence.glsl.h
    ops/FluxTransport.glsl.h
    ops/PaperTransfer.glsl.h
    ops/PushTransport.glsl.h
    ops/ToolKernels.glsl.h
    ops/PaintDrying.glsl.h
)
add_library(ug::sim_gl ALIAS ugSimGl)
# The CPU stage headers (sim/ops) include their siblings as "TiledGrid.h".
target_include_directories(ugSimGl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(ugSimGl PUBLIC ug::sim PRIVATE Qt6::Gui Qt6::OpenGL)
set_target_properties(ugSimGl PROPERTIES POSITION_INDEPENDENT_CODE ON)
ug_compile_options(ugSimGl)
ug_strict_qt(ugSimGl)
