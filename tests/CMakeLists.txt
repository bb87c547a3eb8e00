# One test folder per module; each holds its own CMakeLists.txt.
foreach(module ${WALKVIO_MODULES} apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
