# Warnings apply to project targets only (never to third-party headers, which
# are included as SYSTEM by their imported targets).
function(parkstack_warnings target)
  # -Wno-restrict: GCC 12 reports a false -Wrestrict inside std::string's
  # operator+ and replace at -O3 (GCC bug 105329).
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                                            $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  if(PARKSTACK_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
    # Under -fsanitize GCC 12 inlines differently and reports a false
    # -Wmaybe-uninitialized inside std::variant<..., std::string>'s move (it
    # broke CI's ASan build on planner_settings.cpp's value_of_text when an
    # unrelated row was added). It stays a warning there and an error in every
    # other build, where the same code is checked.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_FLAGS MATCHES "-fsanitize")
      target_compile_options(${target} PRIVATE -Wno-error=maybe-uninitialized)
    endif()
  endif()
endfunction()

# One library per module: parkstack_<name>, aliased parkstack::<name> (and
# exported as parkstack::<name> by cmake/install.cmake), with public headers
# in <module>/include/parkstack/<module>/. Only those headers are installed.
function(parkstack_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(parkstack_${name} ${ARG_SOURCES})
  add_library(parkstack::${name} ALIAS parkstack_${name})
  target_include_directories(parkstack_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(parkstack_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(parkstack_${name} PROPERTIES EXPORT_NAME ${name} VERSION ${PROJECT_VERSION}
                                                     SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  parkstack_warnings(parkstack_${name})
  install(TARGETS parkstack_${name} EXPORT parkstackTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
