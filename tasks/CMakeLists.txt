# One folder per task family: tasks/<family>/CMakeLists.txt calls lwm_add_plugin(KIND family).
file(GLOB LWM_FAMILY_FOLDERS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${LWM_FAMILY_FOLDERS})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
