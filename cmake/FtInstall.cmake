# `cmake --install BUILD --prefix P`:
#   P/bin/{generate-dataset,run-benchmark,train-forecaster}   the tools (run from any folder)
#   P/lib/futuretracks/*.so      what the tools load on demand (ft_add_module, FtHelpers.cmake)
#   P/share/futuretracks/{checkpoints/,recipe.json}            what they load (core/data_dir.h)
#   P/include/futuretracks/{core,metrics}/*.h                  the metric library's headers
#   P/lib/libft_{core,metrics}.a, P/lib/cmake/futuretracks/     find_package(futuretracks)
# find_package(futuretracks) gives futuretracks::metrics (FVMD, FVMD(S), Best-of-K, MSE, kappa,
# LRTL; docs/metrics.md) and futuretracks::core.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

foreach(_tool generate-dataset run-benchmark train-forecaster)
  if(TARGET ${_tool})
    install(TARGETS ${_tool} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/model/checkpoints/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/futuretracks/checkpoints)
install(FILES ${PROJECT_SOURCE_DIR}/model/recipe.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/futuretracks)

set(_ft_include ${CMAKE_INSTALL_INCLUDEDIR}/futuretracks)
foreach(_dir core metrics)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${_dir}/ DESTINATION ${_ft_include}/${_dir}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES ${CMAKE_BINARY_DIR}/generated/core/version.h ${CMAKE_BINARY_DIR}/generated/core/config.h
        DESTINATION ${_ft_include}/core)

install(TARGETS ft_core ft_metrics EXPORT futuretracksTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${_ft_include})
set(_ft_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/futuretracks)
install(EXPORT futuretracksTargets NAMESPACE futuretracks:: DESTINATION ${_ft_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/futuretracksConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/futuretracksConfig.cmake
                              INSTALL_DESTINATION ${_ft_cmake_dir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/futuretracksConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/futuretracksConfig.cmake
              ${CMAKE_BINARY_DIR}/futuretracksConfigVersion.cmake
        DESTINATION ${_ft_cmake_dir})
