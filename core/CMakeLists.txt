configure_file(version.h.in ${CMAKE_BINARY_DIR}/generated/core/version.h @ONLY)
ft_add_library(core
  SOURCES error.cc atomic_file.cc npy.cc json_io.cc json_reader.cc rng.cc progress.cc checksum.cc
  PUBLIC_LIBS nlohmann_json::nlohmann_json Eigen3::Eigen Threads::Threads
  PRIVATE_LIBS OpenSSL::Crypto)
target_include_directories(ft_core PUBLIC ${CMAKE_BINARY_DIR}/generated)
find_package(PNG REQUIRED)
target_sources(ft_core PRIVATE png.cc)
target_link_libraries(ft_core PRIVATE PNG::PNG)
