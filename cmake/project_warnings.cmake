# Warnings apply to project targets only (never to third-party headers, which
# are included as SYSTEM by their imported targets).
function(parkstack_warnings target)
  # -Wno-restrict: GCC 12 reports a false -Wrestrict inside std::string's
  # operator+ and replace at -O3 (GCC bug 105329).
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wno-restrict)
  if(PARKSTACK_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# One library per module: parkstack_<name>, aliased parkstack::<name>, with
# public headers in <module>/include/parkstack/<module>/.
function(parkstack_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(parkstack_${name} ${ARG_SOURCES})
  add_library(parkstack::${name} ALIAS parkstack_${name})
  target_include_directories(parkstack_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(parkstack_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  parkstack_warnings(parkstack_${name})
endfunction()
