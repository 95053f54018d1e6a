# `cmake --install`: headers, static libraries, the CLI and its plugin, and a package
# config so that a downstream project can `find_package(mot3d)` and link mot3d::core,
# mot3d::io, mot3d::eval (and mot3d::viewer when built). See examples/downstream/.
include(CMakePackageConfigHelpers)
get_property(_targets GLOBAL PROPERTY MOT3D_INSTALL_TARGETS)
get_property(_include_dirs GLOBAL PROPERTY MOT3D_INSTALL_INCLUDE_DIRS)
foreach(_dir ${_include_dirs})
  install(DIRECTORY ${_dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(TARGETS ${_targets} EXPORT mot3dTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        OBJECTS DESTINATION ${CMAKE_INSTALL_LIBDIR}/mot3d/objects INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT mot3dTargets NAMESPACE mot3d:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mot3d)
set(MOT3D_CONFIG_WITH_VIEWER ${MOT3D_WITH_VIEWER})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/mot3dConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/mot3dConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mot3d)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mot3dConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mot3dConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/mot3dConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mot3d)
