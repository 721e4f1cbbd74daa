# ug::sim — paint physics. Plain C++20: no Qt, no files, no colour spaces.
add_library(ugSim STATIC
    TiledGrid.h TiledGrid.cpp
    CanvasState.h CanvasState.cpp
    Pigment.h Medium.h
)
add_library(ug::sim ALIAS ugSim)
ug_expose_headers(ugSim sim)
target_link_libraries(ugSim PUBLIC Threads::Threads)
set_target_properties(ugSim PROPERTIES POSITION_INDEPENDENT_CODE ON)
ug_compile_options(ugSim)
