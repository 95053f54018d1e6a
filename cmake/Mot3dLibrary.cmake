# mot3d_add_library(<layer> SOURCES ... [PUBLIC ...] [PRIVATE ...])
# One static library per layer, mot3d_<layer> (alias mot3d::<layer>). Its public headers
# live in include/<layer>/ and nowhere else, so a library sees only the headers of the
# libraries it links: a layer that includes a header of a layer above it does not compile.
function(mot3d_add_library layer)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  set(target mot3d_${layer})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(mot3d::${layer} ALIAS ${target})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include/${layer}> $<INSTALL_INTERFACE:include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} $<BUILD_INTERFACE:mot3d_warnings>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${layer})
  set_property(GLOBAL APPEND PROPERTY MOT3D_INSTALL_TARGETS ${target})
  set_property(GLOBAL APPEND PROPERTY MOT3D_INSTALL_INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/include/${layer})
endfunction()
