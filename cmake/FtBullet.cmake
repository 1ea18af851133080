# Imported target ft_bullet_float64 from Debian's float64 Bullet build, and FT_BULLET_FOUND.
# Its config file gives paths relative to BULLET_ROOT_DIR and the definition
# BT_USE_DOUBLE_PRECISION, which every translation unit that includes Bullet headers must be
# compiled with (or it crashes).
if(TARGET ft_bullet_float64)
  return()
endif()
set(FT_BULLET_FOUND FALSE)
find_file(FT_BULLET_F64_CONFIG BulletConfig-float64.cmake
          PATHS /usr/lib/x86_64-linux-gnu/cmake/bullet /usr/lib/cmake/bullet /usr/local/lib/cmake/bullet
                ${CMAKE_LIBRARY_ARCHITECTURE}
          PATH_SUFFIXES cmake/bullet)
if(NOT FT_BULLET_F64_CONFIG)
  return()
endif()
include(${FT_BULLET_F64_CONFIG})
set(_ft_bullet_libs)
foreach(_lib LinearMath-float64 BulletCollision-float64 BulletDynamics-float64)
  find_library(_ft_lib_${_lib} ${_lib} HINTS ${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS})
  if(NOT _ft_lib_${_lib})
    return()
  endif()
  list(PREPEND _ft_bullet_libs ${_ft_lib_${_lib}})
endforeach()
add_library(ft_bullet_float64 INTERFACE IMPORTED GLOBAL)
target_include_directories(ft_bullet_float64 INTERFACE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
string(REPLACE "-D" "" _ft_bullet_defs "${BULLET_DEFINITIONS}")
target_compile_definitions(ft_bullet_float64 INTERFACE ${_ft_bullet_defs})
target_link_libraries(ft_bullet_float64 INTERFACE ${_ft_bullet_libs})
set(FT_BULLET_VERSION ${BULLET_VERSION_STRING})
set(FT_BULLET_FOUND TRUE)
