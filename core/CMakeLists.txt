# core/version.h: the version and the current git commit, refreshed at every build
set(_ft_version_args -DFT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DFT_VERSION_IN=${CMAKE_CURRENT_SOURCE_DIR}/version.h.in
    -DFT_VERSION_OUT=${CMAKE_BINARY_DIR}/generated/core/version.h
    -DPROJECT_VERSION=${PROJECT_VERSION})
execute_process(COMMAND ${CMAKE_COMMAND} ${_ft_version_args}
                -P ${PROJECT_SOURCE_DIR}/cmake/FtVersion.cmake)  # present before the first build
add_custom_target(ft_version
  COMMAND ${CMAKE_COMMAND} ${_ft_version_args} -P ${PROJECT_SOURCE_DIR}/cmake/FtVersion.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/core/version.h
  COMMENT "futuretracks: stamping the git commit"
  VERBATIM)
ft_add_library(core
  SOURCES error.cc atomic_file.cc npy.cc json_io.cc json_reader.cc png.cc rng.cc progress.cc
          checksum.cc parallel_for.cc tool_main.cc data_dir.cc shard.cc regular_file.cc
          shared_library.cc malloc_policy.cc writer_lock.cc stop_signal.cc byte_size.cc
          system_resources.cc base64.cc query_grid.cc
  PUBLIC_LIBS nlohmann_json::nlohmann_json Eigen3::Eigen Threads::Threads
  PRIVATE_LIBS OpenSSL::Crypto PNG::PNG ${CMAKE_DL_LIBS})
# core/shared_library.h: the folder of the libraries loaded on demand (ft_add_module), from bin/
file(RELATIVE_PATH _ft_reldir ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/${FT_MODULE_DIR})
set_source_files_properties(shared_library.cc PROPERTIES
                            COMPILE_DEFINITIONS FT_PROGRAM_LIBRARY_RELDIR="${_ft_reldir}")
# the generated headers: core/version.h (this file) and core/config.h (the top-level file)
target_include_directories(ft_core PUBLIC $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>)
add_dependencies(ft_core ft_version)
