# A project that uses an installed trampedach through find_package
# (make test configures it with CMAKE_PREFIX_PATH set to the test prefix).
# REQUEST is the version asked for (tests/cmake/versions.sh tries several);
# the default is the oldest minor this SONAME (libtrampedach.so.0) serves.
cmake_minimum_required(VERSION 3.13)
project(uses_trampedach C)
if(NOT DEFINED REQUEST)
  set(REQUEST 0.1)
endif()
find_package(trampedach ${REQUEST} REQUIRED)
add_executable(installed ../c/installed.c)
target_link_libraries(installed PRIVATE trampedach::trampedach)
set_target_properties(installed PROPERTIES BUILD_RPATH_USE_LINK_PATH TRUE)
# The static library, with the system libraries its target carries.
add_executable(installed_static ../c/installed.c)
target_link_libraries(installed_static PRIVATE trampedach::trampedach_static)
