# A project that uses an installed trampedach through find_package
# (make test configures it with CMAKE_PREFIX_PATH set to the test prefix).
cmake_minimum_required(VERSION 3.13)
project(uses_trampedach C)
find_package(trampedach 0.1 REQUIRED)
add_executable(installed ../c/installed.c)
target_link_libraries(installed PRIVATE trampedach::trampedach)
set_target_properties(installed PROPERTIES BUILD_RPATH_USE_LINK_PATH TRUE)
