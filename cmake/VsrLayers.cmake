# vsr_add_layer(<name> SOURCES ... [DEPENDS ...] [PRIVATE_DEPENDS ...])
#
# One layer of libvsrover = one folder libvsrover/<name>/ with include/vsrover/<name>/ (public
# headers), src/ (implementation) and test/ (unit tests beside the code). Each layer is its own
# library target vsrover::<name>; a layer sees only the headers of the layers it DEPENDS on, so
# the build itself enforces "lower layers never include higher ones".
function(vsr_add_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  set(target vsrover_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(vsrover::${name} ALIAS ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_DEPENDS}
                                  PRIVATE ${ARG_PRIVATE_DEPENDS} $<BUILD_INTERFACE:vsr_warnings>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME ${name}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    POSITION_INDEPENDENT_CODE ON)
  install(TARGETS ${target} EXPORT vsroverTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY VSR_LAYERS ${name})
endfunction()

# vsr_add_executable(<name> SOURCES ... [LIBS ...]): a program in apps/ or calib/, installed.
function(vsr_add_executable name)
  cmake_parse_arguments(ARG "NO_INSTALL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} vsr_warnings)
  vsr_reuse_pch(${name} vsr_pch_programs)
  if(NOT ARG_NO_INSTALL)
    install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endfunction()
