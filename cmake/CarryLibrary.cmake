# carry_library(TARGET EXPORT_NAME HEADERS h1 h2 ...): makes TARGET part of the
# installed package as carry::EXPORT_NAME and installs its public headers under
# include/carry/, keeping their paths from the source root, so that code built
# against the installed package includes them as it does in the tree
# ("sandbox/model/scenario.h"). Headers not listed are private to the library.
function(carry_library target export_name)
  cmake_parse_arguments(ARG "" "" "HEADERS" ${ARGN})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/carry>)
  foreach(h IN LISTS ARG_HEADERS)
    if(IS_ABSOLUTE "${h}")
      set(path "${h}")
    else()
      set(path "${CMAKE_CURRENT_SOURCE_DIR}/${h}")
    endif()
    if(path MATCHES "^${PROJECT_BINARY_DIR}")
      file(RELATIVE_PATH rel "${CMAKE_CURRENT_BINARY_DIR}/generated" "${path}")
    else()
      file(RELATIVE_PATH rel "${PROJECT_SOURCE_DIR}" "${path}")
    endif()
    get_filename_component(dir "${rel}" DIRECTORY)
    install(FILES "${path}" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/carry/${dir}")
  endforeach()
  install(TARGETS ${target} EXPORT carryTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()
