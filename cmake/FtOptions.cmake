# Build options: each engine/backend is compiled in behind its own switch.
option(FT_WITH_BULLET "Build the Bullet physics backend" ON)
option(FT_WITH_ODE "Build the ODE physics backend" ON)
option(FT_WITH_TORCH "Build the LibTorch forecaster (model/, its tests and benchmarks)" ON)
option(FT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FT_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(GTest)
include(GoogleTest)

# the generator version and git commit are stamped into every output: core/CMakeLists.txt
# regenerates the header at every build (cmake/FtVersion.cmake)
