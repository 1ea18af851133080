# Build options. Each optional backend takes AUTO, ON or OFF:
#   AUTO  build it when its Debian package is found (the default)
#   ON    build it, and fail at configure time when the package is missing
#   OFF   leave it out
# After this file, FT_WITH_<NAME> is a plain ON/OFF variable for the CMake code below, and the
# generated header core/config.h defines FT_WITH_<NAME> as 1 or 0 for C++ (cmake/config.h.in;
# BULLET, ODE and TORCH: no C++ code depends on PYTHON, which only adds the folder python/).
set(_ft_backends BULLET ODE TORCH PYTHON)
set(_ft_doc_BULLET "Bullet physics backend (libbullet-dev, float64 build)")
set(_ft_doc_ODE "ODE physics backend (libode-dev)")
set(_ft_doc_TORCH "LibTorch forecaster: model/, train-forecaster, the learned methods (libtorch-dev)")
set(_ft_doc_PYTHON "Python module futuretracks: python/ (pybind11-dev, python3-dev, python3-numpy)")
foreach(_b ${_ft_backends})
  set(FT_WITH_${_b} AUTO CACHE STRING "${_ft_doc_${_b}}: AUTO, ON or OFF")
  set_property(CACHE FT_WITH_${_b} PROPERTY STRINGS AUTO ON OFF)
endforeach()
option(FT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FT_BUILD_PERF "Build the speed programs in perf/ (Google Benchmark)" ON)

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(PNG REQUIRED)
find_package(GTest)
include(GoogleTest)

# ft_resolve_backend(NAME FOUND): turns FT_WITH_NAME (AUTO/ON/OFF) into ON or OFF given whether
# the package was found, failing when ON was asked of a missing package.
function(ft_resolve_backend name found)
  string(TOUPPER "${FT_WITH_${name}}" _want)
  if(_want STREQUAL "AUTO")
    set(_on ${found})
  elseif(_want MATCHES "^(ON|YES|TRUE|1)$")
    if(NOT found)
      message(FATAL_ERROR "futuretracks: FT_WITH_${name}=ON but ${_ft_doc_${name}} was not found; "
                          "install it (scripts/setup.sh) or configure with -DFT_WITH_${name}=OFF")
    endif()
    set(_on TRUE)
  elseif(_want MATCHES "^(OFF|NO|FALSE|0)$")
    set(_on FALSE)
  else()
    message(FATAL_ERROR "futuretracks: FT_WITH_${name} is '${FT_WITH_${name}}'; expected AUTO, ON or OFF")
  endif()
  if(_on)
    set(FT_WITH_${name} ON PARENT_SCOPE)
    set(FT_WITH_${name}_01 1 PARENT_SCOPE)
  else()
    set(FT_WITH_${name} OFF PARENT_SCOPE)
    set(FT_WITH_${name}_01 0 PARENT_SCOPE)
  endif()
  message(STATUS "futuretracks: ${_ft_doc_${name}}: ${_on} (FT_WITH_${name}=${FT_WITH_${name}})")
endfunction()

# Bullet (cmake/FtBullet.cmake defines ft_bullet_float64 when found)
include(FtBullet)
ft_resolve_backend(BULLET "${FT_BULLET_FOUND}")

# ODE
find_package(PkgConfig REQUIRED)
pkg_check_modules(FT_ODE QUIET IMPORTED_TARGET GLOBAL ode)
ft_resolve_backend(ODE "${FT_ODE_FOUND}")

# LibTorch (its imported targets are made here, so every folder below sees them)
if(NOT FT_WITH_TORCH MATCHES "^([Oo][Ff][Ff]|NO|FALSE|0)$")
  find_package(Torch QUIET)
endif()
ft_resolve_backend(TORCH "${Torch_FOUND}")

# Python (pybind11 over the system interpreter, whose packages scripts/setup.sh installs:
# python3-numpy, python3-pytest, python3-torch; -DPython3_EXECUTABLE=... picks another)
if(NOT FT_WITH_PYTHON MATCHES "^([Oo][Ff][Ff]|NO|FALSE|0)$")
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 QUIET COMPONENTS Interpreter Development.Module NumPy)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
endif()
if(Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
  ft_resolve_backend(PYTHON TRUE)
else()
  ft_resolve_backend(PYTHON FALSE)
endif()
