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
  # A sanitized static archive references the sanitizer runtimes: whoever links the
  # installed library must link them too (in the tree, add_link_options does it).
  if(MOT3D_SANITIZER_LINK_FLAGS)
    target_link_options(${target} INTERFACE $<INSTALL_INTERFACE:${MOT3D_SANITIZER_LINK_FLAGS}>)
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${layer})
  set_property(GLOBAL APPEND PROPERTY MOT3D_INSTALL_TARGETS ${target})
  set_property(GLOBAL APPEND PROPERTY MOT3D_INSTALL_INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/include/${layer})
endfunction()
