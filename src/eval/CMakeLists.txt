# KITTI-protocol CLEAR MOT, sAMOTA/AMOTA and HOTA. Depends on io, never on the viewer.
file(GLOB MOT3D_EVAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(MOT3D_EVAL_SOURCES)
  add_library(mot3d_eval STATIC ${MOT3D_EVAL_SOURCES})
else()
  add_library(mot3d_eval INTERFACE)
endif()
if(MOT3D_EVAL_SOURCES)
  target_include_directories(mot3d_eval PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(mot3d_eval PUBLIC mot3d_io mot3d_core PRIVATE nlohmann_json::nlohmann_json mot3d_warnings)
endif()
# The reference numbers depend on exact double rounding (track-score re-averaging):
# no fused multiply-add contraction, and never -ffast-math.
if(MOT3D_EVAL_SOURCES)
  target_compile_options(mot3d_eval PRIVATE -ffp-contract=off)
endif()
